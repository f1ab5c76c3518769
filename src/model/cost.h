// The tracking cost shared by the controllers and the metrics. With the
// error state e = (p - r, wrap(theta - alpha)) = (p~, theta~), one stage costs
//
//   l(e, u) = p~' Q p~ + q (1 - cos theta~)^2 + u' R u
//
// and a run costs sum_k gamma^k l(e_k, u_k).
#ifndef SAFETRACK_SRC_MODEL_COST_H_
#define SAFETRACK_SRC_MODEL_COST_H_

#include <Eigen/Core>

#include "src/model/unicycle.h"

namespace safetrack {

struct StageCost {
  Eigen::Matrix2d Q = 100.0 * Eigen::Matrix2d::Identity();
  double q = 50.0;
  Eigen::Matrix2d R = 8.0 * Eigen::Matrix2d::Identity();
  double gamma = 0.9;

  double Tracking(const Pose& pose, const Pose& reference) const;
  double Effort(const Control& u) const;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_MODEL_COST_H_
