#include "src/model/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safetrack {

World World::None() {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  World world;
  world.x_limits = {-kInfinity, kInfinity};
  world.y_limits = {-kInfinity, kInfinity};
  return world;
}

bool World::HasArena() const {
  return std::isfinite(x_limits.lower) && std::isfinite(x_limits.upper) &&
         std::isfinite(y_limits.lower) && std::isfinite(y_limits.upper);
}

double World::ObstacleClearance(double x, double y) const {
  double clearance = std::numeric_limits<double>::infinity();
  for (const CircleObstacle& obstacle : obstacles) {
    const double distance =
        std::hypot(x - obstacle.center_x, y - obstacle.center_y);
    clearance = std::min(clearance, distance - obstacle.radius);
  }
  return clearance;
}

double World::WallClearance(double x, double y) const {
  return std::min({x - x_limits.lower, x_limits.upper - x, y - y_limits.lower,
                   y_limits.upper - y});
}

double World::Clearance(double x, double y) const {
  return std::min(ObstacleClearance(x, y), WallClearance(x, y));
}

}  // namespace safetrack
