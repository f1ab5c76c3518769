#include "src/model/unicycle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/base/angles.h"

namespace safetrack {
namespace {

TEST(EulerStepTest, StraightLineAlongHeading) {
  Pose pose{1.0, -2.0, kPi / 4};
  for (int k = 0; k < 10; ++k) pose = EulerStep(pose, {0.8, 0.0}, 0.5);
  // 10 steps of 0.4 m along 45 degrees.
  EXPECT_NEAR(pose.x, 1.0 + 4.0 * std::cos(kPi / 4), 1e-12);
  EXPECT_NEAR(pose.y, -2.0 + 4.0 * std::sin(kPi / 4), 1e-12);
  EXPECT_DOUBLE_EQ(pose.theta_radians, kPi / 4);
}

TEST(EulerStepTest, PureRotationStaysInPlace) {
  Pose pose{0.3, 0.7, 0.0};
  for (int k = 0; k < 8; ++k) pose = EulerStep(pose, {0.0, -1.0}, 0.5);
  EXPECT_EQ(pose.x, 0.3);
  EXPECT_EQ(pose.y, 0.7);
  EXPECT_DOUBLE_EQ(pose.theta_radians, -4.0);  // not wrapped
}

TEST(EulerStepTest, ConstantTurnFollowsTheEulerPolygon) {
  // With v and w constant the Euler iterates lie on a regular polygon:
  // x_k = sum_j dt v cos(j dt w), closed form from the geometric series.
  const double v = 1.0, w = 0.5, dt = 0.5;
  Pose pose{0.0, 0.0, 0.0};
  const int steps = 12;
  for (int k = 0; k < steps; ++k) pose = EulerStep(pose, {v, w}, dt);
  const double phi = dt * w;
  const double x = dt * v * std::sin(steps * phi / 2) / std::sin(phi / 2) *
                   std::cos((steps - 1) * phi / 2);
  const double y = dt * v * std::sin(steps * phi / 2) / std::sin(phi / 2) *
                   std::sin((steps - 1) * phi / 2);
  EXPECT_NEAR(pose.x, x, 1e-12);
  EXPECT_NEAR(pose.y, y, 1e-12);
  EXPECT_NEAR(pose.theta_radians, steps * phi, 1e-12);
}

TEST(ControlLimitsTest, ClampsEachComponent) {
  const ControlLimits limits;  // v in [0, 1], w in [-1, 1]
  const Control clipped = limits.Clamp({1.7, -3.0});
  EXPECT_EQ(clipped.v, 1.0);
  EXPECT_EQ(clipped.w_radians, -1.0);
  const Control inside = limits.Clamp({0.25, 0.5});
  EXPECT_EQ(inside.v, 0.25);
  EXPECT_EQ(inside.w_radians, 0.5);
  EXPECT_EQ(limits.Clamp({-0.1, 0.0}).v, 0.0);
}

}  // namespace
}  // namespace safetrack
