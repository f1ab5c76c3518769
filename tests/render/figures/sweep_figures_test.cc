// The sweep figures: their data from hand-made records (bars are the
// summary's means, error bars its confidence intervals clipped to the
// metric's range, reported values only for their own metric, differences
// from a baseline paired on the seeds against closed forms, no timing
// figure without timing, the timing load in its title), grids grouped by their
// axes (chosen and overridden), labels measured on the laid-out scene (never
// cut, never overlapping, inside the figure), the trajectory grid from short
// real runs, and the files written: one per metric, styled to the stated sizes.
#include "render/figures/sweep_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "render/plot/plot_draw.h"
#include "render/text/text_metrics.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/number_format.h"
#include "src/run/run_job.h"
#include "src/scenario/scenario.h"
#include "src/sweep/sweep_report.h"

namespace safetrack {
namespace {
namespace fs = std::filesystem;

// Three cases of three seeds. position_error_mean of case c, seed s is
// c + s / 10, starter_error_wrapped ten times that; solve_us_mean is
// 100 (c + 1) + s when timed, else null. Case "b" has no reported value.
struct HandSweep {
  SweepPlan plan;
  std::vector<RunRecord> records;
};

HandSweep MakeHandSweep(bool timed) {
  HandSweep sweep;
  SweepPlan& plan = sweep.plan;
  plan.name = "hand";
  plan.seeds = {1, 2, 3};
  plan.metrics = {"position_error_mean", "starter_error_wrapped"};
  plan.reported_metric = "starter_error_wrapped";
  plan.measure_time = timed;
  plan.cases = {{"a", 2.5, "", {}}, {"b", NAN, "", {}}, {"c", 31.0, "", {}}};
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    const double c = static_cast<double>(plan.case_of(run));
    const double s = static_cast<double>(plan.seed_of(run));
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[plan.case_of(run)].name;
    record.seed = plan.seed_of(run);
    record.metrics.position_error_mean = c + s / 10;
    record.metrics.starter_error_wrapped = 10 * c + s;
    record.metrics.solve_us_mean = timed ? 100 * (c + 1) + s : NAN;
    sweep.records.push_back(record);
  }
  return sweep;
}

SweepFigureRequest RequestOf(const HandSweep& sweep,
                             const std::string& metric = "") {
  SweepFigureRequest request;
  request.plan = &sweep.plan;
  request.records = &sweep.records;
  if (!metric.empty()) request.metrics = {metric};
  return request;
}

std::vector<std::string> Names(const SweepFigureSet& set) {
  std::vector<std::string> names;
  for (const SweepFigure& figure : set.figures) names.push_back(figure.name);
  return names;
}

TEST(SweepFiguresTest, BarsAreTheSummaryMeansWithTheirIntervals) {
  const HandSweep sweep = MakeHandSweep(true);
  const Figure figure =
      MetricByCaseFigure(RequestOf(sweep), "position_error_mean");
  ASSERT_EQ(figure.axes.size(), 1u);
  const Axes& axes = figure.axes[0];
  EXPECT_EQ(axes.x_categories, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(axes.y_label, "mean position error (m)");
  ASSERT_EQ(axes.bars.size(), 1u);
  const BarSeries& bars = axes.bars[0];
  const std::vector<CaseSummary> summary = Summarize(sweep.plan, sweep.records);
  ASSERT_EQ(bars.height.size(), summary.size());
  for (std::size_t c = 0; c < summary.size(); ++c) {
    const SampleStats& stats = summary[c].stats[0];
    EXPECT_EQ(bars.x[c], static_cast<double>(c));
    EXPECT_EQ(bars.height[c], stats.mean);
    EXPECT_EQ(bars.error[c], stats.ci95_high - stats.mean);
    EXPECT_NEAR(bars.error[c], stats.mean - stats.ci95_low, 1e-12);
    // Case a's interval reaches below zero, which an error cannot.
    EXPECT_NEAR(bars.error_low[c], stats.mean - std::max(stats.ci95_low, 0.0),
                1e-12);
  }
  EXPECT_LT(bars.error_low[0], bars.error[0]);
  EXPECT_EQ(axes.y_min, 0.0);
  // Case b: 1.1, 1.2, 1.3; t(0.975, 2) = 4.3027 times 0.1 / sqrt(3).
  EXPECT_NEAR(bars.height[1], 1.2, 1e-12);
  EXPECT_NEAR(bars.error[1], 4.302652729749464 * 0.1 / std::sqrt(3.0), 1e-9);
  EXPECT_NE(bars.label.find("95% CI"), std::string::npos) << bars.label;
  // The reported values are another metric's: not drawn.
  EXPECT_TRUE(axes.scatters.empty());
}

// Bars of height zero are invisible: the title says every run was at zero
// (a safe sweep's collisions), and only then.
TEST(SweepFiguresTest, AMetricAtZeroInEveryRunSaysSo) {
  HandSweep sweep = MakeHandSweep(true);
  for (RunRecord& record : sweep.records) record.metrics.collisions = 0;
  sweep.plan.metrics.push_back("collisions");
  EXPECT_NE(MetricByCaseFigure(RequestOf(sweep), "collisions")
                .title.find("; 0 in every run"),
            std::string::npos);
  sweep.records[4].metrics.collisions = 1;
  EXPECT_EQ(MetricByCaseFigure(RequestOf(sweep), "collisions")
                .title.find("0 in every run"),
            std::string::npos);
}

TEST(SweepFiguresTest, ReportedValuesBesideTheirOwnMetricOnly) {
  const HandSweep sweep = MakeHandSweep(true);
  const Figure figure =
      MetricByCaseFigure(RequestOf(sweep), "starter_error_wrapped");
  const Axes& axes = figure.axes[0];
  ASSERT_EQ(axes.scatters.size(), 1u);
  const ScatterSeries& reported = axes.scatters[0];
  EXPECT_EQ(reported.y, (std::vector<double>{2.5, 31.0}));  // b has none
  ASSERT_EQ(reported.x.size(), 2u);
  EXPECT_GT(reported.x[0], 0.0);  // beside bar 0, not on it
  EXPECT_LT(reported.x[0], 0.5);
  EXPECT_GT(reported.x[1], 2.0);
  EXPECT_NEAR(axes.bars[0].height[2], 22.0, 1e-12);  // 21, 22, 23

  const SweepFigureSet other =
      BuildSweepFigures(RequestOf(sweep, "position_error_mean"));
  ASSERT_FALSE(other.notes.empty());
  EXPECT_NE(other.notes[0].find("reported values are starter_error_wrapped"),
            std::string::npos)
      << other.notes[0];
  // The reported metric is the figures' default.
  const SweepFigureSet defaults = BuildSweepFigures(RequestOf(sweep));
  EXPECT_EQ(defaults.figures[0].name, "metric_by_case-starter_error_wrapped");
  EXPECT_TRUE(defaults.notes.size() < other.notes.size());
}

TEST(SweepFiguresTest, FigureMetricsDefaultToTheReportedOne) {
  HandSweep sweep = MakeHandSweep(true);
  SweepPlan& plan = sweep.plan;
  EXPECT_EQ(SweepFigureMetrics(plan, {}),
            (std::vector<std::string>{"starter_error_wrapped"}));
  EXPECT_EQ(SweepFigureMetrics(plan, {"position_error_mean"}),
            (std::vector<std::string>{"position_error_mean"}));
  EXPECT_EQ(SweepFigureMetrics(plan, {"all"}), plan.metrics);
  plan.figures.metrics = {"position_error_mean", "starter_error_wrapped"};
  EXPECT_EQ(SweepFigureMetrics(plan, {}), plan.figures.metrics);
  plan.figures.metrics.clear();
  plan.reported_metric.clear();
  EXPECT_EQ(SweepFigureMetrics(plan, {}),
            (std::vector<std::string>{"position_error_mean"}));
}

TEST(SweepFiguresTest, ErrorAgainstTimeHasOneLabelledMarkerPerCase) {
  const HandSweep sweep = MakeHandSweep(true);
  const std::optional<Figure> figure =
      ErrorVsTimeFigure(RequestOf(sweep), "position_error_mean");
  ASSERT_TRUE(figure.has_value());
  const Axes& axes = figure->axes[0];
  EXPECT_EQ(axes.x_label, "mean controller time per step (µs)");
  EXPECT_EQ(axes.y_label, "mean position error (m)");
  ASSERT_EQ(axes.scatters.size(), 2u);  // the markers and their legend key
  EXPECT_TRUE(axes.scatters[1].x.empty());
  EXPECT_FALSE(axes.scatters[1].label.empty());
  const ScatterSeries& means = axes.scatters[0];
  ASSERT_EQ(means.x.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(means.x[c], 100.0 * (c + 1) + 2.0, 1e-12);  // mean time
    EXPECT_NEAR(means.y[c], c + 0.2, 1e-12);                // mean error
  }
  ASSERT_EQ(axes.labels.size(), 3u);
  EXPECT_NE(axes.labels[2].text.find("c"), std::string::npos);
  // One vertical whisker per case, each the metric's interval.
  ASSERT_EQ(axes.lines.size(), 1u);
  const LineSeries& whiskers = axes.lines[0];
  ASSERT_EQ(whiskers.y.size(), 9u);
  const SampleStats stats = Summarize(sweep.plan, sweep.records)[0].stats[0];
  EXPECT_EQ(whiskers.y[0], std::max(stats.ci95_low, 0.0));  // clipped
  EXPECT_EQ(whiskers.y[1], stats.ci95_high);
  EXPECT_EQ(whiskers.x[0], whiskers.x[1]);
  EXPECT_TRUE(std::isnan(whiskers.y[2]));
}

TEST(SweepFiguresTest, NoTimingFigureWithoutTiming) {
  const HandSweep sweep = MakeHandSweep(false);
  EXPECT_FALSE(HasSweepSolveTimes(RequestOf(sweep)));
  EXPECT_FALSE(
      ErrorVsTimeFigure(RequestOf(sweep), "position_error_mean").has_value());
  const SweepFigureSet set = BuildSweepFigures(RequestOf(sweep));
  EXPECT_EQ(Names(set),
            (std::vector<std::string>{"metric_by_case-starter_error_wrapped"}));
  bool noted = false;
  for (const std::string& note : set.notes) {
    noted = noted || note.find("error_vs_time") != std::string::npos;
  }
  EXPECT_TRUE(noted);
}

// The hand sweep with baseline "a" and case b's seed 2 raised by 0.3: b - a
// is 1, 1.3, 1 (mean 1.1, standard deviation sqrt(0.03), so the paired
// half-width is t(0.975, 2) sqrt(0.03) / sqrt(3) = 0.1 t(0.975, 2)), and
// c - a is 2 on every seed.
HandSweep PairedHandSweep() {
  HandSweep sweep = MakeHandSweep(true);
  sweep.plan.baseline = "a";
  for (RunRecord& record : sweep.records) {
    if (record.case_name == "b" && record.seed == 2) {
      record.metrics.position_error_mean += 0.3;
    }
  }
  return sweep;
}

TEST(SweepFiguresTest, DifferencesFromTheBaselineArePairedOnTheSeeds) {
  const HandSweep sweep = PairedHandSweep();
  const std::optional<Figure> figure =
      DifferenceFromBaselineFigure(RequestOf(sweep), "position_error_mean");
  ASSERT_TRUE(figure.has_value());
  ASSERT_EQ(figure->axes.size(), 1u);
  const Axes& axes = figure->axes[0];
  EXPECT_EQ(axes.x_categories, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(axes.y_label, "difference in mean position error (m)");
  EXPECT_NE(figure->title.find("from a"), std::string::npos) << figure->title;
  ASSERT_EQ(axes.bars.size(), 1u);
  const BarSeries& bars = axes.bars[0];
  // The baseline has no bar of its own: its slot is the line at zero.
  EXPECT_EQ(bars.x, (std::vector<double>{1.0, 2.0}));
  const double half = 0.1 * 4.302652729749464;
  EXPECT_NEAR(bars.height[0], 1.1, 1e-12);
  EXPECT_NEAR(bars.error[0], half, 1e-9);
  EXPECT_NEAR(bars.error_low[0], half, 1e-9);  // a difference is not clipped
  EXPECT_NEAR(bars.height[1], 2.0, 1e-12);
  EXPECT_NEAR(bars.error[1], 0.0, 1e-12);
  ASSERT_EQ(axes.reference_lines.size(), 1u);
  EXPECT_EQ(axes.reference_lines[0].value, 0.0);
  EXPECT_FALSE(axes.reference_lines[0].vertical);
  EXPECT_EQ(axes.reference_lines[0].label, "the baseline");
  // A difference can be negative: a -> c reversed puts the bars below zero.
  HandSweep reversed = sweep;
  reversed.plan.baseline = "c";
  const Figure below =
      *DifferenceFromBaselineFigure(RequestOf(reversed), "position_error_mean");
  EXPECT_NEAR(below.axes[0].bars[0].height[0], -2.0, 1e-12);
  EXPECT_LT(*below.axes[0].y_min, -2.0);
  EXPECT_GE(*below.axes[0].y_max, 0.0);
}

TEST(SweepFiguresTest, ADifferenceFigurePerMetricOnlyWithABaseline) {
  EXPECT_FALSE(DifferenceFromBaselineFigure(RequestOf(MakeHandSweep(true)),
                                            "position_error_mean")
                   .has_value());
  const HandSweep sweep = PairedHandSweep();
  SweepFigureRequest request = RequestOf(sweep);
  request.metrics = {"all"};
  request.metrics = SweepFigureMetrics(sweep.plan, request.metrics);
  EXPECT_EQ(Names(BuildSweepFigures(request)),
            (std::vector<std::string>{
                "metric_by_case-position_error_mean",
                "difference_from_baseline-position_error_mean",
                "error_vs_time-position_error_mean",
                "metric_by_case-starter_error_wrapped",
                "difference_from_baseline-starter_error_wrapped",
                "error_vs_time-starter_error_wrapped"}));
}

TEST(SweepFiguresTest, TheTimingTitleSaysHowManyRunsMeasuredAtOnce) {
  HandSweep sweep = MakeHandSweep(true);
  auto title_with = [&sweep](std::vector<int> jobs) {
    for (std::size_t r = 0; r < sweep.records.size(); ++r) {
      sweep.records[r].timing_jobs = jobs[std::min(r, jobs.size() - 1)];
    }
    return ErrorVsTimeFigure(RequestOf(sweep), "position_error_mean")->title;
  };
  EXPECT_NE(title_with({2}).find("times measured 2 runs at once"),
            std::string::npos);
  EXPECT_NE(title_with({1}).find("times measured one run at a time"),
            std::string::npos);
  EXPECT_NE(title_with({2, 1}).find("times measured 1 to 2 runs at once"),
            std::string::npos);
  // Records that do not say (older folders): nothing claimed.
  EXPECT_EQ(title_with({0}).find("measured"), std::string::npos);
}

// Short P runs of the default scenario, one per case, from two starts.
struct CaseRuns {
  std::vector<Scenario> scenarios;
  std::vector<TrajectoryRecord> records;
  void AddTo(SweepFigureRequest* request) const {
    for (std::size_t c = 0; c < scenarios.size(); ++c) {
      request->trajectories.push_back({&scenarios[c], &records[c]});
    }
  }
};

CaseRuns ShortRuns(std::size_t count) {
  CaseRuns runs;
  for (std::size_t c = 0; c < count; ++c) {
    Scenario scenario = DefaultScenario();
    scenario.controller = ControllerKind::kP;
    scenario.start.x = c % 2 == 0 ? 1.5 : 2.0;
    SetSteps(30, &scenario);
    runs.records.push_back(RunScenario(scenario, false).record);
    runs.scenarios.push_back(std::move(scenario));
  }
  return runs;
}

TEST(SweepFiguresTest, OneEqualAspectTrajectoryPanelPerCase) {
  HandSweep sweep = MakeHandSweep(true);
  while (sweep.plan.cases.size() < 14) {
    sweep.plan.cases.push_back(
        {"case " + std::to_string(sweep.plan.cases.size()), NAN, "", {}});
  }
  const CaseRuns runs = ShortRuns(14);
  SweepFigureRequest request = RequestOf(sweep);
  request.seed = 7;
  runs.AddTo(&request);
  const Figure figure = TrajectoryGridFigure(request);
  ASSERT_EQ(figure.axes.size(), 14u);
  EXPECT_EQ(figure.columns, 5);  // wider than tall: 5 x 3, not 4 x 4
  EXPECT_EQ(figure.rows, 3);
  EXPECT_NE(figure.title.find("seed 7"), std::string::npos) << figure.title;
  for (std::size_t c = 0; c < 14; ++c) {
    const Axes& panel = figure.axes[c];
    EXPECT_EQ(panel.title, sweep.plan.cases[c].name);
    EXPECT_TRUE(panel.equal_aspect);
    EXPECT_EQ(panel.legend, LegendPlace::kNone);
    std::size_t discs = 0;  // filled: the obstacles, not the margin rings
    for (const CircleShape& circle : panel.circles)
      discs += circle.fill ? 1 : 0;
    EXPECT_EQ(discs, runs.scenarios[c].world.obstacles.size());
    // The reference (dashed) and the robot's path.
    ASSERT_GE(panel.lines.size(), 2u);
    EXPECT_FALSE(panel.lines[panel.lines.size() - 2].dash_pt.empty());
    EXPECT_EQ(panel.lines.back().x.size(), runs.records[c].samples.size());
    EXPECT_EQ(panel.lines.back().x.front(),
              runs.records[c].samples.front().pose.x);
  }
  EXPECT_NO_THROW(BuildFigureScene(figure));

  request.trajectories.pop_back();
  EXPECT_THROW(TrajectoryGridFigure(request), std::invalid_argument);
}

// A 3 x 3 x 3 grid of long names, as a new user's first grid: cec.horizon,
// the margin by labels and cec.R; 27 cases named like
// "cec.horizon=5 tight margin cec.R=0.1".
constexpr const char* kLongGrid = R"(
name = "long"
set = ["controller.kind=p", "time.duration=5"]
seeds = [1, 2]
metrics = ["position_error_mean", "collisions"]
[[grid]]
key = "cec.horizon"
values = [5, 10, 15]
[[grid]]
key = "cec.margin"
values = [0.04, 0.08, 0.16]
labels = ["tight margin", "medium margin", "loose margin"]
[[grid]]
key = "cec.R"
values = [0.1, 0.3, 1.0]
)";

// The plan of a sweep file with records: case c, seed s has
// position_error_mean 0.1 (c + 1) + 0.02 s, collisions c % 2 and a
// controller time of 50 (c + 1) + s µs.
HandSweep GridSweep(const std::string& text) {
  HandSweep sweep;
  sweep.plan = ParseSweep(text, "grid.toml", "").plan;
  const SweepPlan& plan = sweep.plan;
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    const double c = static_cast<double>(plan.case_of(run));
    const double s = static_cast<double>(plan.seed_of(run));
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[plan.case_of(run)].name;
    record.seed = plan.seed_of(run);
    record.metrics.position_error_mean = 0.1 * (c + 1) + 0.02 * s;
    record.metrics.collisions = static_cast<int>(plan.case_of(run) % 2);
    record.metrics.solve_us_mean = 50 * (c + 1) + s;
    sweep.records.push_back(record);
  }
  return sweep;
}

std::string Grid(const std::string& axes, const std::string& figures = "") {
  return "set = [\"controller.kind=p\", \"time.duration=5\"]\nseeds = 2\n" +
         axes + figures;
}

const char* const kHorizon3 =
    "[[grid]]\nkey = \"cec.horizon\"\nvalues = [5, 10, 15]\n";
const char* const kMargin2 =
    "[[grid]]\nkey = \"cec.margin\"\nvalues = [0.04, 0.08]\n"
    "labels = [\"tight\", \"loose\"]\n";
const char* const kR4 =
    "[[grid]]\nkey = \"cec.R\"\nvalues = [0.1, 0.2, 0.3, 0.4]\n";

TEST(SweepGroupingTest, ChosenFromTheGridAxes) {
  // One axis: along x.
  SweepGrouping one = ChooseSweepGrouping(GridSweep(Grid(kHorizon3)).plan);
  ASSERT_TRUE(one.grouped());
  EXPECT_EQ(one.x->name, "cec.horizon");
  EXPECT_EQ(one.x->values, (std::vector<std::string>{"5", "10", "15"}));
  EXPECT_FALSE(one.series.has_value());
  EXPECT_TRUE(one.facets.empty());
  // Two: x the one of more values, series the other, by its labels.
  SweepGrouping two = ChooseSweepGrouping(
      GridSweep(Grid(std::string(kMargin2) + kHorizon3)).plan);
  ASSERT_TRUE(two.grouped());
  EXPECT_EQ(two.x->name, "cec.horizon");
  ASSERT_TRUE(two.series.has_value());
  EXPECT_EQ(two.series->name, "cec.margin");
  EXPECT_EQ(two.series->values, (std::vector<std::string>{"tight", "loose"}));
  EXPECT_EQ(two.series->value_of_case,
            (std::vector<std::size_t>{0, 0, 0, 1, 1, 1}));
  // Three: x the most values, series the fewest, facets the rest.
  SweepGrouping three = ChooseSweepGrouping(
      GridSweep(Grid(std::string(kHorizon3) + kR4 + kMargin2)).plan);
  ASSERT_TRUE(three.grouped());
  EXPECT_EQ(three.x->name, "cec.R");
  EXPECT_EQ(three.series->name, "cec.margin");
  ASSERT_EQ(three.facets.size(), 1u);
  EXPECT_EQ(three.facets[0].name, "cec.horizon");
  // Equal counts go in axis order.
  SweepGrouping cube = ChooseSweepGrouping(GridSweep(kLongGrid).plan);
  ASSERT_TRUE(cube.grouped());
  EXPECT_EQ(cube.x->name, "cec.horizon");
  EXPECT_EQ(cube.series->name, "cec.margin");
  EXPECT_EQ(cube.series->values[0], "tight margin");
  ASSERT_EQ(cube.facets.size(), 1u);
  EXPECT_EQ(cube.facets[0].name, "cec.R");
}

TEST(SweepGroupingTest, TheSweepFileOverridesIt) {
  const std::string axes = std::string(kHorizon3) + kR4 + kMargin2;
  SweepGrouping all = ChooseSweepGrouping(
      GridSweep(Grid(axes,
                     "[figures]\nx = \"cec.margin_label\"\nseries = "
                     "\"cec.horizon\"\nfacet = \"cec.R\"\n"))
          .plan);
  ASSERT_TRUE(all.grouped());
  EXPECT_EQ(all.x->name, "cec.margin");
  EXPECT_EQ(all.x->values, (std::vector<std::string>{"tight", "loose"}));
  EXPECT_EQ(all.series->name, "cec.horizon");
  ASSERT_EQ(all.facets.size(), 1u);
  EXPECT_EQ(all.facets[0].name, "cec.R");
  // Only x named: the others chosen from what is left.
  SweepGrouping some = ChooseSweepGrouping(
      GridSweep(Grid(axes, "[figures]\nx = \"cec.horizon\"\n")).plan);
  EXPECT_EQ(some.x->name, "cec.horizon");
  EXPECT_EQ(some.series->name, "cec.margin");
  EXPECT_EQ(some.facets[0].name, "cec.R");
}

TEST(SweepGroupingTest, ExplicitCasesKeepABarEach) {
  const HandSweep sweep = GridSweep(
      "set = [\"controller.kind=p\", \"time.duration=5\"]\nseeds = 2\n"
      "columns = [\"p.k_v\"]\n"
      "[[case]]\nname = \"slow\"\nset = [\"p.k_v=0.3\"]\n"
      "[[case]]\nname = \"fast\"\nset = [\"p.k_v=0.9\"]\n");
  // p.k_v varies, but it is a column shown, not an axis of a grid.
  EXPECT_FALSE(ChooseSweepGrouping(sweep.plan).grouped());
  const Figure figure =
      MetricByCaseFigure(RequestOf(sweep), "position_error_mean");
  EXPECT_EQ(figure.axes[0].x_categories,
            (std::vector<std::string>{"slow", "fast"}));
  // Two file cases over one axis: the axis alone cannot tell them apart.
  const HandSweep mixed = GridSweep(
      "set = [\"controller.kind=p\", \"time.duration=5\"]\nseeds = 2\n"
      "[[case]]\nname = \"slow\"\nset = [\"p.k_v=0.3\"]\n"
      "[[case]]\nname = \"fast\"\nset = [\"p.k_v=0.9\"]\n" +
      std::string(kHorizon3));
  const SweepGrouping grouping = ChooseSweepGrouping(mixed.plan);
  EXPECT_FALSE(grouping.grouped());
  EXPECT_NE(grouping.note.find("a bar per case"), std::string::npos)
      << grouping.note;
}

TEST(SweepFiguresTest, GridBarsByXSeriesAndFacetsOnOneRange) {
  const HandSweep sweep = GridSweep(kLongGrid);
  const Figure figure =
      MetricByCaseFigure(RequestOf(sweep), "position_error_mean");
  ASSERT_EQ(figure.axes.size(), 3u);  // a panel per cec.R
  const std::vector<CaseSummary> summary = Summarize(sweep.plan, sweep.records);
  for (std::size_t p = 0; p < 3; ++p) {
    const Axes& axes = figure.axes[p];
    EXPECT_EQ(axes.x_categories, (std::vector<std::string>{"5", "10", "15"}));
    EXPECT_EQ(axes.title, "cec.R = " + std::string(p == 0   ? "0.1"
                                                   : p == 1 ? "0.3"
                                                            : "1"));
    EXPECT_EQ(axes.legend, p == 0 ? LegendPlace::kBest : LegendPlace::kNone);
    EXPECT_EQ(axes.y_min, figure.axes[0].y_min);
    EXPECT_EQ(axes.y_max, figure.axes[0].y_max);
    ASSERT_EQ(axes.bars.size(), 3u);  // a series per margin
    EXPECT_EQ(axes.bars[1].label, "cec.margin = medium margin");
    EXPECT_EQ(axes.bars[1].color, kSeriesColors[1]);
    for (std::size_t s = 0; s < 3; ++s) {
      ASSERT_EQ(axes.bars[s].height.size(), 3u);
      for (std::size_t h = 0; h < 3; ++h) {
        // horizon h, margin s, R p: case 9 h + 3 s + p.
        const std::size_t c = 9 * h + 3 * s + p;
        EXPECT_EQ(axes.bars[s].x[h], static_cast<double>(h));
        EXPECT_EQ(axes.bars[s].height[h], summary[c].stats[0].mean);
      }
    }
  }
  EXPECT_EQ(figure.axes[0].y_label, "mean position error (m)");
  EXPECT_EQ(figure.axes[0].y_min, 0.0);
}

TEST(SweepFiguresTest, GridDifferencesLeaveTheBaselinesSlotEmpty) {
  HandSweep sweep = GridSweep(kLongGrid);
  // horizon 10 (x = 1), medium margin (series 1), R 0.3 (panel 1).
  const std::size_t baseline = 9 * 1 + 3 * 1 + 1;
  sweep.plan.baseline = sweep.plan.cases[baseline].name;
  const Figure figure =
      *DifferenceFromBaselineFigure(RequestOf(sweep), "position_error_mean");
  ASSERT_EQ(figure.axes.size(), 3u);
  for (std::size_t p = 0; p < 3; ++p) {
    for (std::size_t s = 0; s < 3; ++s) {
      const BarSeries& bars = figure.axes[p].bars[s];
      EXPECT_EQ(bars.x.size(), p == 1 && s == 1 ? 2u : 3u);
      for (std::size_t i = 0; i < bars.x.size(); ++i) {
        // Case c minus the baseline on every seed: 0.1 (c - baseline).
        const std::size_t h = static_cast<std::size_t>(bars.x[i]);
        const double c = static_cast<double>(9 * h + 3 * s + p);
        EXPECT_NEAR(bars.height[i], 0.1 * (c - baseline), 1e-9);
      }
    }
  }
}

// In a column, a legend of several entries would cover the bars: it goes
// under the panels, named once.
TEST(SweepFiguresTest, ANarrowGridHasItsLegendUnderThePanels) {
  const HandSweep sweep = GridSweep(kLongGrid);
  SweepFigureRequest request = RequestOf(sweep, "position_error_mean");
  request.style.preset = FigureStylePreset::kColumn;
  const Figure figure = MetricByCaseFigure(request, "position_error_mean");
  ASSERT_EQ(figure.axes.size(), 3u);
  EXPECT_EQ(figure.columns, 1);
  EXPECT_EQ(figure.axes[0].legend, LegendPlace::kNone);
  EXPECT_EQ(figure.axes[1].legend, LegendPlace::kNone);
  EXPECT_EQ(figure.axes[2].legend, LegendPlace::kBelow);
  request.style.preset = FigureStylePreset::kScreen;
  EXPECT_EQ(MetricByCaseFigure(request, "position_error_mean").axes[0].legend,
            LegendPlace::kBest);
}

// Every text of a laid-out scene: its box as the renderers place it.
std::vector<std::pair<std::string, Rect>> TextBoxes(const Scene& scene) {
  const TextMetrics metrics;
  std::vector<std::pair<std::string, Rect>> boxes;
  for (const SceneItem& item : scene.items) {
    if (const auto* text = std::get_if<TextItem>(&item)) {
      boxes.push_back({text->text, TextBounds(*text, metrics)});
    }
  }
  return boxes;
}

// No two texts overlap, none leaves the page and none is cut.
void ExpectLabelsClear(const Figure& figure, const std::string& what) {
  const Scene scene = BuildFigureScene(figure);
  const std::vector<std::pair<std::string, Rect>> boxes = TextBoxes(scene);
  ASSERT_GT(boxes.size(), 10u) << what;
  constexpr double kEps = 1e-6;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& [text, box] = boxes[i];
    EXPECT_EQ(text.find("\u2026"), std::string::npos) << what << ": " << text;
    EXPECT_GE(box.x, -kEps) << what << ": " << text;
    EXPECT_GE(box.y, -kEps) << what << ": " << text;
    EXPECT_LE(box.x + box.width, scene.width_px + kEps) << what << ": " << text;
    EXPECT_LE(box.y + box.height, scene.height_px + kEps)
        << what << ": " << text;
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      EXPECT_FALSE(RectsOverlap(box, boxes[j].second))
          << what << ": \"" << text << "\" and \"" << boxes[j].first << "\"";
    }
  }
}

TEST(SweepFiguresTest, LabelsOfALongNamedGridNeitherMeetNorLeaveTheFigure) {
  HandSweep grid = GridSweep(kLongGrid);
  // Their differences from a case too.
  grid.plan.baseline = grid.plan.cases[13].name;
  // The grid as it is grouped, and the same 27 long names a bar each.
  HandSweep flat = grid;
  flat.plan.column_names.clear();
  for (SweepCase& c : flat.plan.cases) c.columns.clear();
  ASSERT_FALSE(ChooseSweepGrouping(flat.plan).grouped());
  for (const HandSweep* sweep : {static_cast<const HandSweep*>(&grid),
                                 static_cast<const HandSweep*>(&flat)}) {
    for (const FigureStylePreset preset :
         {FigureStylePreset::kScreen, FigureStylePreset::kColumn,
          FigureStylePreset::kPage}) {
      SweepFigureRequest request = RequestOf(*sweep, "position_error_mean");
      request.style.preset = preset;
      const std::string what =
          std::string(sweep == &grid ? "grouped " : "per case ") +
          std::string(NameOf(kFigureStylePresetNames, preset));
      for (const SweepFigure& figure : BuildSweepFigures(request).figures) {
        if (figure.name.rfind("metric_by_case", 0) == 0 ||
            figure.name.rfind("difference_from_baseline", 0) == 0) {
          ExpectLabelsClear(figure.figure, what + " " + figure.name);
        }
      }
    }
  }
}

// The case labels beside the markers: inside the frame, apart, and crossed
// by no whisker.
TEST(SweepFiguresTest, TimingLabelsStayInsideAndClearOfWhiskers) {
  for (const HandSweep& sweep : {GridSweep(kLongGrid), MakeHandSweep(true)}) {
    for (const FigureStylePreset preset :
         {FigureStylePreset::kScreen, FigureStylePreset::kColumn}) {
      SweepFigureRequest request = RequestOf(sweep, "position_error_mean");
      request.style.preset = preset;
      const SweepFigureSet set = BuildSweepFigures(request);
      const auto found = std::find_if(
          set.figures.begin(), set.figures.end(), [](const SweepFigure& f) {
            return f.name.rfind("error_vs_time", 0) == 0;
          });
      ASSERT_NE(found, set.figures.end());
      const Figure& figure = found->figure;
      const Axes& axes = figure.axes[0];
      const Scene scene = BuildFigureScene(figure);
      // The frame: the spine, the closed path of four corners drawn after
      // the clip of the data is lifted; the labels are the texts drawn
      // inside the data clip.
      const TextMetrics metrics;
      std::optional<Rect> clip;
      std::vector<Rect> labels;
      std::vector<std::pair<Point, Point>> whiskers;
      for (const SceneItem& item : scene.items) {
        if (const auto* c = std::get_if<ClipItem>(&item)) {
          if (c->rect_px) clip = c->rect_px;
        } else if (const auto* text = std::get_if<TextItem>(&item)) {
          const bool is_label = std::any_of(
              axes.labels.begin(), axes.labels.end(),
              [&](const TextLabel& l) { return l.text == text->text; });
          if (is_label) labels.push_back(TextBounds(*text, metrics));
        } else if (const auto* path = std::get_if<PathItem>(&item)) {
          if (path->points.size() == 2 && path->stroke &&
              path->stroke->width_px == 0.8 &&
              path->points[0].x == path->points[1].x) {
            whiskers.push_back({path->points[0], path->points[1]});
          }
        }
      }
      ASSERT_TRUE(clip.has_value());
      ASSERT_EQ(labels.size(), axes.labels.size());
      const std::string what =
          std::string(NameOf(kFigureStylePresetNames, preset)) + " " +
          std::to_string(sweep.plan.cases.size());
      for (std::size_t i = 0; i < labels.size(); ++i) {
        const Rect& r = labels[i];
        EXPECT_GE(r.x, clip->x - 1e-6) << what << " label " << i;
        EXPECT_GE(r.y, clip->y - 1e-6) << what << " label " << i;
        EXPECT_LE(r.x + r.width, clip->x + clip->width + 1e-6) << what;
        EXPECT_LE(r.y + r.height, clip->y + clip->height + 1e-6) << what;
        for (std::size_t j = i + 1; j < labels.size(); ++j) {
          EXPECT_FALSE(RectsOverlap(r, labels[j])) << what << " " << i << j;
        }
        for (const auto& [a, b] : whiskers) {
          const bool crosses = a.x > r.x && a.x < r.x + r.width &&
                               std::max(a.y, b.y) > r.y &&
                               std::min(a.y, b.y) < r.y + r.height;
          EXPECT_FALSE(crosses) << what << " label " << i << " at x " << a.x;
        }
      }
    }
  }
}

// Two seeds far apart: the t interval of a positive metric reaches far
// below zero; the figure's axis does not.
TEST(SweepFiguresTest, ANonNegativeMetricKeepsAZeroFloor) {
  HandSweep sweep = MakeHandSweep(true);
  sweep.plan.seeds = {1, 2};
  sweep.records.clear();
  for (std::size_t run = 0; run < sweep.plan.run_count(); ++run) {
    RunRecord record;
    record.run = run;
    record.case_name = sweep.plan.cases[sweep.plan.case_of(run)].name;
    record.seed = sweep.plan.seed_of(run);
    record.metrics.position_error_mean = run % 2 == 0 ? 0.1 : 3.0;
    record.metrics.solve_us_mean = 100.0 * (run + 1);
    sweep.records.push_back(record);
  }
  const SampleStats stats = Summarize(sweep.plan, sweep.records)[0].stats[0];
  ASSERT_LT(stats.ci95_low, -5.0);  // t(0.975, 1) = 12.7
  const SweepFigureSet set =
      BuildSweepFigures(RequestOf(sweep, "position_error_mean"));
  for (const SweepFigure& figure : set.figures) {
    if (figure.name == "trajectories") continue;
    const Axes& axes = figure.figure.axes[0];
    ASSERT_TRUE(axes.y_min.has_value()) << figure.name;
    EXPECT_GE(*axes.y_min, 0.0) << figure.name;
    for (const BarSeries& bars : axes.bars) {
      for (std::size_t i = 0; i < bars.x.size(); ++i) {
        EXPECT_LE(bars.error_low[i], bars.height[i]);
      }
    }
    for (const LineSeries& line : axes.lines) {
      for (double y : line.y) EXPECT_FALSE(y < 0.0) << figure.name;
    }
    // No tick says a negative number.
    for (const auto& [text, box] : TextBoxes(BuildFigureScene(figure.figure))) {
      EXPECT_NE(text.rfind("\u2212", 0), 0u) << figure.name << ": " << text;
    }
  }
}

// A temporary folder per test, removed afterwards.
class SweepFigureFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("sweep_figures_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(SweepFigureFilesTest, WritesEveryFigureAndDropsStaleOnes) {
  const HandSweep timed = MakeHandSweep(true);
  const CaseRuns runs = ShortRuns(3);
  SweepFigureRequest request = RequestOf(timed, "position_error_mean");
  runs.AddTo(&request);
  // A figure of the names before they said the metric.
  fs::create_directories(root_ / "figures");
  WriteFileAtomically((root_ / "figures" / "metric_by_case.png").string(), "x");
  const SweepFiguresReport report = WriteSweepFigures(request, root_.string());
  EXPECT_EQ(report.written,
            (std::vector<std::string>{"metric_by_case-position_error_mean",
                                      "error_vs_time-position_error_mean",
                                      "trajectories"}));
  for (const std::string& name : report.written) {
    for (const char* extension : {".png", ".svg", ".pdf"}) {
      const fs::path path = root_ / "figures" / (name + extension);
      EXPECT_TRUE(fs::is_regular_file(path)) << path;
      EXPECT_GT(fs::file_size(path), 1000u) << path;
    }
  }
  EXPECT_FALSE(fs::exists(root_ / "figures" / "metric_by_case.png"));

  const HandSweep untimed = MakeHandSweep(false);
  request.records = &untimed.records;
  request.plan = &untimed.plan;
  request.metrics = {"starter_error_wrapped"};
  const SweepFiguresReport again = WriteSweepFigures(request, root_.string());
  EXPECT_EQ(again.written,
            (std::vector<std::string>{"metric_by_case-starter_error_wrapped",
                                      "trajectories"}));
  for (const char* gone : {"error_vs_time-position_error_mean.png",
                           "error_vs_time-position_error_mean.pdf",
                           "metric_by_case-position_error_mean.svg"}) {
    EXPECT_FALSE(fs::exists(root_ / "figures" / gone)) << gone;
  }
  EXPECT_TRUE(fs::exists(root_ / "figures" / "trajectories.svg"));
}

// Several metrics: a file each, named by its metric, none overwriting
// another.
TEST_F(SweepFigureFilesTest, OneFilePerMetricNamedByIt) {
  const HandSweep sweep = MakeHandSweep(true);
  SweepFigureRequest request = RequestOf(sweep);
  request.metrics = {"position_error_mean", "starter_error_wrapped"};
  request.style.preset = FigureStylePreset::kColumn;
  WriteSweepFigures(request, root_.string());
  std::vector<std::string> titles;
  for (const std::string& metric : request.metrics) {
    for (const char* figure : {"metric_by_case-", "error_vs_time-"}) {
      const fs::path path = root_ / "figures" / (figure + metric + ".svg");
      ASSERT_TRUE(fs::is_regular_file(path)) << path;
      const std::string svg = ReadFile(path.string(), 1 << 24);
      titles.push_back(svg.substr(svg.find("<title>"), 80));
    }
  }
  EXPECT_NE(titles[0], titles[2]);  // other metrics, other figures
  EXPECT_NE(titles[0].find("mean position error"), std::string::npos)
      << titles[0];
  EXPECT_NE(titles[2].find("accumulated error"), std::string::npos)
      << titles[2];
}

// The page size a PDF declares and an SVG's width and height, in points.
std::vector<double> PdfPageSize(const std::string& pdf) {
  const std::size_t at = pdf.find("/MediaBox [");
  if (at == std::string::npos) return {};
  double x0, y0, x1, y1;
  if (std::sscanf(pdf.c_str() + at, "/MediaBox [ %lf %lf %lf %lf", &x0, &y0,
                  &x1, &y1) != 4) {
    return {};
  }
  return {x1 - x0, y1 - y0};
}

std::vector<double> SvgPageSize(const std::string& svg) {
  const std::size_t at = svg.find("<svg");
  double width, height;
  if (std::sscanf(svg.c_str() + svg.find("width=\"", at),
                  "width=\"%lfpt\" height=\"%lfpt\"", &width, &height) != 2) {
    return {};
  }
  return {width, height};
}

TEST_F(SweepFigureFilesTest, StylePresetsGiveTheirSizesInPoints) {
  const HandSweep sweep = MakeHandSweep(true);
  struct Case {
    FigureStylePreset preset;
    double width_pt;
    double font_pt;
  };
  for (const Case& c : {Case{FigureStylePreset::kColumn, 252.0, 8.0},
                        Case{FigureStylePreset::kPage, 504.0, 9.0}}) {
    SweepFigureRequest request = RequestOf(sweep, "position_error_mean");
    request.style.preset = c.preset;
    const SweepFigureSet set = BuildSweepFigures(request);
    for (const SweepFigure& figure : set.figures) {
      EXPECT_EQ(figure.figure.width_pt, c.width_pt) << figure.name;
      EXPECT_EQ(figure.figure.font_size_pt, c.font_pt) << figure.name;
    }
    const fs::path out =
        root_ / std::string(NameOf(kFigureStylePresetNames, c.preset));
    WriteSweepFigures(request, out.string());
    const fs::path stem =
        out / "figures" / "metric_by_case-position_error_mean";
    const std::vector<double> pdf =
        PdfPageSize(ReadFile(stem.string() + ".pdf", 1 << 24));
    const std::vector<double> svg =
        SvgPageSize(ReadFile(stem.string() + ".svg", 1 << 24));
    ASSERT_EQ(pdf.size(), 2u);
    ASSERT_EQ(svg.size(), 2u);
    EXPECT_EQ(pdf[0], c.width_pt);
    EXPECT_EQ(svg[0], c.width_pt);
    EXPECT_EQ(pdf[1], svg[1]);
    // The figure's own proportions at that width (460 x 300 pt).
    EXPECT_NEAR(pdf[1], std::ceil(c.width_pt * 300.0 / 460.0), 1.0);
  }
  // A width and height given override the preset's; the PNG's dpi too.
  SweepFigureRequest request = RequestOf(sweep, "position_error_mean");
  request.style.preset = FigureStylePreset::kColumn;
  request.style.height_pt = 180.0;
  request.style.dpi = 72.0;
  WriteSweepFigures(request, (root_ / "sized").string());
  const fs::path stem =
      root_ / "sized" / "figures" / "metric_by_case-position_error_mean";
  EXPECT_EQ(PdfPageSize(ReadFile(stem.string() + ".pdf", 1 << 24)),
            (std::vector<double>{252.0, 180.0}));
  const std::string png = ReadFile(stem.string() + ".png", 1 << 24);
  ASSERT_GT(png.size(), 24u);
  auto be32 = [&png](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) |
           static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 252u);  // 72 dpi: a pixel a point
  EXPECT_EQ(be32(20), 180u);

  request.style.width_pt = 5.0;  // below half an inch
  try {
    WriteSweepFigures(request, (root_ / "never").string());
    ADD_FAILURE() << "a 5 pt figure was drawn";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("figures.width: expected"),
              std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(fs::exists(root_ / "never"));
}

}  // namespace
}  // namespace safetrack
