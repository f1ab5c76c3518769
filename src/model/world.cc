#include "src/model/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safetrack {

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
