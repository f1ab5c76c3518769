#include "src/control/p/p_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/base/angles.h"

namespace safetrack {
namespace {

ControlDecision Decide(const Pose& pose, const Pose& reference) {
  const PController controller(PControllerOptions{});
  const LissajousReference lissajous(ReferenceConfig{}, 0.5);
  ControlRequest request;
  request.pose = pose;
  request.reference_pose = reference;
  request.reference = &lissajous;
  ControlDecision decision;
  controller.Compute(request, nullptr, &decision);
  return decision;
}

TEST(PControllerTest, ProportionalInsideTheLimits) {
  const ControlDecision d = Decide({1.5, 0.0, 1.0}, {2.0, 0.0, 1.3});
  EXPECT_DOUBLE_EQ(d.control.v, 0.55 * 0.5);
  EXPECT_DOUBLE_EQ(d.control.w_radians, 0.3);
  EXPECT_EQ(d.status, SolverStatus::kOk);
}

TEST(PControllerTest, HeadingErrorIsWrappedTheShortWayRound) {
  // alpha - theta = (pi - 0.1) - (-pi + 0.1) = 2 pi - 0.2, wrapped to -0.2.
  const ControlDecision d =
      Decide({0.0, 0.0, -kPi + 0.1}, {0.0, 0.0, kPi - 0.1});
  EXPECT_NEAR(d.control.w_radians, -0.2, 1e-12);
  EXPECT_EQ(d.control.v, 0.0);
}

TEST(PControllerTest, ClipsToTheLimits) {
  const ControlDecision d = Decide({0.0, 0.0, 0.0}, {4.0, 3.0, 2.5});
  EXPECT_EQ(d.control.v, 1.0);          // 0.55 * 5 clipped
  EXPECT_EQ(d.control.w_radians, 1.0);  // 2.5 clipped
  const ControlDecision back = Decide({0.0, 0.0, 0.0}, {0.0, 0.0, -2.0});
  EXPECT_EQ(back.control.w_radians, -1.0);
}

TEST(PControllerTest, NonFiniteStateGivesABoundedControlAndAStatus) {
  const ControlDecision d = Decide({NAN, 0.0, 0.0}, {1.0, 1.0, 0.0});
  EXPECT_EQ(d.status, SolverStatus::kNonFiniteInput);
  EXPECT_TRUE(std::isfinite(d.control.v));
  EXPECT_TRUE(std::isfinite(d.control.w_radians));
  EXPECT_GE(d.control.v, 0.0);
  EXPECT_LE(d.control.v, 1.0);
}

}  // namespace
}  // namespace safetrack
