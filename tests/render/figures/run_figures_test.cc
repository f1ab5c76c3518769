#include "render/figures/run_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "render/canvas/surface_grid.h"
#include "src/base/angles.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/control/gpi/gpi_policy_file.h"
#include "src/run/run_job.h"
#include "src/scenario/gpi_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"

namespace safetrack {
namespace {
namespace fs = std::filesystem;

// A short P run: fast, deterministic, and it leaves the reference enough to
// have errors worth drawing.
struct SimulatedRun {
  Scenario scenario;
  TrajectoryRecord record;
  std::shared_ptr<const GpiSolution> gpi_solution;
  RunFigureInput input(const std::string& label) const {
    return {label, &scenario, &record, gpi_solution, {}};
  }
};

SimulatedRun ShortRun(ControllerKind controller, int steps) {
  SimulatedRun run;
  run.scenario = DefaultScenario();
  run.scenario.controller = controller;
  SetSteps(steps, &run.scenario);
  run.record = RunScenario(run.scenario, false).record;
  return run;
}

const LineSeries* FindLine(const Axes& axes, const std::string& label) {
  for (const LineSeries& line : axes.lines) {
    if (line.label == label) return &line;
  }
  return nullptr;
}

std::vector<std::string> Names(const std::vector<RunFigure>& figures) {
  std::vector<std::string> names;
  for (const RunFigure& figure : figures) names.push_back(figure.name);
  return names;
}

// A temporary folder per test, removed afterwards.
class RunFiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("run_figures_test." + std::to_string(::getpid()) + "." +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // The default scenario on a tiny GPI grid (a solve of a few tens of
  // milliseconds), its policy in the test folder rather than the cache.
  Scenario TinyGpiScenario() const {
    Scenario scenario = DefaultScenario();
    scenario.controller = ControllerKind::kGpi;
    scenario.gpi.error_points = {9, 9};
    scenario.gpi.heading_points = 8;
    scenario.gpi.v_points = 3;
    scenario.gpi.w_points = 5;
    scenario.gpi.lookup = GpiLookup::kNearest;
    scenario.gpi.policy_path = (root_ / "tiny.policy").string();
    SolveGpiToFile(scenario, MakeScenarioGpiProblem(scenario),
                   scenario.gpi.policy_path, nullptr);
    SetSteps(20, &scenario);
    return scenario;
  }

  fs::path root_;
};

TEST_F(RunFiguresTest, TrajectoryDrawsTheSamplesPositions) {
  const SimulatedRun run = ShortRun(ControllerKind::kCec, 30);
  const Figure figure = TrajectoryFigure({run.input("CEC")});
  ASSERT_EQ(figure.axes.size(), 1u);
  const Axes& axes = figure.axes[0];
  EXPECT_TRUE(axes.equal_aspect);
  EXPECT_EQ(axes.x_label, "x (m)");
  EXPECT_EQ(axes.y_label, "y (m)");
  EXPECT_EQ(axes.x_min, run.scenario.world.x_limits.lower);
  EXPECT_EQ(axes.y_max, run.scenario.world.y_limits.upper);
  const LineSeries* path = FindLine(axes, "CEC");
  ASSERT_NE(path, nullptr);
  EXPECT_EQ(path->color, kSeriesColors[0]);
  ASSERT_EQ(path->x.size(), run.record.samples.size());
  for (std::size_t k = 0; k < path->x.size(); ++k) {
    EXPECT_EQ(path->x[k], run.record.samples[k].pose.x);
    EXPECT_EQ(path->y[k], run.record.samples[k].pose.y);
  }
  const LineSeries* reference = FindLine(axes, "reference");
  ASSERT_NE(reference, nullptr);
  EXPECT_FALSE(reference->dash_pt.empty());
  EXPECT_EQ(reference->x.back(), run.record.samples.back().reference.x);
  EXPECT_EQ(axes.circles[0].fill, kObstacleColor);
  // The P controller keeps no margin: obstacles without rings.
  const SimulatedRun p = ShortRun(ControllerKind::kP, 5);
  EXPECT_EQ(TrajectoryFigure({p.input("P")}).axes[0].circles.size(),
            p.scenario.world.obstacles.size());
}

TEST_F(RunFiguresTest, TrajectoryDrawsTheMarginOfACecRun) {
  const SimulatedRun run = ShortRun(ControllerKind::kCec, 4);
  const Figure figure = TrajectoryFigure({run.input("CEC")});
  const auto& circles = figure.axes[0].circles;
  const std::size_t obstacles = run.scenario.world.obstacles.size();
  ASSERT_EQ(circles.size(), 2 * obstacles);
  // What is drawn is what the controller keeps at its next step: the
  // margin and the noise term, 0.04 + 3 x 0.04 m.
  const double margin_m = DrawnMargin(run.scenario);
  EXPECT_DOUBLE_EQ(margin_m, run.scenario.cec.margin_m +
                                 run.scenario.cec.margin_sigma_multiple *
                                     run.scenario.sigma[0]);
  EXPECT_DOUBLE_EQ(circles[obstacles].radius,
                   run.scenario.world.obstacles[0].radius + margin_m);
  EXPECT_FALSE(circles[obstacles].fill.has_value());
  EXPECT_FALSE(circles[obstacles].dash_pt.empty());
  const std::vector<RunFigure> figures = BuildRunFigures({run.input("CEC")});
  EXPECT_NE(figures[0].caption.find("0.16 m safety margin"), std::string::npos)
      << figures[0].caption;
}

TEST_F(RunFiguresTest, CollisionMarkersAreExactlyTheCollidingSamples) {
  SimulatedRun run = ShortRun(ControllerKind::kCec, 30);
  const CircleObstacle& obstacle = run.scenario.world.obstacles[0];
  const std::vector<std::size_t> colliding = {3, 7, 12};
  run.record.samples[3].pose = {obstacle.center_x, obstacle.center_y, 0.0};
  run.record.samples[7].pose = {obstacle.center_x + 0.9 * obstacle.radius,
                                obstacle.center_y, 0.0};
  run.record.samples[12].pose = {run.scenario.world.x_limits.upper + 0.25, 0.0,
                                 0.0};
  const Figure figure = TrajectoryFigure({run.input("CEC")});
  const Axes& axes = figure.axes[0];
  const auto crosses =
      std::find_if(axes.scatters.begin(), axes.scatters.end(),
                   [](auto& s) { return s.shape == MarkerShape::kCross; });
  ASSERT_NE(crosses, axes.scatters.end());
  EXPECT_EQ(crosses->color, kCollisionColor);
  ASSERT_EQ(crosses->x.size(), colliding.size());
  for (std::size_t i = 0; i < colliding.size(); ++i) {
    EXPECT_EQ(crosses->x[i], run.record.samples[colliding[i]].pose.x);
    EXPECT_EQ(crosses->y[i], run.record.samples[colliding[i]].pose.y);
  }
  // The robot left the arena: the view grows past the wall to show it.
  EXPECT_GT(*axes.x_max, run.scenario.world.x_limits.upper + 0.25);
  const std::string caption = BuildRunFigures({run.input("CEC")})[0].caption;
  EXPECT_NE(caption.find("Red crosses mark the 3 steps"), std::string::npos)
      << caption;

  const SimulatedRun clean = ShortRun(ControllerKind::kCec, 4);
  const Figure clean_figure = TrajectoryFigure({clean.input("CEC")});
  const Axes& clean_axes = clean_figure.axes[0];
  EXPECT_TRUE(
      std::none_of(clean_axes.scatters.begin(), clean_axes.scatters.end(),
                   [](auto& s) { return s.shape == MarkerShape::kCross; }));
  EXPECT_NE(
      BuildRunFigures({clean.input("CEC")})[0].caption.find("No collisions."),
      std::string::npos);
}

TEST_F(RunFiguresTest, ErrorPanelsAreTheMetricsErrors) {
  const SimulatedRun run = ShortRun(ControllerKind::kP, 30);
  const Figure figure = TrackingErrorFigure({run.input("P")});
  ASSERT_EQ(figure.axes.size(), 2u);
  EXPECT_EQ(figure.rows, 2);
  EXPECT_TRUE(figure.share_x);
  EXPECT_EQ(figure.axes[1].x_label, "time (s)");
  const LineSeries* position = FindLine(figure.axes[0], "P");
  ASSERT_NE(position, nullptr);
  ASSERT_EQ(position->y.size(), run.record.samples.size());
  double max_error = 0.0;
  for (std::size_t k = 0; k < position->y.size(); ++k) {
    const TrajectorySample& s = run.record.samples[k];
    EXPECT_DOUBLE_EQ(position->x[k], s.t_seconds);
    EXPECT_DOUBLE_EQ(position->y[k], std::hypot(s.pose.x - s.reference.x,
                                                s.pose.y - s.reference.y));
    max_error = std::max(max_error, position->y[k]);
  }
  const Metrics metrics = ComputeMetrics(
      run.record, run.scenario.world, run.scenario.limits, run.scenario.cost);
  EXPECT_EQ(max_error, metrics.position_error_max);
  // The heading panel: wrapped errors, broken by NaN where they wrap.
  for (double error : figure.axes[1].lines[0].y) {
    if (!std::isnan(error)) {
      EXPECT_GE(error, -kPi);
      EXPECT_LT(error, kPi);
    }
  }
}

TEST_F(RunFiguresTest, ControlsAreStaircasesBetweenTheLimits) {
  SimulatedRun run;
  run.scenario = DefaultScenario();
  run.scenario.controller = ControllerKind::kP;
  run.scenario.limits.v = {0.1, 0.8};
  run.scenario.limits.w = {-0.6, 0.7};
  SetSteps(30, &run.scenario);
  run.record = RunScenario(run.scenario, false).record;
  const Figure figure = ControlsFigure({run.input("P")});
  ASSERT_EQ(figure.axes.size(), 2u);
  EXPECT_EQ(figure.axes[0].y_label, "v (m/s)");
  EXPECT_EQ(figure.axes[1].y_label, "ω (rad/s)");
  const struct {
    const Axes& axes;
    Interval bounds;
  } panels[] = {{figure.axes[0], run.scenario.limits.v},
                {figure.axes[1], run.scenario.limits.w}};
  for (const auto& panel : panels) {
    std::vector<double> values;
    for (const ReferenceLine& line : panel.axes.reference_lines) {
      EXPECT_FALSE(line.vertical);
      EXPECT_FALSE(line.dash_pt.empty());
      values.push_back(line.value);
    }
    EXPECT_EQ(values,
              (std::vector<double>{panel.bounds.lower, panel.bounds.upper}));
    EXPECT_EQ(panel.axes.reference_lines[0].label, "bounds");
    ASSERT_EQ(panel.axes.lines.size(), 1u);
    EXPECT_TRUE(panel.axes.lines[0].steps);
  }
  const LineSeries& v = figure.axes[0].lines[0];
  // One step per control, and the last held to the final sample.
  ASSERT_EQ(v.x.size(), run.record.samples.size());
  for (std::size_t k = 0; k + 1 < v.x.size(); ++k) {
    EXPECT_EQ(v.y[k], run.record.samples[k].control.v);
  }
  EXPECT_EQ(v.x.back(), run.record.samples.back().t_seconds);
  EXPECT_EQ(v.y.back(), v.y[v.y.size() - 2]);
}

TEST_F(RunFiguresTest, ClearanceEmphasizesTheZeroLine) {
  const SimulatedRun run = ShortRun(ControllerKind::kP, 30);
  const Figure figure = ClearanceFigure({run.input("P")});
  const Axes& axes = figure.axes[0];
  EXPECT_EQ(axes.y_label, "clearance (m)");
  const auto zero =
      std::find_if(axes.reference_lines.begin(), axes.reference_lines.end(),
                   [](const ReferenceLine& line) { return line.value == 0.0; });
  ASSERT_NE(zero, axes.reference_lines.end());
  EXPECT_FALSE(zero->vertical);
  EXPECT_GT(zero->width_pt, axes.lines[0].width_pt);
  EXPECT_GT(zero->color.r, 150);
  const LineSeries* obstacles = FindLine(axes, "obstacles");
  const LineSeries* walls = FindLine(axes, "walls");
  ASSERT_NE(obstacles, nullptr);
  ASSERT_NE(walls, nullptr);
  EXPECT_FALSE(walls->dash_pt.empty());
  const TrajectorySample& s = run.record.samples[10];
  EXPECT_EQ(obstacles->y[10],
            run.scenario.world.ObstacleClearance(s.pose.x, s.pose.y));
  EXPECT_EQ(walls->y[10], run.scenario.world.WallClearance(s.pose.x, s.pose.y));
}

TEST_F(RunFiguresTest, SolveTimeOnlyWhenMeasured) {
  SimulatedRun run = ShortRun(ControllerKind::kP, 200);
  EXPECT_FALSE(HasSolveTimes({run.input("P")}));
  EXPECT_EQ(Names(BuildRunFigures({run.input("P")})),
            (std::vector<std::string>{"trajectory", "tracking_error",
                                      "controls", "clearance"}));

  // 200 controls timed 10 ... 59 us, and one slow step of 5 ms.
  for (std::size_t k = 0; k + 1 < run.record.samples.size(); ++k) {
    run.record.samples[k].solve_us = 10.0 + k % 50;
  }
  run.record.samples[5].solve_us = 5000.0;
  ASSERT_TRUE(HasSolveTimes({run.input("P")}));
  const std::vector<RunFigure> figures = BuildRunFigures({run.input("P")});
  ASSERT_EQ(figures.size(), 5u);
  EXPECT_EQ(figures[4].name, "solve_time");
  const Figure& figure = figures[4].figure;
  ASSERT_EQ(figure.axes.size(), 2u);
  const Axes& histogram = figure.axes[1];
  ASSERT_EQ(histogram.histograms.size(), 1u);
  const Metrics metrics = ComputeMetrics(
      run.record, run.scenario.world, run.scenario.limits, run.scenario.cost);
  ASSERT_EQ(histogram.reference_lines.size(), 2u);
  const ReferenceLine& median = histogram.reference_lines[0];
  EXPECT_TRUE(median.vertical);
  EXPECT_EQ(median.value, metrics.solve_us_median);
  EXPECT_EQ(median.label, "median 35 µs");
  EXPECT_EQ(histogram.reference_lines[1].value, metrics.solve_us_p99);
  // Every step counted once; the bins end past the 99th percentile (59 us)
  // by its distance from the median, the slow step in the last one.
  const HistogramSeries& bins = histogram.histograms[0];
  double counted = 0.0;
  for (double count : bins.counts) counted += count;
  EXPECT_EQ(counted, 200.0);
  EXPECT_GE(bins.edges.back(),
            2 * metrics.solve_us_p99 - metrics.solve_us_median);
  EXPECT_LT(bins.edges.back(), 100.0);
  EXPECT_GE(bins.counts.back(), 1.0);
  EXPECT_NE(figures[4].caption.find("counted in the last bin"),
            std::string::npos)
      << figures[4].caption;
}

TEST_F(RunFiguresTest, ComparisonKeepsEachRunsColourInEveryFigure) {
  const SimulatedRun p = ShortRun(ControllerKind::kP, 20);
  const SimulatedRun cec = ShortRun(ControllerKind::kCec, 20);
  const std::vector<RunFigureInput> runs = {p.input("P"), cec.input("CEC")};
  const std::vector<Figure> figures = {
      TrajectoryFigure(runs), TrackingErrorFigure(runs), ControlsFigure(runs)};
  for (const Figure& figure : figures) {
    const Axes& axes = figure.axes[0];
    const LineSeries* first = FindLine(axes, "P");
    const LineSeries* second = FindLine(axes, "CEC");
    ASSERT_NE(first, nullptr) << figure.title;
    ASSERT_NE(second, nullptr) << figure.title;
    EXPECT_EQ(first->color, kSeriesColors[0]) << figure.title;
    EXPECT_EQ(second->color, kSeriesColors[1]) << figure.title;
    EXPECT_NE(axes.legend, LegendPlace::kNone) << figure.title;
  }
  const Figure clearance_figure = ClearanceFigure(runs);
  const Axes& clearance = clearance_figure.axes[0];
  // Obstacle clearance solid per run, walls dashed in the run's colour with
  // one key for the dashed style.
  ASSERT_EQ(clearance.lines.size(), 5u);
  EXPECT_EQ(clearance.lines[0].label, "P");
  EXPECT_EQ(clearance.lines[1].color, kSeriesColors[0]);
  EXPECT_FALSE(clearance.lines[1].dash_pt.empty());
  EXPECT_EQ(clearance.lines[2].label, "CEC");
  EXPECT_EQ(clearance.lines[2].color, kSeriesColors[1]);
  EXPECT_EQ(clearance.lines[4].label, "walls");
  EXPECT_TRUE(clearance.lines[4].x.empty());
}

TEST_F(RunFiguresTest, GpiRunsAddTheirSlices) {
  SimulatedRun run;
  run.scenario = TinyGpiScenario();
  GpiSolutions solutions(nullptr);
  run.record = RunScenario(run.scenario, false, &solutions).record;
  // Figures never obtain a solution themselves: without one, none of GPI's.
  EXPECT_EQ(Names(BuildRunFigures({run.input("GPI")})),
            (std::vector<std::string>{"trajectory", "tracking_error",
                                      "controls", "clearance"}));
  run.gpi_solution = solutions.For(run.scenario);
  EXPECT_EQ(Names(BuildRunFigures({run.input("GPI")})),
            (std::vector<std::string>{"trajectory", "tracking_error",
                                      "controls", "clearance", "gpi_value",
                                      "gpi_policy_v", "gpi_policy_w"}));
  // The same problem twice is drawn once.
  EXPECT_EQ(GpiRunFigures({run.input("a"), run.input("b")}).size(), 3u);
}

TEST_F(RunFiguresTest, GpiSlicesAreTheSolutionAtZeroHeadingError) {
  const Scenario scenario = TinyGpiScenario();
  const GpiProblem problem = MakeScenarioGpiProblem(scenario);
  const GpiSolution solution =
      ObtainGpiSolution(scenario, problem, /*progress=*/nullptr);
  const std::vector<int> layers = GpiSliceLayers(problem);
  ASSERT_EQ(problem.layer_count(), 100);
  EXPECT_EQ(layers, (std::vector<int>{0, 25, 50, 75}));
  const int heading = problem.heading_axis.Nearest(0.0);
  ASSERT_EQ(problem.heading_axis.node(heading), 0.0);
  const int zero = problem.x_axis.size() / 2;  // the node at zero error

  const Figure value =
      GpiSliceFigure(problem, solution, GpiSliceQuantity::kValue);
  ASSERT_EQ(value.axes.size(), 4u);
  EXPECT_EQ(value.rows, 2);
  EXPECT_EQ(value.columns, 2);
  const int centre = kGpiSliceCells / 2;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const Axes& axes = value.axes[i];
    EXPECT_EQ(axes.title, "phase " + std::to_string(layers[i]) +
                              " (t = " + std::to_string(layers[i] / 2) +
                              (layers[i] % 2 ? ".5" : "") + " s)");
    ASSERT_EQ(axes.heatmaps.size(), 1u);
    const HeatmapSeries& heatmap = axes.heatmaps[0];
    EXPECT_EQ(heatmap.colorbar_label, i % 2 == 1 ? "log₁₀(1 + V)" : "");
    ASSERT_EQ(heatmap.values.size(),
              std::size_t{kGpiSliceCells} * kGpiSliceCells);
    // The centre cell sits on the node at zero error.
    EXPECT_NEAR(
        heatmap.values[centre * kGpiSliceCells + centre],
        std::log10(
            1.0 +
            solution.value[problem.StateIndex(layers[i], zero, zero, heading)]),
        1e-9);
  }

  const Figure v =
      GpiSliceFigure(problem, solution, GpiSliceQuantity::kPolicyV);
  const Figure w =
      GpiSliceFigure(problem, solution, GpiSliceQuantity::kPolicyW);
  EXPECT_EQ(v.axes[1].heatmaps[0].colorbar_label, "v (m/s)");
  EXPECT_EQ(w.axes[3].heatmaps[0].colorbar_label, "ω (rad/s)");
  EXPECT_EQ(*w.axes[0].heatmaps[0].value_min, -1.0);
  EXPECT_EQ(*w.axes[0].heatmaps[0].value_max, 1.0);
  // Every cell of a policy slice is the control at its nearest node.
  const HeatmapSeries& cells = v.axes[1].heatmaps[0];
  const double size_x = (cells.x_max - cells.x_min) / kGpiSliceCells;
  const double size_y = (cells.y_max - cells.y_min) / kGpiSliceCells;
  for (int row = 0; row < kGpiSliceCells; row += 7) {
    for (int column = 0; column < kGpiSliceCells; column += 5) {
      const int ix =
          problem.x_axis.Nearest(cells.x_min + (column + 0.5) * size_x);
      const int iy = problem.y_axis.Nearest(cells.y_min + (row + 0.5) * size_y);
      const int control =
          solution.policy[problem.StateIndex(layers[1], ix, iy, heading)];
      EXPECT_EQ(cells.values[row * kGpiSliceCells + column],
                problem.ControlAt(control).v);
    }
  }

  // The policy file, read on its own, slices the same way.
  const GpiPolicyContents contents =
      ReadGpiPolicyContents(scenario.gpi.policy_path);
  const SurfaceGrid from_file = SliceGpiTable(
      contents.x_axis.nodes(), contents.y_axis.nodes(),
      static_cast<int>(contents.counts[2]), layers[2], heading,
      [&](std::uint64_t state) { return contents.solution.value[state]; });
  for (int ix = 0; ix < problem.x_axis.size(); ++ix) {
    for (int iy = 0; iy < problem.y_axis.size(); ++iy) {
      EXPECT_EQ(from_file.At(ix, iy),
                solution.value[problem.StateIndex(layers[2], ix, iy, heading)]);
    }
  }
}

// A circle of radius 2 run at 0.5 rad/s: the speed its poses imply is the
// chord over the time, 2 * 2 sin(0.25 dt) / dt, and the turn rate 0.5.
TEST_F(RunFiguresTest, MotionRatesAreThePosesDifferences) {
  TrajectoryRecord record;
  const double dt = 0.2;
  for (int k = 0; k <= 50; ++k) {
    TrajectorySample s;
    s.t_seconds = k * dt;
    const double phase = 0.5 * s.t_seconds;
    s.pose = {2 * std::cos(phase), 2 * std::sin(phase), phase + kPi / 2};
    record.samples.push_back(s);
  }
  record.samples.push_back(record.samples.back());  // a repeated time
  const std::vector<MotionRate> rates = MotionRates(record);
  ASSERT_EQ(rates.size(), 50u);
  for (const MotionRate& rate : rates) {
    EXPECT_NEAR(rate.speed_mps, 4 * std::sin(0.25 * dt) / dt, 1e-12);
    EXPECT_NEAR(rate.turn_rate_radps, 0.5, 1e-12);
    EXPECT_NEAR(rate.t1_seconds - rate.t0_seconds, dt, 1e-12);
  }
}

// A trajectory from elsewhere with poses alone gets the figures its data
// supports: the path (framed by the data, no arena, no reference) and the
// speed and turn rate from its poses; nothing about errors, controls or
// clearance, no margin.
TEST_F(RunFiguresTest, PosesAloneGetThePathAndItsMotion) {
  SimulatedRun run = ShortRun(ControllerKind::kCec, 20);
  run.scenario.world = World::None();
  for (TrajectorySample& s : run.record.samples) {
    s.pose.x += 10.0;  // far from the course arena
    s.reference = {NAN, NAN, NAN};
    s.has_control = false;
  }
  RunFigureInput input = run.input("log");
  input.content = {false, false, false, false, false, false, false};
  const std::vector<RunFigure> figures = BuildRunFigures({input});
  EXPECT_EQ(Names(figures), (std::vector<std::string>{"trajectory", "motion"}));
  const Axes& axes = figures[0].figure.axes[0];
  EXPECT_EQ(FindLine(axes, "reference"), nullptr);
  EXPECT_TRUE(axes.circles.empty());  // no obstacles, no margin rings
  double x_min = 1e9, x_max = -1e9;
  for (const TrajectorySample& s : run.record.samples) {
    x_min = std::min(x_min, s.pose.x), x_max = std::max(x_max, s.pose.x);
  }
  EXPECT_LT(axes.x_min, x_min);
  EXPECT_GT(axes.x_max, x_max);
  EXPECT_GT(axes.x_min, x_min - 0.1 * (x_max - x_min) - 1.0);
  EXPECT_NE(figures[0].caption.find("No world was given"), std::string::npos);
  EXPECT_EQ(figures[0].caption.find("grey discs"), std::string::npos);
  // Its motion is its poses' differences.
  const std::vector<MotionRate> rates = MotionRates(run.record);
  const LineSeries& speed = figures[1].figure.axes[0].lines.at(0);
  ASSERT_EQ(speed.y.size(), rates.size() + 1);
  EXPECT_EQ(speed.y[3], rates[3].speed_mps);
}

// Controls without requests and known limits: bounds drawn, and the
// caption counts the controls on a bound rather than claiming clipping.
TEST_F(RunFiguresTest, ControlsWithoutRequestsCountTheBoundsInstead) {
  SimulatedRun run = ShortRun(ControllerKind::kP, 40);
  RunFigureInput input = run.input("mine");
  input.content.requested = false;
  input.content.controller = false;
  int at_bound = 0;
  for (const TrajectorySample& s : run.record.samples) {
    if (!s.has_control) continue;
    const ControlLimits& l = run.scenario.limits;
    if (s.control.v == l.v.lower || s.control.v == l.v.upper ||
        s.control.w_radians == l.w.lower || s.control.w_radians == l.w.upper) {
      ++at_bound;
    }
  }
  ASSERT_GT(at_bound, 0);
  const std::vector<RunFigure> figures = BuildRunFigures({input});
  const auto controls =
      std::find_if(figures.begin(), figures.end(),
                   [](const RunFigure& f) { return f.name == "controls"; });
  ASSERT_NE(controls, figures.end());
  EXPECT_EQ(controls->caption.find("clipped"), std::string::npos);
  EXPECT_NE(controls->caption.find("mine: " + std::to_string(at_bound) +
                                   " of 40 controls on a bound"),
            std::string::npos)
      << controls->caption;
}

TEST_F(RunFiguresTest, WritesEveryFigureInEveryFormat) {
  SimulatedRun run = ShortRun(ControllerKind::kCec, 30);
  for (std::size_t k = 0; k + 1 < run.record.samples.size(); ++k) {
    run.record.samples[k].solve_us = 20.0 + (k % 7);
  }
  const std::string folder = (root_ / "figures" / "nested").string();
  const std::vector<WrittenFigure> written =
      WriteRunFigures({run.input("CEC")}, folder, {});
  ASSERT_EQ(written.size(), 5u);
  for (const WrittenFigure& figure : written) {
    EXPECT_FALSE(figure.title.empty());
    EXPECT_FALSE(figure.caption.empty());
    for (const char* extension : {".png", ".svg", ".pdf"}) {
      const fs::path path = fs::path(folder) / (figure.name + extension);
      ASSERT_TRUE(fs::is_regular_file(path)) << path;
      EXPECT_GT(fs::file_size(path), 100u) << path;
    }
  }
  EXPECT_EQ(ReadFile(folder + "/trajectory.png").substr(1, 3), "PNG");
}

TEST_F(RunFiguresTest, RefusesAFolderThatCannotBeCreated) {
  const SimulatedRun run = ShortRun(ControllerKind::kP, 5);
  const std::string file = (root_ / "a-file").string();
  WriteFileAtomically(file, "not a folder");
  try {
    WriteRunFigures({run.input("P")}, file + "/figures", {});
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(file + "/figures"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace safetrack
