// One closed-loop run from a resolved scenario to a run folder:
// trajectory.csv, metrics.json and the resolved scenario.toml, each written
// complete-or-absent.
#ifndef SAFETRACK_SRC_RUN_RUN_JOB_H_
#define SAFETRACK_SRC_RUN_RUN_JOB_H_

#include <string>
#include <string_view>
#include <vector>

#include "src/scenario/gpi_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/controller.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct RunOutcome {
  TrajectoryRecord record;
  Metrics metrics;
};

// Simulates the scenario; with measure_time false the output carries no
// timing and is byte-identical for the same scenario. A GPI controller takes
// its solution from `solutions` when given (MakeController).
RunOutcome RunScenario(const Scenario& scenario, bool measure_time,
                       GpiSolutions* solutions = nullptr);

// Simulates `controller` (one the caller built: a user's own, a GPI policy
// solved in memory) under `options` (MakeSimulationOptions(scenario),
// perhaps changed) and measures the run as RunScenario does, with the
// controller's name in the metrics. Throws InputError if the run leaves
// the finite numbers.
RunOutcome RunController(const Scenario& scenario,
                         const SimulationOptions& options,
                         const Controller& controller);

// A record's metrics as a run of `scenario` reports them: ComputeMetrics
// with its world, limits and cost and what the record holds, and its seed,
// noise stream and the controller's name (a record from elsewhere names
// its source).
Metrics MeasureRun(const Scenario& scenario, const TrajectoryRecord& record,
                   std::string_view controller,
                   const RecordContent& content = {});

// Writes the run's files into out_folder (created if missing):
// trajectory.csv, metrics.json, RunScenarioFiles, and plan.csv when the
// controller planned. Returns their names.
std::vector<std::string> WriteRunFiles(const Scenario& scenario,
                                       const RunOutcome& outcome,
                                       const std::string& out_folder);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_RUN_RUN_JOB_H_
