// The differential-drive robot: a unicycle whose pose (x, y, theta) moves by
// the Euler-discretized kinematics
//
//   x_{t+1} = x_t + dt * [cos(theta_t) 0; sin(theta_t) 0; 0 1] * (v_t, w_t)
//
// with bounded controls v in [v_min, v_max], w in [w_min, w_max]. Motion noise
// is added by the simulator, not here, so controllers can roll the same model
// out noise-free (certainty equivalence).
#ifndef SAFETRACK_SRC_MODEL_UNICYCLE_H_
#define SAFETRACK_SRC_MODEL_UNICYCLE_H_

#include <cmath>

#include "src/base/interval.h"

namespace safetrack {

struct Pose {
  double x = 0.0;  // m
  double y = 0.0;  // m
  double theta_radians = 0.0;
};

inline bool IsFinite(const Pose& pose) {
  return std::isfinite(pose.x) && std::isfinite(pose.y) &&
         std::isfinite(pose.theta_radians);
}

struct Control {
  double v = 0.0;          // linear velocity, m/s
  double w_radians = 0.0;  // angular velocity, rad/s
};

struct ControlLimits {
  Interval v{0.0, 1.0};
  Interval w{-1.0, 1.0};
  Control Clamp(const Control& u) const {
    return {v.Clamp(u.v), w.Clamp(u.w_radians)};
  }
};

// One noise-free Euler step. The operations are ordered as in the starter's
// `cur_state + time_step * (rot @ control)` so results match it bit for bit.
inline Pose EulerStep(const Pose& pose, const Control& u, double dt_seconds) {
  return {pose.x + dt_seconds * (std::cos(pose.theta_radians) * u.v),
          pose.y + dt_seconds * (std::sin(pose.theta_radians) * u.v),
          pose.theta_radians + dt_seconds * u.w_radians};
}

}  // namespace safetrack

#endif  // SAFETRACK_SRC_MODEL_UNICYCLE_H_
