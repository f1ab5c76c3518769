#include "src/sim/simulator.h"

#include <chrono>
#include <cmath>

#include "src/base/interrupt.h"

namespace safetrack {
namespace {

using Clock = std::chrono::steady_clock;

double MicrosecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start)
      .count();
}

// A controller must return finite controls; if one does not, the step
// applies the bounded control closest to standing still and is marked.
Control SanitizedControl(const ControlLimits& limits, Control u,
                         SolverStatus* status) {
  if (std::isfinite(u.v) && std::isfinite(u.w_radians)) return u;
  *status = SolverStatus::kFailed;
  return {limits.v.Clamp(0.0), limits.w.Clamp(0.0)};
}

}  // namespace

TrajectoryRecord Simulate(const SimulationOptions& options,
                          const Reference& reference,
                          const Controller& controller) {
  const Clock::time_point run_start = Clock::now();
  std::unique_ptr<NoiseStream> noise =
      MakeNoiseStream(options.noise, options.seed);
  std::unique_ptr<ControllerWorkspace> workspace = controller.MakeWorkspace();

  TrajectoryRecord record;
  record.samples.reserve(options.steps + 1);
  ControlDecision decision;
  Pose pose = options.start;
  for (int k = 0; k <= options.steps; ++k) {
    ThrowIfInterrupted();
    TrajectorySample& sample = record.samples.emplace_back();
    sample.step = k;
    sample.t_seconds = k * options.dt_seconds;
    sample.pose = pose;
    sample.reference = reference.At(k);
    if (k == options.steps) break;

    ControlRequest request;
    request.step = k;
    request.t_seconds = sample.t_seconds;
    request.pose = pose;
    request.reference_pose = sample.reference;
    request.reference = &reference;
    decision.status = SolverStatus::kOk;
    decision.iterations = 0;
    decision.plan_poses.clear();
    decision.plan_controls.clear();
    const Clock::time_point solve_start = Clock::now();
    controller.Compute(request, workspace.get(), &decision);
    if (options.measure_time) sample.solve_us = MicrosecondsSince(solve_start);

    sample.has_control = true;
    sample.status = decision.status;
    sample.iterations = decision.iterations;
    sample.requested =
        SanitizedControl(options.limits, decision.control, &sample.status);
    sample.control = options.limits.Clamp(sample.requested);
    if (options.safety_filter) {
      const SafetyFilterResult safe =
          options.safety_filter->Filter(pose, sample.control);
      sample.control = safe.control;
      sample.safety_intervened = safe.intervened;
    }
    sample.plan_poses = decision.plan_poses;
    sample.plan_controls = decision.plan_controls;

    // Drawn even when sigma is zero, as the starter does, so streams stay
    // aligned; kOff draws nothing and adds nothing.
    const Pose next = EulerStep(pose, sample.control, options.dt_seconds);
    if (options.noise == NoiseKind::kOff) {
      pose = next;
    } else {
      const std::array<double, 3> w = noise->Draw(options.sigma);
      pose = {next.x + w[0], next.y + w[1], next.theta_radians + w[2]};
    }
  }
  if (options.measure_time) {
    record.wall_seconds = MicrosecondsSince(run_start) * 1e-6;
  }
  return record;
}

}  // namespace safetrack
