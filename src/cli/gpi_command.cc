#include <iostream>

#include "src/cli/commands.h"
#include "src/scenario/gpi_job.h"

namespace safetrack {

int RunGpiCommand(const GpiFlags& flags) {
  const Scenario scenario = flags.scenario.Resolve();
  const GpiProblem problem = MakeScenarioGpiProblem(scenario);
  const GpiSolveReport report = SolveGpiToFile(
      scenario, problem, flags.out, flags.quiet ? nullptr : &std::cerr);
  if (!flags.quiet) {
    std::cout << "safetrack gpi: scenario " << scenario.name << " -> "
              << report.path << "\n"
              << FormatGpiSolveSummary(problem, report.solution);
  }
  return 0;
}

}  // namespace safetrack
