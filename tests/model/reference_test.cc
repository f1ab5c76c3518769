#include "src/model/reference.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/base/angles.h"

namespace safetrack {
namespace {

ReferenceConfig StarterLissajous() { return ReferenceConfig{}; }

TEST(LissajousReferenceTest, StartsAtTwoZeroWithPeriodHundred) {
  const LissajousReference reference(StarterLissajous(), 0.5);
  EXPECT_EQ(reference.period_steps(), 100);
  const Pose r0 = reference.At(0);
  EXPECT_DOUBLE_EQ(r0.x, 2.0);
  EXPECT_NEAR(r0.y, 0.0, 1e-15);
  // Velocity at k = 0 is (A a cos(pi/2), B b) = (~0, 2 * 3 * 2 pi / 50).
  EXPECT_NEAR(r0.theta_radians, kPi / 2, 1e-12);
}

TEST(LissajousReferenceTest, RepeatsEveryPeriod) {
  const LissajousReference reference(StarterLissajous(), 0.5);
  for (int k : {0, 1, 37, 99}) {
    const Pose a = reference.At(k);
    const Pose b = reference.At(k + 100);
    const Pose c = reference.At(k + 300);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, c.y);
    EXPECT_EQ(a.theta_radians, c.theta_radians);
  }
}

// Independent closed form: r(t) = (2 cos(a t), 2 sin(3 a t)) since
// sin(x + pi/2) = cos(x), and alpha = atan2(6 a cos(3 a t), -2 a sin(a t)).
TEST(LissajousReferenceTest, MatchesTheClosedForm) {
  const LissajousReference reference(StarterLissajous(), 0.5);
  const double a = 2 * kPi / 50;
  for (int k = 0; k < 100; ++k) {
    const double t = 0.5 * k;
    const Pose r = reference.At(k);
    EXPECT_NEAR(r.x, 2 * std::cos(a * t), 1e-12) << k;
    EXPECT_NEAR(r.y, 2 * std::sin(3 * a * t), 1e-12) << k;
    const double expected =
        std::atan2(6 * a * std::cos(3 * a * t), -2 * a * std::sin(a * t));
    EXPECT_NEAR(WrapToPi(r.theta_radians - expected), 0.0, 1e-9) << k;
  }
}

// Printed by tests/python/starter.py reference (numpy 1.24, float.hex()).
// numpy's SIMD sin/cos/arctan2 may differ from the C library in the last
// bit, so values agree to a few ulp rather than bit for bit.
TEST(LissajousReferenceTest, MatchesTheStarterFunction) {
  struct Row {
    int k;
    double x, y, theta;
  };
  const Row rows[] = {
      {1, 0x1.fefd5bfe443ffp+0, 0x1.7fc1c65037a7ap-2, 0x1.9793e934e5ab6p+0},
      {7, 0x1.cf457dcdc158bp+0, 0x1.efea21d101ee2p+0, 0x1.0b71248e6d608p+1},
      {25, 0x1.1a62633145c07p-52, -0x1.0000000000000p+1, -0x1.921fb54442d17p+1},
      {99, 0x1.fefd5bfe443ffp+0, -0x1.7fc1c65037a6dp-2, 0x1.8cab81539ff7ap+0},
      {123, 0x1.00aeb5da15beap-2, -0x1.dc0ba9def5ae5p+0, -0x1.26beda89ac59fp+1},
  };
  const LissajousReference reference(StarterLissajous(), 0.5);
  for (const Row& row : rows) {
    const Pose r = reference.At(row.k);
    EXPECT_NEAR(r.x, row.x, 1e-15) << row.k;
    EXPECT_NEAR(r.y, row.y, 1e-15) << row.k;
    EXPECT_NEAR(r.theta_radians, row.theta, 1e-14) << row.k;
  }
}

TEST(CircleReferenceTest, RunsOnTheCircleTangentially) {
  ReferenceConfig config;
  config.kind = ReferenceKind::kCircle;
  config.center_x = 0.5;
  config.center_y = -0.5;
  config.radius = 1.5;
  config.period_s = 20.0;
  config.phase_radians = 0.0;
  const CircleReference reference(config, 0.5);
  EXPECT_EQ(reference.period_steps(), 40);
  for (int k = 0; k < 40; ++k) {
    const Pose r = reference.At(k);
    EXPECT_NEAR(std::hypot(r.x - 0.5, r.y + 0.5), 1.5, 1e-12);
    const Pose next = reference.At(k + 1);
    // Counter-clockwise: heading is the angle plus 90 degrees.
    const double angle = std::atan2(r.y + 0.5, r.x - 0.5);
    EXPECT_NEAR(WrapToPi(r.theta_radians - angle - kPi / 2), 0.0, 1e-12);
    EXPECT_GT((r.x - 0.5) * (next.y + 0.5) - (r.y + 0.5) * (next.x - 0.5), 0);
  }
  config.direction = -1;
  const CircleReference clockwise(config, 0.5);
  EXPECT_NEAR(clockwise.At(10).y, -0.5 - 1.5, 1e-12);  // quarter turn down
}

TEST(WaypointReferenceTest, LoopsOrHoldsTheLastPose) {
  const std::vector<Pose> poses = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1.5}};
  const WaypointReference looping(poses, true);
  EXPECT_EQ(looping.period_steps(), 3);
  EXPECT_EQ(looping.At(4).x, 1.0);
  EXPECT_EQ(looping.At(4).y, 0.0);
  const WaypointReference holding(poses, false);
  EXPECT_EQ(holding.period_steps(), 0);
  EXPECT_EQ(holding.At(50).theta_radians, 1.5);
}

TEST(MakeReferenceTest, BuildsEachKind) {
  ReferenceConfig config;
  EXPECT_EQ(MakeReference(config, 0.5)->period_steps(), 100);
  config.kind = ReferenceKind::kCircle;
  EXPECT_EQ(MakeReference(config, 0.5)->period_steps(), 100);
  config.kind = ReferenceKind::kCsv;
  config.waypoints = {{0, 0, 0}};
  EXPECT_EQ(MakeReference(config, 0.5)->At(3).x, 0.0);
}

}  // namespace
}  // namespace safetrack
