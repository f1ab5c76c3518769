#include "src/run/run_job.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/scenario/controllers.h"

namespace safetrack {

namespace {

// Values in range can still be too large to simulate (noise.sigma of
// 1e308, a period of 1e-300 s): such a run is refused before anything is
// written, rather than written and refused by what reads it.
void CheckFinite(const TrajectoryRecord& record) {
  auto finite = [](const Pose& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) &&
           std::isfinite(p.theta_radians);
  };
  for (const TrajectorySample& sample : record.samples) {
    const char* what = !finite(sample.pose)        ? "the robot's pose"
                       : !finite(sample.reference) ? "the reference"
                                                   : nullptr;
    if (what == nullptr) continue;
    throw InputError(std::string(what) + " is not a finite number at step " +
                     std::to_string(sample.step) +
                     ": the scenario's values (noise.sigma, the reference's "
                     "period or amplitude, the arena) are too large to "
                     "simulate");
  }
}

}  // namespace

RunOutcome RunScenario(const Scenario& scenario, bool measure_time,
                       GpiSolutions* solutions) {
  const std::unique_ptr<Controller> controller =
      MakeController(scenario, solutions);
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = measure_time;
  return RunController(scenario, options, *controller);
}

RunOutcome RunController(const Scenario& scenario,
                         const SimulationOptions& options,
                         const Controller& controller) {
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  RunOutcome outcome;
  outcome.record = Simulate(options, *reference, controller);
  CheckFinite(outcome.record);
  outcome.metrics = MeasureRun(scenario, outcome.record, controller.name());
  return outcome;
}

Metrics MeasureRun(const Scenario& scenario, const TrajectoryRecord& record,
                   std::string_view controller, const RecordContent& content) {
  Metrics metrics = ComputeMetrics(record, scenario.world, scenario.limits,
                                   scenario.cost, content);
  metrics.seed = scenario.seed;
  metrics.controller = std::string(controller);
  metrics.noise = std::string(ToString(scenario.noise));
  return metrics;
}

std::vector<std::string> WriteRunFiles(const Scenario& scenario,
                                       const RunOutcome& outcome,
                                       const std::string& out_folder) {
  const std::filesystem::path folder(out_folder);
  std::vector<std::string> files = {"trajectory.csv", "metrics.json"};
  WriteFileAtomically((folder / files[0]).string(),
                      FormatTrajectoryCsv(outcome.record));
  WriteFileAtomically((folder / files[1]).string(),
                      FormatMetricsJson(outcome.metrics));
  for (const ScenarioFile& file : RunScenarioFiles(scenario)) {
    WriteFileAtomically((folder / file.name).string(), file.bytes);
    files.push_back(file.name);
  }
  if (HasPlans(outcome.record)) {
    files.push_back("plan.csv");
    WriteFileAtomically((folder / files.back()).string(),
                        FormatPlanCsv(outcome.record));
  }
  return files;
}

}  // namespace safetrack
