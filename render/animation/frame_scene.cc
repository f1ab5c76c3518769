#include "render/animation/frame_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>
#include <string_view>
#include <tuple>

#include "render/canvas/arena_grid.h"
#include "render/plot/plot.h"
#include "render/text/text_metrics.h"

namespace safetrack {
namespace {

constexpr double kSidePaddingM = 0.45;  // room for the tick labels
constexpr double kTopPaddingM = 0.15;

std::string Format(const char* format, double a) {
  char text[64];
  std::snprintf(text, sizeof text, format, a);
  // A real minus sign reads better than a hyphen.
  std::string out(text);
  if (!out.empty() && out[0] == '-') out.replace(0, 1, "\u2212");
  return out;
}

Scene EmptyScene(const Viewport& view, const FrameStyle& style) {
  Scene scene;
  scene.width_px = style.width_px;
  scene.height_px = style.height_px;
  scene.background = style.background;
  scene.view = view;
  return scene;
}

Scene EmptyScene(const World& world, const TrajectoryRecord& record,
                 const FrameStyle& style) {
  return EmptyScene(FrameViewport(world, record, style), style);
}

// The run's reference positions where it has one.
std::vector<Point> ReferencePath(const TrajectoryRecord& record) {
  std::vector<Point> points;
  for (const TrajectorySample& s : record.samples) {
    if (IsFinite(s.reference)) points.push_back({s.reference.x, s.reference.y});
  }
  return points;
}

// Whether two paths are the same (one a first part of the other counts:
// a shorter run of the same reference), to a micrometre.
bool SamePath(const std::vector<Point>& a, const std::vector<Point>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (std::hypot(a[i].x - b[i].x, a[i].y - b[i].y) > 1e-6) return false;
  }
  return n > 0;
}

// A trail segment, from sample k to k + 1 of a run, ordered for drawing
// by the time it ends (compared runs before the main run at equal times).
struct TrailSegment {
  double t_end;
  int run;  // 0 ... compared - 1, then the main run
  int k;
  bool operator<(const TrailSegment& o) const {
    return std::tie(t_end, run, k) < std::tie(o.t_end, o.run, o.k);
  }
};

// The segments from sample `from` to sample `to` of a run's trail. One of
// no length (the robot stood still) is left out: its round cap would only
// draw over the end already there.
void CollectTrailSegments(const std::vector<TrajectorySample>& samples,
                          int from, int to, int run,
                          std::vector<TrailSegment>* out) {
  for (int k = std::max(from, 0); k < to; ++k) {
    if (samples[k].pose.x == samples[k + 1].pose.x &&
        samples[k].pose.y == samples[k + 1].pose.y) {
      continue;
    }
    out->push_back({samples[k + 1].t_seconds, run, k});
  }
}

constexpr double kTickGapPx = 4.0;
constexpr double kTickFontScale = 0.85;

// The axes of a trajectory drawn in no world: the extent of its poses and
// references (and the compared runs'), padded by 5 % and by the robot's
// length, and one tick step for both axes so the grid is square.
struct DataAxes {
  Interval xs;
  Interval ys;
  double step = 1.0;
  int decimals = 0;
};

// The bounds of every pose and reference of the runs (empty: all NaN).
struct DataBounds {
  double x_lo, x_hi, y_lo, y_hi;
  double extent() const { return std::max({x_hi - x_lo, y_hi - y_lo, 1e-9}); }
};

DataBounds BoundsOfData(const TrajectoryRecord& record,
                        const FrameStyle& style) {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  auto include = [&](const Pose& p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
    y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
  };
  auto include_run = [&](const TrajectoryRecord& run) {
    for (const TrajectorySample& s : run.samples) {
      include(s.pose);
      include(s.reference);
    }
  };
  include_run(record);
  for (const ComparedRun& run : style.compared) include_run(*run.record);
  for (const TrajectoryRecord* run : style.framed) include_run(*run);
  if (!(x_lo <= x_hi)) x_lo = x_hi = y_lo = y_hi = 0.0;
  return {x_lo, x_hi, y_lo, y_hi};
}

DataAxes MakeDataAxes(const TrajectoryRecord& record, const FrameStyle& style) {
  const DataBounds b = BoundsOfData(record, style);
  const double pad = std::max(0.05 * b.extent(), style.robot_length_m);
  DataAxes axes;
  axes.xs = {b.x_lo - pad, b.x_hi + pad};
  axes.ys = {b.y_lo - pad, b.y_hi + pad};
  // A step that puts a few ticks on the shorter side, unless that crowds
  // the longer one.
  const bool wider =
      axes.xs.upper - axes.xs.lower >= axes.ys.upper - axes.ys.lower;
  const Interval& longer = wider ? axes.xs : axes.ys;
  const Interval& shorter = wider ? axes.ys : axes.xs;
  Ticks ticks = NiceTicks(shorter.lower, shorter.upper, 4);
  if ((longer.upper - longer.lower) / ticks.step > kMaxGridLines) {
    ticks = NiceTicks(longer.lower, longer.upper, 6);
  }
  axes.step = ticks.step;
  axes.decimals = ticks.decimals;
  return axes;
}

// The pixels tick labels take beside and below the axes.
struct LabelRoom {
  double left_px;
  double bottom_px;
};

LabelRoom DataLabelRoom(const DataAxes& axes, const FrameStyle& style) {
  const TextMetrics metrics;
  const double size = style.font_size_px * kTickFontScale;
  double widest = 0.0;
  for (double y : GridLines(axes.ys, axes.step)) {
    widest =
        std::max(widest, metrics.WidthPx(FormatTick(y, axes.decimals), size));
  }
  return {widest + 2 * kTickGapPx + 2.0, 1.3 * size + 2 * kTickGapPx};
}

void AddGrid(const World& world, const TrajectoryRecord& record,
             const FrameStyle& style, Scene* scene) {
  const bool arena = world.HasArena();
  const DataAxes data = arena ? DataAxes() : MakeDataAxes(record, style);
  const Interval& xs = arena ? world.x_limits : data.xs;
  const Interval& ys = arena ? world.y_limits : data.ys;
  const ViewTransform transform(scene->view, style.width_px, style.height_px);
  const double label_gap_px = kTickGapPx;
  const double step_m = arena ? ArenaGridStep(world) : data.step;
  const auto label = [&](double value) {
    return arena ? Format("%.0f", value) : FormatTick(value, data.decimals);
  };
  for (const double x : GridLines(xs, step_m)) {
    if (style.show_grid) {
      scene->items.push_back(PathItem{{{x, ys.lower}, {x, ys.upper}},
                                      false,
                                      std::nullopt,
                                      Stroke{style.grid, 1.0, {}},
                                      Space::kWorld});
    }
    Point at = transform.ToPixel({x, ys.lower});
    at.y += label_gap_px;
    scene->items.push_back(
        TextItem{at, label(x), style.font_size_px * kTickFontScale,
                 style.tick_text, TextAnchor::kTopCenter, Space::kScreen});
  }
  for (const double y : GridLines(ys, step_m)) {
    if (style.show_grid) {
      scene->items.push_back(PathItem{{{xs.lower, y}, {xs.upper, y}},
                                      false,
                                      std::nullopt,
                                      Stroke{style.grid, 1.0, {}},
                                      Space::kWorld});
    }
    Point at = transform.ToPixel({xs.lower, y});
    at.x -= label_gap_px;
    scene->items.push_back(
        TextItem{at, label(y), style.font_size_px * kTickFontScale,
                 style.tick_text, TextAnchor::kCenterRight, Space::kScreen});
  }
}

std::vector<Point> Triangle(const Pose& pose, const FrameStyle& style) {
  return PoseTriangle(pose.x, pose.y, pose.theta_radians, style.robot_length_m,
                      style.robot_width_m);
}

// The heads-up text is laid out in fields at fixed positions (in units of
// the font size) with right-aligned values: the labels belong to the static
// layer and only digits that change are redrawn, which keeps GIF frames
// small. DejaVu Sans has tabular digits, so values do not jitter.
// What a field needs of the data to be shown (FitFrameStyleToData).
enum class HudNeed { kNothing, kControls, kReference, kWorld };
struct HudField {
  int row;
  double label_em;  // where the label starts
  double value_em;  // where the value ends
  const char* label;
  const char* unit;
  HudNeed need;
};
constexpr HudField kHudFields[] = {
    {0, 0.0, 4.6, "t =", "s", HudNeed::kNothing},
    {0, 6.6, 11.0, "step", nullptr, HudNeed::kNothing},
    {0, 14.8, 19.4, "v =", "m/s", HudNeed::kControls},
    {0, 22.4, 27.7, "\u03c9 =", "rad/s", HudNeed::kControls},
    {1, 0.0, 11.2, "position error", "m", HudNeed::kReference},
    {1, 14.8, 23.9, "clearance", "m", HudNeed::kWorld},
};
constexpr double kHudLeftPx = 10.0;
constexpr double kHudTopPx = 8.0;

// The rows of text above the heads-up rows: a title, when there is one.
int TitleRows(const FrameStyle& style) { return style.title.empty() ? 0 : 1; }

Point HudPoint(const FrameStyle& style, int row, double em) {
  return {kHudLeftPx + em * style.font_size_px,
          kHudTopPx + (row + TitleRows(style)) * style.font_size_px * 1.35};
}

// With runs compared, the heads-up text is the shared time, then a row per
// run (the main run first): its colour, its name and its own values at
// that time, in columns each shown when some run has the data for it.
enum class RunColumn { kV, kW, kError, kClearance };
struct RunColumnSpec {
  RunColumn column;
  double label_em;  // from the first column's start
  double value_em;  // where the value ends
  const char* label;
  const char* unit;
};
constexpr RunColumnSpec kRunColumns[] = {
    {RunColumn::kV, 0.0, 5.2, "v =", "m/s"},
    {RunColumn::kW, 8.6, 13.8, "\u03c9 =", "rad/s"},
    {RunColumn::kError, 0.0, 6.6, "error", "m"},
    {RunColumn::kClearance, 0.0, 9.8, "clearance", "m"},
};
// Each column's width beyond its value's end (the unit and a gap).
constexpr double kRunColumnGapEm[] = {0.0, 3.6, 1.8, 1.8};
// The em a row takes besides the name: swatch, gaps, every column and the
// status text.
constexpr double kControlColumnsEm = 19.0;
constexpr double kRunRowFixedEm = 2.8 + kControlColumnsEm + 10.0 + 13.2 + 8.3;
constexpr double kMinRunRowFontPx = 8.0;

struct RunRow {
  std::string label;
  Color color;
  const TrajectoryRecord* record;
  bool has_controls;
  bool has_reference;
};

// Whether a run's row has data for a column (its label and unit are drawn,
// and its values).
bool RowHas(const RunRow& row, RunColumn column) {
  switch (column) {
    case RunColumn::kV:
    case RunColumn::kW:
      return row.has_controls;
    case RunColumn::kError:
      return row.has_reference;
    case RunColumn::kClearance:
      return true;
  }
  return true;
}

std::vector<RunRow> RunRows(const TrajectoryRecord& record,
                            const FrameStyle& style) {
  std::vector<RunRow> rows = {{style.label, style.trail, &record,
                               style.hud_controls, style.hud_position_error}};
  for (const ComparedRun& run : style.compared) {
    rows.push_back({run.label, run.color, run.record, run.has_controls,
                    run.has_reference});
  }
  return rows;
}

// Where each shown column's label starts and value ends, in px from the
// left; the status text starts at *status_px.
struct PlacedColumn {
  const RunColumnSpec* spec;
  double label_px;
  double value_px;
};
std::vector<PlacedColumn> PlaceRunColumns(const std::vector<RunRow>& rows,
                                          const FrameStyle& style,
                                          double* status_px) {
  const double em = style.run_row_font_px;
  bool controls = false, reference = false;
  for (const RunRow& row : rows) {
    controls = controls || (row.has_controls && style.run_row_controls);
    reference = reference || row.has_reference;
  }
  double x = kHudLeftPx + 2.8 * em + style.run_row_label_px;
  std::vector<PlacedColumn> placed;
  double start = x;  // the v and ω columns share a start
  for (std::size_t i = 0; i < std::size(kRunColumns); ++i) {
    const RunColumnSpec& spec = kRunColumns[i];
    const bool shown =
        spec.column == RunColumn::kV || spec.column == RunColumn::kW ? controls
        : spec.column == RunColumn::kError                           ? reference
                                           : style.hud_clearance;
    if (!shown) continue;
    if (spec.column != RunColumn::kW) start = x;
    placed.push_back(
        {&spec, start + spec.label_em * em, start + spec.value_em * em});
    x = start + (spec.value_em + kRunColumnGapEm[i] + 1.6) * em;
  }
  *status_px = x;
  return placed;
}

double RunRowTop(const FrameStyle& style, int row) {
  return kHudTopPx + (1 + TitleRows(style)) * 1.35 * style.font_size_px +
         row * 1.35 * style.run_row_font_px;
}

void AddRunHudLabels(const TrajectoryRecord& record, const FrameStyle& style,
                     Scene* scene) {
  const double em = style.run_row_font_px;
  const std::vector<RunRow> rows = RunRows(record, style);
  double status_px = 0.0;
  const std::vector<PlacedColumn> columns =
      PlaceRunColumns(rows, style, &status_px);
  const auto text = [&](double x, double y, const std::string& value) {
    scene->items.push_back(TextItem{{x, y},
                                    value,
                                    em,
                                    style.hud_text,
                                    TextAnchor::kTopLeft,
                                    Space::kScreen});
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double y = RunRowTop(style, static_cast<int>(i));
    scene->items.push_back(PathItem{
        {{kHudLeftPx, y + 0.6 * em}, {kHudLeftPx + 1.4 * em, y + 0.6 * em}},
        false,
        std::nullopt,
        Stroke{rows[i].color, 3.0, {}},
        Space::kScreen});
    text(kHudLeftPx + 1.8 * em, y, rows[i].label);
    for (const PlacedColumn& column : columns) {
      if (!RowHas(rows[i], column.spec->column)) continue;
      text(column.label_px, y, column.spec->label);
      text(column.value_px + 0.3 * em, y, column.spec->unit);
    }
  }
}

void AddRunHudValues(const World& world, const TrajectoryRecord& record,
                     int frame, const FrameStyle& style, Scene* scene) {
  const double em = style.run_row_font_px;
  const double t = FrameTime(record, style, frame);
  const std::vector<RunRow> rows = RunRows(record, style);
  double status_px = 0.0;
  const std::vector<PlacedColumn> columns =
      PlaceRunColumns(rows, style, &status_px);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double y = RunRowTop(style, static_cast<int>(i));
    const TrajectoryRecord& run = *rows[i].record;
    const TrajectorySample& s = i == 0
                                    ? run.samples[MainSampleOfFrame(run, frame)]
                                    : run.samples[SampleAtTime(run, t)];
    for (const PlacedColumn& column : columns) {
      if (!RowHas(rows[i], column.spec->column)) continue;
      std::string value;
      switch (column.spec->column) {
        case RunColumn::kV:
          if (s.has_control) value = Format("%.2f", s.control.v);
          break;
        case RunColumn::kW:
          if (s.has_control) value = Format("%.2f", s.control.w_radians);
          break;
        case RunColumn::kError: {
          const double error =
              std::hypot(s.pose.x - s.reference.x, s.pose.y - s.reference.y);
          value = std::isfinite(error) ? Format("%.3f", error) : "n/a";
          break;
        }
        case RunColumn::kClearance:
          value = Format("%.3f", world.Clearance(s.pose.x, s.pose.y));
          break;
      }
      if (value.empty()) continue;
      scene->items.push_back(TextItem{{column.value_px, y},
                                      value,
                                      em,
                                      style.hud_text,
                                      TextAnchor::kTopRight,
                                      Space::kScreen});
    }
    // What the run is doing, most urgent first.
    const bool ended = t > run.samples.back().t_seconds;
    const bool colliding = world.InCollision(s.pose.x, s.pose.y);
    if (!colliding && !s.safety_intervened && !ended) continue;
    const char* status = colliding             ? "COLLISION"
                         : s.safety_intervened ? "SAFETY FILTER"
                                               : "ended";
    const Color color = colliding             ? style.collision
                        : s.safety_intervened ? style.safety
                                              : kEndedRunColor;
    scene->items.push_back(TextItem{{status_px, y},
                                    status,
                                    em,
                                    color,
                                    TextAnchor::kTopLeft,
                                    Space::kScreen});
  }
}

// Whether the style shows a heads-up field (the data may have no
// controls, reference or world to fill it).
bool HudFieldShown(const HudField& field, const FrameStyle& style) {
  switch (field.need) {
    case HudNeed::kNothing:
      return true;
    case HudNeed::kControls:
      return style.hud_controls;
    case HudNeed::kReference:
      return style.hud_position_error;
    case HudNeed::kWorld:
      return style.hud_clearance;
  }
  return true;
}

// Runs compared show only the time in the first row; their rows hold the
// rest.
bool HudFieldInFirstRows(const HudField& field, const FrameStyle& style) {
  return HudFieldShown(field, style) &&
         (style.compared.empty() || &field == &kHudFields[0]);
}

void AddHudLabels(const TrajectoryRecord& record, const FrameStyle& style,
                  Scene* scene) {
  if (!style.title.empty()) {
    scene->items.push_back(TextItem{{style.width_px / 2.0, kHudTopPx},
                                    style.title,
                                    style.font_size_px,
                                    style.trail,
                                    TextAnchor::kTopCenter,
                                    Space::kScreen});
  }
  if (!style.compared.empty()) AddRunHudLabels(record, style, scene);
  const double unit_gap_em = 0.3;
  for (const HudField& field : kHudFields) {
    if (!HudFieldInFirstRows(field, style)) continue;
    scene->items.push_back(TextItem{HudPoint(style, field.row, field.label_em),
                                    field.label, style.font_size_px,
                                    style.hud_text, TextAnchor::kTopLeft,
                                    Space::kScreen});
    std::string unit = field.unit != nullptr ? field.unit : "";
    if (field.unit == nullptr && !record.samples.empty()) {
      unit = "/ " + std::to_string(record.samples.back().step);
    }
    scene->items.push_back(
        TextItem{HudPoint(style, field.row, field.value_em + unit_gap_em), unit,
                 style.font_size_px, style.hud_text, TextAnchor::kTopLeft,
                 Space::kScreen});
  }
}

// The values of the first rows, the time that of the frame; runs compared
// get theirs in their rows (AddRunHudValues).
void AddHudValues(const World& world, const TrajectorySample& s,
                  double t_seconds, bool colliding, const FrameStyle& style,
                  Scene* scene) {
  const double error =
      std::hypot(s.pose.x - s.reference.x, s.pose.y - s.reference.y);
  // A trajectory from elsewhere may have no reference.
  const std::string error_text =
      std::isfinite(error) ? Format("%.3f", error) : "n/a";
  const std::string values[] = {
      Format("%.1f", t_seconds),
      std::to_string(s.step),
      s.has_control ? Format("%.2f", s.control.v) : "",
      s.has_control ? Format("%.2f", s.control.w_radians) : "",
      error_text,
      Format("%.3f", world.Clearance(s.pose.x, s.pose.y))};
  for (std::size_t i = 0; i < std::size(kHudFields); ++i) {
    const HudField& field = kHudFields[i];
    if (!HudFieldInFirstRows(field, style)) continue;
    scene->items.push_back(TextItem{HudPoint(style, field.row, field.value_em),
                                    values[i], style.font_size_px,
                                    style.hud_text, TextAnchor::kTopRight,
                                    Space::kScreen});
  }
  if (!style.compared.empty()) return;  // each run's row says it
  if (colliding) {
    scene->items.push_back(TextItem{{style.width_px - kHudLeftPx, kHudTopPx},
                                    "COLLISION",
                                    style.font_size_px * 1.3,
                                    style.collision,
                                    TextAnchor::kTopRight,
                                    Space::kScreen});
  }
  if (s.safety_intervened) {
    scene->items.push_back(
        TextItem{{style.width_px - kHudLeftPx, HudPoint(style, 1, 0).y},
                 "SAFETY FILTER",
                 style.font_size_px,
                 style.safety,
                 TextAnchor::kTopRight,
                 Space::kScreen});
  }
}

Color FromRgba(std::uint32_t rgba) {
  return {static_cast<std::uint8_t>(rgba >> 24),
          static_cast<std::uint8_t>(rgba >> 16),
          static_cast<std::uint8_t>(rgba >> 8),
          static_cast<std::uint8_t>(rgba)};
}

Color* StyleColor(FrameStyle* style, std::string_view name) {
  if (name == "background") return &style->background;
  if (name == "grid") return &style->grid;
  if (name == "wall") return &style->wall;
  if (name == "tick_text") return &style->tick_text;
  if (name == "obstacle") return &style->obstacle;
  if (name == "margin") return &style->margin;
  if (name == "reference_path") return &style->reference_path;
  if (name == "reference_pose") return &style->reference_pose;
  if (name == "robot") return &style->robot;
  if (name == "trail") return &style->trail;
  if (name == "plan") return &style->plan;
  if (name == "hud_text") return &style->hud_text;
  if (name == "collision") return &style->collision;
  if (name == "safety") return &style->safety;
  return nullptr;
}

}  // namespace

FrameStyle MakeFrameStyle(const RenderSettings& settings, double margin_m) {
  FrameStyle style;
  style.width_px = settings.width_px;
  style.height_px = settings.height_px;
  style.show_grid = settings.show_grid;
  style.show_reference_path = settings.show_reference_path;
  style.show_trail = settings.show_trail;
  style.show_plan = settings.show_plan;
  style.show_hud = settings.show_hud;
  style.margin_m = margin_m;
  // Sizes follow the image; the heads-up text (about 32 em wide) always
  // fits its width.
  const double scale = std::min(style.width_px, style.height_px) / 800.0;
  style.font_size_px =
      std::min(std::max(8.0, 14.0 * scale), style.width_px / 32.0);
  style.line_width_px = std::max(1.0, 2.0 * scale);
  if (settings.robot_length_m > 0) {
    style.robot_width_m *= settings.robot_length_m / style.robot_length_m;
    style.robot_length_m = settings.robot_length_m;
    style.robot_length_set = true;
  }
  for (const auto& [name, rgba] : settings.colors) {
    if (Color* color = StyleColor(&style, name)) *color = FromRgba(rgba);
  }
  return style;
}

int FrameCount(const TrajectoryRecord& record, const FrameStyle& style) {
  return static_cast<int>(record.samples.size() +
                          style.later_frame_times.size());
}

int MainSampleOfFrame(const TrajectoryRecord& record, int frame) {
  return std::min(frame, static_cast<int>(record.samples.size()) - 1);
}

double FrameTime(const TrajectoryRecord& record, const FrameStyle& style,
                 int frame) {
  const int samples = static_cast<int>(record.samples.size());
  return frame < samples ? record.samples[frame].t_seconds
                         : style.later_frame_times[frame - samples];
}

namespace {

bool HasControls(const TrajectoryRecord& record) {
  return std::any_of(record.samples.begin(), record.samples.end(),
                     [](const TrajectorySample& s) { return s.has_control; });
}

bool HasReference(const TrajectoryRecord& record) {
  return std::any_of(
      record.samples.begin(), record.samples.end(),
      [](const TrajectorySample& s) { return IsFinite(s.reference); });
}

}  // namespace

void UseRunColors(const RenderSettings& settings, FrameStyle* style) {
  const auto unless_set = [&](const char* name, Color* color, Color value) {
    if (settings.colors.count(name) == 0) *color = value;
  };
  unless_set("trail", &style->trail, kSeriesColors[0]);
  unless_set("robot", &style->robot, kSeriesColors[0]);
  unless_set("reference_path", &style->reference_path,
             kReferenceColor.WithAlpha(110));
  unless_set("reference_pose", &style->reference_pose, kReferenceColor);
}

void FitFrameStyleToData(const World& world, const TrajectoryRecord& record,
                         FrameStyle* style) {
  style->hud_controls = HasControls(record);
  style->hud_position_error = HasReference(record);
  style->hud_clearance = world.HasBounds();
  // A compared run that ends after the main one gets the frames of its
  // later samples; the main run and the others stay where they stopped.
  style->later_frame_times.clear();
  const ComparedRun* last = nullptr;
  for (ComparedRun& run : style->compared) {
    run.has_controls = HasControls(*run.record);
    run.has_reference = HasReference(*run.record);
    if (run.record->samples.empty()) continue;
    if (last == nullptr || run.record->samples.back().t_seconds >
                               last->record->samples.back().t_seconds) {
      last = &run;
    }
  }
  if (last != nullptr && !record.samples.empty()) {
    const double end = record.samples.back().t_seconds;
    for (const TrajectorySample& s : last->record->samples) {
      if (s.t_seconds > end) style->later_frame_times.push_back(s.t_seconds);
    }
  }
  if (!style->compared.empty()) {
    // The rows fit the image's width: the font shrinks for long names.
    const TextMetrics metrics;
    double widest_em = 0.0;
    for (const RunRow& row : RunRows(record, *style)) {
      widest_em =
          std::max(widest_em, metrics.WidthPx(row.label, 100.0) / 100.0);
    }
    // Narrow images drop the controls' columns rather than shrink the rows
    // below a legible size.
    const double room_px = style->width_px - 2 * kHudLeftPx;
    const double legible_px = std::min(style->font_size_px, kMinRunRowFontPx);
    style->run_row_controls =
        room_px / (kRunRowFixedEm + widest_em) >= legible_px;
    const double row_em = kRunRowFixedEm + widest_em -
                          (style->run_row_controls ? 0.0 : kControlColumnsEm);
    style->run_row_font_px = std::min(style->font_size_px, room_px / row_em);
    style->run_row_label_px = widest_em * style->run_row_font_px;
  }
  if (!world.HasArena() && !style->robot_length_set) {
    const double longest = BoundsOfData(record, *style).extent() / 8.0;
    if (style->robot_length_m > longest) {
      style->robot_width_m *= longest / style->robot_length_m;
      style->robot_length_m = longest;
    }
  }
  const double pixels_per_metre =
      ViewTransform(FrameViewport(world, record, *style), style->width_px,
                    style->height_px)
          .pixels_per_metre();
  const double length_px = style->robot_length_m * pixels_per_metre;
  if (length_px > 0 && length_px < style->robot_min_length_px) {
    const double grow = style->robot_min_length_px / length_px;
    style->robot_length_m *= grow;
    style->robot_width_m *= grow;
  }
}

Viewport FrameViewport(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style) {
  const double strip_px = style.show_hud ? HudHeightPx(style) : 0.0;
  if (!world.HasArena()) {
    // Room in pixels for the tick labels left and below, and a little on
    // the other sides; the scale that fits the axes into what is left.
    const DataAxes axes = MakeDataAxes(record, style);
    const LabelRoom room = DataLabelRoom(axes, style);
    const double right_px = 8.0, top_px = 8.0;
    const double width_m = axes.xs.upper - axes.xs.lower;
    const double height_m = axes.ys.upper - axes.ys.lower;
    const double scale = std::max(
        1e-12, std::min((style.width_px - room.left_px - right_px) / width_m,
                        (style.height_px - strip_px - top_px - room.bottom_px) /
                            height_m));
    return {axes.xs.lower - room.left_px / scale,
            axes.xs.upper + right_px / scale,
            axes.ys.lower - room.bottom_px / scale,
            axes.ys.upper + (top_px + strip_px) / scale};
  }
  Viewport view{world.x_limits.lower, world.x_limits.upper,
                world.y_limits.lower, world.y_limits.upper};
  auto include = [&view](const TrajectoryRecord& run) {
    for (const TrajectorySample& s : run.samples) {
      if (!std::isfinite(s.pose.x) || !std::isfinite(s.pose.y)) continue;
      view.x_min = std::min(view.x_min, s.pose.x);
      view.x_max = std::max(view.x_max, s.pose.x);
      view.y_min = std::min(view.y_min, s.pose.y);
      view.y_max = std::max(view.y_max, s.pose.y);
    }
  };
  include(record);
  for (const ComparedRun& run : style.compared) include(*run.record);
  for (const TrajectoryRecord* run : style.framed) include(*run);
  view.x_min -= kSidePaddingM;
  view.x_max += kSidePaddingM;
  view.y_min -= kSidePaddingM;
  view.y_max += kTopPaddingM;
  // Reserve the heads-up strip in pixels: with s the scale that fits the
  // view into the image below the strip, growing the view by strip / s
  // keeps that scale when the whole image is fitted.
  const double width_m = view.x_max - view.x_min;
  const double height_m = view.y_max - view.y_min;
  const double scale = std::min(style.width_px / width_m,
                                (style.height_px - strip_px) / height_m);
  if (scale > 0) view.y_max += strip_px / scale;
  return view;
}

std::vector<Point> PoseTriangle(double x, double y, double theta_radians,
                                double length_m, double width_m) {
  const double c = std::cos(theta_radians);
  const double s = std::sin(theta_radians);
  const double half = width_m / 2;
  return {{x + length_m * c, y + length_m * s},
          {x - half * s, y + half * c},
          {x + half * s, y - half * c}};
}

Scene BuildStaticScene(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style) {
  Scene scene = EmptyScene(world, record, style);
  AddGrid(world, record, style, &scene);
  if (world.HasArena()) {
    const Interval& xs = world.x_limits;
    const Interval& ys = world.y_limits;
    scene.items.push_back(PathItem{{{xs.lower, ys.lower},
                                    {xs.upper, ys.lower},
                                    {xs.upper, ys.upper},
                                    {xs.lower, ys.upper}},
                                   true,
                                   std::nullopt,
                                   Stroke{style.wall, 2.5, {}},
                                   Space::kWorld});
  }
  for (const CircleObstacle& o : world.obstacles) {
    if (style.margin_m > 0) {
      scene.items.push_back(CircleItem{{o.center_x, o.center_y},
                                       o.radius + style.margin_m,
                                       style.margin,
                                       std::nullopt,
                                       Space::kWorld});
    }
    scene.items.push_back(CircleItem{{o.center_x, o.center_y},
                                     o.radius,
                                     style.obstacle,
                                     std::nullopt,
                                     Space::kWorld});
  }
  // No margin ring: the controllers that keep one refuse polygons.
  for (const PolygonObstacle& polygon : world.polygons) {
    std::vector<Point> points;
    for (const PlanarPoint& v : polygon.vertices) points.push_back({v.x, v.y});
    scene.items.push_back(PathItem{std::move(points), true, style.obstacle,
                                   std::nullopt, Space::kWorld});
  }
  if (style.show_reference_path && !record.samples.empty()) {
    const std::vector<Point> main_reference = ReferencePath(record);
    PathItem path{main_reference, false, std::nullopt,
                  Stroke{style.reference_path, style.line_width_px, {}},
                  Space::kWorld};
    if (path.points.size() >= 2) scene.items.push_back(std::move(path));
    // Runs compared share the main run's reference when theirs is the
    // same path; one that follows another is drawn too, dashed in the
    // run's colour.
    for (const ComparedRun& run : style.compared) {
      std::vector<Point> reference = ReferencePath(*run.record);
      if (reference.size() < 2 || SamePath(reference, main_reference)) {
        continue;
      }
      scene.items.push_back(PathItem{
          std::move(reference), false, std::nullopt,
          Stroke{run.color.WithAlpha(150), style.line_width_px, {6.0, 4.0}},
          Space::kWorld});
    }
  }
  if (style.show_hud) AddHudLabels(record, style, &scene);
  return scene;
}

namespace {

// A compared run's robot at its sample `shown`; greyed once the main run's
// time `t_seconds` is past the compared run's last sample (it has ended and
// stays where it stopped).
void AddComparedRobot(const World& world, const ComparedRun& run, int shown,
                      double t_seconds, const FrameStyle& style, Scene* scene) {
  const Pose& pose = run.record->samples[shown].pose;
  const bool ended = t_seconds > run.record->samples.back().t_seconds;
  scene->items.push_back(PathItem{Triangle(pose, style), true,
                                  ended ? kEndedRunColor : run.color,
                                  std::nullopt, Space::kWorld});
  if (world.InCollision(pose.x, pose.y)) {
    scene->items.push_back(CircleItem{{pose.x, pose.y},
                                      style.robot_length_m * 0.8,
                                      std::nullopt,
                                      Stroke{style.collision, 3.0, {}},
                                      Space::kWorld});
  }
}

}  // namespace

TrailReach TrailReachAt(const TrajectoryRecord& record, int frame,
                        const FrameStyle& style) {
  TrailReach reach;
  reach.main = MainSampleOfFrame(record, frame);
  const double t = FrameTime(record, style, frame);
  for (const ComparedRun& run : style.compared) {
    reach.compared.push_back(SampleAtTime(*run.record, t));
  }
  return reach;
}

bool TrailReach::Covers(const TrailReach& earlier) const {
  if (main < earlier.main || compared.size() != earlier.compared.size()) {
    return false;
  }
  for (std::size_t i = 0; i < compared.size(); ++i) {
    if (compared[i] < earlier.compared[i]) return false;
  }
  return true;
}

Scene BuildTrailScene(const Viewport& view, const TrajectoryRecord& record,
                      const TrailReach& from, const TrailReach& to,
                      const FrameStyle& style) {
  Scene scene = EmptyScene(view, style);
  if (!style.show_trail) return scene;
  // All segments in one order, by the time each ends: any frame's trails
  // are then a first part of that order, and the segments between two
  // frames the next part, so that where trails cross, the one drawn on
  // top does not depend on which frames were drawn before.
  const int runs = static_cast<int>(style.compared.size());
  std::vector<TrailSegment> segments;
  for (int i = 0; i < runs; ++i) {
    CollectTrailSegments(
        style.compared[i].record->samples,
        i < static_cast<int>(from.compared.size()) ? from.compared[i] : 0,
        to.compared[i], i, &segments);
  }
  CollectTrailSegments(record.samples, from.main, to.main, runs, &segments);
  std::sort(segments.begin(), segments.end());
  for (const TrailSegment& segment : segments) {
    const bool main = segment.run == runs;
    const std::vector<TrajectorySample>& samples =
        main ? record.samples : style.compared[segment.run].record->samples;
    PathItem item;
    item.points = {
        {samples[segment.k].pose.x, samples[segment.k].pose.y},
        {samples[segment.k + 1].pose.x, samples[segment.k + 1].pose.y}};
    item.stroke = Stroke{main ? style.trail : style.compared[segment.run].color,
                         style.line_width_px,
                         {}};
    scene.items.push_back(std::move(item));
  }
  return scene;
}

Scene BuildDynamicScene(const World& world, const TrajectoryRecord& record,
                        int frame, const FrameStyle& style) {
  const Viewport view = FrameViewport(world, record, style);
  Scene scene = BuildTrailScene(view, record, TrailReach(),
                                TrailReachAt(record, frame, style), style);
  Scene moving = BuildMovingScene(view, world, record, frame, style);
  for (SceneItem& item : moving.items) scene.items.push_back(std::move(item));
  return scene;
}

Scene BuildMovingScene(const Viewport& view, const World& world,
                       const TrajectoryRecord& record, int frame,
                       const FrameStyle& style) {
  Scene scene = EmptyScene(view, style);
  const TrajectorySample& s = record.samples[MainSampleOfFrame(record, frame)];
  const double t = FrameTime(record, style, frame);
  const bool ended = t > record.samples.back().t_seconds;
  for (const ComparedRun& run : style.compared) {
    AddComparedRobot(world, run, SampleAtTime(*run.record, t), t, style,
                     &scene);
  }
  if (style.show_plan && !s.plan_poses.empty()) {
    PathItem plan;
    plan.points.push_back({s.pose.x, s.pose.y});
    for (const Pose& p : s.plan_poses) plan.points.push_back({p.x, p.y});
    plan.stroke = Stroke{style.plan, style.line_width_px, {6.0, 4.0}};
    scene.items.push_back(std::move(plan));
  }
  if (IsFinite(s.reference)) {
    scene.items.push_back(PathItem{Triangle(s.reference, style), true,
                                   style.reference_pose, std::nullopt,
                                   Space::kWorld});
  }
  scene.items.push_back(PathItem{Triangle(s.pose, style), true,
                                 ended ? kEndedRunColor : style.robot,
                                 std::nullopt, Space::kWorld});
  if (s.safety_intervened) {
    scene.items.push_back(CircleItem{{s.pose.x, s.pose.y},
                                     style.robot_length_m * 0.65,
                                     std::nullopt,
                                     Stroke{style.safety, 2.0, {}},
                                     Space::kWorld});
  }
  const bool colliding = world.InCollision(s.pose.x, s.pose.y);
  if (colliding) {
    scene.items.push_back(CircleItem{{s.pose.x, s.pose.y},
                                     style.robot_length_m * 0.8,
                                     std::nullopt,
                                     Stroke{style.collision, 3.0, {}},
                                     Space::kWorld});
    const double w = style.width_px, h = style.height_px;
    scene.items.push_back(
        PathItem{{{2, 2}, {w - 2, 2}, {w - 2, h - 2}, {2, h - 2}},
                 true,
                 std::nullopt,
                 Stroke{style.collision, 4.0, {}},
                 Space::kScreen});
  }
  if (style.show_hud) {
    AddHudValues(world, s, t, colliding, style, &scene);
    if (!style.compared.empty()) {
      AddRunHudValues(world, record, frame, style, &scene);
    }
  }
  return scene;
}

double HudHeightPx(const FrameStyle& style) {
  if (style.compared.empty()) {
    return kHudTopPx + (2.35 + TitleRows(style)) * 1.35 * style.font_size_px;
  }
  const int rows = 1 + static_cast<int>(style.compared.size());
  return RunRowTop(style, rows) + 0.35 * 1.35 * style.run_row_font_px;
}

int SampleAtTime(const TrajectoryRecord& record, double t_seconds) {
  const auto later = std::upper_bound(
      record.samples.begin(), record.samples.end(), t_seconds,
      [](double t, const TrajectorySample& s) { return t < s.t_seconds; });
  return std::max(0, static_cast<int>(later - record.samples.begin()) - 1);
}

Scene BuildHudScene(const World& world, const TrajectoryRecord& record,
                    int step, const FrameStyle& style) {
  Scene scene;
  scene.width_px = style.width_px;
  scene.height_px = static_cast<int>(std::ceil(HudHeightPx(style)));
  scene.background = Color{0, 0, 0, 0};
  if (!style.show_hud) return scene;
  // A light backing keeps the text readable over whatever is behind it.
  const double w = scene.width_px, h = scene.height_px;
  scene.items.push_back(PathItem{{{0, 0}, {w, 0}, {w, h}, {0, h}},
                                 true,
                                 style.background.WithAlpha(210),
                                 std::nullopt,
                                 Space::kScreen});
  AddHudLabels(record, style, &scene);
  const TrajectorySample& s = record.samples[step];
  AddHudValues(world, s, s.t_seconds, world.InCollision(s.pose.x, s.pose.y),
               style, &scene);
  return scene;
}

Scene BuildFrameScene(const World& world, const TrajectoryRecord& record,
                      int step, const FrameStyle& style) {
  Scene scene = BuildStaticScene(world, record, style);
  Scene dynamic = BuildDynamicScene(world, record, step, style);
  for (SceneItem& item : dynamic.items) scene.items.push_back(std::move(item));
  return scene;
}

}  // namespace safetrack
