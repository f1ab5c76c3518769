#include <iostream>

#include "src/cli/commands.h"
#include "src/scenario/gpi_job.h"

namespace safetrack {

CLI::App* AddGpiCommand(CLI::App* app, GpiFlags* flags) {
  CLI::App* gpi = app->add_subcommand(
      "gpi",
      "Solve the GPI controller's value and policy tables for a scenario and "
      "write the policy file");
  flags->scenario.AddTo(gpi);
  gpi->add_option("--out", flags->out,
                  "Policy file (default: the cache out/gpi/<scenario>-<hash>"
                  ".policy that `run --controller gpi` reads)");
  gpi->add_flag("-q,--quiet", flags->quiet,
                "Print nothing on success (no progress either)");
  return gpi;
}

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
