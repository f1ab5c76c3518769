#include "src/snapshot/snapshot_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/model/noise.h"
#include "src/model/reference.h"
#include "src/model/unicycle.h"
#include "src/scenario/controllers.h"
#include "src/sim/simulator.h"

namespace safetrack {
namespace {

constexpr const char* kQuantities[] = {"v_cmd", "w_cmd", "v",    "w",
                                       "x",     "y",     "theta"};
constexpr int kControlQuantities = 4;

void CheckFits(const TrajectoryRecord& golden) {
  if (golden.samples.size() < 2) {
    throw InputError(
        "the golden trajectory needs at least two rows to "
        "replay a step");
  }
  for (std::size_t k = 0; k < golden.samples.size(); ++k) {
    if (golden.samples[k].step != static_cast<int>(k)) {
      throw InputError("the golden trajectory's row " + std::to_string(k + 1) +
                       " is step " + std::to_string(golden.samples[k].step) +
                       ", expected " + std::to_string(k) +
                       " (a replay needs every step from 0)");
    }
  }
}

}  // namespace

ReplayResult ReplayRecord(const Scenario& scenario,
                          const TrajectoryRecord& golden,
                          const ReplayTolerances& tolerances) {
  CheckFits(golden);
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const std::unique_ptr<Controller> controller = MakeController(scenario);
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = false;
  options.start = golden.samples[0].pose;
  // The golden's steps, whatever the (perhaps changed) scenario's duration.
  options.steps = static_cast<int>(golden.samples.size()) - 1;
  Simulation simulation(options, *reference);
  std::unique_ptr<ControllerWorkspace> workspace = controller->MakeWorkspace();
  std::unique_ptr<NoiseStream> model_noise =
      MakeNoiseStream(scenario.noise, scenario.seed);

  ReplayResult result;
  for (const char* quantity : kQuantities) {
    ReplayDeviation d;
    d.quantity = quantity;
    result.largest.push_back(d);
  }
  auto compare = [&](int step, int index, double golden_value,
                     double replayed) {
    const double difference = std::fabs(golden_value - replayed);
    const bool same =
        difference == 0.0 || (std::isnan(golden_value) && std::isnan(replayed));
    ReplayDeviation& largest = result.largest[index];
    if (largest.step < 0 || difference > largest.difference ||
        (!same && std::isnan(difference))) {
      largest = {step, kQuantities[index], golden_value, replayed, difference};
    }
    const double allowed =
        index < kControlQuantities ? tolerances.control : tolerances.state;
    if (result.matched && !same && !(difference <= allowed)) {
      result.matched = false;
      result.first = {step, kQuantities[index], golden_value, replayed,
                      difference};
    }
  };

  const int steps = static_cast<int>(golden.samples.size()) - 1;
  result.restored_plans = std::any_of(
      golden.samples.begin(), golden.samples.end(),
      [](const TrajectorySample& s) { return !s.plan_controls.empty(); });
  for (int k = 0; k < steps; ++k) {
    ThrowIfInterrupted();
    const TrajectorySample& was = golden.samples[k];
    // The controller at the golden state, warm-started from the golden's
    // plan of the step before when the record has plans.
    simulation.SetPose(was.pose);
    if (result.restored_plans && k > 0) {
      controller->RestorePlan(golden.samples[k - 1].plan_controls,
                              workspace.get());
    }
    ControlDecision decision;
    controller->Compute(simulation.Request(), workspace.get(), &decision);
    const TrajectorySample& taken = simulation.Advance(decision);
    compare(k, 0, was.requested.v, taken.requested.v);
    compare(k, 1, was.requested.w_radians, taken.requested.w_radians);
    compare(k, 2, was.control.v, taken.control.v);
    compare(k, 3, was.control.w_radians, taken.control.w_radians);
    // The model with the golden's own control and the same noise draw.
    Pose next = EulerStep(was.pose, was.control, scenario.dt_seconds);
    if (scenario.noise != NoiseKind::kOff) {
      const std::array<double, 3> w = model_noise->Draw(scenario.sigma);
      next = {next.x + w[0], next.y + w[1], next.theta_radians + w[2]};
    }
    const Pose& recorded = golden.samples[k + 1].pose;
    compare(k + 1, 4, recorded.x, next.x);
    compare(k + 1, 5, recorded.y, next.y);
    compare(k + 1, 6, recorded.theta_radians, next.theta_radians);
  }
  result.steps = steps;
  return result;
}

std::string FormatReplayReport(const ReplayResult& result,
                               const ReplayTolerances& tolerances,
                               const std::string& golden_name) {
  char line[320];
  std::string out = "safetrack snapshot replay: " + golden_name + ", " +
                    std::to_string(result.steps) + " steps (" +
                    (result.restored_plans
                         ? "warm starts from the golden's plans"
                         : "no plans recorded: warm starts follow the replay") +
                    ")\n";
  if (result.matched) {
    std::snprintf(line, sizeof line,
                  "  every step matches: controls within %.3g, states "
                  "within %.3g\n",
                  tolerances.control, tolerances.state);
    out += line;
  } else {
    const ReplayDeviation& f = result.first;
    const bool control = f.quantity == "v_cmd" || f.quantity == "w_cmd" ||
                         f.quantity == "v" || f.quantity == "w";
    std::snprintf(
        line, sizeof line,
        "  DIFFERS first at step %d in %s (%s): golden %.17g, replayed "
        "%.17g, |diff| %.3g > %.3g\n",
        f.step, f.quantity.c_str(),
        control ? "the controller's output at the golden state"
                : "the model's next state from the golden control",
        f.golden, f.replayed, f.difference,
        control ? tolerances.control : tolerances.state);
    out += line;
  }
  out += "  largest differences:";
  for (const ReplayDeviation& d : result.largest) {
    std::snprintf(line, sizeof line, " %s %.3g (step %d);", d.quantity.c_str(),
                  d.difference, d.step);
    out += line;
  }
  out.back() = '\n';
  return out;
}

}  // namespace safetrack
