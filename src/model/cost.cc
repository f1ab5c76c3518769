#include "src/model/cost.h"

#include <cmath>

#include "src/base/angles.h"

namespace safetrack {

double StageCost::Tracking(const Pose& pose, const Pose& reference) const {
  const Eigen::Vector2d p(pose.x - reference.x, pose.y - reference.y);
  const double heading =
      1.0 - std::cos(WrapToPi(pose.theta_radians - reference.theta_radians));
  return p.dot(Q * p) + q * heading * heading;
}

double StageCost::Effort(const Control& u) const {
  const Eigen::Vector2d v(u.v, u.w_radians);
  return v.dot(R * v);
}

}  // namespace safetrack
