#include "render/plot/plot_draw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "src/base/angles.h"

namespace safetrack {
namespace {}  // namespace

Stroke MakeStroke(Color color, double width_pt,
                  const std::vector<double>& dash_pt) {
  return Stroke{color, width_pt, dash_pt};
}

bool Finite(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

void AddPolyline(std::vector<Point> points, const Stroke& stroke,
                 std::vector<SceneItem>* items) {
  if (points.size() < 2) return;
  PathItem path;
  path.points = std::move(points);
  path.stroke = stroke;
  path.space = Space::kScreen;
  items->push_back(std::move(path));
}

void AddPolygon(std::vector<Point> points, std::optional<Color> fill,
                std::optional<Stroke> stroke, std::vector<SceneItem>* items) {
  if (points.size() < 3) return;
  PathItem path;
  path.points = std::move(points);
  path.closed = true;
  path.fill = fill;
  path.stroke = std::move(stroke);
  path.space = Space::kScreen;
  items->push_back(std::move(path));
}

void AddMarker(MarkerShape shape, const Point& c, double size_pt, Color color,
               bool filled, std::vector<SceneItem>* items) {
  const double r = size_pt / 2;
  const std::optional<Color> fill =
      filled ? std::optional<Color>(color) : std::nullopt;
  const Stroke stroke = MakeStroke(color, std::max(size_pt / 6, 0.75));
  switch (shape) {
    case MarkerShape::kCircle: {
      CircleItem circle;
      circle.center = c;
      circle.radius = r;
      circle.fill = fill;
      if (!filled) circle.stroke = stroke;
      circle.space = Space::kScreen;
      items->push_back(circle);
      return;
    }
    case MarkerShape::kSquare:
      AddPolygon({{c.x - r, c.y - r},
                  {c.x + r, c.y - r},
                  {c.x + r, c.y + r},
                  {c.x - r, c.y + r}},
                 fill, filled ? std::nullopt : std::optional<Stroke>(stroke),
                 items);
      return;
    case MarkerShape::kTriangle:
      AddPolygon({{c.x, c.y - r * 1.15},
                  {c.x + r, c.y + r * 0.75},
                  {c.x - r, c.y + r * 0.75}},
                 fill, filled ? std::nullopt : std::optional<Stroke>(stroke),
                 items);
      return;
    case MarkerShape::kCross:
      AddPolyline({{c.x - r, c.y - r}, {c.x + r, c.y + r}}, stroke, items);
      AddPolyline({{c.x - r, c.y + r}, {c.x + r, c.y - r}}, stroke, items);
      return;
  }
}

namespace {

std::vector<Point> PageRect(const AxesTransform& t, double x0, double y0,
                            double x1, double y1) {
  return {t.ToPage(x0, y0), t.ToPage(x1, y0), t.ToPage(x1, y1),
          t.ToPage(x0, y1)};
}

void DrawLine(const LineSeries& line, const AxesTransform& t,
              std::vector<SceneItem>* items) {
  const Stroke stroke = MakeStroke(line.color, line.width_pt, line.dash_pt);
  std::vector<Point> run{};
  for (std::size_t i = 0; i < line.x.size(); ++i) {
    if (!Finite(line.x[i], line.y[i])) {
      AddPolyline(std::move(run), stroke, items);
      run.clear();
      continue;
    }
    if (line.steps && !run.empty()) {
      run.push_back(t.ToPage(line.x[i], line.y[i - 1]));
    }
    run.push_back(t.ToPage(line.x[i], line.y[i]));
  }
  AddPolyline(std::move(run), stroke, items);
}

void DrawBand(const BandSeries& band, const AxesTransform& t,
              std::vector<SceneItem>* items) {
  std::vector<Point> upper, lower;
  auto flush = [&]() {
    std::vector<Point> polygon = upper;
    polygon.insert(polygon.end(), lower.rbegin(), lower.rend());
    AddPolygon(std::move(polygon), band.color, std::nullopt, items);
    upper.clear();
    lower.clear();
  };
  for (std::size_t i = 0; i < band.x.size(); ++i) {
    if (!Finite(band.x[i], band.y_low[i]) || !std::isfinite(band.y_high[i])) {
      flush();
      continue;
    }
    upper.push_back(t.ToPage(band.x[i], band.y_high[i]));
    lower.push_back(t.ToPage(band.x[i], band.y_low[i]));
  }
  flush();
}

void DrawHeatmap(const HeatmapSeries& heatmap, const AxesTransform& t,
                 std::vector<SceneItem>* items) {
  if (heatmap.columns <= 0 || heatmap.rows <= 0) return;
  double lo, hi;
  HeatmapRange(heatmap, &lo, &hi);
  auto image = std::make_shared<ImageRgba>(heatmap.columns, heatmap.rows);
  for (int row = 0; row < heatmap.rows; ++row) {
    for (int column = 0; column < heatmap.columns; ++column) {
      const double value = heatmap.values[row * heatmap.columns + column];
      // Row 0 is at y_min, the bottom of the image.
      std::uint8_t* p =
          &image->pixels[4u *
                         ((heatmap.rows - 1 - row) * heatmap.columns + column)];
      if (!std::isfinite(value)) continue;  // stays transparent
      const Color c = ColormapColor(heatmap.colormap,
                                    hi > lo ? (value - lo) / (hi - lo) : 0.5);
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      p[3] = 255;
    }
  }
  const Point top_left = t.ToPage(heatmap.x_min, heatmap.y_max);
  const Point bottom_right = t.ToPage(heatmap.x_max, heatmap.y_min);
  ImageItem item;
  item.rect_px = {top_left.x, top_left.y, bottom_right.x - top_left.x,
                  bottom_right.y - top_left.y};
  item.image = std::move(image);
  items->push_back(std::move(item));
}

void DrawBars(const Axes& axes, const AxesTransform& t,
              std::vector<SceneItem>* items) {
  const double groups = static_cast<double>(axes.bars.size());
  for (std::size_t j = 0; j < axes.bars.size(); ++j) {
    const BarSeries& bars = axes.bars[j];
    const double width = bars.slot_width / groups;
    const double offset = (static_cast<double>(j) - (groups - 1) / 2) * width;
    for (std::size_t i = 0; i < bars.x.size(); ++i) {
      if (!Finite(bars.x[i], bars.height[i])) continue;
      const double x0 = bars.x[i] + offset - width * 0.45;
      const double x1 = bars.x[i] + offset + width * 0.45;
      AddPolygon(PageRect(t, x0, 0.0, x1, bars.height[i]), bars.color,
                 std::nullopt, items);
      if (i >= bars.error.size() || !std::isfinite(bars.error[i])) continue;
      const Stroke whisker = MakeStroke({40, 40, 40, 255}, 1.0);
      const double xc = bars.x[i] + offset;
      const double lo =
          bars.height[i] -
          (i < bars.error_low.size() ? bars.error_low[i] : bars.error[i]);
      const double hi = bars.height[i] + bars.error[i];
      const double cap = width * 0.2;
      AddPolyline({t.ToPage(xc, lo), t.ToPage(xc, hi)}, whisker, items);
      AddPolyline({t.ToPage(xc - cap, lo), t.ToPage(xc + cap, lo)}, whisker,
                  items);
      AddPolyline({t.ToPage(xc - cap, hi), t.ToPage(xc + cap, hi)}, whisker,
                  items);
    }
  }
}

void DrawCircleShape(const CircleShape& circle, const AxesTransform& t,
                     std::vector<SceneItem>* items) {
  constexpr int kSegments = 96;
  std::vector<Point> points{};
  for (int i = 0; i < kSegments; ++i) {
    const double a = 2 * kPi * i / kSegments;
    points.push_back(t.ToPage(circle.x + circle.radius * std::cos(a),
                              circle.y + circle.radius * std::sin(a)));
  }
  std::optional<Stroke> stroke{};
  if (circle.stroke) {
    stroke = MakeStroke(*circle.stroke, circle.width_pt, circle.dash_pt);
  }
  AddPolygon(std::move(points), circle.fill, stroke, items);
}

bool RectInside(const Rect& inner, const Rect& outer) {
  return inner.x >= outer.x && inner.y >= outer.y &&
         inner.x + inner.width <= outer.x + outer.width &&
         inner.y + inner.height <= outer.y + outer.height;
}

// What a label's box would meet: other labels and lines (whiskers) count
// a thousand, markers and bar tops one (a label may touch a marker rather
// than cross a whisker or another label).
int LabelConflicts(const Axes& axes, const AxesTransform& t, const Rect& r,
                   const std::vector<Rect>& placed) {
  // Inflated a little: markers count by their centres.
  const Rect near{r.x - 1.5, r.y - 1.5, r.width + 3.0, r.height + 3.0};
  int count = 1000 * LineSegmentsMeeting(axes, t, r) +
              MarkersAndBarTopsIn(axes, t, near);
  for (const Rect& other : placed) count += 1000 * RectsOverlap(r, other);
  return count;
}

// Places `text` (at its point) in the nearest of the places around the
// point, at growing distances, whose box lies inside the axes box and meets
// nothing (LabelConflicts); where none is clear, the same a little smaller,
// then the place inside the box that meets the least, and failing that its
// point moved into the box.
void PlaceClearLabel(const Axes& axes, const AxesTransform& t,
                     const TextMetrics& metrics,
                     const std::vector<Rect>& placed, TextItem* text) {
  const Point p = text->position;
  const double full_size = text->size_px;
  const Rect& box = t.box();
  int best_conflicts = std::numeric_limits<int>::max();
  TextItem best = *text;
  bool found = false;
  for (const double scale : {1.0, 0.85, 0.7}) {
    text->size_px = full_size * scale;
    const double gap = text->size_px * 0.45;
    for (const double d : {1.0, 2.0, 3.5, 5.5, 8.0}) {
      const double g = gap * d;
      const std::pair<TextAnchor, Point> options[] = {
          {TextAnchor::kCenterLeft, {p.x + g, p.y}},
          {TextAnchor::kCenterRight, {p.x - g, p.y}},
          {TextAnchor::kBottomLeft, {p.x + g * 0.7, p.y - g * 0.7}},
          {TextAnchor::kTopLeft, {p.x + g * 0.7, p.y + g * 0.7}},
          {TextAnchor::kBottomRight, {p.x - g * 0.7, p.y - g * 0.7}},
          {TextAnchor::kTopRight, {p.x - g * 0.7, p.y + g * 0.7}},
          {TextAnchor::kBottomCenter, {p.x, p.y - g}},
          {TextAnchor::kTopCenter, {p.x, p.y + g}}};
      for (const auto& [anchor, position] : options) {
        text->anchor = anchor;
        text->position = position;
        const Rect bounds = TextBounds(*text, metrics);
        if (!RectInside(bounds, box)) continue;
        const int conflicts = LabelConflicts(axes, t, bounds, placed);
        if (conflicts == 0) return;
        if (conflicts < best_conflicts) {
          best_conflicts = conflicts;
          best = *text;
          found = true;
        }
      }
    }
    if (found && best_conflicts < 1000) break;  // only markers touched
  }
  if (found) {
    *text = best;
    return;
  }
  text->size_px = full_size;
  const double gap = text->size_px * 0.45;
  // Nothing fits inside: the label at its point, shifted into the box.
  text->anchor = TextAnchor::kCenterLeft;
  text->position = {p.x + gap, p.y};
  const Rect b = TextBounds(*text, metrics);
  double dx = 0.0, dy = 0.0;
  if (b.x + b.width > box.x + box.width) dx = box.x + box.width - b.x - b.width;
  if (b.x + dx < box.x) dx = box.x - b.x;
  if (b.y + b.height > box.y + box.height) {
    dy = box.y + box.height - b.y - b.height;
  }
  if (b.y + dy < box.y) dy = box.y - b.y;
  text->position.x += dx;
  text->position.y += dy;
}

// What a legend row shows before its text.
}  // namespace

void HeatmapRange(const HeatmapSeries& heatmap, double* lo, double* hi) {
  *lo = std::numeric_limits<double>::infinity();
  *hi = -std::numeric_limits<double>::infinity();
  for (double v : heatmap.values) {
    if (!std::isfinite(v)) continue;
    *lo = std::min(*lo, v);
    *hi = std::max(*hi, v);
  }
  if (heatmap.value_min) *lo = *heatmap.value_min;
  if (heatmap.value_max) *hi = *heatmap.value_max;
  if (!std::isfinite(*lo) || !std::isfinite(*hi)) *lo = 0.0, *hi = 1.0;
}

void DrawSeries(const Axes& axes, const AxesFrame& frame,
                const TextMetrics& metrics, std::vector<SceneItem>* items) {
  const AxesTransform& t = frame.transform;
  items->push_back(ClipItem{t.box()});
  for (const auto& heatmap : axes.heatmaps) DrawHeatmap(heatmap, t, items);
  for (const auto& band : axes.bands) DrawBand(band, t, items);
  for (const auto& histogram : axes.histograms) {
    for (std::size_t i = 0; i + 1 < histogram.edges.size(); ++i) {
      if (!(histogram.counts[i] > 0)) continue;
      AddPolygon(PageRect(t, histogram.edges[i], 0.0, histogram.edges[i + 1],
                          histogram.counts[i]),
                 histogram.color, MakeStroke({255, 255, 255, 255}, 0.5), items);
    }
  }
  DrawBars(axes, t, items);
  for (const auto& circle : axes.circles) DrawCircleShape(circle, t, items);
  for (const auto& polygon : axes.polygons) {
    std::vector<Point> points{};
    for (std::size_t i = 0; i < polygon.x.size(); ++i) {
      points.push_back(t.ToPage(polygon.x[i], polygon.y[i]));
    }
    std::optional<Stroke> stroke{};
    if (polygon.stroke) {
      stroke = MakeStroke(*polygon.stroke, polygon.width_pt, {});
    }
    AddPolygon(std::move(points), polygon.fill, stroke, items);
  }
  for (const auto& line : axes.reference_lines) {
    const Stroke stroke = MakeStroke(line.color, line.width_pt, line.dash_pt);
    if (line.vertical) {
      AddPolyline({t.ToPage(line.value, frame.y_min),
                   t.ToPage(line.value, frame.y_max)},
                  stroke, items);
    } else {
      AddPolyline({t.ToPage(frame.x_min, line.value),
                   t.ToPage(frame.x_max, line.value)},
                  stroke, items);
    }
  }
  for (const auto& line : axes.lines) DrawLine(line, t, items);
  for (const auto& scatter : axes.scatters) {
    for (std::size_t i = 0; i < scatter.x.size(); ++i) {
      if (!Finite(scatter.x[i], scatter.y[i])) continue;
      AddMarker(scatter.shape, t.ToPage(scatter.x[i], scatter.y[i]),
                scatter.size_pt, scatter.color, scatter.filled, items);
    }
  }
  // Labels of nearby points would collide: each takes the first of its own
  // anchor, then right, left, above and below its point that is clear of
  // the labels placed before it; keep_clear labels search further
  // (PlaceClearLabel).
  std::vector<Rect> placed;
  for (const auto& label : axes.labels) {
    if (!Finite(label.x, label.y)) continue;
    TextItem text;
    text.position = t.ToPage(label.x, label.y);
    text.text = label.text;
    text.size_px = label.size_pt;
    text.color = label.color;
    if (label.keep_clear) {
      PlaceClearLabel(axes, t, metrics, placed, &text);
      placed.push_back(TextBounds(text, metrics));
      items->push_back(std::move(text));
      continue;
    }
    const double gap = label.size_pt * 0.4;
    const Point p = text.position;
    const std::pair<TextAnchor, Point> options[] = {
        {label.anchor, p},
        {TextAnchor::kCenterLeft, {p.x + gap, p.y}},
        {TextAnchor::kCenterRight, {p.x - gap, p.y}},
        {TextAnchor::kBottomCenter, {p.x, p.y - gap}},
        {TextAnchor::kTopCenter, {p.x, p.y + gap}}};
    for (const auto& [anchor, position] : options) {
      text.anchor = anchor;
      text.position = position;
      const Rect bounds = TextBounds(text, metrics);
      if (std::none_of(placed.begin(), placed.end(), [&](const Rect& o) {
            return RectsOverlap(bounds, o);
          })) {
        break;
      }
      if (anchor == options[4].first) {  // nothing clear: the label's own
        text.anchor = label.anchor;
        text.position = p;
      }
    }
    placed.push_back(TextBounds(text, metrics));
    items->push_back(std::move(text));
  }
  items->push_back(ClipItem{std::nullopt});
}

Rect TextBounds(const TextItem& item, const TextMetrics& metrics) {
  const double w = metrics.WidthPx(item.text, item.size_px);
  const double h =
      metrics.AscentPx(item.size_px) + metrics.DescentPx(item.size_px);
  // The box in the text's own frame, relative to the anchor point (y down).
  double x0 = 0.0, y0 = 0.0;
  switch (item.anchor) {
    case TextAnchor::kTopLeft:
      break;
    case TextAnchor::kTopCenter:
      x0 = -w / 2;
      break;
    case TextAnchor::kTopRight:
      x0 = -w;
      break;
    case TextAnchor::kCenter:
      x0 = -w / 2, y0 = -h / 2;
      break;
    case TextAnchor::kCenterLeft:
      y0 = -h / 2;
      break;
    case TextAnchor::kCenterRight:
      x0 = -w, y0 = -h / 2;
      break;
    case TextAnchor::kBottomCenter:
      x0 = -w / 2, y0 = -h;
      break;
    case TextAnchor::kBottomLeft:
      y0 = -h;
      break;
    case TextAnchor::kBottomRight:
      x0 = -w, y0 = -h;
      break;
  }
  // Counter-clockwise on screen (y down): (x, y) -> (x c + y s, -x s + y c).
  const double r = item.rotation_degrees * kPi / 180;
  const double c = std::cos(r), s = std::sin(r);
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (double x : {x0, x0 + w}) {
    for (double y : {y0, y0 + h}) {
      const double px = x * c + y * s, py = -x * s + y * c;
      lo_x = std::min(lo_x, px), hi_x = std::max(hi_x, px);
      lo_y = std::min(lo_y, py), hi_y = std::max(hi_y, py);
    }
  }
  return {item.position.x + lo_x, item.position.y + lo_y, hi_x - lo_x,
          hi_y - lo_y};
}

bool RectsOverlap(const Rect& a, const Rect& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height &&
         b.y < a.y + a.height;
}

}  // namespace safetrack
