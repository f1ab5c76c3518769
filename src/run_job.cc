#include "run_job.h"

#include <filesystem>
#include <memory>

#include "controllers.h"
#include "files.h"
#include "simulator.h"

namespace safetrack {

RunOutcome RunScenario(const Scenario& scenario, bool measure_time) {
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const std::unique_ptr<Controller> controller = MakeController(scenario);
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = measure_time;
  RunOutcome outcome;
  outcome.record = Simulate(options, *reference, *controller);
  outcome.metrics =
      ComputeMetrics(outcome.record, scenario.world, scenario.cost);
  outcome.metrics.seed = scenario.seed;
  outcome.metrics.controller = std::string(controller->name());
  outcome.metrics.noise = std::string(ToString(scenario.noise));
  return outcome;
}

RunOutcome RunScenarioToFolder(const Scenario& scenario, bool measure_time,
                               const std::string& out_folder) {
  RunOutcome outcome = RunScenario(scenario, measure_time);
  const std::filesystem::path folder(out_folder);
  WriteFileAtomically((folder / "trajectory.csv").string(),
                      FormatTrajectoryCsv(outcome.record));
  WriteFileAtomically((folder / "scenario.toml").string(),
                      FormatScenarioToml(scenario));
  WriteFileAtomically((folder / "metrics.json").string(),
                      FormatMetricsJson(outcome.metrics));
  return outcome;
}

}  // namespace safetrack
