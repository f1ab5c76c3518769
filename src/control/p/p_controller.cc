#include "src/control/p/p_controller.h"

#include <cmath>

#include "src/base/angles.h"

namespace safetrack {

// Written operation by operation as the starter, so results match it.
void PController::Compute(const ControlRequest& request, ControllerWorkspace*,
                          ControlDecision* decision) const {
  const Pose& x = request.pose;
  const Pose& r = request.reference_pose;
  const double dx = x.x - r.x;
  const double dy = x.y - r.y;
  double v = options_.k_v * std::sqrt(dx * dx + dy * dy);
  double w = options_.k_w * WrapToPi(r.theta_radians - x.theta_radians);
  if (!std::isfinite(v) || !std::isfinite(w)) {
    decision->control = {options_.limits.v.Clamp(0.0),
                         options_.limits.w.Clamp(0.0)};
    decision->status = SolverStatus::kNonFiniteInput;
    return;
  }
  decision->control = options_.limits.Clamp({v, w});
  decision->status = SolverStatus::kOk;
}

}  // namespace safetrack
