// From a scenario to a GPI policy and controller: builds the problem the
// scenario describes, and gets its solution from gpi.policy if that names a
// file, else from the cache under out/gpi/ if a valid one is there, else by
// solving it (progress on stderr) and writing the cache.
#ifndef SAFETRACK_SRC_SCENARIO_GPI_JOB_H_
#define SAFETRACK_SRC_SCENARIO_GPI_JOB_H_

#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "src/control/gpi/gpi_problem.h"
#include "src/control/gpi/gpi_solver.h"
#include "src/scenario/scenario.h"
#include "src/sim/controller.h"

namespace safetrack {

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

// Solutions for many scenarios, each distinct problem obtained once
// (ObtainGpiSolution): runs, sweep cases and report figures that share a
// problem share its solution.
class GpiSolutions {
 public:
  // `progress` (may be null) gets a line for each solve. Without
  // `file_cache` the cache under out/gpi/ is neither read nor written
  // (policies are solved in memory; gpi.policy files are still read).
  explicit GpiSolutions(std::ostream* progress, bool file_cache = true)
      : progress_(progress), file_cache_(file_cache) {}
  std::shared_ptr<const GpiSolution> For(const Scenario& scenario,
                                         const GpiProblem& problem);
  std::shared_ptr<const GpiSolution> For(const Scenario& scenario) {
    return For(scenario, MakeScenarioGpiProblem(scenario));
  }

 private:
  std::ostream* progress_;
  bool file_cache_;
  std::map<std::uint64_t, std::shared_ptr<const GpiSolution>> by_hash_;
};

// The GPI controller; `fallback` (may be null) takes the steps whose error
// is off the grid (GpiController). The solution comes from `solutions` when
// given, else from ObtainGpiSolution (progress on stderr).
std::unique_ptr<Controller> MakeGpiController(
    const Scenario& scenario, std::unique_ptr<Controller> fallback,
    GpiSolutions* solutions = nullptr);

// A short aligned summary of a solve for the terminal.
std::string FormatGpiSolveSummary(const GpiProblem& problem,
                                  const GpiSolution& solution);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SCENARIO_GPI_JOB_H_
