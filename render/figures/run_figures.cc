// The run figures in the arena and over time.
#include "render/figures/run_figures.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "render/figures/run_figures_internal.h"
#include "render/figures/world_shapes.h"
#include "src/base/angles.h"
#include "src/model/world.h"
#include "src/sim/metrics.h"

namespace safetrack {
namespace {

using run_figures_internal::DrawnMarginGroup;
using run_figures_internal::DrawnMargins;
using run_figures_internal::FormatMicroseconds;
using run_figures_internal::FormatNumber;
using run_figures_internal::JoinedLabels;
using run_figures_internal::MeasuredSolveUs;
using run_figures_internal::RunColor;
using run_figures_internal::SolveTimeEdges;
using run_figures_internal::SolveTimeScaleTop;

constexpr Color kDarkGrey{40, 40, 40, 255};
constexpr Color kBoundsColor{90, 90, 90, 255};
constexpr Color kZeroLineColor{200, 30, 30, 255};
constexpr double kTwoPanelHeightPt = 400.0;
const std::vector<double> kDashPt{5.0, 3.0};

std::string FigureTitle(const std::string& title,
                        const std::vector<RunFigureInput>& runs) {
  return title + " (" + JoinedLabels(runs) + ")";
}

// A legend names runs only when there are several to tell apart.
LegendPlace RunLegend(const std::vector<RunFigureInput>& runs) {
  return runs.size() > 1 ? LegendPlace::kBest : LegendPlace::kNone;
}

// One line of a per-run quantity over time, a NaN in it breaking the line.
template <typename Quantity>
LineSeries TimeLine(const RunFigureInput& run, std::size_t index,
                    Quantity quantity) {
  LineSeries line;
  line.color = RunColor(index);
  line.label = run.label;
  for (const TrajectorySample& sample : run.record->samples) {
    line.x.push_back(sample.t_seconds);
    line.y.push_back(quantity(sample));
  }
  return line;
}

// A control held from its step's time to the next, the last one until the
// final sample's time.
template <typename Component>
LineSeries ControlSteps(const RunFigureInput& run, std::size_t index,
                        Component component) {
  LineSeries line;
  line.color = RunColor(index);
  line.label = run.label;
  line.steps = true;
  for (const TrajectorySample& sample : run.record->samples) {
    if (!sample.has_control) continue;
    line.x.push_back(sample.t_seconds);
    line.y.push_back(component(sample.control));
  }
  const auto& samples = run.record->samples;
  if (!line.y.empty() && !samples.back().has_control) {
    line.x.push_back(samples.back().t_seconds);
    line.y.push_back(line.y.back());
  }
  return line;
}

// Dashed horizontal lines at each distinct interval's ends; one legend entry.
void AddBounds(const std::vector<Interval>& bounds, Axes* axes) {
  std::vector<double> values;
  for (const Interval& interval : bounds) {
    for (double value : {interval.lower, interval.upper}) {
      if (std::find(values.begin(), values.end(), value) != values.end()) {
        continue;
      }
      values.push_back(value);
      axes->reference_lines.push_back(
          {false, value, kBoundsColor, 1.0, kDashPt,
           axes->reference_lines.empty() ? "bounds" : ""});
    }
  }
}

// The view: the arena, grown to every pose and reference point when a run
// leaves it (padded, with the wall drawn, as it is no longer the frame). In
// a world without an arena, the data and its obstacles, padded.
void SetTrajectoryView(const std::vector<RunFigureInput>& runs,
                       const World& world, Axes* axes) {
  const bool arena = world.HasArena();
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  double x_lo = arena ? world.x_limits.lower : kInfinity;
  double x_hi = arena ? world.x_limits.upper : -kInfinity;
  double y_lo = arena ? world.y_limits.lower : kInfinity;
  double y_hi = arena ? world.y_limits.upper : -kInfinity;
  auto include = [&](double x, double y) {
    if (std::isnan(x) || std::isnan(y)) return;  // no reference there
    x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
    y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  };
  for (const RunFigureInput& run : runs) {
    for (const TrajectorySample& s : run.record->samples) {
      include(s.pose.x, s.pose.y);
      include(s.reference.x, s.reference.y);
    }
  }
  if (!arena) {
    for (const CircleObstacle& o : world.obstacles) {
      include(o.center_x - o.radius, o.center_y - o.radius);
      include(o.center_x + o.radius, o.center_y + o.radius);
    }
    for (const PolygonObstacle& polygon : world.polygons) {
      for (const PlanarPoint& v : polygon.vertices) include(v.x, v.y);
    }
    // A robot standing still still gets a view of a metre.
    const double extent = std::max({x_hi - x_lo, y_hi - y_lo, 1.0});
    const double pad = 0.05 * extent;
    const double x_mid = 0.5 * (x_lo + x_hi), y_mid = 0.5 * (y_lo + y_hi);
    x_lo = std::min(x_lo, x_mid - 0.5), x_hi = std::max(x_hi, x_mid + 0.5);
    y_lo = std::min(y_lo, y_mid - 0.5), y_hi = std::max(y_hi, y_mid + 0.5);
    axes->x_min = x_lo - pad, axes->x_max = x_hi + pad;
    axes->y_min = y_lo - pad, axes->y_max = y_hi + pad;
    return;
  }
  const bool beyond_arena =
      x_lo < world.x_limits.lower || x_hi > world.x_limits.upper ||
      y_lo < world.y_limits.lower || y_hi > world.y_limits.upper;
  if (beyond_arena) {
    const double pad = 0.03 * std::max(x_hi - x_lo, y_hi - y_lo);
    x_lo -= pad, x_hi += pad, y_lo -= pad, y_hi += pad;
    axes->lines.push_back(WallOutline(world));
  }
  axes->x_min = x_lo, axes->x_max = x_hi, axes->y_min = y_lo,
  axes->y_max = y_hi;
}

// The obstacles, and the margin each group of runs keeps as dashed rings.
void AddObstaclesAndMargins(const std::vector<RunFigureInput>& runs,
                            const World& world, Axes* axes) {
  AddObstacleShapes(world, "obstacle", axes);
  for (const DrawnMarginGroup& group : DrawnMargins(runs)) {
    const std::string label =
        FormatNumber(group.margin_m) + " m margin" +
        (runs.size() > 1 ? " (" + JoinedLabels(group.runs) + ")" : "");
    for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
      const CircleObstacle& obstacle = world.obstacles[i];
      axes->circles.push_back({obstacle.center_x,
                               obstacle.center_y,
                               obstacle.radius + group.margin_m,
                               std::nullopt,
                               kObstacleColor.WithAlpha(140),
                               0.8,
                               {3.0, 2.0},
                               i == 0 ? label : ""});
    }
  }
}

// Each run's path, its start and end, and the samples in collision or
// whose control the safety filter changed.
void AddPaths(const std::vector<RunFigureInput>& runs, Axes* axes) {
  ScatterSeries starts{{},  {},   kDarkGrey, "start", MarkerShape::kCircle,
                       6.0, false};
  ScatterSeries ends{{}, {}, kDarkGrey, "end", MarkerShape::kSquare, 5.0, true};
  ScatterSeries collisions{
      {}, {}, kCollisionColor, "collision", MarkerShape::kCross, 6.0, true};
  ScatterSeries filtered{
      {},  {},   kSafetyColor, "safety filter", MarkerShape::kTriangle,
      5.0, false};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& samples = runs[i].record->samples;
    if (samples.empty()) continue;
    LineSeries path;
    path.color = RunColor(i);
    path.label = runs[i].label;
    for (const TrajectorySample& s : samples) {
      path.x.push_back(s.pose.x);
      path.y.push_back(s.pose.y);
      if (runs[i].scenario->world.InCollision(s.pose.x, s.pose.y)) {
        collisions.x.push_back(s.pose.x);
        collisions.y.push_back(s.pose.y);
      }
      if (s.safety_intervened) {
        filtered.x.push_back(s.pose.x);
        filtered.y.push_back(s.pose.y);
      }
    }
    axes->lines.push_back(std::move(path));
    starts.x.push_back(samples.front().pose.x);
    starts.y.push_back(samples.front().pose.y);
    ends.x.push_back(samples.back().pose.x);
    ends.y.push_back(samples.back().pose.y);
  }
  axes->scatters.push_back(std::move(starts));
  axes->scatters.push_back(std::move(ends));
  if (!filtered.x.empty()) axes->scatters.push_back(std::move(filtered));
  if (!collisions.x.empty()) axes->scatters.push_back(std::move(collisions));
}

}  // namespace

Figure TrajectoryFigure(const std::vector<RunFigureInput>& runs) {
  Figure figure;
  figure.title = FigureTitle("Trajectory", runs);
  figure.height_pt = 340.0;
  Axes& axes = figure.AddAxes();
  axes.x_label = "x (m)";
  axes.y_label = "y (m)";
  axes.equal_aspect = true;
  axes.legend = LegendPlace::kOutsideRight;
  // The arena and obstacles of the first run, the reference of the longest:
  // runs compared share a scenario but for the controller.
  const World& world = runs.front().scenario->world;
  const RunFigureInput* longest = nullptr;
  for (const RunFigureInput& run : runs) {
    if (run.content.reference &&
        (longest == nullptr ||
         run.record->samples.size() > longest->record->samples.size())) {
      longest = &run;
    }
  }
  SetTrajectoryView(runs, world, &axes);
  AddObstaclesAndMargins(runs, world, &axes);
  if (longest != nullptr) {
    LineSeries reference;
    reference.color = kReferenceColor.WithAlpha(170);
    reference.label = "reference";
    reference.width_pt = 1.0;
    reference.dash_pt = kDashPt;
    for (const TrajectorySample& s : longest->record->samples) {
      reference.x.push_back(s.reference.x);
      reference.y.push_back(s.reference.y);
    }
    axes.lines.push_back(std::move(reference));
  }
  AddPaths(runs, &axes);
  return figure;
}

// Two panels over a shared time axis, the top one with the runs' legend.
Figure TwoPanelsOverTime(const std::string& title,
                         const std::vector<RunFigureInput>& runs) {
  Figure figure;
  figure.title = FigureTitle(title, runs);
  figure.height_pt = kTwoPanelHeightPt;
  figure.rows = 2;
  figure.share_x = true;
  figure.axes.resize(2);
  figure.axes[0].legend = RunLegend(runs);
  figure.axes[1].x_label = "time (s)";
  figure.axes[1].legend = LegendPlace::kNone;
  return figure;
}

Figure TrackingErrorFigure(const std::vector<RunFigureInput>& runs) {
  Figure figure = TwoPanelsOverTime("Tracking error", runs);
  Axes& position = figure.axes[0];
  position.y_label = "position error (m)";
  position.y_min = 0.0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].content.reference) continue;
    position.lines.push_back(TimeLine(runs[i], i, PositionError));
  }
  Axes& heading = figure.axes[1];
  heading.y_label = "heading error (rad)";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].content.reference) continue;
    LineSeries line = TimeLine(runs[i], i, HeadingError);
    // A wrap from +pi to -pi is not a change of error: break the line there.
    LineSeries broken = line;
    broken.x.clear(), broken.y.clear();
    for (std::size_t k = 0; k < line.x.size(); ++k) {
      if (k > 0 && std::abs(line.y[k] - line.y[k - 1]) > kPi) {
        broken.x.push_back(NAN);
        broken.y.push_back(NAN);
      }
      broken.x.push_back(line.x[k]);
      broken.y.push_back(line.y[k]);
    }
    heading.lines.push_back(std::move(broken));
  }
  return figure;
}

Figure ControlsFigure(const std::vector<RunFigureInput>& runs) {
  Figure figure;
  figure.title = FigureTitle("Controls", runs);
  figure.height_pt = kTwoPanelHeightPt;
  figure.rows = 2;
  figure.share_x = true;
  std::vector<Interval> v_bounds, w_bounds;
  for (const RunFigureInput& run : runs) {
    if (!run.content.limits) continue;
    v_bounds.push_back(run.scenario->limits.v);
    w_bounds.push_back(run.scenario->limits.w);
  }
  figure.axes.resize(2);
  Axes& v = figure.axes[0];
  v.y_label = "v (m/s)";
  v.legend = LegendPlace::kBest;
  AddBounds(v_bounds, &v);
  Axes& w = figure.axes[1];
  w.x_label = "time (s)";
  w.y_label = "ω (rad/s)";
  w.legend = LegendPlace::kNone;
  AddBounds(w_bounds, &w);
  // Where the safety filter lowered v: what the controller asked for.
  ScatterSeries filtered{
      {},  {},   kSafetyColor, "asked, filtered", MarkerShape::kTriangle,
      5.0, false};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].content.controls) continue;
    v.lines.push_back(
        ControlSteps(runs[i], i, [](const Control& u) { return u.v; }));
    w.lines.push_back(
        ControlSteps(runs[i], i, [](const Control& u) { return u.w_radians; }));
    for (const TrajectorySample& s : runs[i].record->samples) {
      if (!s.safety_intervened) continue;
      filtered.x.push_back(s.t_seconds);
      filtered.y.push_back(runs[i].scenario->limits.v.Clamp(s.requested.v));
    }
  }
  if (!filtered.x.empty()) v.scatters.push_back(std::move(filtered));
  return figure;
}

Figure ClearanceFigure(const std::vector<RunFigureInput>& runs) {
  Figure figure;
  figure.title = FigureTitle("Clearance", runs);
  Axes& axes = figure.AddAxes();
  axes.x_label = "time (s)";
  axes.y_label = "clearance (m)";
  axes.reference_lines.push_back(
      {false, 0.0, kZeroLineColor, 1.75, {}, "zero clearance"});
  const bool several = runs.size() > 1;
  for (const DrawnMarginGroup& group : DrawnMargins(runs)) {
    axes.reference_lines.push_back(
        {false,
         group.margin_m,
         kZeroLineColor.WithAlpha(150),
         1.0,
         {1.5, 2.0},
         FormatNumber(group.margin_m) + " m margin" +
             (several ? " (" + JoinedLabels(group.runs) + ")" : "")});
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const World& world = runs[i].scenario->world;
    if (!world.HasBounds()) continue;
    if (!world.obstacles.empty()) {
      LineSeries obstacles = TimeLine(runs[i], i, [&](auto& s) {
        return world.ObstacleClearance(s.pose.x, s.pose.y);
      });
      if (!several) obstacles.label = "obstacles";
      axes.lines.push_back(std::move(obstacles));
    }
    if (!world.HasArena()) continue;
    LineSeries walls = TimeLine(runs[i], i, [&](auto& s) {
      return world.WallClearance(s.pose.x, s.pose.y);
    });
    walls.label = several ? "" : "walls";
    walls.dash_pt = kDashPt;
    walls.width_pt = 1.0;
    axes.lines.push_back(std::move(walls));
  }
  if (several && std::any_of(runs.begin(), runs.end(), [](auto& run) {
        return run.scenario->world.HasArena();
      })) {
    // One key for the dashed style instead of a wall entry per run: a line
    // without points, so it is only in the legend.
    LineSeries key;
    key.color = kBoundsColor;
    key.label = "walls";
    key.dash_pt = kDashPt;
    key.width_pt = 1.0;
    axes.lines.push_back(std::move(key));
  }
  return figure;
}

std::vector<MotionRate> MotionRates(const TrajectoryRecord& record) {
  std::vector<MotionRate> rates;
  const auto& samples = record.samples;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double dt = samples[k + 1].t_seconds - samples[k].t_seconds;
    if (!(dt > 0)) continue;  // a repeated time tells no rate
    const Pose& a = samples[k].pose;
    const Pose& b = samples[k + 1].pose;
    rates.push_back({samples[k].t_seconds, samples[k + 1].t_seconds,
                     std::hypot(b.x - a.x, b.y - a.y) / dt,
                     WrapToPi(b.theta_radians - a.theta_radians) / dt});
  }
  return rates;
}

Figure MotionFigure(const std::vector<RunFigureInput>& runs) {
  Figure figure = TwoPanelsOverTime("Speed and turn rate", runs);
  Axes& speed = figure.axes[0];
  speed.y_label = "speed (m/s)";
  speed.y_min = 0.0;
  Axes& turn = figure.axes[1];
  turn.y_label = "turn rate (rad/s)";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].content.controls) continue;
    LineSeries v, w;
    for (LineSeries* line : {&v, &w}) {
      line->color = RunColor(i);
      line->label = runs[i].label;
      line->steps = true;
    }
    const std::vector<MotionRate> rates = MotionRates(*runs[i].record);
    for (const MotionRate& rate : rates) {
      v.x.push_back(rate.t0_seconds), v.y.push_back(rate.speed_mps);
      w.x.push_back(rate.t0_seconds), w.y.push_back(rate.turn_rate_radps);
    }
    if (!rates.empty()) {
      v.x.push_back(rates.back().t1_seconds), v.y.push_back(v.y.back());
      w.x.push_back(rates.back().t1_seconds), w.y.push_back(w.y.back());
    }
    speed.lines.push_back(std::move(v));
    turn.lines.push_back(std::move(w));
  }
  return figure;
}

bool HasSolveTimes(const std::vector<RunFigureInput>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const RunFigureInput& run) {
    return !MeasuredSolveUs(*run.record).empty();
  });
}

Figure SolveTimeFigure(const std::vector<RunFigureInput>& runs) {
  Figure figure;
  figure.title = FigureTitle("Controller time per step", runs);
  figure.height_pt = 260.0;
  figure.columns = 2;
  figure.axes.resize(2);
  Axes& over_time = figure.axes[0];
  over_time.x_label = "time (s)";
  over_time.y_label = "time per step (µs)";
  over_time.y_min = 0.0;
  over_time.legend = RunLegend(runs);
  Axes& histogram = figure.axes[1];
  histogram.x_label = "time per step (µs)";
  histogram.y_label = "steps";
  histogram.y_min = 0.0;
  histogram.legend = LegendPlace::kUpperRight;
  const std::vector<double> edges = SolveTimeEdges(runs);
  const double top_us = SolveTimeScaleTop(edges);
  ScatterSeries off_scale{{},  {},  kDarkGrey, "", MarkerShape::kTriangle,
                          5.0, true};
  double slowest_us = 0.0;
  const bool several = runs.size() > 1;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::vector<double> us = MeasuredSolveUs(*runs[i].record);
    if (us.empty()) continue;
    LineSeries line;
    line.color = RunColor(i);
    line.label = runs[i].label;
    line.width_pt = 0.8;
    for (const TrajectorySample& s : runs[i].record->samples) {
      if (std::isnan(s.solve_us)) continue;
      line.x.push_back(s.t_seconds);
      line.y.push_back(s.solve_us);
    }
    over_time.lines.push_back(std::move(line));
    for (const TrajectorySample& s : runs[i].record->samples) {
      if (s.solve_us > top_us) {
        off_scale.x.push_back(s.t_seconds);
        off_scale.y.push_back(0.97 * top_us);
        slowest_us = std::max(slowest_us, s.solve_us);
      }
    }

    HistogramSeries bins;
    bins.edges = edges;
    bins.counts.assign(edges.size() - 1, 0.0);
    bins.color = RunColor(i).WithAlpha(several ? 110 : 170);
    for (double value : us) {
      const auto bin = std::upper_bound(edges.begin(), edges.end(), value) -
                       edges.begin() - 1;
      ++bins.counts[std::clamp<std::ptrdiff_t>(bin, 0, bins.counts.size() - 1)];
    }
    histogram.histograms.push_back(std::move(bins));

    const Color mark = several ? RunColor(i) : kDarkGrey;
    const std::string prefix = several ? runs[i].label + " " : "";
    const double median = Percentile(us, 50);
    const double p99 = Percentile(us, 99);
    histogram.reference_lines.push_back(
        {true,
         median,
         mark,
         1.25,
         {},
         prefix + "median " + FormatMicroseconds(median)});
    histogram.reference_lines.push_back(
        {true, p99, mark, 1.25, kDashPt,
         prefix + "p99 " + FormatMicroseconds(p99)});
  }
  if (!off_scale.x.empty()) {
    // A few slow steps (the first solves, a preempted one) would squeeze the
    // rest into the bottom row of pixels: mark them at the top instead.
    over_time.y_max = top_us;
    off_scale.label = std::to_string(off_scale.x.size()) + " above, up to " +
                      FormatMicroseconds(slowest_us);
    over_time.scatters.push_back(std::move(off_scale));
    over_time.legend = LegendPlace::kBest;
  }
  return figure;
}

}  // namespace safetrack
