// Free space: a rectangular arena minus obstacles, circles and simple
// polygons. Clearance is the signed distance to the nearest boundary
// (negative inside an obstacle or outside the arena), the quantity
// controllers keep positive and metrics report. The controllers and the
// safety filter keep clear of circles only; polygons are for worlds that
// trajectories from elsewhere are drawn and measured in (and the P
// controller, which ignores obstacles).
#ifndef SAFETRACK_SRC_MODEL_WORLD_H_
#define SAFETRACK_SRC_MODEL_WORLD_H_

#include <cstddef>
#include <string>
#include <vector>

#include "src/model/unicycle.h"

namespace safetrack {

struct CircleObstacle {
  double center_x = 0.0;
  double center_y = 0.0;
  double radius = 0.0;
};

struct PlanarPoint {
  double x = 0.0;
  double y = 0.0;
};

// A simple polygon (its edges meet only at shared vertices), its vertices
// in order, either way round, the last joined to the first.
struct PolygonObstacle {
  std::vector<PlanarPoint> vertices;

  // The signed distance from (x, y) to the boundary: the distance to the
  // nearest edge, negative inside (even-odd rule).
  double SignedDistance(double x, double y) const;
  // Empty if the polygon is valid: at least 3 finite vertices, no edge of
  // zero length, edges that meet only where adjacent ones share a vertex,
  // a nonzero area; else what is wrong ("edges 1 and 3 cross").
  std::string Problem() const;
};

// The most vertices a polygon obstacle may have (checking that it is simple
// takes time quadratic in them).
inline constexpr std::size_t kMaxPolygonVertices = 1000;

struct World {
  Interval x_limits{-3.0, 3.0};
  Interval y_limits{-3.0, 3.0};
  std::vector<CircleObstacle> obstacles;
  std::vector<PolygonObstacle> polygons;

  // No arena and no obstacles: the world of a trajectory from elsewhere
  // given none, which nothing collides with (its clearance is infinite) and
  // in which nothing is drawn but the data.
  static World None();
  // Whether the arena has walls (finite limits).
  bool HasArena() const;
  // Whether there is anything to keep clear of.
  bool HasBounds() const {
    return HasArena() || !obstacles.empty() || !polygons.empty();
  }

  // Signed distance from (x, y) to the nearest obstacle boundary.
  double ObstacleClearance(double x, double y) const;
  // Signed distance from (x, y) to the nearest arena wall (positive inside).
  double WallClearance(double x, double y) const;
  double Clearance(double x, double y) const;
  bool InCollision(double x, double y) const { return Clearance(x, y) < 0; }
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_MODEL_WORLD_H_
