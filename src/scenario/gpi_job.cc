#include "src/scenario/gpi_job.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "src/base/input_error.h"
#include "src/control/gpi/gpi_controller.h"
#include "src/control/gpi/gpi_policy_file.h"

namespace safetrack {

std::string GpiCachePath(const Scenario& scenario, const GpiProblem& problem) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(ProblemHash(problem)));
  return "out/gpi/" + scenario.name + "-" + hash + ".policy";
}

GpiSolveReport SolveGpiToFile(const Scenario& scenario,
                              const GpiProblem& problem,
                              const std::string& path, std::ostream* progress) {
  GpiSolveReport report;
  report.path = path.empty() ? GpiCachePath(scenario, problem) : path;
  GpiSolveOptions options;
  options.progress = progress;
  report.solution = SolveGpi(problem, options);
  WriteGpiPolicy(report.path, problem, report.solution);
  return report;
}

GpiSolution ObtainGpiSolution(const Scenario& scenario,
                              const GpiProblem& problem,
                              std::ostream* progress) {
  if (!scenario.gpi.policy_path.empty()) {
    return ReadGpiPolicy(scenario.gpi.policy_path, problem);
  }
  const std::string cache = GpiCachePath(scenario, problem);
  std::error_code error;
  if (std::filesystem::is_regular_file(cache, error)) {
    try {
      return ReadGpiPolicy(cache, problem);
    } catch (const InputError& refused) {
      if (progress != nullptr) {
        *progress << "safetrack: ignoring the cached policy: " << refused.what()
                  << "\n";
      }
    }
  }
  if (progress != nullptr) {
    *progress << "safetrack: solving the GPI policy (" << problem.state_count()
              << " states, " << problem.control_count()
              << " controls); it will be cached as " << cache << "\n";
  }
  return SolveGpiToFile(scenario, problem, cache, progress).solution;
}

std::unique_ptr<Controller> MakeGpiController(
    const Scenario& scenario, std::unique_ptr<Controller> fallback,
    GpiSolutions* solutions) {
  GpiProblem problem = MakeScenarioGpiProblem(scenario);
  GpiSolutions own(&std::cerr);
  const std::shared_ptr<const GpiSolution> solution =
      (solutions != nullptr ? *solutions : own).For(scenario, problem);
  return std::make_unique<GpiController>(std::move(problem), *solution,
                                         scenario.limits, std::move(fallback));
}

std::shared_ptr<const GpiSolution> GpiSolutions::For(
    const Scenario& scenario, const GpiProblem& problem) {
  std::shared_ptr<const GpiSolution>& solution = by_hash_[ProblemHash(problem)];
  if (solution != nullptr) return solution;
  if (file_cache_ || !scenario.gpi.policy_path.empty()) {
    solution = std::make_shared<const GpiSolution>(
        ObtainGpiSolution(scenario, problem, progress_));
  } else {
    GpiSolveOptions options;
    options.progress = progress_;
    solution = std::make_shared<const GpiSolution>(SolveGpi(problem, options));
  }
  return solution;
}

std::string FormatGpiSolveSummary(const GpiProblem& problem,
                                  const GpiSolution& solution) {
  char text[600];
  std::snprintf(
      text, sizeof text,
      "  layers                   %d (%s)\n"
      "  grid                     %d x %d x %d per layer, %zu states\n"
      "  controls                 %zu x %zu\n"
      "  iterations               %d (%d sweeps, %d per iteration)\n"
      "  residual                 %.6g (threshold %.6g, %s)\n"
      "  solve                    %.3f s\n",
      problem.layer_count(), std::string(ToString(problem.kind)).c_str(),
      problem.x_axis.size(), problem.y_axis.size(), problem.heading_axis.size(),
      problem.state_count(), problem.v_values.size(), problem.w_values.size(),
      solution.iterations, solution.sweeps, problem.evaluation_sweeps,
      solution.residual, problem.threshold,
      solution.converged ? "converged" : "not converged", solution.seconds);
  return text;
}

}  // namespace safetrack
