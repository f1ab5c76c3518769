// Internal to the plotting layer: turning an axes' series into scene items
// once the layout (render/plot/plot_layout.cc) has fixed its box and limits
// (render/plot/plot_draw.cc), and drawing its legend
// (render/plot/plot_legend.cc).
#ifndef SAFETRACK_RENDER_PLOT_PLOT_DRAW_H_
#define SAFETRACK_RENDER_PLOT_PLOT_DRAW_H_

#include <vector>

#include "render/canvas/scene.h"
#include "render/plot/plot.h"
#include "render/text/text_metrics.h"

namespace safetrack {

// Everything the layout decided about one axes.
struct AxesFrame {
  AxesTransform transform;
  double x_min, x_max, y_min, y_max;
  double font_size_pt;
};

// Scene items in page points, shared by the series and the legend.
Stroke MakeStroke(Color color, double width_pt,
                  const std::vector<double>& dash_pt = {});
bool Finite(double x, double y);
void AddPolyline(std::vector<Point> points, const Stroke& stroke,
                 std::vector<SceneItem>* items);
void AddPolygon(std::vector<Point> points, std::optional<Color> fill,
                std::optional<Stroke> stroke, std::vector<SceneItem>* items);
void AddMarker(MarkerShape shape, const Point& c, double size_pt, Color color,
               bool filled, std::vector<SceneItem>* items);

// The data inside the axes box, clipped to it, in Axes' drawing order.
void DrawSeries(const Axes& axes, const AxesFrame& frame,
                const TextMetrics& metrics, std::vector<SceneItem>* items);

// The page box a text item's glyphs are placed in (advance width by ascent
// plus descent, rotated), as the renderers place it.
Rect TextBounds(const TextItem& item, const TextMetrics& metrics);
bool RectsOverlap(const Rect& a, const Rect& b);

// The legend box, if any series has a label and the axes wants one.
// `outside_right_x_pt` is where an outside legend starts. When the legend
// is to go in the best corner and does not fit inside the box, or every
// corner would cover data and `may_go_outside`, it returns false and draws
// nothing: the layout then puts it outside (below the axes in a figure of
// several columns). Otherwise it draws and returns true.
// A legend below the axes goes at `below`'s top, centred under the axes
// box but inside `below`'s width (the axes' cell).
bool DrawLegend(const Axes& axes, const AxesFrame& frame,
                const TextMetrics& metrics, double outside_right_x_pt,
                bool may_go_outside, std::vector<SceneItem>* items,
                const Rect& below = {});

// Whether the segment a-b meets the rectangle.
bool SegmentMeetsRect(const Point& a, const Point& b, const Rect& r);

// The line segments that meet a page rectangle (a line crossing it without
// a vertex in it counts), and the markers and bar tops inside it.
int LineSegmentsMeeting(const Axes& axes, const AxesTransform& t,
                        const Rect& r);
int MarkersAndBarTopsIn(const Axes& axes, const AxesTransform& t,
                        const Rect& r);

// How much of the axes' data lies in a page rectangle: line segments that
// meet it, markers, bar tops and histogram bins inside it.
int DataInside(const Axes& axes, const AxesTransform& t, const Rect& r);

// The height a legend below the axes takes (0 when the axes has none).
double BelowLegendHeight(const Axes& axes, double font_size_pt,
                         const TextMetrics& metrics);

// The width an outside-right legend takes (0 when the axes has none).
double OutsideLegendWidth(const Axes& axes, double font_size_pt,
                          const TextMetrics& metrics);

// The heatmap's value range (its explicit limits, else the finite range).
void HeatmapRange(const HeatmapSeries& heatmap, double* lo, double* hi);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_PLOT_PLOT_DRAW_H_
