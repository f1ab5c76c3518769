// The sweep figures and writing them. The per-case numbers come from
// Summarize (src/sweep/sweep_report.h), the same code as summary.csv, so a bar
// is the mean the table prints; the trajectory panels are the run figures' own
// trajectory axes, so a case looks as its run report draws it.
#include "render/figures/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "render/figures/figure_file.h"
#include "render/figures/run_figures.h"
#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/sim/metrics.h"
#include "src/sweep/sweep_report.h"

namespace safetrack {
namespace {

constexpr Color kWhiskerColor{60, 60, 60, 255};
constexpr Color kLabelColor{40, 40, 40, 255};
const char* const kSolveTimeMetric = "solve_us_mean";

// The metric's name as summary.csv spells it, with its unit where it has
// one (the starter errors and costs mix units and have none).
std::string MetricLabel(const std::string& metric) {
  const std::string unit = MetricUnit(metric);
  return unit.empty() ? metric : metric + " (" + unit + ")";
}

// Per case with records: stats[0] of the request's metric, stats[1] of the
// controller time per step.
std::vector<CaseSummary> MetricAndTime(const SweepFigureRequest& request) {
  SweepPlan plan = *request.plan;
  plan.metrics = {SweepFigureMetric(plan, request.metric), kSolveTimeMetric};
  return Summarize(plan, *request.records);
}

double HalfInterval(const SampleStats& stats) {
  return stats.ci95_high - stats.mean;
}

bool HasReportedValues(const SweepPlan& plan) {
  return std::any_of(
      plan.cases.begin(), plan.cases.end(),
      [](const SweepCase& c) { return std::isfinite(c.reported); });
}

bool DrawsReported(const SweepPlan& plan, const std::string& metric) {
  return HasReportedValues(plan) && plan.reported_metric == metric;
}

std::string SeedCount(const SweepPlan& plan) {
  const std::size_t n = plan.seeds.size();
  return std::to_string(n) + (n == 1 ? " seed" : " seeds");
}

// Appends a vertical whisker at x from y_low to y_high to a line broken by
// NaNs, so all error bars of a series are one line.
void AddWhisker(double x, double y_low, double y_high, LineSeries* line) {
  if (!std::isfinite(x + y_low + y_high)) return;
  line->x.insert(line->x.end(), {x, x, NAN});
  line->y.insert(line->y.end(), {y_low, y_high, NAN});
}

}  // namespace

Figure MetricByCaseFigure(const SweepFigureRequest& request) {
  const SweepPlan& plan = *request.plan;
  const std::string metric = SweepFigureMetric(plan, request.metric);
  Figure figure;
  figure.title = metric + " per case (" + SeedCount(plan) + " each)";
  // Wide enough that short case names stay horizontal up to a few dozen.
  figure.width_pt = std::max(460.0, 80.0 + 22.0 * plan.cases.size());
  Axes& axes = figure.AddAxes();
  axes.x_label = "case";
  axes.y_label = MetricLabel(metric);
  for (const SweepCase& c : plan.cases) axes.x_categories.push_back(c.name);

  const bool reported = DrawsReported(plan, metric);
  BarSeries bars;
  bars.label = "mean ± 95% CI of the mean";
  // Narrower bars leave room for the reported marker beside each.
  if (reported) bars.slot_width = 0.55;
  for (const CaseSummary& entry : MetricAndTime(request)) {
    bars.x.push_back(static_cast<double>(entry.case_index));
    bars.height.push_back(entry.stats[0].mean);
    bars.error.push_back(HalfInterval(entry.stats[0]));
  }
  axes.bars.push_back(std::move(bars));
  if (reported) {
    ScatterSeries values;
    values.color = kSeriesColors[1];
    values.label = "reported (one run)";
    values.shape = MarkerShape::kSquare;
    for (std::size_t c = 0; c < plan.cases.size(); ++c) {
      if (!std::isfinite(plan.cases[c].reported)) continue;
      values.x.push_back(static_cast<double>(c) + 0.32);
      values.y.push_back(plan.cases[c].reported);
    }
    axes.scatters.push_back(std::move(values));
  }
  return figure;
}

bool HasSweepSolveTimes(const SweepFigureRequest& request) {
  const std::vector<CaseSummary> summary = MetricAndTime(request);
  return std::any_of(summary.begin(), summary.end(), [](const CaseSummary& s) {
    return std::isfinite(s.stats[1].mean);
  });
}

std::optional<Figure> ErrorVsTimeFigure(const SweepFigureRequest& request) {
  if (!HasSweepSolveTimes(request)) return std::nullopt;
  const SweepPlan& plan = *request.plan;
  const std::string metric = SweepFigureMetric(plan, request.metric);
  Figure figure;
  figure.title =
      metric + " against controller time (" + SeedCount(plan) + " per case)";
  Axes& axes = figure.AddAxes();
  axes.x_label = "controller time per step, mean (µs)";
  axes.y_label = MetricLabel(metric);

  LineSeries whiskers;
  whiskers.color = kWhiskerColor;
  whiskers.width_pt = 0.8;
  whiskers.label = "95% CI of the mean";
  ScatterSeries means;
  means.label = "case mean";
  for (const CaseSummary& entry : MetricAndTime(request)) {
    const SampleStats& value = entry.stats[0];
    const SampleStats& time = entry.stats[1];
    if (!std::isfinite(value.mean) || !std::isfinite(time.mean)) continue;
    means.x.push_back(time.mean);
    means.y.push_back(value.mean);
    // The metric's interval only: per-step times vary from run to run with
    // the machine's load, and their interval over a few seeds would dwarf
    // the differences between cases (and reach below zero).
    AddWhisker(time.mean, value.ci95_low, value.ci95_high, &whiskers);
    // A leading space keeps the name clear of its marker.
    axes.labels.push_back({time.mean, value.mean,
                           " " + plan.cases[entry.case_index].name, kLabelColor,
                           7.5, TextAnchor::kBottomLeft});
  }
  if (whiskers.x.empty()) whiskers.label.clear();
  axes.lines.push_back(std::move(whiskers));
  axes.scatters.push_back(std::move(means));
  return figure;
}

Figure TrajectoryGridFigure(const SweepFigureRequest& request) {
  const SweepPlan& plan = *request.plan;
  const std::size_t count = request.trajectories.size();
  if (count != plan.cases.size()) {
    throw std::invalid_argument(
        "sweep figures: one trajectory per case is needed");
  }
  Figure figure;
  figure.title =
      "Trajectories at seed " + std::to_string(request.seed) +
      " (x, y in m): reference dashed, robot path solid from the circle to "
      "the square, obstacles grey";
  figure.font_size_pt = 8.0;
  // The squarest grid, one row shorter when a column more holds every
  // case: a page is wider than tall (14 cases make 5 x 3, not 4 x 4).
  int columns = 1;
  while (static_cast<std::size_t>(columns * columns) < count) ++columns;
  int rows = static_cast<int>((count + columns - 1) / columns);
  if (rows > 1 &&
      static_cast<std::size_t>((columns + 1) * (rows - 1)) >= count) {
    ++columns;
    --rows;
  }
  figure.columns = columns;
  figure.rows = std::max(rows, 1);
  figure.width_pt = std::max(460.0, 124.0 * figure.columns);
  const double cell_pt = figure.width_pt / figure.columns;
  figure.height_pt = 30.0 + figure.rows * (cell_pt + 10.0);

  for (std::size_t c = 0; c < count; ++c) {
    const SweepTrajectory& run = request.trajectories[c];
    if (run.scenario == nullptr || run.record == nullptr) {
      throw std::invalid_argument("sweep figures: a case has no trajectory");
    }
    Figure single = TrajectoryFigure(
        {{plan.cases[c].name, run.scenario, run.record, nullptr, {}}});
    Axes panel = std::move(single.axes.front());
    panel.title = plan.cases[c].name;
    panel.legend = LegendPlace::kNone;
    // The title names the axes once: axis names on some panels would shrink
    // those equal-aspect boxes and leave the panels of unequal size.
    panel.x_label.clear();
    panel.y_label.clear();
    figure.axes.push_back(std::move(panel));
  }
  return figure;
}

SweepFigureSet BuildSweepFigures(const SweepFigureRequest& request) {
  const SweepPlan& plan = *request.plan;
  const std::string metric = SweepFigureMetric(plan, request.metric);
  SweepFigureSet set;
  set.figures.push_back({"metric_by_case", MetricByCaseFigure(request)});
  if (HasReportedValues(plan) && !DrawsReported(plan, metric)) {
    set.notes.push_back("metric_by_case: the reported values are " +
                        plan.reported_metric + ", not " + metric +
                        ", so they are not drawn");
  }
  if (std::optional<Figure> figure = ErrorVsTimeFigure(request)) {
    set.figures.push_back({"error_vs_time", std::move(*figure)});
  } else {
    set.notes.push_back(
        "error_vs_time: not drawn, the sweep did not measure controller "
        "time (--no-timing)");
  }
  if (request.trajectories.empty()) {
    set.notes.push_back("trajectories: not drawn, no trajectories given");
  } else {
    set.figures.push_back({"trajectories", TrajectoryGridFigure(request)});
  }
  return set;
}

SweepFiguresReport WriteSweepFigures(const SweepFigureRequest& request,
                                     const std::string& folder) {
  const std::filesystem::path figures_dir =
      std::filesystem::path(folder) / "figures";
  std::error_code error;
  std::filesystem::create_directories(figures_dir, error);
  if (error) {
    throw InputError(figures_dir.string() +
                     ": cannot create the figures folder (" + error.message() +
                     ")");
  }
  SweepFigureSet set = BuildSweepFigures(request);
  SweepFiguresReport report;
  FigureFileOptions options;
  for (const SweepFigure& figure : set.figures) {
    ThrowIfInterrupted();
    options.title = figure.figure.title;
    std::string png;
    WriteFigureFiles(BuildFigureScene(figure.figure),
                     (figures_dir / figure.name).string(), options, &png);
    report.written.push_back(figure.name);
    report.titles.push_back(figure.figure.title);
    report.png.push_back(std::move(png));
  }
  // A folder keeps no figure of data it no longer draws.
  if (std::find(report.written.begin(), report.written.end(),
                "error_vs_time") == report.written.end()) {
    for (FigureFormat format : options.formats) {
      std::filesystem::remove(figures_dir / (std::string("error_vs_time.") +
                                             FigureFormatExtension(format)),
                              error);
    }
  }
  report.notes = std::move(set.notes);
  return report;
}

}  // namespace safetrack
