// The plotting layer: figures made of axes that hold series (lines, scatter
// markers, filled bands, bars with error bars, heatmaps, reference lines,
// circles and text labels), with titles, axis labels with units, legends
// and "nice number" ticks. A figure is plain data; BuildFigureScene lays it
// out into a scene in points (1/72 inch), so the same drawing code writes
// PNG, SVG and PDF (render/figures/figure_file.h). Layout measures every label
// with the embedded font, so labels never overlap whatever their length.
//
//   Figure figure;
//   Axes& axes = figure.AddAxes();
//   axes.x_label = "time (s)";
//   axes.y_label = "position error (m)";
//   axes.lines.push_back({t, error, kSeriesColors[0], "CEC"});
//   WriteFigureFiles(BuildFigureScene(figure), "figures/error", {});
#ifndef SAFETRACK_RENDER_PLOT_PLOT_H_
#define SAFETRACK_RENDER_PLOT_PLOT_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/canvas/image.h"
#include "render/canvas/scene.h"

namespace safetrack {

// Colours of series that stand for the same thing in every figure: runs
// being compared take kSeriesColors[i] in order (Okabe-Ito, readable by
// colour-blind readers and in greyscale print).
inline constexpr std::array<Color, 8> kSeriesColors = {{
    {0, 114, 178, 255},    // blue
    {213, 94, 0, 255},     // vermillion
    {0, 158, 115, 255},    // bluish green
    {204, 121, 167, 255},  // reddish purple
    {230, 159, 0, 255},    // orange
    {86, 180, 233, 255},   // sky blue
    {120, 120, 120, 255},  // grey
    {240, 228, 66, 255},   // yellow
}};
// The reference trajectory is always this colour in figures: a neutral
// dark grey, so it never reads as one of the runs.
inline constexpr Color kReferenceColor{70, 70, 70, 255};
inline constexpr Color kObstacleColor{150, 150, 150, 255};
inline constexpr Color kCollisionColor{230, 0, 0, 255};
// Steps whose control the safety filter changed (amber, as in the frames).
inline constexpr Color kSafetyColor{230, 145, 0, 255};

struct LineSeries {
  std::vector<double> x{};
  std::vector<double> y{};  // a NaN in x or y breaks the line
  Color color = kSeriesColors[0];
  std::string label{};  // empty: not in the legend
  double width_pt = 1.25;
  std::vector<double> dash_pt{};  // empty: solid
  bool steps = false;  // draw as a staircase (value held until next x)
};

enum class MarkerShape { kCircle, kSquare, kTriangle, kCross };

struct ScatterSeries {
  std::vector<double> x{};
  std::vector<double> y{};
  Color color = kSeriesColors[0];
  std::string label{};
  MarkerShape shape = MarkerShape::kCircle;
  double size_pt = 5.0;  // marker diameter
  bool filled = true;
};

// A filled region between two curves over the same x (e.g. mean ± std).
struct BandSeries {
  std::vector<double> x{};
  std::vector<double> y_low{};
  std::vector<double> y_high{};
  Color color = kSeriesColors[0].WithAlpha(64);
  std::string label{};
};

// Bars centred at x with optional symmetric error bars; several bar series
// in one axes share the slot of each x side by side (grouped bars).
struct BarSeries {
  std::vector<double> x{};
  std::vector<double> height{};
  std::vector<double> error{};  // empty, or one half-length per bar
  // Empty: the error bars are symmetric; else one length below each bar's
  // top (an interval clipped to a metric's range is not symmetric).
  std::vector<double> error_low{};
  Color color = kSeriesColors[0];
  std::string label{};
  double slot_width = 0.8;  // data units of x taken by the group of bars
};

// A histogram: bar edges (bins + 1 values) and counts, drawn as adjoining
// bars from zero.
struct HistogramSeries {
  std::vector<double> edges{};
  std::vector<double> counts{};
  Color color = kSeriesColors[0].WithAlpha(160);
  std::string label{};
};

enum class Colormap { kViridis, kMagma, kCoolWarm };

// Values on a regular grid of columns × rows cells covering
// [x_min, x_max] × [y_min, y_max]; values[row * columns + column], row 0 at
// y_min. Non-finite cells are drawn transparent. With the axes'
// colorbar_label set, a colour bar is drawn beside the axes.
struct HeatmapSeries {
  int columns = 0;
  int rows = 0;
  double x_min = 0.0, x_max = 1.0;
  double y_min = 0.0, y_max = 1.0;
  std::vector<double> values{};
  Colormap colormap = Colormap::kViridis;
  std::optional<double> value_min{};  // default: the finite minimum
  std::optional<double> value_max{};  // default: the finite maximum
  std::string colorbar_label{};       // empty: no colour bar
};

// A horizontal (y = value) or vertical (x = value) line across the axes.
struct ReferenceLine {
  bool vertical = false;
  double value = 0.0;
  Color color{0, 0, 0, 255};
  double width_pt = 1.0;
  std::vector<double> dash_pt{};
  std::string label{};  // in the legend when not empty
};

// A circle in data units (obstacles); drawn as a true circle only on
// equal-aspect axes, else as the ellipse the data transform makes of it.
struct CircleShape {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
  std::optional<Color> fill{};
  std::optional<Color> stroke{};
  double width_pt = 1.0;
  std::vector<double> dash_pt{};
  std::string label{};
};

// A closed polygon in data units (polygon obstacles).
struct PolygonShape {
  std::vector<double> x{};
  std::vector<double> y{};
  std::optional<Color> fill{};
  std::optional<Color> stroke{};
  double width_pt = 1.0;
  std::string label{};
};

// A text label at a data position.
struct TextLabel {
  double x = 0.0;
  double y = 0.0;
  std::string text{};
  Color color{40, 40, 40, 255};
  double size_pt = 8.0;
  TextAnchor anchor = TextAnchor::kCenterLeft;
  // Placed beside its point where it stays inside the axes box and clear of
  // the markers, lines and labels drawn before it (the nearest such place
  // around the point), instead of at `anchor` unless another label is there.
  bool keep_clear = false;
};

enum class LegendPlace {
  kBest,  // the corner whose box covers the fewest data points
  kUpperRight,
  kUpperLeft,
  kLowerRight,
  kLowerLeft,
  kOutsideRight,
  kBelow,  // under the axes and its x label (narrow figures)
  kNone
};

struct Axes {
  std::string title{};
  std::string x_label{};  // with units, e.g. "time (s)"
  std::string y_label{};
  // Limits default to the data range with a small pad; ticks come from
  // NiceTicks over the limits.
  std::optional<double> x_min, x_max, y_min, y_max;
  bool equal_aspect = false;  // one data unit is as long in x as in y
  bool grid = true;
  bool show_x_tick_labels = true;  // off for the upper panels of shared x
  // Category labels at x = 0, 1, 2 ... instead of numeric x ticks (bars).
  std::vector<std::string> x_categories{};
  LegendPlace legend = LegendPlace::kBest;
  std::string colorbar_label{};  // set from a heatmap series when empty

  // Drawn in this order: heatmaps, bands, histograms, bars, circles,
  // reference lines, lines, scatter, labels.
  std::vector<HeatmapSeries> heatmaps{};
  std::vector<BandSeries> bands{};
  std::vector<HistogramSeries> histograms{};
  std::vector<BarSeries> bars{};
  std::vector<CircleShape> circles{};
  std::vector<PolygonShape> polygons{};
  std::vector<ReferenceLine> reference_lines{};
  std::vector<LineSeries> lines{};
  std::vector<ScatterSeries> scatters{};
  std::vector<TextLabel> labels{};
};

struct Figure {
  double width_pt = 460.0;  // 6.4 in: readable at one column of A4 / letter
  double height_pt = 300.0;
  std::string title{};
  int rows = 1;  // axes are laid out in a rows × columns grid, row-major
  int columns = 1;
  bool share_x = false;  // one x range for all axes; tick labels only at
                         // the bottom row
  double font_size_pt = 9.0;
  // A page of equal-aspect panels loses the width and height none of them
  // can use, unless it was asked for (a figure style's size).
  bool fixed_width = false;
  bool fixed_height = false;
  Color background{255, 255, 255, 255};
  std::vector<Axes> axes{};

  // Appends an axes and returns it (references stay valid until the next
  // AddAxes).
  Axes& AddAxes() { return axes.emplace_back(); }
};

// The scene of the figure, in points: width_px × height_px is
// width_pt × height_pt rounded up. Throws std::invalid_argument if the
// figure has more axes than rows × columns or series of unequal lengths
// (programmer errors: figure builders make figures, users do not).
Scene BuildFigureScene(const Figure& figure);

// Tick positions for an axis range by the "nice numbers" rule: the step is
// 1, 2 or 5 times a power of ten, the smallest that puts at most
// target_count + 1 ticks inside [lo, hi] (as matplotlib's MaxNLocator).
struct Ticks {
  double step = 1.0;
  std::vector<double> values{};
  int decimals = 0;  // digits after the point that label every tick exactly
};
Ticks NiceTicks(double lo, double hi, int target_count = 5);
// The label of a tick value with the given decimals ("−" U+2212 for minus,
// never "-0").
std::string FormatTick(double value, int decimals);

// Maps data coordinates to points inside an axes rectangle (y up in data,
// down on the page) and back.
class AxesTransform {
 public:
  AxesTransform(const Rect& box_pt, double x_min, double x_max, double y_min,
                double y_max);
  Point ToPage(double x, double y) const;
  Point ToData(const Point& page) const;
  const Rect& box() const { return box_; }

 private:
  Rect box_;
  double x_min_, x_max_, y_min_, y_max_;
};

// The colour of `t` in [0, 1] on a colormap.
Color ColormapColor(Colormap colormap, double t);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_PLOT_PLOT_H_
