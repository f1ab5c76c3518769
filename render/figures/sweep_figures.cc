// The sweep figures and writing them. The per-case numbers come from
// Summarize (src/sweep/sweep_report.h), the same code as summary.csv, so a bar
// is the mean the table prints; the trajectory panels are the run figures' own
// trajectory axes, so a case looks as its run report draws it.
#include "render/figures/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <system_error>

#include "render/figures/figure_file.h"
#include "render/figures/run_figures.h"
#include "render/plot/plot_draw.h"
#include "render/text/text_metrics.h"
#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/sim/metrics.h"
#include "src/sweep/sweep_report.h"

namespace safetrack {
namespace {

constexpr Color kWhiskerColor{60, 60, 60, 255};
constexpr Color kLabelColor{40, 40, 40, 255};
const char* const kSolveTimeMetric = "solve_us_mean";
// One colour per series value; more values than colours become facets.
constexpr std::size_t kMaxSeriesValues = kSeriesColors.size();
constexpr std::size_t kMaxFacetPanels = 16;
constexpr MarkerShape kFacetShapes[] = {
    MarkerShape::kCircle, MarkerShape::kSquare, MarkerShape::kTriangle,
    MarkerShape::kCross};

// Per case with records: stats[0] of `metric`, stats[1] of the controller
// time per step.
std::vector<CaseSummary> MetricAndTime(const SweepPlan& source,
                                       const std::vector<RunRecord>& records,
                                       const std::string& metric) {
  SweepPlan plan = source;
  plan.metrics = {metric, kSolveTimeMetric};
  return Summarize(plan, records);
}

// The interval of a mean, clipped to the metric's range.
struct Interval95 {
  double mean, low, high;
};
Interval95 ClippedInterval(const SampleStats& stats, bool non_negative) {
  Interval95 out{stats.mean, stats.ci95_low, stats.ci95_high};
  if (non_negative && std::isfinite(out.low)) out.low = std::max(out.low, 0.0);
  return out;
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

// The y range a metric figure shows: [lo, hi] padded by 5 % (and by
// `headroom` of the span above, room for a legend), from zero when
// `from_zero` (bars), never below zero for a non-negative metric. Nothing
// when there is nothing finite to show.
void SetMetricLimits(double lo, double hi, bool non_negative, bool from_zero,
                     double headroom, std::vector<Axes>* panels) {
  if (!(hi >= lo)) return;
  if (from_zero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
  double span = hi - lo;
  if (span <= 0) span = std::max(std::fabs(hi), 1.0);
  double y_min = from_zero && lo == 0.0 ? 0.0 : lo - 0.05 * span;
  if (non_negative) y_min = std::max(y_min, 0.0);
  const double y_max = hi + (0.05 + headroom) * span;
  for (Axes& axes : *panels) {
    axes.y_min = y_min;
    axes.y_max = y_max;
  }
}

// A case's value in column `index`: the NAME_label column's when the axis
// has labels.
std::size_t LabelColumn(const SweepPlan& plan, std::size_t index) {
  const std::string label = plan.column_names[index] + "_label";
  for (std::size_t k = 0; k < plan.column_names.size(); ++k) {
    if (plan.column_names[k] == label) return k;
  }
  return index;
}

SweepFigureAxis AxisOfColumn(const SweepPlan& plan, std::size_t index) {
  SweepFigureAxis axis;
  axis.name = plan.column_names[index];
  const std::size_t shown = LabelColumn(plan, index);
  for (const SweepCase& c : plan.cases) {
    const std::string& value = c.columns[shown];
    auto found = std::find(axis.values.begin(), axis.values.end(), value);
    if (found == axis.values.end()) {
      axis.values.push_back(value);
      found = axis.values.end() - 1;
    }
    axis.value_of_case.push_back(
        static_cast<std::size_t>(found - axis.values.begin()));
  }
  return axis;
}

bool IsGridAxis(const SweepPlan& plan, std::size_t index) {
  const std::string& name = plan.column_names[index];
  if (LabelColumn(plan, index) != index) return true;
  return std::all_of(plan.cases.begin(), plan.cases.end(),
                     [&name](const SweepCase& c) {
                       return c.name.find(name + "=") != std::string::npos;
                     });
}

std::size_t ColumnIndex(const SweepPlan& plan, const std::string& name) {
  const std::string axis = FigureAxisColumn(name, plan.column_names);
  return static_cast<std::size_t>(
      std::find(plan.column_names.begin(), plan.column_names.end(), axis) -
      plan.column_names.begin());
}

// The panel of each case: its facet values' combination, numbered in plan
// order; `count` receives how many there are.
std::vector<std::size_t> FacetOfCase(const SweepGrouping& grouping,
                                     std::size_t cases, std::size_t* count) {
  std::map<std::vector<std::size_t>, std::size_t> numbers;
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < cases; ++c) {
    std::vector<std::size_t> key;
    for (const SweepFigureAxis& facet : grouping.facets) {
      key.push_back(facet.value_of_case[c]);
    }
    const auto [it, added] = numbers.emplace(key, numbers.size());
    out.push_back(it->second);
  }
  *count = numbers.size();
  return out;
}

// "cec.R = 0.1, cec.Q = 5": the facet values of case c.
std::string FacetTitle(const SweepGrouping& grouping, std::size_t c) {
  std::string title;
  for (const SweepFigureAxis& facet : grouping.facets) {
    title += (title.empty() ? "" : ", ") + facet.name + " = " +
             facet.values[facet.value_of_case[c]];
  }
  return title;
}

// The first case of each panel.
std::vector<std::size_t> FirstCaseOfPanels(const std::vector<std::size_t>& of,
                                           std::size_t panels) {
  std::vector<std::size_t> first(panels, of.size());
  for (std::size_t c = of.size(); c-- > 0;) first[of[c]] = c;
  return first;
}

// The style a request asks: the plan's [figures] style with the request's
// over it. Throws InputError when it is invalid.
ResolvedFigureStyle StyleOfRequest(const SweepFigureRequest& request) {
  FigureStyle asked = request.plan->figures.style;
  asked.Overlay(request.style);
  std::string error;
  if (!asked.IsValid(&error)) throw InputError("figures." + error);
  return ResolveFigureStyle(asked);
}

constexpr double kBodyFontPt = 9.0;  // Figure's default font size

// Lays `panels` axes out in rows of at most three, squarer beyond nine,
// each at least 20 em wide at the style's width (a column's 3.5 in holds
// one); the height follows unless the style gives one.
void PanelGrid(std::size_t panels, const ResolvedFigureStyle& style,
               Figure* figure) {
  const double font = style.font_size_pt.value_or(kBodyFontPt);
  int columns = static_cast<int>(std::min<std::size_t>(panels, 3));
  if (panels > 9) {
    columns =
        static_cast<int>(std::ceil(std::sqrt(static_cast<double>(panels))));
  }
  if (style.width_pt) {
    columns = std::clamp(static_cast<int>(*style.width_pt / (20.0 * font)), 1,
                         columns);
  }
  figure->columns = std::max(columns, 1);
  figure->rows = std::max(
      1, static_cast<int>((panels + figure->columns - 1) / figure->columns));
  figure->width_pt = style.width_pt.value_or(
      figure->columns > 1 ? std::max(460.0, 240.0 * figure->columns) : 460.0);
  const double panel_w = figure->width_pt / figure->columns;
  figure->height_pt =
      figure->rows == 1 && !style.width_pt
          ? 300.0
          : 4.0 * font + figure->rows * (std::max(0.6 * panel_w, 14.0 * font) +
                                         4.0 * font);
}

// The size of a figure of per-case bars: wide enough that short case names
// stay horizontal up to a few dozen, and tall enough for longer ones turned
// upright, uncut, at the size the layout will give them.
void PerCaseSize(const SweepPlan& plan, const ResolvedFigureStyle& style,
                 Figure* figure) {
  const TextMetrics metrics;
  const std::size_t n = std::max<std::size_t>(plan.cases.size(), 1);
  figure->width_pt = style.width_pt.value_or(std::max(460.0, 80.0 + 22.0 * n));
  const double base =
      style.width_pt ? std::max(0.65 * figure->width_pt, 150.0) : 300.0;
  const double tick = 0.9 * style.font_size_pt.value_or(kBodyFontPt);
  const double slot = figure->width_pt * 0.8 / n;
  double longest = 0.0;
  for (const SweepCase& c : plan.cases) {
    longest = std::max(longest, metrics.WidthPx(c.name, tick));
  }
  figure->height_pt = base;
  if (longest <= 0.9 * slot) return;
  const double line = metrics.AscentPx(tick) + metrics.DescentPx(tick);
  const double size = std::min(tick, tick * slot / (line * 1.1));
  figure->height_pt = base + longest * size / tick;
}

// What a bar figure draws: per case a metric's mean or, paired, its mean
// difference from the baseline case on their common seeds.
struct CaseBar {
  std::size_t case_index;
  Interval95 value;
};
struct BarValues {
  std::string quantity;  // the title's subject: "mean position error"
  std::string what;      // the title's parenthesis: what a bar is, of what
  std::string legend;    // the bars' legend entry
  std::string y_label;
  bool non_negative = false;    // the metric's range, for the axis
  std::string reported_metric;  // the plan's reported values beside the bars
  std::string zero_line;        // legend entry of a line at y = 0, if any
  std::vector<CaseBar> bars;
};

// The metric's mean per case, its interval clipped to the metric's range.
BarValues MeanValues(const SweepFigureRequest& request,
                     const std::string& metric) {
  const SweepPlan& plan = *request.plan;
  BarValues values;
  values.quantity = MetricDisplayName(metric);
  values.what = "mean ± 95% CI of the mean, " + SeedCount(plan) + " each";
  values.legend = "mean ± 95% CI of the mean";
  values.y_label = MetricAxisTitle(metric);
  values.non_negative = IsNonNegativeMetric(metric);
  if (DrawsReported(plan, metric)) values.reported_metric = metric;
  // Bars of height zero are invisible: an empty-looking figure says why.
  bool all_zero = true;
  for (const CaseSummary& entry :
       MetricAndTime(plan, *request.records, metric)) {
    const SampleStats& stats = entry.stats[0];
    all_zero = all_zero && stats.min == 0.0 && stats.max == 0.0;
    values.bars.push_back(
        {entry.case_index, ClippedInterval(stats, values.non_negative)});
  }
  if (all_zero && !values.bars.empty()) values.what += "; 0 in every run";
  return values;
}

// Each other case's mean difference from the baseline on the seeds both
// ran, with its paired-t 95% interval (the summary's vs_baseline numbers).
// A difference has no range to clip to.
BarValues PairedValues(const SweepFigureRequest& request,
                       const std::string& metric) {
  const SweepPlan& plan = *request.plan;
  BarValues values;
  values.quantity =
      "difference in " + MetricDisplayName(metric) + " from " + plan.baseline;
  values.what = "paired on common seeds: mean difference ± 95% CI";
  values.legend = "mean difference ± paired 95% CI";
  values.y_label = "difference in " + MetricAxisTitle(metric);
  // The title names the baseline; a legend entry of a long case name would
  // not fit a panel.
  values.zero_line = "the baseline";
  for (const CaseSummary& entry :
       MetricAndTime(plan, *request.records, metric)) {
    if (entry.paired.empty()) continue;
    const PairedStats& paired = entry.paired[0];
    values.bars.push_back(
        {entry.case_index,
         {paired.mean_diff, paired.ci95_low, paired.ci95_high}});
  }
  return values;
}

// Appends a bar of `value` at x, its error bars the interval (none without
// one), and widens [lo, hi] to all it shows.
void AddBar(double x, const Interval95& value, BarSeries* bars, double* lo,
            double* hi) {
  const bool interval = std::isfinite(value.low + value.high);
  bars->x.push_back(x);
  bars->height.push_back(value.mean);
  bars->error.push_back(interval ? value.high - value.mean : NAN);
  bars->error_low.push_back(interval ? value.mean - value.low : NAN);
  for (double y : {value.mean, interval ? value.low : value.mean,
                   interval ? value.high : value.mean}) {
    if (std::isfinite(y)) *lo = std::min(*lo, y), *hi = std::max(*hi, y);
  }
}

// A dashed line at y = 0 in every panel, named in the legend of panel
// `legend`.
void AddZeroLine(const BarValues& values, std::size_t legend,
                 std::vector<Axes>* panels) {
  if (values.zero_line.empty()) return;
  for (std::size_t p = 0; p < panels->size(); ++p) {
    ReferenceLine line;
    line.value = 0.0;
    line.color = kReferenceColor;
    line.dash_pt = {4.0, 2.0};
    if (p == legend) line.label = values.zero_line;
    (*panels)[p].reference_lines.push_back(std::move(line));
  }
}

Figure GroupedBarFigure(const SweepFigureRequest& request,
                        const BarValues& values,
                        const SweepGrouping& grouping) {
  const SweepPlan& plan = *request.plan;
  const SweepFigureAxis& x = *grouping.x;
  std::size_t panels = 0;
  const std::vector<std::size_t> panel_of =
      FacetOfCase(grouping, plan.cases.size(), &panels);
  const std::vector<std::size_t> first = FirstCaseOfPanels(panel_of, panels);
  const std::size_t series_count =
      grouping.series ? grouping.series->values.size() : 1;

  Figure figure;
  figure.title =
      values.quantity + " by " + x.name +
      (grouping.series ? " and " + grouping.series->name : "") +
      (grouping.facets.empty() ? ""
                               : ", a panel per " + grouping.facets[0].name) +
      " (" + values.what + ")";
  const ResolvedFigureStyle style = StyleOfRequest(request);
  PanelGrid(panels, style, &figure);
  // A legend of several entries would cover a narrow panel's bars: it goes
  // under the last panel, and the figure grows by its rows.
  const std::size_t entries = (grouping.series ? series_count : 1) +
                              !values.reported_metric.empty() +
                              !values.zero_line.empty();
  const bool below = style.width_pt && *style.width_pt < 360.0 && entries > 1;
  const std::size_t legend = below ? panels - 1 : 0;
  for (std::size_t p = 0; p < panels; ++p) {
    Axes& axes = figure.AddAxes();
    axes.title = FacetTitle(grouping, first[p]);
    axes.x_categories = x.values;
    axes.x_label = x.name;
    if (p % figure.columns == 0) axes.y_label = values.y_label;
    axes.legend = p != legend ? LegendPlace::kNone
                  : below     ? LegendPlace::kBelow
                              : LegendPlace::kBest;
    for (std::size_t s = 0; s < series_count; ++s) {
      BarSeries bars;
      bars.color = kSeriesColors[s % kSeriesColors.size()];
      bars.label = grouping.series ? grouping.series->name + " = " +
                                         grouping.series->values[s]
                                   : values.legend;
      axes.bars.push_back(std::move(bars));
    }
  }
  const bool reported = !values.reported_metric.empty();
  ScatterSeries reported_template;
  reported_template.color = kReferenceColor;
  reported_template.shape = MarkerShape::kSquare;
  reported_template.filled = false;
  std::vector<ScatterSeries> reported_values(panels, reported_template);
  reported_values[legend].label = "reported (one run)";
  double lo = INFINITY, hi = -INFINITY;
  for (const CaseBar& bar : values.bars) {
    const std::size_t c = bar.case_index;
    const std::size_t s =
        grouping.series ? grouping.series->value_of_case[c] : 0;
    AddBar(static_cast<double>(x.value_of_case[c]), bar.value,
           &figure.axes[panel_of[c]].bars[s], &lo, &hi);
    if (reported && std::isfinite(plan.cases[c].reported)) {
      // On its own bar: the group's bars share the slot side by side.
      const double width = 0.8 / series_count;
      const double offset =
          (static_cast<double>(s) - (series_count - 1) / 2.0) * width;
      reported_values[panel_of[c]].x.push_back(x.value_of_case[c] + offset);
      reported_values[panel_of[c]].y.push_back(plan.cases[c].reported);
      lo = std::min(lo, plan.cases[c].reported);
      hi = std::max(hi, plan.cases[c].reported);
    }
  }
  if (reported) {
    for (std::size_t p = 0; p < panels; ++p) {
      figure.axes[p].scatters.push_back(std::move(reported_values[p]));
    }
  }
  AddZeroLine(values, legend, &figure.axes);
  // The figure grows by the rows of a legend below, as the layout measures
  // them.
  figure.height_pt += BelowLegendHeight(
      figure.axes[legend], style.font_size_pt.value_or(kBodyFontPt),
      TextMetrics());
  // Room above the bars for the legend of the first panel.
  SetMetricLimits(lo, hi, values.non_negative, true,
                  below                                           ? 0.05
                  : series_count > 1 || !values.zero_line.empty() ? 0.3
                                                                  : 0.15,
                  &figure.axes);
  return figure;
}

Figure PerCaseBarFigure(const SweepFigureRequest& request,
                        const BarValues& values) {
  const SweepPlan& plan = *request.plan;
  Figure figure;
  figure.title = values.quantity + " per case (" + values.what + ")";
  PerCaseSize(plan, StyleOfRequest(request), &figure);
  Axes& axes = figure.AddAxes();
  axes.x_label = "case";
  axes.y_label = values.y_label;
  for (const SweepCase& c : plan.cases) axes.x_categories.push_back(c.name);

  const bool reported = !values.reported_metric.empty();
  BarSeries bars;
  bars.label = values.legend;
  // Narrower bars leave room for the reported marker beside each.
  if (reported) bars.slot_width = 0.55;
  double lo = INFINITY, hi = -INFINITY;
  for (const CaseBar& bar : values.bars) {
    AddBar(static_cast<double>(bar.case_index), bar.value, &bars, &lo, &hi);
  }
  axes.bars.push_back(std::move(bars));
  if (reported) {
    ScatterSeries reported_values;
    reported_values.color = kSeriesColors[1];
    reported_values.label = "reported (one run)";
    reported_values.shape = MarkerShape::kSquare;
    for (std::size_t c = 0; c < plan.cases.size(); ++c) {
      if (!std::isfinite(plan.cases[c].reported)) continue;
      reported_values.x.push_back(static_cast<double>(c) + 0.32);
      reported_values.y.push_back(plan.cases[c].reported);
      lo = std::min(lo, plan.cases[c].reported);
      hi = std::max(hi, plan.cases[c].reported);
    }
    axes.scatters.push_back(std::move(reported_values));
  }
  AddZeroLine(values, 0, &figure.axes);
  SetMetricLimits(lo, hi, values.non_negative, true,
                  values.zero_line.empty() ? 0.0 : 0.15, &figure.axes);
  return figure;
}

// A case's label beside its marker, placed clear of the others
// (TextLabel::keep_clear).
TextLabel CaseLabel(double x, double y, const std::string& text,
                    double size_pt) {
  TextLabel label{x, y, text, kLabelColor, size_pt, TextAnchor::kCenterLeft};
  label.keep_clear = true;
  return label;
}

}  // namespace

std::vector<std::string> SweepFigureMetrics(
    const SweepPlan& plan, const std::vector<std::string>& requested) {
  if (!requested.empty()) {
    if (std::find(requested.begin(), requested.end(), "all") !=
        requested.end()) {
      return plan.metrics;
    }
    std::vector<std::string> unique;
    for (const std::string& metric : requested) {
      if (std::find(unique.begin(), unique.end(), metric) == unique.end()) {
        unique.push_back(metric);
      }
    }
    return unique;
  }
  if (!plan.figures.metrics.empty()) return plan.figures.metrics;
  if (!plan.reported_metric.empty()) return {plan.reported_metric};
  if (plan.metrics.empty()) return {};
  return {plan.metrics.front()};
}

void CheckSweepFigureMetrics(const SweepPlan& plan,
                             const std::vector<std::string>& requested,
                             const std::string& what) {
  for (const std::string& metric : requested) {
    if (metric == "all" || std::find(plan.metrics.begin(), plan.metrics.end(),
                                     metric) != plan.metrics.end()) {
      continue;
    }
    std::string names;
    for (const std::string& summarized : plan.metrics) {
      names += (names.empty() ? "" : ", ") + summarized;
    }
    throw InputError(what + ": \"" + metric +
                     "\" is not a summarized metric of sweep \"" + plan.name +
                     "\" (it summarizes " + names + ", or give \"all\")");
  }
}

std::string MetricAxisTitle(const std::string& metric) {
  const std::string display = MetricDisplayName(metric);
  const std::string unit = MetricUnit(metric);
  // A count's unit is often a word of its name ("clipped steps").
  bool says_unit = false;
  std::string word;
  for (const char c : display + " ") {
    if (c == ' ' || c == '(' || c == ')') {
      says_unit = says_unit || (!unit.empty() && word == unit);
      word.clear();
    } else {
      word += c;
    }
  }
  return unit.empty() || says_unit ? display : display + " (" + unit + ")";
}

SweepGrouping ChooseSweepGrouping(const SweepPlan& plan) {
  SweepGrouping grouping;
  const SweepFigureSettings& settings = plan.figures;
  std::vector<std::size_t> free_axes;  // varying grid axes, not named
  std::set<std::size_t> named;
  for (const std::string* name :
       {&settings.x, &settings.series, &settings.facet}) {
    if (!name->empty()) named.insert(ColumnIndex(plan, *name));
  }
  for (std::size_t k = 0; k < plan.column_names.size(); ++k) {
    if (named.count(k) > 0 ||
        FigureAxisColumn(plan.column_names[k], plan.column_names) !=
            plan.column_names[k] ||
        !IsGridAxis(plan, k) || AxisOfColumn(plan, k).values.size() < 2) {
      continue;
    }
    free_axes.push_back(k);
  }
  auto value_count = [&plan](std::size_t k) {
    return AxisOfColumn(plan, k).values.size();
  };
  auto take = [&free_axes](std::vector<std::size_t>::iterator it) {
    const std::size_t k = *it;
    free_axes.erase(it);
    return k;
  };
  if (!settings.x.empty()) {
    grouping.x = AxisOfColumn(plan, ColumnIndex(plan, settings.x));
  } else if (!free_axes.empty()) {
    // The axis of most values (the first of equals) along x.
    auto most = free_axes.begin();
    for (auto it = free_axes.begin(); it != free_axes.end(); ++it) {
      if (value_count(*it) > value_count(*most)) most = it;
    }
    grouping.x = AxisOfColumn(plan, take(most));
  }
  if (!settings.series.empty()) {
    grouping.series = AxisOfColumn(plan, ColumnIndex(plan, settings.series));
  } else if (!free_axes.empty()) {
    auto fewest = free_axes.begin();
    for (auto it = free_axes.begin(); it != free_axes.end(); ++it) {
      if (value_count(*it) < value_count(*fewest)) fewest = it;
    }
    if (value_count(*fewest) <= kMaxSeriesValues) {
      grouping.series = AxisOfColumn(plan, take(fewest));
    }
  }
  if (!settings.facet.empty()) {
    grouping.facets.push_back(
        AxisOfColumn(plan, ColumnIndex(plan, settings.facet)));
  }
  for (const std::size_t k : free_axes) {
    grouping.facets.push_back(AxisOfColumn(plan, k));
  }
  auto ungrouped = [](const std::string& why) {
    SweepGrouping out;
    out.note = why;
    return out;
  };
  if (!grouping.x) {
    return ungrouped(grouping.series || !grouping.facets.empty()
                         ? "no grid axis is left for x: a bar per case"
                         : "");
  }
  if (grouping.series && grouping.series->values.size() > kMaxSeriesValues) {
    return ungrouped("series " + grouping.series->name + " has more than " +
                     std::to_string(kMaxSeriesValues) +
                     " values (one colour each): a bar per case");
  }
  // Every case must have a place of its own.
  std::set<std::vector<std::size_t>> places;
  std::size_t panels = 0;
  const std::vector<std::size_t> panel_of =
      FacetOfCase(grouping, plan.cases.size(), &panels);
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    const std::vector<std::size_t> place{
        grouping.x->value_of_case[c],
        grouping.series ? grouping.series->value_of_case[c] : 0, panel_of[c]};
    if (!places.insert(place).second) {
      return ungrouped("the grid axes do not tell case \"" +
                       plan.cases[c].name + "\" from another: a bar per case");
    }
  }
  if (panels > kMaxFacetPanels) {
    return ungrouped("more than " + std::to_string(kMaxFacetPanels) +
                     " panels: a bar per case");
  }
  return grouping;
}

Figure MetricByCaseFigure(const SweepFigureRequest& request,
                          const std::string& metric) {
  const SweepGrouping grouping = ChooseSweepGrouping(*request.plan);
  const BarValues values = MeanValues(request, metric);
  return grouping.grouped() ? GroupedBarFigure(request, values, grouping)
                            : PerCaseBarFigure(request, values);
}

std::optional<Figure> DifferenceFromBaselineFigure(
    const SweepFigureRequest& request, const std::string& metric) {
  if (request.plan->BaselineIndex() >= request.plan->cases.size()) {
    return std::nullopt;
  }
  const SweepGrouping grouping = ChooseSweepGrouping(*request.plan);
  const BarValues values = PairedValues(request, metric);
  return grouping.grouped() ? GroupedBarFigure(request, values, grouping)
                            : PerCaseBarFigure(request, values);
}

bool HasSweepSolveTimes(const SweepFigureRequest& request) {
  const SweepPlan& plan = *request.plan;
  if (plan.metrics.empty()) return false;
  const std::vector<CaseSummary> summary =
      MetricAndTime(plan, *request.records, plan.metrics.front());
  return std::any_of(summary.begin(), summary.end(), [](const CaseSummary& s) {
    return std::isfinite(s.stats[1].mean);
  });
}

std::optional<Figure> ErrorVsTimeFigure(const SweepFigureRequest& request,
                                        const std::string& metric) {
  if (!HasSweepSolveTimes(request)) return std::nullopt;
  const SweepPlan& plan = *request.plan;
  const bool non_negative = IsNonNegativeMetric(metric);
  const SweepGrouping grouping = ChooseSweepGrouping(plan);
  std::size_t panels = 1;
  std::vector<std::size_t> panel_of(plan.cases.size(), 0);
  if (grouping.grouped()) {
    panel_of = FacetOfCase(grouping, plan.cases.size(), &panels);
  }
  // Facets by marker shape while there are shapes enough; beyond, the
  // facet values join the labels.
  const bool shaped =
      panels > 1 && panels <= sizeof kFacetShapes / sizeof kFacetShapes[0];
  const std::size_t series_count =
      grouping.series ? grouping.series->values.size() : 1;

  const ResolvedFigureStyle style = StyleOfRequest(request);
  const double font = style.font_size_pt.value_or(kBodyFontPt);
  const std::vector<CaseSummary> summary =
      MetricAndTime(plan, *request.records, metric);
  // Times measured side by side slow each other: the title says which
  // these are (RunRecord::timing_jobs).
  const std::string load = TimingLoad(summary);
  Figure figure;
  figure.title = MetricDisplayName(metric) + " against controller time (" +
                 SeedCount(plan) + " per case" +
                 (load.empty() ? "" : "; times measured " + load) + ")";
  Axes& axes = figure.AddAxes();
  // A narrow figure has no width to spare beside its axes for the legend.
  const bool narrow = style.width_pt && *style.width_pt < 360.0;
  if (narrow) axes.legend = LegendPlace::kBelow;
  axes.x_label = MetricAxisTitle(kSolveTimeMetric);
  axes.y_label = MetricAxisTitle(metric);

  LineSeries whiskers;
  whiskers.color = kWhiskerColor;
  whiskers.width_pt = 0.8;
  whiskers.label = "95% CI of the mean";
  // One marker series per colour and shape; the legend names colours and
  // shapes apart.
  std::map<std::pair<std::size_t, std::size_t>, ScatterSeries> markers;
  double lo = INFINITY, hi = -INFINITY;
  for (const CaseSummary& entry : summary) {
    const std::size_t c = entry.case_index;
    const Interval95 value = ClippedInterval(entry.stats[0], non_negative);
    const SampleStats& time = entry.stats[1];
    if (!std::isfinite(value.mean) || !std::isfinite(time.mean)) continue;
    const std::size_t s =
        grouping.series ? grouping.series->value_of_case[c] : 0;
    const std::size_t f = shaped ? panel_of[c] : 0;
    ScatterSeries& series = markers[{s, f}];
    series.color = kSeriesColors[s % kSeriesColors.size()];
    series.shape = kFacetShapes[f % 4];
    series.x.push_back(time.mean);
    series.y.push_back(value.mean);
    // The metric's interval only: per-step times vary from run to run with
    // the machine's load, and their interval over a few seeds would dwarf
    // the differences between cases (and reach below zero).
    AddWhisker(time.mean, value.low, value.high, &whiskers);
    for (double y : {value.mean, value.low, value.high}) {
      if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
    }
    std::string text = plan.cases[c].name;
    if (grouping.grouped()) {
      text = grouping.x->values[grouping.x->value_of_case[c]];
      if (!shaped && !grouping.facets.empty()) {
        text += " (" + FacetTitle(grouping, c) + ")";
      }
    }
    axes.labels.push_back(
        CaseLabel(time.mean, value.mean, text, font * 7.5 / kBodyFontPt));
  }
  if (whiskers.x.empty()) whiskers.label.clear();
  axes.lines.push_back(std::move(whiskers));
  for (auto& [key, series] : markers)
    axes.scatters.push_back(std::move(series));
  // The legend: what colours and shapes stand for, or the one kind of
  // marker.
  if (!grouping.grouped() || (!grouping.series && !shaped)) {
    ScatterSeries key;
    key.label = grouping.grouped()
                    ? "case mean, labelled by " + grouping.x->name
                    : "case mean";
    axes.scatters.push_back(key);
  } else {
    for (std::size_t s = 0; grouping.series && s < series_count; ++s) {
      ScatterSeries key;
      key.color = kSeriesColors[s % kSeriesColors.size()];
      key.label = grouping.series->name + " = " + grouping.series->values[s];
      axes.scatters.push_back(key);
    }
    if (shaped) {
      const std::vector<std::size_t> first =
          FirstCaseOfPanels(panel_of, panels);
      for (std::size_t f = 0; f < panels; ++f) {
        ScatterSeries key;
        key.color = kWhiskerColor;
        key.shape = kFacetShapes[f];
        key.label = FacetTitle(grouping, first[f]);
        axes.scatters.push_back(key);
      }
    }
    axes.x_label += "; labels: " + grouping.x->name;
  }
  SetMetricLimits(lo, hi, non_negative, false, 0.1, &figure.axes);
  figure.width_pt = style.width_pt.value_or(figure.width_pt);
  figure.height_pt =
      style.width_pt ? std::max(0.7 * figure.width_pt, 150.0) : 300.0;
  // Room for the rows of a legend below, as the layout measures them.
  figure.height_pt += BelowLegendHeight(axes, font, TextMetrics());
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
  const ResolvedFigureStyle style = StyleOfRequest(request);
  const std::vector<std::string> metrics =
      request.metrics.empty() ? SweepFigureMetrics(plan, {}) : request.metrics;
  SweepFigureSet set;
  const SweepGrouping grouping = ChooseSweepGrouping(plan);
  if (!grouping.note.empty())
    set.notes.push_back("metric_by_case: " + grouping.note);
  const bool timed = HasSweepSolveTimes(request);
  for (const std::string& metric : metrics) {
    set.figures.push_back(
        {"metric_by_case-" + metric, MetricByCaseFigure(request, metric)});
    if (HasReportedValues(plan) && !DrawsReported(plan, metric)) {
      set.notes.push_back("metric_by_case-" + metric +
                          ": the reported values are " + plan.reported_metric +
                          ", not " + metric + ", so they are not drawn");
    }
    if (std::optional<Figure> figure =
            DifferenceFromBaselineFigure(request, metric)) {
      set.figures.push_back(
          {"difference_from_baseline-" + metric, std::move(*figure)});
    }
    if (std::optional<Figure> figure = ErrorVsTimeFigure(request, metric)) {
      set.figures.push_back({"error_vs_time-" + metric, std::move(*figure)});
    }
  }
  if (!timed) {
    set.notes.push_back(
        "error_vs_time: not drawn, the sweep did not measure controller "
        "time (--no-timing)");
  }
  if (request.trajectories.empty()) {
    set.notes.push_back("trajectories: not drawn, no trajectories given");
  } else {
    set.figures.push_back({"trajectories", TrajectoryGridFigure(request)});
  }
  for (SweepFigure& figure : set.figures)
    ApplyFigureStyle(style, &figure.figure);
  return set;
}

SweepFiguresReport WriteSweepFigures(const SweepFigureRequest& request,
                                     const std::string& folder) {
  const std::filesystem::path figures_dir =
      std::filesystem::path(folder) / "figures";
  // Built (and the style checked) before anything is written.
  SweepFigureSet set = BuildSweepFigures(request);
  std::error_code error;
  std::filesystem::create_directories(figures_dir, error);
  if (error) {
    throw InputError(figures_dir.string() +
                     ": cannot create the figures folder (" + error.message() +
                     ")");
  }
  FigureFileOptions options = FigureFileOptionsOf(StyleOfRequest(request));
  SweepFiguresReport report;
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
  // A folder keeps no metric figure it did not draw this time: another
  // metric's, a timing figure without timing, or one of the names before
  // figures were named by metric.
  std::set<std::string> drawn;
  for (const std::string& name : report.written) {
    for (FigureFormat format : options.formats) {
      drawn.insert(name + "." + FigureFormatExtension(format));
    }
  }
  std::vector<std::filesystem::path> stale;
  for (const auto& entry :
       std::filesystem::directory_iterator(figures_dir, error)) {
    const std::string file = entry.path().filename().string();
    const std::string extension = entry.path().extension().string();
    const bool figure_file =
        extension == ".png" || extension == ".svg" || extension == ".pdf";
    const bool metric_figure = file.rfind("metric_by_case", 0) == 0 ||
                               file.rfind("difference_from_baseline", 0) == 0 ||
                               file.rfind("error_vs_time", 0) == 0;
    if (figure_file && metric_figure && drawn.count(file) == 0) {
      stale.push_back(entry.path());
    }
  }
  std::sort(stale.begin(), stale.end());
  for (const std::filesystem::path& path : stale) {
    std::filesystem::remove(path, error);
  }
  report.notes = std::move(set.notes);
  return report;
}

}  // namespace safetrack
