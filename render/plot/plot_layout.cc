// Figure layout: data limits, tick counts that leave room for their labels,
// margins sized from measured text and aligned across the grid of axes (so
// stacked panels share their left edge), equal-aspect boxes, frames, ticks,
// axis labels, titles and colour bars. The series themselves are drawn by
// render/plot/plot_draw.cc.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "render/plot/plot.h"
#include "render/plot/plot_draw.h"
#include "render/text/text_metrics.h"

namespace safetrack {
namespace {

constexpr Color kFrameColor{64, 64, 64, 255};
constexpr Color kGridColor{232, 232, 232, 255};
constexpr Color kTextColor{30, 30, 30, 255};

// A data range being gathered; `sticky` ends (heatmap edges, the zero of
// bars) get no padding.
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  bool sticky_lo = false, sticky_hi = false;

  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void AddSticky(double v) {
    if (!std::isfinite(v)) return;
    if (v <= lo) sticky_lo = true;
    if (v >= hi) sticky_hi = true;
    Add(v);
  }
  void Merge(const Range& o) {
    if (o.lo <= lo) sticky_lo = o.sticky_lo || (o.lo == lo && sticky_lo);
    if (o.hi >= hi) sticky_hi = o.sticky_hi || (o.hi == hi && sticky_hi);
    lo = std::min(lo, o.lo);
    hi = std::max(hi, o.hi);
  }
  bool empty() const { return !(hi >= lo); }
};

void CheckLength(std::size_t expected, std::size_t actual, const char* what) {
  if (expected != actual) {
    throw std::invalid_argument(std::string("plot: ") + what +
                                " of unequal lengths");
  }
}

void Validate(const Figure& figure) {
  if (figure.rows < 1 || figure.columns < 1 ||
      figure.axes.size() > static_cast<std::size_t>(figure.rows) *
                               static_cast<std::size_t>(figure.columns)) {
    throw std::invalid_argument("plot: more axes than rows x columns");
  }
  if (!(figure.width_pt > 0 && figure.height_pt > 0 &&
        figure.font_size_pt > 0)) {
    throw std::invalid_argument("plot: figure size and font must be > 0");
  }
  for (const Axes& a : figure.axes) {
    for (const auto& s : a.lines) CheckLength(s.x.size(), s.y.size(), "line");
    for (const auto& s : a.scatters) {
      CheckLength(s.x.size(), s.y.size(), "scatter");
    }
    for (const auto& s : a.bands) {
      CheckLength(s.x.size(), s.y_low.size(), "band");
      CheckLength(s.x.size(), s.y_high.size(), "band");
    }
    for (const auto& s : a.bars) {
      CheckLength(s.x.size(), s.height.size(), "bars");
      if (!s.error.empty()) CheckLength(s.x.size(), s.error.size(), "bars");
      if (!s.error_low.empty()) {
        CheckLength(s.x.size(), s.error_low.size(), "bars");
      }
    }
    for (const auto& s : a.histograms) {
      if (!s.counts.empty()) {
        CheckLength(s.counts.size() + 1, s.edges.size(), "histogram");
      }
    }
    for (const auto& s : a.heatmaps) {
      CheckLength(static_cast<std::size_t>(std::max(s.rows, 0)) *
                      static_cast<std::size_t>(std::max(s.columns, 0)),
                  s.values.size(), "heatmap");
    }
  }
}

Range DataRange(const Axes& a, bool x_axis) {
  Range r;
  auto add = [&r](const std::vector<double>& v) {
    for (double d : v) r.Add(d);
  };
  for (const auto& s : a.lines) add(x_axis ? s.x : s.y);
  for (const auto& s : a.scatters) add(x_axis ? s.x : s.y);
  for (const auto& s : a.bands) {
    if (x_axis) {
      add(s.x);
    } else {
      add(s.y_low);
      add(s.y_high);
    }
  }
  for (const auto& s : a.bars) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (x_axis) {
        r.Add(s.x[i] - 0.5);
        r.Add(s.x[i] + 0.5);
      } else {
        const double e = i < s.error.size() ? s.error[i] : 0.0;
        r.Add(s.height[i] + e);
        r.Add(s.height[i] - (i < s.error_low.size() ? s.error_low[i] : e));
        r.AddSticky(0.0);
      }
    }
  }
  for (const auto& s : a.histograms) {
    if (x_axis) {
      for (double e : s.edges) r.AddSticky(e);
    } else {
      add(s.counts);
      r.AddSticky(0.0);
    }
  }
  for (const auto& s : a.heatmaps) {
    r.AddSticky(x_axis ? s.x_min : s.y_min);
    r.AddSticky(x_axis ? s.x_max : s.y_max);
  }
  for (const auto& s : a.circles) {
    r.Add((x_axis ? s.x : s.y) - s.radius);
    r.Add((x_axis ? s.x : s.y) + s.radius);
  }
  for (const auto& s : a.polygons) add(x_axis ? s.x : s.y);
  for (const auto& s : a.reference_lines) {
    if (s.vertical == x_axis) r.Add(s.value);
  }
  for (const auto& s : a.labels) r.Add(x_axis ? s.x : s.y);
  if (x_axis && !a.x_categories.empty()) {
    r.AddSticky(-0.5);
    r.AddSticky(static_cast<double>(a.x_categories.size()) - 0.5);
  }
  return r;
}

// Final limits: the range padded by 5 % at non-sticky ends, widened when
// empty or flat, with explicit limits taking precedence.
void Limits(Range r, const std::optional<double>& want_lo,
            const std::optional<double>& want_hi, double* lo, double* hi) {
  if (r.empty()) {
    r.lo = 0.0;
    r.hi = 1.0;
  }
  if (r.hi - r.lo < 1e-12 * std::max(1.0, std::fabs(r.lo))) {
    if (r.lo == 0 && r.sticky_lo) {
      r.hi = 1.0;  // all zero over a zero baseline (counts): [0, 1]
    } else {
      const double half = r.lo == 0 ? 1.0 : 0.1 * std::fabs(r.lo);
      r.lo -= half;
      r.hi += half;
      r.sticky_lo = r.sticky_hi = false;
    }
  }
  const double pad = 0.05 * (r.hi - r.lo);
  *lo = want_lo ? *want_lo : r.lo - (r.sticky_lo ? 0.0 : pad);
  *hi = want_hi ? *want_hi : r.hi + (r.sticky_hi ? 0.0 : pad);
  if (!(*hi > *lo)) *hi = *lo + 1.0;
}

struct Sizes {
  double tick, label, title, tick_length, gap;
};

struct TickLabels {
  std::vector<double> values;
  std::vector<std::string> texts;
  double max_width = 0.0;
};

TickLabels MakeTickLabels(double lo, double hi, int target,
                          const TextMetrics& metrics, double size) {
  const Ticks ticks = NiceTicks(lo, hi, target);
  TickLabels labels;
  for (double v : ticks.values) {
    labels.values.push_back(v);
    labels.texts.push_back(FormatTick(v, ticks.decimals));
    labels.max_width =
        std::max(labels.max_width, metrics.WidthPx(labels.texts.back(), size));
  }
  return labels;
}

// As many ticks as fit along `length_pt`, labels a little apart.
TickLabels FittingTicks(double lo, double hi, double length_pt, bool horizontal,
                        const TextMetrics& metrics, const Sizes& s) {
  const double line = metrics.AscentPx(s.tick) + metrics.DescentPx(s.tick);
  int target = std::clamp(
      static_cast<int>(length_pt / (horizontal ? 3.5 * s.tick : 3.2 * line)), 2,
      10);
  TickLabels labels = MakeTickLabels(lo, hi, target, metrics, s.tick);
  while (horizontal && target > 2 &&
         labels.values.size() * (labels.max_width + 1.5 * s.tick) > length_pt) {
    labels = MakeTickLabels(lo, hi, --target, metrics, s.tick);
  }
  return labels;
}

// Text that fits `max_width`: shrunk down to 80 % of its size, then cut
// with an ellipsis.
std::string FitText(std::string text, double* size, double max_width,
                    const TextMetrics& metrics) {
  const double width = metrics.WidthPx(text, *size);
  if (width <= max_width || text.empty()) return text;
  const double smallest = *size * 0.8;
  *size = std::max(smallest, *size * max_width / width);
  if (metrics.WidthPx(text, *size) <= max_width) return text;
  const std::string ellipsis = "\u2026";
  while (!text.empty() && metrics.WidthPx(text + ellipsis, *size) > max_width) {
    // Drop one UTF-8 code point: its continuation bytes, then its lead.
    while (!text.empty() &&
           (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) {
      text.pop_back();
    }
    if (!text.empty()) text.pop_back();
  }
  return text + ellipsis;
}

// `text` broken at spaces into lines no wider than `max_width` (a word
// wider than that is a line of its own).
std::vector<std::string> WrapText(const std::string& text, double size,
                                  double max_width,
                                  const TextMetrics& metrics) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(' ', begin);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(begin, end - begin);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && metrics.WidthPx(longer, size) > max_width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
    begin = end + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

// A title that fits `max_width` uncut: as FitText while shrinking is
// enough, else wrapped at spaces at its own size, and shrunk further only
// if a single word is still too wide.
std::vector<std::string> FitLines(const std::string& text, double* size,
                                  double max_width,
                                  const TextMetrics& metrics) {
  const double asked = *size;
  const std::string fitted = FitText(text, size, max_width, metrics);
  if (fitted == text) return {text};
  *size = asked;
  std::vector<std::string> lines = WrapText(text, *size, max_width, metrics);
  double widest = 0.0;
  for (const std::string& line : lines) {
    widest = std::max(widest, metrics.WidthPx(line, *size));
  }
  if (widest > max_width && max_width > 0) *size *= max_width / widest;
  return lines;
}

std::string ColorbarLabel(const Axes& a) {
  if (!a.colorbar_label.empty()) return a.colorbar_label;
  for (const auto& h : a.heatmaps) {
    if (!h.colorbar_label.empty()) return h.colorbar_label;
  }
  return "";
}

// Everything decided for one axes before drawing.
struct Plan {
  double x_min, x_max, y_min, y_max;
  Rect cell;
  double top, bottom, left, right;  // margins inside the cell
  bool x_tick_labels, x_label, rotate_categories = false;
  double category_length = 0.0;  // longest a category label may be
  // Category labels too wide for their slots: each wrapped into lines
  // (when every line fits), else rotated whole at category_size.
  std::vector<std::vector<std::string>> category_lines;
  double category_size = 0.0;
  std::vector<std::string> title_lines;
  double title_size = 0.0;
  // Axis titles too long for their side even shrunk: wrapped (one line is
  // fitted to the box as drawn instead).
  std::vector<std::string> x_label_lines, y_label_lines;
  double x_label_size = 0.0, y_label_size = 0.0;
  double legend_below = 0.0;  // the height of a legend below, in the bottom
  // Or, for one axes of a grid of rows, the strip under the grid its
  // legend below goes in (so that its box is as tall as the others').
  Rect legend_strip{};
  // Only a one-column figure has width to spare for a legend outside.
  bool legend_may_go_outside = false;
  Rect box;            // before an equal aspect shrinks it
  double scale = 0.0;  // points per data unit, equal aspect
  double colorbar_width = 0.0, legend_width = 0.0;
  TickLabels y_ticks, colorbar_ticks;
};

// The distance between the lines of a wrapped axis title: a little more
// than a line's height, so that neighbouring lines never touch.
double WrappedLineStep(double size, const TextMetrics& metrics) {
  return 1.1 * (metrics.AscentPx(size) + metrics.DescentPx(size));
}

void AddText(std::vector<SceneItem>* items, Point at, std::string text,
             double size, TextAnchor anchor, double rotation = 0.0) {
  if (text.empty()) return;
  TextItem t;
  t.position = at;
  t.text = std::move(text);
  t.size_px = size;
  t.color = kTextColor;
  t.anchor = anchor;
  t.rotation_degrees = rotation;
  items->push_back(std::move(t));
}

void AddLine(std::vector<SceneItem>* items, Point a, Point b, Color color,
             double width) {
  PathItem p;
  p.points = {a, b};
  p.stroke = Stroke{color, width, {}};
  p.space = Space::kScreen;
  items->push_back(std::move(p));
}

void DrawColorbar(const Axes& a, const Plan& plan, const Rect& box,
                  const Sizes& s, std::vector<SceneItem>* items) {
  double lo, hi;
  HeatmapRange(a.heatmaps.front(), &lo, &hi);
  constexpr int kSteps = 256;
  auto ramp = std::make_shared<ImageRgba>(1, kSteps);
  for (int i = 0; i < kSteps; ++i) {
    const Color c = ColormapColor(a.heatmaps.front().colormap,
                                  1.0 - i / static_cast<double>(kSteps - 1));
    std::uint8_t* p = &ramp->pixels[4u * i];
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
  }
  const double bar_width = s.tick * 1.2;
  const Rect bar{box.x + box.width + s.gap * 1.5, box.y, bar_width, box.height};
  items->push_back(ImageItem{bar, ramp, true});
  PathItem frame;
  frame.points = {{bar.x, bar.y},
                  {bar.x + bar.width, bar.y},
                  {bar.x + bar.width, bar.y + bar.height},
                  {bar.x, bar.y + bar.height}};
  frame.closed = true;
  frame.stroke = Stroke{kFrameColor, 0.6, {}};
  frame.space = Space::kScreen;
  items->push_back(frame);
  const AxesTransform t({bar.x, bar.y, bar.width, bar.height}, 0, 1, lo, hi);
  const double x = bar.x + bar.width;
  for (std::size_t i = 0; i < plan.colorbar_ticks.values.size(); ++i) {
    const double y = t.ToPage(0, plan.colorbar_ticks.values[i]).y;
    AddLine(items, {x, y}, {x + s.tick_length, y}, kFrameColor, 0.6);
    AddText(items, {x + s.tick_length + s.gap * 0.5, y},
            plan.colorbar_ticks.texts[i], s.tick, TextAnchor::kCenterLeft);
  }
  const double label_x =
      x + s.tick_length + s.gap + plan.colorbar_ticks.max_width + s.gap * 0.5;
  AddText(items, {label_x, bar.y + bar.height / 2}, ColorbarLabel(a), s.label,
          TextAnchor::kTopCenter, 90.0);
}

// Draws one axes; false if its legend found no free corner.
bool DrawAxes(const Axes& a, const Plan& plan, const Rect& box, const Sizes& s,
              const TextMetrics& metrics, double font_size,
              std::vector<SceneItem>* items) {
  const AxesFrame frame{
      AxesTransform(box, plan.x_min, plan.x_max, plan.y_min, plan.y_max),
      plan.x_min,
      plan.x_max,
      plan.y_min,
      plan.y_max,
      font_size};
  const AxesTransform& t = frame.transform;
  TickLabels x_ticks;
  if (a.x_categories.empty()) {
    x_ticks = FittingTicks(plan.x_min, plan.x_max, box.width, true, metrics, s);
  } else {
    for (std::size_t i = 0; i < a.x_categories.size(); ++i) {
      x_ticks.values.push_back(static_cast<double>(i));
      x_ticks.texts.push_back(a.x_categories[i]);
    }
  }
  const double bottom = box.y + box.height;
  if (a.grid) {
    for (double v : x_ticks.values) {
      const double x = t.ToPage(v, 0).x;
      AddLine(items, {x, box.y}, {x, bottom}, kGridColor, 0.5);
    }
    for (double v : plan.y_ticks.values) {
      const double y = t.ToPage(0, v).y;
      AddLine(items, {box.x, y}, {box.x + box.width, y}, kGridColor, 0.5);
    }
  }
  DrawSeries(a, frame, metrics, items);
  PathItem spine;
  spine.points = {{box.x, box.y},
                  {box.x + box.width, box.y},
                  {box.x + box.width, bottom},
                  {box.x, bottom}};
  spine.closed = true;
  spine.stroke = Stroke{kFrameColor, 0.8, {}};
  spine.space = Space::kScreen;
  items->push_back(spine);
  // Upright categories were sized for the cell's width; the box may have
  // come out narrower (wide margins, a legend beside it), and smaller text
  // still fits the height kept for it.
  double category_size = plan.category_size;
  if (plan.rotate_categories && !a.x_categories.empty()) {
    const double slot = std::fabs(t.ToPage(1, 0).x - t.ToPage(0, 0).x);
    const double line =
        metrics.AscentPx(category_size) + metrics.DescentPx(category_size);
    if (line * 1.1 > slot) category_size *= slot / (line * 1.1);
  }
  for (std::size_t i = 0; i < x_ticks.values.size(); ++i) {
    const double x = t.ToPage(x_ticks.values[i], 0).x;
    AddLine(items, {x, bottom}, {x, bottom + s.tick_length}, kFrameColor, 0.8);
    if (!plan.x_tick_labels) continue;
    const Point at{x, bottom + s.tick_length + s.gap * 0.4};
    if (plan.rotate_categories) {
      AddText(items, at, x_ticks.texts[i], category_size,
              TextAnchor::kCenterRight, 90.0);
    } else if (i < plan.category_lines.size()) {
      const double line = metrics.AscentPx(s.tick) + metrics.DescentPx(s.tick);
      for (std::size_t k = 0; k < plan.category_lines[i].size(); ++k) {
        AddText(items, {at.x, at.y + k * line}, plan.category_lines[i][k],
                s.tick, TextAnchor::kTopCenter);
      }
    } else {
      AddText(items, at, x_ticks.texts[i], s.tick, TextAnchor::kTopCenter);
    }
  }
  for (std::size_t i = 0; i < plan.y_ticks.values.size(); ++i) {
    const double y = t.ToPage(0, plan.y_ticks.values[i]).y;
    AddLine(items, {box.x - s.tick_length, y}, {box.x, y}, kFrameColor, 0.8);
    AddText(items, {box.x - s.tick_length - s.gap * 0.5, y},
            plan.y_ticks.texts[i], s.tick, TextAnchor::kCenterRight);
  }
  // Axis labels keep to the box, which an equal aspect may have shrunk
  // inside the margins; each is fitted to its side of the box.
  double size = s.label;
  if (plan.x_label && plan.x_label_lines.size() > 1) {
    const double line = WrappedLineStep(plan.x_label_size, metrics);
    const std::size_t n = plan.x_label_lines.size();
    for (std::size_t k = 0; k < n; ++k) {
      // Centred under the box but inside the cell: the lines were wrapped
      // to the cell's width before the box was known.
      const double half =
          metrics.WidthPx(plan.x_label_lines[k], plan.x_label_size) / 2;
      const double x = std::max(
          std::min(box.x + box.width / 2, plan.cell.x + plan.cell.width - half),
          plan.cell.x + half);
      AddText(items,
              {x, bottom + plan.bottom - plan.legend_below - s.gap * 0.3 -
                      (n - 1 - k) * line},
              plan.x_label_lines[k], plan.x_label_size,
              TextAnchor::kBottomCenter);
    }
  } else if (plan.x_label) {
    const std::string label = FitText(a.x_label, &size, box.width, metrics);
    AddText(items,
            {box.x + box.width / 2,
             bottom + plan.bottom - plan.legend_below - s.gap * 0.3},
            label, size, TextAnchor::kBottomCenter);
  }
  size = s.label;
  if (plan.y_label_lines.size() > 1) {
    const double line = WrappedLineStep(plan.y_label_size, metrics);
    for (std::size_t k = 0; k < plan.y_label_lines.size(); ++k) {
      AddText(items, {box.x - plan.left + k * line, box.y + box.height / 2},
              plan.y_label_lines[k], plan.y_label_size, TextAnchor::kTopCenter,
              90.0);
    }
  } else {
    AddText(items, {box.x - plan.left, box.y + box.height / 2},
            FitText(a.y_label, &size, box.height, metrics), size,
            TextAnchor::kTopCenter, 90.0);
  }
  // The title's lines, the last just above the box, centred on it but
  // kept inside the cell, so neighbouring panels' titles never meet.
  const double title_line =
      metrics.AscentPx(plan.title_size) + metrics.DescentPx(plan.title_size);
  for (std::size_t k = 0; k < plan.title_lines.size(); ++k) {
    const std::string& line = plan.title_lines[k];
    const double half = metrics.WidthPx(line, plan.title_size) / 2;
    const double lo = plan.cell.x + s.gap / 2 + half;
    const double hi = plan.cell.x + plan.cell.width - s.gap / 2 - half;
    const double x = lo <= hi ? std::clamp(box.x + box.width / 2, lo, hi)
                              : plan.cell.x + plan.cell.width / 2;
    const double up = (plan.title_lines.size() - 1 - k) * title_line * 1.15;
    AddText(items, {x, box.y - s.gap * 0.6 - up}, line, plan.title_size,
            TextAnchor::kBottomCenter);
  }
  if (plan.colorbar_width > 0) DrawColorbar(a, plan, box, s, items);
  Rect below{plan.cell.x,
             bottom + plan.bottom - plan.legend_below + s.gap * 0.5,
             plan.cell.width, plan.legend_below};
  if (plan.legend_strip.height > 0.0) {
    below = plan.legend_strip;
    below.y += s.gap * 0.5;
  }
  return DrawLegend(a, frame, metrics,
                    box.x + box.width + plan.colorbar_width + s.gap,
                    plan.legend_may_go_outside, items, below);
}

// What one layout pass learnt that a second pass can use.
struct PassReport {
  std::vector<bool> legend_blocked;  // per axes: no corner fits or is free
  // With every axes equal-aspect: page space no box could use.
  double slack_width_pt = 0.0;
  double slack_height_pt = 0.0;
};

// The text sizes and line heights of a figure's font size.
struct Type {
  Sizes s;
  double line_tick, line_label, line_title;
};

Type TypeOf(const Figure& figure, const TextMetrics& metrics) {
  const double f = figure.font_size_pt;
  Type t{{f * 0.9, f, f * 1.1, f * 0.35, f * 0.6}, 0, 0, 0};
  t.line_tick = metrics.AscentPx(t.s.tick) + metrics.DescentPx(t.s.tick);
  t.line_label = metrics.AscentPx(t.s.label) + metrics.DescentPx(t.s.label);
  t.line_title = metrics.AscentPx(t.s.title) + metrics.DescentPx(t.s.title);
  return t;
}

// The page's grid of cells, below the figure's title.
struct Grid {
  double outer, top, cell_w, cell_h;
  int last_row;
  bool all_equal_aspect;
  // Under the cells: the legend below of one axes (strip_axes), the last
  // that has one, in a figure of several rows.
  double legend_strip = 0.0;
  std::size_t strip_axes = 0;
};

// Draws the figure's title, if it has one, and lays out the cells below it.
Grid LayOutGrid(const Figure& figure, const TextMetrics& metrics,
                Scene* scene) {
  const double f = figure.font_size_pt;
  Grid g;
  g.outer = f * 0.6;
  g.top = g.outer;
  if (!figure.title.empty()) {
    double size = f * 1.25;
    const std::vector<std::string> lines =
        FitLines(figure.title, &size, figure.width_pt - 2 * g.outer, metrics);
    const double line = metrics.AscentPx(size) + metrics.DescentPx(size);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      AddText(&scene->items, {figure.width_pt / 2, g.outer + k * line * 1.1},
              lines[k], size, TextAnchor::kTopCenter);
    }
    g.top += line * 1.3 + (lines.size() - 1) * line * 1.1;
  }
  g.cell_w = (figure.width_pt - 2 * g.outer) / figure.columns;
  // A legend below an axes of several rows goes under the whole grid: in
  // its cell it would leave that axes shorter than the others.
  for (std::size_t i = figure.axes.size(); figure.rows > 1 && i-- > 0;) {
    g.legend_strip = BelowLegendHeight(figure.axes[i], f, metrics);
    if (g.legend_strip > 0.0) {
      g.strip_axes = i;
      break;
    }
  }
  g.cell_h =
      (figure.height_pt - g.top - g.outer - g.legend_strip) / figure.rows;
  g.last_row = (static_cast<int>(figure.axes.size()) - 1) / figure.columns;
  g.all_equal_aspect =
      !figure.axes.empty() &&
      std::all_of(figure.axes.begin(), figure.axes.end(),
                  [](const Axes& a) { return a.equal_aspect; });
  return g;
}

// Axes i's cell, limits, tick-label choices and its own top and bottom
// margins (before rows share theirs).
Plan PlanVertically(const Figure& figure, std::size_t i, const Grid& g,
                    const TextMetrics& metrics, const Type& type) {
  const Sizes& s = type.s;
  const Axes& a = figure.axes[i];
  Plan p{};
  const int row = static_cast<int>(i) / figure.columns;
  const int column = static_cast<int>(i) % figure.columns;
  p.cell = {g.outer + column * g.cell_w, g.top + row * g.cell_h, g.cell_w,
            g.cell_h};
  if (figure.share_x) {
    Range shared_x;
    std::optional<double> shared_x_min, shared_x_max;
    for (const Axes& other : figure.axes) {
      shared_x.Merge(DataRange(other, true));
      if (other.x_min) shared_x_min = other.x_min;
      if (other.x_max) shared_x_max = other.x_max;
    }
    Limits(shared_x, shared_x_min, shared_x_max, &p.x_min, &p.x_max);
  } else {
    Limits(DataRange(a, true), a.x_min, a.x_max, &p.x_min, &p.x_max);
  }
  Limits(DataRange(a, false), a.y_min, a.y_max, &p.y_min, &p.y_max);
  const bool bottom_row = !figure.share_x || row == g.last_row;
  p.x_tick_labels = a.show_x_tick_labels && bottom_row;
  p.legend_may_go_outside = figure.columns == 1;
  p.x_label = !a.x_label.empty() && bottom_row;
  double category_width = 0.0;
  for (const std::string& c : a.x_categories) {
    category_width = std::max(category_width, metrics.WidthPx(c, s.tick));
  }
  // An outside legend takes its width from the box the categories share.
  const double slot =
      a.x_categories.empty()
          ? 0.0
          : (g.cell_w - OutsideLegendWidth(a, figure.font_size_pt, metrics)) *
                0.8 / a.x_categories.size();
  p.rotate_categories = category_width > 0.9 * slot && slot > 0;
  p.category_length = std::max(slot / 0.8, category_width);
  p.category_size = s.tick;
  double category_extent = type.line_tick;
  if (p.rotate_categories) {
    // Wrapped upright when every line fits its slot in up to three lines,
    // else turned upright whole (never cut), smaller when the slots are
    // narrower than a line.
    std::size_t most_lines = 0;
    bool wraps = true;
    for (const std::string& c : a.x_categories) {
      p.category_lines.push_back(WrapText(c, s.tick, 0.9 * slot, metrics));
      most_lines = std::max(most_lines, p.category_lines.back().size());
      for (const std::string& line : p.category_lines.back()) {
        wraps = wraps && metrics.WidthPx(line, s.tick) <= 0.9 * slot;
      }
    }
    if (wraps && most_lines <= 3) {
      p.rotate_categories = false;
      category_extent = most_lines * type.line_tick;
    } else {
      p.category_lines.clear();
      if (type.line_tick * 1.1 > slot) {
        p.category_size = s.tick * slot / (type.line_tick * 1.1);
      }
      category_extent = category_width * p.category_size / s.tick;
      p.category_length = category_extent;
    }
  }
  p.title_size = s.title;
  if (!a.title.empty()) {
    p.title_lines = FitLines(a.title, &p.title_size, g.cell_w - s.gap, metrics);
  }
  const double title_line =
      metrics.AscentPx(p.title_size) + metrics.DescentPx(p.title_size);
  p.top = a.title.empty() ? s.gap * 1.5
                          : type.line_title * 1.4 + s.gap +
                                (p.title_lines.size() - 1) * title_line * 1.15;
  p.x_label_size = s.label;
  double x_label_extra = 0.0;
  if (p.x_label) {
    // The box is not known yet: most of the cell's width.
    p.x_label_lines =
        FitLines(a.x_label, &p.x_label_size, 0.8 * g.cell_w, metrics);
    x_label_extra =
        (p.x_label_lines.size() - 1) * WrappedLineStep(p.x_label_size, metrics);
  }
  p.legend_below = BelowLegendHeight(a, figure.font_size_pt, metrics);
  if (i == g.strip_axes && g.legend_strip > 0.0) {
    p.legend_strip = {g.outer, g.top + figure.rows * g.cell_h,
                      figure.width_pt - 2 * g.outer, g.legend_strip};
    p.legend_below = 0.0;
  }
  p.bottom = s.tick_length +
             (p.x_tick_labels ? s.gap * 0.4 + category_extent : 0.0) +
             (p.x_label ? s.gap + type.line_label + x_label_extra : 0.0) +
             s.gap * 0.3 + p.legend_below;
  return p;
}

// Axes a's y ticks for its box height and its own left and right margins
// (before columns share theirs): tick labels, axis label, colour bar and a
// legend outside.
void PlanHorizontally(const Axes& a, double font_size_pt,
                      const TextMetrics& metrics, const Type& type, Plan* p) {
  const Sizes& s = type.s;
  const double box_h = p->cell.height - p->top - p->bottom;
  p->y_ticks = FittingTicks(p->y_min, p->y_max, box_h, false, metrics, s);
  p->y_label_size = s.label;
  double y_label_extra = 0.0;
  if (!a.y_label.empty()) {
    p->y_label_lines = FitLines(a.y_label, &p->y_label_size, box_h, metrics);
    y_label_extra = (p->y_label_lines.size() - 1) *
                    WrappedLineStep(p->y_label_size, metrics);
  }
  p->left =
      s.tick_length + s.gap * 0.5 + p->y_ticks.max_width + s.gap * 0.5 +
      (a.y_label.empty() ? 0.0 : type.line_label + s.gap * 0.5 + y_label_extra);
  p->right = s.gap * 2;
  if (!a.heatmaps.empty() && !ColorbarLabel(a).empty()) {
    double lo, hi;
    HeatmapRange(a.heatmaps.front(), &lo, &hi);
    p->colorbar_ticks = FittingTicks(lo, hi, box_h, false, metrics, s);
    p->colorbar_width = s.gap * 1.5 + s.tick * 1.2 + s.tick_length + s.gap +
                        p->colorbar_ticks.max_width + s.gap + type.line_label;
  }
  p->legend_width = OutsideLegendWidth(a, font_size_pt, metrics);
  p->right += p->colorbar_width + p->legend_width;
}

Scene LayoutPass(const Figure& figure, const TextMetrics& metrics,
                 PassReport* report) {
  const Type type = TypeOf(figure, metrics);
  const Sizes& s = type.s;
  Scene scene;
  scene.width_px = static_cast<int>(std::ceil(figure.width_pt));
  scene.height_px = static_cast<int>(std::ceil(figure.height_pt));
  scene.background = figure.background;
  const Grid g = LayOutGrid(figure, metrics, &scene);
  const bool all_equal_aspect = g.all_equal_aspect;

  std::vector<Plan> plans;
  for (std::size_t i = 0; i < figure.axes.size(); ++i) {
    plans.push_back(PlanVertically(figure, i, g, metrics, type));
  }
  // Rows share their top and bottom margins, columns their left and right,
  // so the boxes of a grid line up; a grid of equal-aspect panels shares
  // all four, so its panels come out the same size.
  const int rows = all_equal_aspect ? 1 : figure.rows;
  const int columns = all_equal_aspect ? 1 : figure.columns;
  auto row_of = [&](std::size_t i) {
    return all_equal_aspect ? 0 : static_cast<int>(i) / figure.columns;
  };
  auto column_of = [&](std::size_t i) {
    return all_equal_aspect ? 0 : static_cast<int>(i) % figure.columns;
  };
  std::vector<double> row_top(rows, 0.0), row_bottom(rows, 0.0);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    row_top[row_of(i)] = std::max(row_top[row_of(i)], plans[i].top);
    row_bottom[row_of(i)] = std::max(row_bottom[row_of(i)], plans[i].bottom);
  }
  // Rows of unequal margins (stacked panels whose tick labels only the
  // bottom row shows) get cells of unequal height, so that every row's
  // boxes are as tall as the others'.
  std::vector<double> row_y(rows, g.top), row_h(rows, g.cell_h);
  if (rows > 1) {
    double margins = 0.0;
    for (int r = 0; r < rows; ++r) margins += row_top[r] + row_bottom[r];
    const double box_h = (rows * g.cell_h - margins) / rows;
    if (box_h > 1.0) {
      double y = g.top;
      for (int r = 0; r < rows; ++r) {
        row_y[r] = y;
        row_h[r] = row_top[r] + box_h + row_bottom[r];
        y += row_h[r];
      }
    }
  }
  for (std::size_t i = 0; i < plans.size(); ++i) {
    plans[i].top = row_top[row_of(i)];
    plans[i].bottom = row_bottom[row_of(i)];
    if (!all_equal_aspect) {
      plans[i].cell.y = row_y[row_of(i)];
      plans[i].cell.height = row_h[row_of(i)];
    }
    PlanHorizontally(figure.axes[i], figure.font_size_pt, metrics, type,
                     &plans[i]);
  }
  std::vector<double> column_left(columns, 0.0), column_right(columns, 0.0);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    column_left[column_of(i)] =
        std::max(column_left[column_of(i)], plans[i].left);
    column_right[column_of(i)] =
        std::max(column_right[column_of(i)], plans[i].right);
  }
  // Equal-aspect panels share one scale: the largest every one of them fits.
  double common_scale = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < plans.size(); ++i) {
    Plan& p = plans[i];
    p.left = column_left[column_of(i)];
    p.right = column_right[column_of(i)];
    p.box = {p.cell.x + p.left, p.cell.y + p.top,
             std::max(p.cell.width - p.left - p.right, 1.0),
             std::max(p.cell.height - p.top - p.bottom, 1.0)};
    if (figure.axes[i].equal_aspect) {
      p.scale = std::min(p.box.width / (p.x_max - p.x_min),
                         p.box.height / (p.y_max - p.y_min));
      if (all_equal_aspect) common_scale = std::min(common_scale, p.scale);
    }
  }
  report->legend_blocked.assign(plans.size(), false);
  report->slack_width_pt = report->slack_height_pt =
      all_equal_aspect ? std::numeric_limits<double>::infinity() : 0.0;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const Axes& a = figure.axes[i];
    Plan& p = plans[i];
    Rect box = p.box;
    if (a.equal_aspect) {
      // Shrink the box (not the limits) so one unit is as long either way.
      const double scale = all_equal_aspect ? common_scale : p.scale;
      const double w = scale * (p.x_max - p.x_min);
      const double h = scale * (p.y_max - p.y_min);
      if (all_equal_aspect) {
        report->slack_width_pt =
            std::min(report->slack_width_pt, box.width - w);
        report->slack_height_pt =
            std::min(report->slack_height_pt, box.height - h);
      }
      box.x += (box.width - w) / 2;
      box.y += (box.height - h) / 2;
      box.width = w;
      box.height = h;
      p.y_ticks = FittingTicks(p.y_min, p.y_max, h, false, metrics, s);
    }
    report->legend_blocked[i] =
        !DrawAxes(a, p, box, s, metrics, figure.font_size_pt, &scene.items);
  }
  return scene;
}

}  // namespace

Scene BuildFigureScene(const Figure& figure) {
  Validate(figure);
  const TextMetrics metrics;
  PassReport report;
  Scene scene = LayoutPass(figure, metrics, &report);
  const bool blocked =
      std::find(report.legend_blocked.begin(), report.legend_blocked.end(),
                true) != report.legend_blocked.end();
  constexpr double kSlackPt = 1.0;
  if (!blocked && report.slack_width_pt < kSlackPt &&
      report.slack_height_pt < kSlackPt) {
    return scene;
  }
  // A second pass: legends with no free corner, or too big for one, go
  // outside the axes, and a page of equal-aspect panels loses the space
  // none of them can use.
  Figure adjusted = figure;
  for (std::size_t i = 0; i < adjusted.axes.size(); ++i) {
    if (!report.legend_blocked[i]) continue;
    // Beside the axes where no neighbour is and it leaves the axes most of
    // the width; else below them.
    Axes& axes = adjusted.axes[i];
    axes.legend = LegendPlace::kOutsideRight;
    const double beside =
        OutsideLegendWidth(axes, figure.font_size_pt, metrics);
    if (figure.columns > 1 || beside > 0.3 * figure.width_pt) {
      axes.legend = LegendPlace::kBelow;
    }
  }
  if (blocked) scene = LayoutPass(adjusted, metrics, &report);
  if (report.slack_width_pt >= kSlackPt || report.slack_height_pt >= kSlackPt) {
    if (!figure.fixed_width) {
      adjusted.width_pt -=
          std::max(report.slack_width_pt, 0.0) * figure.columns;
    }
    if (!figure.fixed_height) {
      adjusted.height_pt -= std::max(report.slack_height_pt, 0.0) * figure.rows;
    }
    scene = LayoutPass(adjusted, metrics, &report);
  }
  return scene;
}

}  // namespace safetrack
