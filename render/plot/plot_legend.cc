// The legend of an axes: its entries, its size, where it goes (the corner
// covering the least data, or outside) and its drawing.
#include <algorithm>
#include <limits>

#include "render/plot/plot_draw.h"

namespace safetrack {
namespace {

struct LegendEntry {
  enum class Kind { kLine, kMarker, kPatch, kCircle } kind;
  Color color;
  std::vector<double> dash_pt{};
  double width_pt = 1.0;
  MarkerShape shape = MarkerShape::kCircle;
  bool filled = true;
  std::optional<Color> outline{};
  std::string label{};
};

std::vector<LegendEntry> LegendEntries(const Axes& axes) {
  std::vector<LegendEntry> entries{};
  using Kind = LegendEntry::Kind;
  auto add_patch = [&entries](Color color, const std::string& label) {
    if (label.empty()) return;
    entries.push_back({Kind::kPatch, color, {}});
    entries.back().label = label;
  };
  for (const auto& s : axes.bands) add_patch(s.color, s.label);
  for (const auto& s : axes.histograms) add_patch(s.color, s.label);
  for (const auto& s : axes.bars) add_patch(s.color, s.label);
  for (const auto& s : axes.polygons) {
    add_patch(s.fill.value_or(s.stroke.value_or(Color{0, 0, 0, 0})), s.label);
  }
  for (const auto& s : axes.circles) {
    if (s.label.empty()) continue;
    LegendEntry e{Kind::kCircle, s.fill.value_or(Color{0, 0, 0, 0}), s.dash_pt};
    e.outline = s.stroke;
    e.label = s.label;
    entries.push_back(e);
  }
  for (const auto& s : axes.reference_lines) {
    if (s.label.empty()) continue;
    entries.push_back({Kind::kLine, s.color, s.dash_pt, s.width_pt});
    entries.back().label = s.label;
  }
  for (const auto& s : axes.lines) {
    if (s.label.empty()) continue;
    entries.push_back({Kind::kLine, s.color, s.dash_pt, s.width_pt});
    entries.back().label = s.label;
  }
  for (const auto& s : axes.scatters) {
    if (s.label.empty()) continue;
    LegendEntry e{Kind::kMarker, s.color, {}};
    e.shape = s.shape;
    e.filled = s.filled;
    e.label = s.label;
    entries.push_back(e);
  }
  return entries;
}

struct LegendSize {
  double text_size_pt, row_pt, swatch_pt, pad_pt, width_pt, height_pt;
};

LegendSize MeasureLegend(const std::vector<LegendEntry>& entries,
                         double font_size_pt, const TextMetrics& metrics) {
  LegendSize size;
  size.text_size_pt = font_size_pt * 0.9;
  size.row_pt = size.text_size_pt * 1.45;
  size.swatch_pt = size.text_size_pt * 1.8;
  size.pad_pt = size.text_size_pt * 0.5;
  double text_width = 0.0;
  for (const auto& e : entries) {
    text_width =
        std::max(text_width, metrics.WidthPx(e.label, size.text_size_pt));
  }
  size.width_pt = 3 * size.pad_pt + size.swatch_pt + text_width;
  size.height_pt = 2 * size.pad_pt + size.row_pt * entries.size();
  return size;
}

}  // namespace

// Whether the segment a-b meets the rectangle (Liang-Barsky clipping).
bool SegmentMeetsRect(const Point& a, const Point& b, const Rect& r) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - r.x, r.x + r.width - a.x, a.y - r.y,
                       r.y + r.height - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  return true;
}

int LineSegmentsMeeting(const Axes& axes, const AxesTransform& t,
                        const Rect& r) {
  int count = 0;
  for (const auto& s : axes.lines) {
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
      if (!Finite(s.x[i], s.y[i]) || !Finite(s.x[i + 1], s.y[i + 1])) continue;
      count += SegmentMeetsRect(t.ToPage(s.x[i], s.y[i]),
                                t.ToPage(s.x[i + 1], s.y[i + 1]), r);
    }
  }
  return count;
}

int MarkersAndBarTopsIn(const Axes& axes, const AxesTransform& t,
                        const Rect& r) {
  auto inside = [&r](const Point& p) {
    return p.x >= r.x && p.x <= r.x + r.width && p.y >= r.y &&
           p.y <= r.y + r.height;
  };
  int count = 0;
  for (const auto& s : axes.scatters) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      count += Finite(s.x[i], s.y[i]) && inside(t.ToPage(s.x[i], s.y[i]));
    }
  }
  for (const auto& s : axes.bars) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      count +=
          Finite(s.x[i], s.height[i]) && inside(t.ToPage(s.x[i], s.height[i]));
    }
  }
  return count;
}

int DataInside(const Axes& axes, const AxesTransform& t, const Rect& r) {
  auto inside = [&r](const Point& p) {
    return p.x >= r.x && p.x <= r.x + r.width && p.y >= r.y &&
           p.y <= r.y + r.height;
  };
  int count = LineSegmentsMeeting(axes, t, r) + MarkersAndBarTopsIn(axes, t, r);
  for (const auto& s : axes.histograms) {
    for (std::size_t i = 0; i + 1 < s.edges.size(); ++i) {
      count +=
          inside(t.ToPage(0.5 * (s.edges[i] + s.edges[i + 1]), s.counts[i]));
    }
  }
  for (const auto& s : axes.circles) {
    count += 8 * inside(t.ToPage(s.x, s.y));
  }
  for (const auto& s : axes.polygons) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      count += inside(t.ToPage(s.x[i], s.y[i]));
    }
  }
  for (const auto& s : axes.reference_lines) {
    const Point a = s.vertical ? t.ToPage(s.value, t.ToData({0, r.y}).y)
                               : t.ToPage(t.ToData({r.x, 0}).x, s.value);
    count += s.vertical ? (a.x >= r.x && a.x <= r.x + r.width)
                        : (a.y >= r.y && a.y <= r.y + r.height);
  }
  return count;
}

double BelowLegendHeight(const Axes& axes, double font_size_pt,
                         const TextMetrics& metrics) {
  if (axes.legend != LegendPlace::kBelow) return 0.0;
  const std::vector<LegendEntry> entries = LegendEntries(axes);
  if (entries.empty()) return 0.0;
  return MeasureLegend(entries, font_size_pt, metrics).height_pt +
         font_size_pt * 0.8;
}

double OutsideLegendWidth(const Axes& axes, double font_size_pt,
                          const TextMetrics& metrics) {
  if (axes.legend != LegendPlace::kOutsideRight) return 0.0;
  const std::vector<LegendEntry> entries = LegendEntries(axes);
  if (entries.empty()) return 0.0;
  return MeasureLegend(entries, font_size_pt, metrics).width_pt +
         font_size_pt * 0.8;
}

bool DrawLegend(const Axes& axes, const AxesFrame& frame,
                const TextMetrics& metrics, double outside_right_x_pt,
                bool may_go_outside, std::vector<SceneItem>* items,
                const Rect& below) {
  if (axes.legend == LegendPlace::kNone) return true;
  const std::vector<LegendEntry> entries = LegendEntries(axes);
  if (entries.empty()) return true;
  const LegendSize size = MeasureLegend(entries, frame.font_size_pt, metrics);
  const Rect& box = frame.transform.box();
  const double inset = frame.font_size_pt * 0.5;
  auto corner = [&](LegendPlace place) -> Rect {
    const bool right =
        place == LegendPlace::kUpperRight || place == LegendPlace::kLowerRight;
    const bool upper =
        place == LegendPlace::kUpperRight || place == LegendPlace::kUpperLeft;
    return {right ? box.x + box.width - inset - size.width_pt : box.x + inset,
            upper ? box.y + inset : box.y + box.height - inset - size.height_pt,
            size.width_pt, size.height_pt};
  };
  Rect r;
  if (axes.legend == LegendPlace::kOutsideRight) {
    r = {outside_right_x_pt, box.y, size.width_pt, size.height_pt};
  } else if (axes.legend == LegendPlace::kBelow) {
    // Centred under the box, kept inside the cell.
    double x = box.x + (box.width - size.width_pt) / 2;
    x = std::max(std::min(x, below.x + below.width - size.width_pt), below.x);
    r = {x, below.y, size.width_pt, size.height_pt};
  } else if (axes.legend == LegendPlace::kBest) {
    // A legend wider or taller than the box cannot be in a corner: it would
    // cover the neighbouring panel or leave the page.
    if (size.width_pt > box.width - 2 * inset ||
        size.height_pt > box.height - 2 * inset) {
      return false;
    }
    int fewest = std::numeric_limits<int>::max();
    for (LegendPlace place :
         {LegendPlace::kUpperRight, LegendPlace::kUpperLeft,
          LegendPlace::kLowerLeft, LegendPlace::kLowerRight}) {
      const Rect candidate = corner(place);
      const int count = DataInside(axes, frame.transform, candidate);
      if (count < fewest) fewest = count, r = candidate;
    }
    if (fewest > 0 && may_go_outside) return false;
  } else {
    r = corner(axes.legend);
  }
  AddPolygon({{r.x, r.y},
              {r.x + r.width, r.y},
              {r.x + r.width, r.y + r.height},
              {r.x, r.y + r.height}},
             Color{255, 255, 255, 225}, MakeStroke({200, 200, 200, 255}, 0.6),
             items);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double yc = r.y + size.pad_pt + size.row_pt * (i + 0.5);
    const double x0 = r.x + size.pad_pt;
    const double x1 = x0 + size.swatch_pt;
    const double half = size.text_size_pt * 0.35;
    using Kind = LegendEntry::Kind;
    switch (e.kind) {
      case Kind::kLine:
        AddPolyline({{x0, yc}, {x1, yc}},
                    MakeStroke(e.color, std::min(e.width_pt, 3.0), e.dash_pt),
                    items);
        break;
      case Kind::kMarker:
        AddMarker(e.shape, {0.5 * (x0 + x1), yc}, size.text_size_pt * 0.6,
                  e.color, e.filled, items);
        break;
      case Kind::kPatch:
        AddPolygon({{x0, yc - half},
                    {x1, yc - half},
                    {x1, yc + half},
                    {x0, yc + half}},
                   e.color, std::nullopt, items);
        break;
      case Kind::kCircle: {
        CircleItem circle;
        circle.center = {0.5 * (x0 + x1), yc};
        circle.radius = half * 1.2;
        if (e.color.a > 0) circle.fill = e.color;
        if (e.outline) circle.stroke = MakeStroke(*e.outline, 0.8, e.dash_pt);
        circle.space = Space::kScreen;
        items->push_back(circle);
        break;
      }
    }
    TextItem text;
    text.position = {x1 + size.pad_pt, yc};
    text.text = e.label;
    text.size_px = size.text_size_pt;
    text.color = {30, 30, 30, 255};
    text.anchor = TextAnchor::kCenterLeft;
    items->push_back(std::move(text));
  }
  return true;
}

}  // namespace safetrack
