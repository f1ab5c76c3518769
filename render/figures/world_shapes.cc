#include "render/figures/world_shapes.h"

#include <optional>
#include <utility>

namespace safetrack {

LineSeries WallOutline(const World& world) {
  LineSeries wall;
  wall.color = kWallColor;
  wall.width_pt = 1.0;
  wall.x = {world.x_limits.lower, world.x_limits.upper, world.x_limits.upper,
            world.x_limits.lower, world.x_limits.lower};
  wall.y = {world.y_limits.lower, world.y_limits.lower, world.y_limits.upper,
            world.y_limits.upper, world.y_limits.lower};
  return wall;
}

void AddObstacleShapes(const World& world, const std::string& label,
                       Axes* axes) {
  bool named = false;
  for (const CircleObstacle& obstacle : world.obstacles) {
    axes->circles.push_back({obstacle.center_x,
                             obstacle.center_y,
                             obstacle.radius,
                             kObstacleColor,
                             std::nullopt,
                             1.0,
                             {},
                             named ? "" : label});
    named = true;
  }
  for (const PolygonObstacle& polygon : world.polygons) {
    PolygonShape shape;
    for (const PlanarPoint& v : polygon.vertices) {
      shape.x.push_back(v.x);
      shape.y.push_back(v.y);
    }
    shape.fill = kObstacleColor;
    // Named in the legend only when no circle is.
    if (!named) shape.label = label;
    named = true;
    axes->polygons.push_back(std::move(shape));
  }
}

}  // namespace safetrack
