#include "src/sim/simulator.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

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

Simulation::Simulation(const SimulationOptions& options,
                       const Reference& reference)
    : options_(options),
      reference_(reference),
      noise_(MakeNoiseStream(options.noise, options.seed)) {
  record_.samples.reserve(options.steps + 1);
  AddSample(0, options.start);
}

void Simulation::AddSample(int step, const Pose& pose) {
  TrajectorySample& sample = record_.samples.emplace_back();
  sample.step = step;
  sample.t_seconds = step * options_.dt_seconds;
  sample.pose = pose;
  sample.reference = reference_.At(step);
}

ControlRequest Simulation::Request() const {
  const TrajectorySample& sample = record_.samples.back();
  ControlRequest request;
  request.step = sample.step;
  request.t_seconds = sample.t_seconds;
  request.pose = sample.pose;
  request.reference_pose = sample.reference;
  request.reference = &reference_;
  return request;
}

const TrajectorySample& Simulation::Advance(const ControlDecision& decision,
                                            double solve_us) {
  if (finished()) {
    throw std::logic_error("Simulation::Advance: the run has ended");
  }
  TrajectorySample& sample = record_.samples.back();
  sample.solve_us = solve_us;
  sample.has_control = true;
  sample.status = decision.status;
  sample.iterations = decision.iterations;
  sample.requested =
      SanitizedControl(options_.limits, decision.control, &sample.status);
  sample.control = options_.limits.Clamp(sample.requested);
  if (options_.safety_filter) {
    const SafetyFilterResult safe =
        options_.safety_filter->Filter(sample.pose, sample.control);
    sample.control = safe.control;
    sample.safety_intervened = safe.intervened;
  }
  sample.plan_poses = decision.plan_poses;
  sample.plan_controls = decision.plan_controls;

  // Drawn even when sigma is zero, as the starter does, so streams stay
  // aligned; kOff draws nothing and adds nothing.
  Pose next = EulerStep(sample.pose, sample.control, options_.dt_seconds);
  if (options_.noise != NoiseKind::kOff) {
    const std::array<double, 3> w = noise_->Draw(options_.sigma);
    next = {next.x + w[0], next.y + w[1], next.theta_radians + w[2]};
  }
  const int step = sample.step;
  AddSample(step + 1, next);  // may move the samples: `sample` is stale
  return record_.samples[step];
}

TrajectoryRecord Simulate(const SimulationOptions& options,
                          const Reference& reference,
                          const Controller& controller) {
  const Clock::time_point run_start = Clock::now();
  Simulation simulation(options, reference);
  std::unique_ptr<ControllerWorkspace> workspace = controller.MakeWorkspace();
  ControlDecision decision;
  ThrowIfInterrupted();
  while (!simulation.finished()) {
    const ControlRequest request = simulation.Request();
    decision.status = SolverStatus::kOk;
    decision.iterations = 0;
    decision.plan_poses.clear();
    decision.plan_controls.clear();
    const Clock::time_point solve_start = Clock::now();
    controller.Compute(request, workspace.get(), &decision);
    simulation.Advance(
        decision, options.measure_time ? MicrosecondsSince(solve_start) : NAN);
    ThrowIfInterrupted();
  }
  TrajectoryRecord record = simulation.TakeRecord();
  if (options.measure_time) {
    record.wall_seconds = MicrosecondsSince(run_start) * 1e-6;
  }
  return record;
}

}  // namespace safetrack
