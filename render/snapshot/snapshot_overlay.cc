#include "render/snapshot/snapshot_overlay.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace safetrack {
namespace {

constexpr double kPaddingM = 0.3;
constexpr double kLegendStripPx = 56.0;

std::vector<Point> Positions(const TrajectoryRecord& record, bool reference) {
  std::vector<Point> points;
  for (const TrajectorySample& s : record.samples) {
    const Pose& pose = reference ? s.reference : s.pose;
    if (std::isfinite(pose.x) && std::isfinite(pose.y)) {
      points.push_back({pose.x, pose.y});
    }
  }
  return points;
}

const TrajectorySample* SampleAtStep(const TrajectoryRecord& record,
                                     long long step) {
  for (const TrajectorySample& s : record.samples) {
    if (s.step == step) return &s;
  }
  return nullptr;
}

// The arena and both paths with padding, and a strip above for the legend
// at the scale the arena is drawn.
Viewport OverlayViewport(const std::vector<Point>& golden_path,
                         const std::vector<Point>& fresh_path,
                         const World& world, const OverlayStyle& style) {
  Viewport view{world.x_limits.lower, world.x_limits.upper,
                world.y_limits.lower, world.y_limits.upper};
  for (const auto* path : {&golden_path, &fresh_path}) {
    for (const Point& p : *path) {
      view.x_min = std::min(view.x_min, p.x);
      view.x_max = std::max(view.x_max, p.x);
      view.y_min = std::min(view.y_min, p.y);
      view.y_max = std::max(view.y_max, p.y);
    }
  }
  view.x_min -= kPaddingM;
  view.x_max += kPaddingM;
  view.y_min -= kPaddingM;
  view.y_max += kPaddingM;
  const double scale =
      std::min(style.width_px / (view.x_max - view.x_min),
               (style.height_px - kLegendStripPx) / (view.y_max - view.y_min));
  if (scale > 0) view.y_max += kLegendStripPx / scale;
  return view;
}

// The walls, the obstacles, the reference path and the two paths.
void AddWorldAndPaths(const TrajectoryRecord& golden,
                      const std::vector<Point>& golden_path,
                      const std::vector<Point>& fresh_path, const World& world,
                      const OverlayStyle& style, Scene* scene) {
  PathItem arena;
  arena.points = {{world.x_limits.lower, world.y_limits.lower},
                  {world.x_limits.upper, world.y_limits.lower},
                  {world.x_limits.upper, world.y_limits.upper},
                  {world.x_limits.lower, world.y_limits.upper}};
  arena.closed = true;
  arena.stroke = Stroke{style.wall, style.line_width_px, {}};
  scene->items.push_back(arena);
  for (const CircleObstacle& obstacle : world.obstacles) {
    CircleItem circle;
    circle.center = {obstacle.center_x, obstacle.center_y};
    circle.radius = obstacle.radius;
    circle.fill = style.obstacle;
    scene->items.push_back(circle);
  }
  PathItem reference;
  reference.points = Positions(golden, true);
  reference.stroke = Stroke{style.reference, style.line_width_px, {}};
  scene->items.push_back(reference);
  PathItem golden_item;
  golden_item.points = golden_path;
  golden_item.stroke = Stroke{style.golden, style.line_width_px * 1.5, {}};
  scene->items.push_back(golden_item);
  PathItem fresh_item;
  fresh_item.points = fresh_path;
  fresh_item.stroke = Stroke{style.fresh, style.line_width_px, {7.0, 4.0}};
  scene->items.push_back(fresh_item);
}

// Rings round both poses at the first diverging step (if any); returns
// the note that says where it is.
std::string AddDivergenceRings(const TrajectoryRecord& golden,
                               const TrajectoryRecord& fresh,
                               long long first_diverging_step,
                               const OverlayStyle& style, Scene* scene) {
  if (first_diverging_step < 0) return "no divergence beyond tolerance";
  const TrajectorySample* a = SampleAtStep(golden, first_diverging_step);
  const TrajectorySample* b = SampleAtStep(fresh, first_diverging_step);
  for (const auto& [sample, color] :
       {std::pair{a, style.golden}, std::pair{b, style.fresh}}) {
    if (sample == nullptr) continue;
    CircleItem ring;
    ring.center = {sample->pose.x, sample->pose.y};
    ring.radius = 9.0;
    ring.space = Space::kScreen;
    ring.center = ViewTransform(scene->view, style.width_px, style.height_px)
                      .ToPixel(ring.center);
    ring.stroke = Stroke{color, style.line_width_px, {}};
    scene->items.push_back(ring);
  }
  return "first divergence at step " + std::to_string(first_diverging_step);
}

// The legend (golden solid, new dashed) at the top left and the note at
// the top right.
void AddLegend(const std::string& note, const OverlayStyle& style,
               Scene* scene) {
  const double size = style.font_size_px;
  const double left = 12.0;
  auto legend_line = [&](double y, Color color, const std::string& text,
                         bool dashed) {
    PathItem swatch;
    swatch.points = {{left, y}, {left + 28.0, y}};
    swatch.space = Space::kScreen;
    swatch.stroke =
        Stroke{color, style.line_width_px * 1.5,
               dashed ? std::vector<double>{7.0, 4.0} : std::vector<double>{}};
    scene->items.push_back(swatch);
    TextItem label;
    label.position = {left + 36.0, y};
    label.text = text;
    label.size_px = size;
    label.color = style.text;
    label.anchor = TextAnchor::kCenterLeft;
    scene->items.push_back(label);
  };
  legend_line(14.0, style.golden, "golden", false);
  legend_line(14.0 + 1.4 * size, style.fresh, "new", true);
  TextItem note_item;
  note_item.position = {style.width_px - left, 14.0};
  note_item.text = note;
  note_item.size_px = size;
  note_item.color = style.text;
  note_item.anchor = TextAnchor::kCenterRight;
  scene->items.push_back(note_item);
}

}  // namespace

Scene BuildTrajectoryOverlayScene(const TrajectoryRecord& golden,
                                  const TrajectoryRecord& fresh,
                                  const World& world,
                                  long long first_diverging_step,
                                  const OverlayStyle& style) {
  const std::vector<Point> golden_path = Positions(golden, false);
  const std::vector<Point> fresh_path = Positions(fresh, false);
  Scene scene;
  scene.width_px = style.width_px;
  scene.height_px = style.height_px;
  scene.background = style.background;
  scene.view = OverlayViewport(golden_path, fresh_path, world, style);
  AddWorldAndPaths(golden, golden_path, fresh_path, world, style, &scene);
  const std::string note =
      AddDivergenceRings(golden, fresh, first_diverging_step, style, &scene);
  AddLegend(note, style, &scene);
  return scene;
}

}  // namespace safetrack
