// Free space: a rectangular arena minus circular obstacles. Clearance is the
// signed distance to the nearest boundary (negative inside an obstacle or
// outside the arena), the quantity controllers keep positive and metrics
// report.
#ifndef SAFETRACK_SRC_MODEL_WORLD_H_
#define SAFETRACK_SRC_MODEL_WORLD_H_

#include <vector>

#include "src/model/unicycle.h"

namespace safetrack {

struct CircleObstacle {
  double center_x = 0.0;
  double center_y = 0.0;
  double radius = 0.0;
};

struct World {
  Interval x_limits{-3.0, 3.0};
  Interval y_limits{-3.0, 3.0};
  std::vector<CircleObstacle> obstacles;

  // No arena and no obstacles: the world of a trajectory from elsewhere
  // given none, which nothing collides with (its clearance is infinite) and
  // in which nothing is drawn but the data.
  static World None();
  // Whether the arena has walls (finite limits).
  bool HasArena() const;
  // Whether there is anything to keep clear of.
  bool HasBounds() const { return HasArena() || !obstacles.empty(); }

  // Signed distance from (x, y) to the nearest obstacle boundary.
  double ObstacleClearance(double x, double y) const;
  // Signed distance from (x, y) to the nearest arena wall (positive inside).
  double WallClearance(double x, double y) const;
  double Clearance(double x, double y) const;
  bool InCollision(double x, double y) const { return Clearance(x, y) < 0; }
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_MODEL_WORLD_H_
