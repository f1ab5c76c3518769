#include "src/model/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace safetrack {
namespace {

PolygonObstacle UnitSquare() { return {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}; }

// An L: the unit square's 2 x 2 grown square with its upper-right quarter
// cut out, so (1.5, 1.5) sits in the notch.
PolygonObstacle LShape() {
  return {{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
}

// The signed distance against its closed form: to the nearest edge, or
// vertex, negative inside.
TEST(PolygonObstacleTest, SignedDistanceIsTheClosedForm) {
  const PolygonObstacle square = UnitSquare();
  EXPECT_DOUBLE_EQ(square.SignedDistance(0.5, 3.0), 2.0);   // to an edge
  EXPECT_DOUBLE_EQ(square.SignedDistance(4.0, 5.0), 5.0);   // to a vertex
  EXPECT_DOUBLE_EQ(square.SignedDistance(0.5, 0.2), -0.2);  // inside
  EXPECT_DOUBLE_EQ(square.SignedDistance(0.5, 0.5), -0.5);
  EXPECT_DOUBLE_EQ(square.SignedDistance(1.0, 0.5), 0.0);  // on the edge
  const PolygonObstacle l = LShape();
  EXPECT_DOUBLE_EQ(l.SignedDistance(1.5, 1.5), 0.5);  // in the notch
  EXPECT_DOUBLE_EQ(l.SignedDistance(1.25, 1.75), 0.25);
  EXPECT_DOUBLE_EQ(l.SignedDistance(2.0, 2.0), 1.0);  // two corners away
  EXPECT_DOUBLE_EQ(l.SignedDistance(3.0, 3.0), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(l.SignedDistance(0.5, 1.5), -0.5);
  // Either way round.
  PolygonObstacle clockwise = l;
  std::reverse(clockwise.vertices.begin(), clockwise.vertices.end());
  for (double x : {-1.0, 0.3, 1.5, 2.4}) {
    for (double y : {-0.5, 0.7, 1.5, 3.0}) {
      EXPECT_DOUBLE_EQ(clockwise.SignedDistance(x, y), l.SignedDistance(x, y));
    }
  }
}

TEST(PolygonObstacleTest, RefusesWhatIsNotASimplePolygon) {
  EXPECT_EQ(UnitSquare().Problem(), "");
  EXPECT_EQ(LShape().Problem(), "");
  EXPECT_EQ((PolygonObstacle{{{0, 0}, {1, 0}}}.Problem()),
            "expected at least 3 vertices, found 2");
  EXPECT_EQ((PolygonObstacle{{{0, 0}, {1, 0}, {1, 0}, {0, 1}}}.Problem()),
            "vertices 2 and 3 are the same point");
  // A bow tie: edges 1 and 3 cross.
  EXPECT_EQ((PolygonObstacle{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}.Problem()),
            "edges 1 and 3 cross (a polygon must be simple)");
  // Folding back along itself.
  EXPECT_EQ((PolygonObstacle{{{0, 0}, {2, 0}, {1, 0}, {1, 1}}}.Problem()),
            "edges 1 and 2 cross (a polygon must be simple)");
  // Collinear points enclose nothing.
  EXPECT_NE((PolygonObstacle{{{0, 0}, {1, 0}, {2, 0}}}.Problem()), "");
  EXPECT_EQ((PolygonObstacle{{{0, 0}, {1, NAN}, {0, 1}}}.Problem()),
            "vertex 2 is not finite");
}

TEST(WorldTest, ClearanceIsTheNearestBoundaryOfAnyKind) {
  World world;  // the arena [-3, 3] x [-3, 3]
  world.obstacles.push_back({-2.0, -2.0, 0.5});
  world.polygons.push_back(UnitSquare());
  EXPECT_DOUBLE_EQ(world.Clearance(0.5, 1.5), 0.5);   // above the square
  EXPECT_DOUBLE_EQ(world.Clearance(0.5, 0.5), -0.5);  // inside it
  EXPECT_TRUE(world.InCollision(0.5, 0.5));
  EXPECT_DOUBLE_EQ(world.Clearance(-2.0, -1.0), 0.5);  // the circle
  EXPECT_NEAR(world.Clearance(2.9, 0.5), 0.1, 1e-12);  // the wall
  World polygons_only = World::None();
  EXPECT_FALSE(polygons_only.HasBounds());
  polygons_only.polygons.push_back(UnitSquare());
  EXPECT_TRUE(polygons_only.HasBounds());
  EXPECT_FALSE(polygons_only.HasArena());
  EXPECT_DOUBLE_EQ(polygons_only.Clearance(3.0, 0.5), 2.0);
}

}  // namespace
}  // namespace safetrack
