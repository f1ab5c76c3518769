// From a scenario to a GPI policy and controller: builds the problem the
// scenario describes, and gets its solution from gpi.policy if that names a
// file, else from the cache under out/gpi/ if a valid one is there, else by
// solving it (progress on stderr) and writing the cache.
#ifndef SAFETRACK_SRC_SCENARIO_GPI_JOB_H_
#define SAFETRACK_SRC_SCENARIO_GPI_JOB_H_

#include <memory>
#include <ostream>
#include <string>

#include "src/control/gpi/gpi_problem.h"
#include "src/control/gpi/gpi_solver.h"
#include "src/scenario/scenario.h"
#include "src/sim/controller.h"

namespace safetrack {

// The problem of the scenario's [gpi] section, reference, free space,
// limits, dt and noise (sigma is zero with the noise off). Throws
// InputError for invalid options.
GpiProblem MakeScenarioGpiProblem(const Scenario& scenario);

// Where the cache keeps a problem's policy: out/gpi/<name>-<hash>.policy.
std::string GpiCachePath(const Scenario& scenario, const GpiProblem& problem);

// Solves and writes the policy file to `path` (the cache path if empty).
struct GpiSolveReport {
  GpiSolution solution;
  std::string path;
};
GpiSolveReport SolveGpiToFile(const Scenario& scenario,
                              const GpiProblem& problem,
                              const std::string& path, std::ostream* progress);

// The solution as described above; `progress` gets a line when it solves.
GpiSolution ObtainGpiSolution(const Scenario& scenario,
                              const GpiProblem& problem,
                              std::ostream* progress);

// The GPI controller; `fallback` (may be null) takes the steps whose error
// is off the grid (GpiController).
std::unique_ptr<Controller> MakeGpiController(
    const Scenario& scenario, std::unique_ptr<Controller> fallback);

// A short aligned summary of a solve for the terminal.
std::string FormatGpiSolveSummary(const GpiProblem& problem,
                                  const GpiSolution& solution);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SCENARIO_GPI_JOB_H_
