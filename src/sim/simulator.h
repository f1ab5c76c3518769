// The closed-loop simulator: it owns the loop and all mutable state (pose,
// noise stream, controller workspace) and produces a trajectory record. Each
// step k it asks the controller for u_k given x_k and the reference, clips
// u_k to the limits, passes it through the safety filter if there is
// one, and advances x_{k+1} = EulerStep(x_k, u_k) + w_k.
#ifndef SAFETRACK_SRC_SIM_SIMULATOR_H_
#define SAFETRACK_SRC_SIM_SIMULATOR_H_

#include <array>
#include <cstdint>
#include <optional>

#include "src/model/noise.h"
#include "src/model/reference.h"
#include "src/model/unicycle.h"
#include "src/sim/controller.h"
#include "src/sim/safety_filter.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct SimulationOptions {
  double dt_seconds = 0.5;
  int steps = 240;
  Pose start{1.5, 0.0, 1.5707963267948966};
  ControlLimits limits;
  NoiseKind noise = NoiseKind::kDefault;
  std::array<double, 3> sigma{0.04, 0.04, 0.004};  // standard deviations
  std::uint64_t seed = 10;
  // Applied to every clipped control before it moves the robot; none when
  // empty.
  std::optional<SafetyFilter> safety_filter;
  // Off for byte-reproducible output: solve times and wall time stay NaN.
  bool measure_time = true;
};

TrajectoryRecord Simulate(const SimulationOptions& options,
                          const Reference& reference,
                          const Controller& controller);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SIM_SIMULATOR_H_
