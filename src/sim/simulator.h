// The closed-loop simulator: it owns the loop and all mutable state (pose,
// noise stream, controller workspace) and produces a trajectory record. Each
// step k it asks the controller for u_k given x_k and the reference, clips
// u_k to the limits, passes it through the safety filter if there is
// one, and advances x_{k+1} = EulerStep(x_k, u_k) + w_k. `Simulation` is
// that state advanced one step at a time, for callers that choose each
// control themselves (a reinforcement-learning environment); `Simulate`
// drives it with a controller.
#ifndef SAFETRACK_SRC_SIM_SIMULATOR_H_
#define SAFETRACK_SRC_SIM_SIMULATOR_H_

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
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

// One closed loop in progress: the record so far, whose last sample holds
// the current state x_k and reference, and the noise stream.
class Simulation {
 public:
  // Starts at options.start, step 0. `reference` must outlive it.
  Simulation(const SimulationOptions& options, const Reference& reference);

  int step() const { return record_.samples.back().step; }
  // Whether options.steps steps have been taken; Advance may not be called.
  bool finished() const { return step() == options_.steps; }
  const Pose& pose() const { return record_.samples.back().pose; }
  // Replaces the current state x_k: a replay puts the robot where a
  // recorded run was at step k before asking its controller.
  void SetPose(const Pose& pose) { record_.samples.back().pose = pose; }
  // What a controller is asked at the current step.
  ControlRequest Request() const;

  // Applies a controller's decision at the current step (its control
  // sanitized, clipped and filtered, its status, iterations and plan
  // recorded with `solve_us`) and moves to the next step. Returns the
  // sample of the step just taken.
  const TrajectorySample& Advance(const ControlDecision& decision,
                                  double solve_us = NAN);

  const TrajectoryRecord& record() const { return record_; }
  // Hands the record over; the simulation may not be used afterwards.
  TrajectoryRecord TakeRecord() { return std::move(record_); }

 private:
  void AddSample(int step, const Pose& pose);

  SimulationOptions options_;
  const Reference& reference_;
  std::unique_ptr<NoiseStream> noise_;
  TrajectoryRecord record_;
};

TrajectoryRecord Simulate(const SimulationOptions& options,
                          const Reference& reference,
                          const Controller& controller);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SIM_SIMULATOR_H_
