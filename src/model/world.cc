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

namespace {

// The distance from p to the segment ab.
double SegmentDistance(double px, double py, const PlanarPoint& a,
                       const PlanarPoint& b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double length_squared = ex * ex + ey * ey;
  double t = ((px - a.x) * ex + (py - a.y) * ey) / length_squared;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (a.x + t * ex), py - (a.y + t * ey));
}

// The sign of the turn a -> b -> c: > 0 left, < 0 right, 0 collinear.
double Turn(const PlanarPoint& a, const PlanarPoint& b, const PlanarPoint& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool OnSegment(const PlanarPoint& a, const PlanarPoint& b,
               const PlanarPoint& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

// Whether the closed segments ab and cd share a point.
bool SegmentsMeet(const PlanarPoint& a, const PlanarPoint& b,
                  const PlanarPoint& c, const PlanarPoint& d) {
  const double d1 = Turn(c, d, a), d2 = Turn(c, d, b);
  const double d3 = Turn(a, b, c), d4 = Turn(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) &&
      ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && OnSegment(c, d, a)) || (d2 == 0 && OnSegment(c, d, b)) ||
         (d3 == 0 && OnSegment(a, b, c)) || (d4 == 0 && OnSegment(a, b, d));
}

}  // namespace

double PolygonObstacle::SignedDistance(double x, double y) const {
  const std::size_t n = vertices.size();
  double distance = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const PlanarPoint& a = vertices[j];
    const PlanarPoint& b = vertices[i];
    distance = std::min(distance, SegmentDistance(x, y, a, b));
    // Even-odd: count the edges a rightward ray from (x, y) crosses.
    if ((b.y > y) != (a.y > y) &&
        x < a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside ? -distance : distance;
}

std::string PolygonObstacle::Problem() const {
  const std::size_t n = vertices.size();
  if (n < 3) {
    return "expected at least 3 vertices, found " + std::to_string(n);
  }
  if (n > kMaxPolygonVertices) {
    return "expected at most " + std::to_string(kMaxPolygonVertices) +
           " vertices, found " + std::to_string(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(vertices[i].x) || !std::isfinite(vertices[i].y)) {
      return "vertex " + std::to_string(i + 1) + " is not finite";
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const PlanarPoint& a = vertices[i];
    const PlanarPoint& b = vertices[(i + 1) % n];
    if (a.x == b.x && a.y == b.y) {
      return "vertices " + std::to_string(i + 1) + " and " +
             std::to_string((i + 1) % n + 1) + " are the same point";
    }
  }
  // Edge i runs from vertex i to vertex i + 1. Adjacent edges share a
  // vertex and must meet only there: not fold back along each other.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const PlanarPoint& a = vertices[i];
      const PlanarPoint& b = vertices[(i + 1) % n];
      const PlanarPoint& c = vertices[j];
      const PlanarPoint& d = vertices[(j + 1) % n];
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      bool meet;
      if (adjacent) {
        // Sharing b == c (or d == a): they overlap only if collinear and
        // folding back.
        const PlanarPoint& shared = j == i + 1 ? b : a;
        const PlanarPoint& p = j == i + 1 ? a : b;
        const PlanarPoint& q = j == i + 1 ? d : c;
        meet = Turn(p, shared, q) == 0 &&
               ((q.x - shared.x) * (p.x - shared.x) +
                    (q.y - shared.y) * (p.y - shared.y) >
                0);
      } else {
        meet = SegmentsMeet(a, b, c, d);
      }
      if (meet) {
        return "edges " + std::to_string(i + 1) + " and " +
               std::to_string(j + 1) + " cross (a polygon must be simple)";
      }
    }
  }
  double twice_area = 0.0;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    twice_area += vertices[j].x * vertices[i].y - vertices[i].x * vertices[j].y;
  }
  if (twice_area == 0.0) return "the polygon has no area";
  return "";
}

double World::ObstacleClearance(double x, double y) const {
  double clearance = std::numeric_limits<double>::infinity();
  for (const CircleObstacle& obstacle : obstacles) {
    const double distance =
        std::hypot(x - obstacle.center_x, y - obstacle.center_y);
    clearance = std::min(clearance, distance - obstacle.radius);
  }
  for (const PolygonObstacle& polygon : polygons) {
    clearance = std::min(clearance, polygon.SignedDistance(x, y));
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
