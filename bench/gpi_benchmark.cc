// The GPI controller's speed and tracking quality, as Google Benchmark
// cases (run by hand, never by ctest):
//   ReportGridSolve        the report grid (assets/scenarios/pr3-report-grid
//                          .toml: 100 phases x 21 x 21 x 11 = 485,100 states,
//                          4 x 4 controls, threshold 1e-3, gamma 0.95) solved
//                          to convergence by GPI with the file's sweeps per
//                          iteration, and by value iteration
//   LargeGridIteration     one GPI iteration (a greedy backup and ten
//                          evaluation sweeps) on the default grid, 100 phases
//                          x 41 x 41 x 32 = 5,379,200 states, 6 x 11 controls
//   Quality*               tracking over seeds 1-20 with the noise on:
//                          position_error_mean (averaged over seeds),
//                          collisions (summed), seeds_with_collisions,
//                          min_clearance (worst), solve_us_mean (averaged),
//                          for the default grid and the report's grid and
//                          variant, with the look-ahead and the
//                          nearest-neighbour lookup
// Every case uses every core (the results are the same for any count).
// Scenario overrides may be given before the benchmark flags, as
//   gpi_benchmark --set gpi.evaluation_sweeps=3 --benchmark_filter=Quality
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bench/scenario_overrides.h"
#include "src/control/gpi/gpi_controller.h"
#include "src/control/gpi/gpi_solver.h"
#include "src/scenario/controllers.h"
#include "src/scenario/gpi_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"

namespace safetrack {
namespace {

Scenario GpiScenario(const std::string& file = "") {
  Scenario scenario = file.empty()
                          ? DefaultScenario()
                          : LoadScenario(std::string(SAFETRACK_SOURCE_DIR) +
                                         "/assets/scenarios/" + file);
  scenario.controller = ControllerKind::kGpi;
  ApplyBenchmarkOverrides(&scenario);
  return scenario;
}

void ReportSolve(const GpiProblem& problem, const GpiSolution& solution,
                 benchmark::State& state) {
  state.counters["states"] = static_cast<double>(problem.state_count());
  state.counters["controls"] = problem.control_count();
  state.counters["iterations"] = solution.iterations;
  state.counters["sweeps"] = solution.sweeps;
  state.counters["residual"] = solution.residual;
  state.counters["converged"] = solution.converged ? 1 : 0;
}

void SolveToConvergence(const Scenario& scenario, benchmark::State& state) {
  const GpiProblem problem = MakeScenarioGpiProblem(scenario);
  GpiSolution solution;
  for (auto _ : state) solution = SolveGpi(problem);
  ReportSolve(problem, solution, state);
}

void BM_GpiReportGridSolve(benchmark::State& state) {
  SolveToConvergence(GpiScenario("pr3-report-grid.toml"), state);
}
BENCHMARK(BM_GpiReportGridSolve)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_GpiReportGridValueIteration(benchmark::State& state) {
  Scenario scenario = GpiScenario("pr3-report-grid.toml");
  scenario.gpi.evaluation_sweeps = 1;
  SolveToConvergence(scenario, state);
}
BENCHMARK(BM_GpiReportGridValueIteration)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_GpiLargeGridIteration(benchmark::State& state) {
  Scenario scenario = GpiScenario();
  scenario.gpi.evaluation_sweeps = 11;  // the greedy backup + 10
  const GpiProblem problem = MakeScenarioGpiProblem(scenario);
  GpiSolveOptions options;
  options.max_iterations = 1;
  GpiSolution solution;
  for (auto _ : state) solution = SolveGpi(problem, options);
  ReportSolve(problem, solution, state);
}
BENCHMARK(BM_GpiLargeGridIteration)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Solves once (not timed), then runs seeds 1-20.
void ReportQuality(const Scenario& base, benchmark::State& state) {
  GpiProblem problem = MakeScenarioGpiProblem(base);
  const GpiSolution solution = SolveGpi(problem);
  const GpiController controller(std::move(problem), solution, base.limits,
                                 MakeCecController(base));
  const std::unique_ptr<Reference> reference =
      MakeReference(base.reference, base.dt_seconds);
  double error_sum = 0.0;
  double solve_us_sum = 0.0;
  double min_clearance = 1e9;
  int collisions = 0;
  int seeds_with_collisions = 0;
  int seeds = 0;
  for (auto _ : state) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      Scenario scenario = base;
      scenario.seed = seed;
      const TrajectoryRecord record =
          Simulate(MakeSimulationOptions(scenario), *reference, controller);
      const Metrics m = ComputeMetrics(record, scenario.world, scenario.limits,
                                       scenario.cost);
      error_sum += m.position_error_mean;
      solve_us_sum += m.solve_us_mean;
      min_clearance = std::min(min_clearance, m.min_clearance);
      collisions += m.collisions;
      if (m.collisions > 0) ++seeds_with_collisions;
      ++seeds;
    }
  }
  state.counters["position_error_mean"] = error_sum / seeds;
  state.counters["collisions"] = collisions;
  state.counters["seeds_with_collisions"] = seeds_with_collisions;
  state.counters["min_clearance"] = min_clearance;
  state.counters["solve_us_mean"] = solve_us_sum / seeds;
  state.counters["solve_s"] = solution.seconds;
}

void BM_GpiQualityDefault(benchmark::State& state) {
  ReportQuality(GpiScenario(), state);
}
BENCHMARK(BM_GpiQualityDefault)->Iterations(1)->Unit(benchmark::kSecond);

void BM_GpiQualityDefaultNearest(benchmark::State& state) {
  Scenario scenario = GpiScenario();
  scenario.gpi.lookup = GpiLookup::kNearest;
  ReportQuality(scenario, state);
}
BENCHMARK(BM_GpiQualityDefaultNearest)->Iterations(1)->Unit(benchmark::kSecond);

void BM_GpiQualityReportGrid(benchmark::State& state) {
  ReportQuality(GpiScenario("pr3-report-grid.toml"), state);
}
BENCHMARK(BM_GpiQualityReportGrid)->Iterations(1)->Unit(benchmark::kSecond);

void BM_GpiQualityReportGridNearest(benchmark::State& state) {
  Scenario scenario = GpiScenario("pr3-report-grid.toml");
  scenario.gpi.lookup = GpiLookup::kNearest;
  ReportQuality(scenario, state);
}
BENCHMARK(BM_GpiQualityReportGridNearest)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_GpiQualityReportHeadingVariant(benchmark::State& state) {
  Scenario scenario = GpiScenario("pr3-report-grid.toml");
  scenario.gpi.layers = GpiLayerKind::kHeading;
  ReportQuality(scenario, state);
}
BENCHMARK(BM_GpiQualityReportHeadingVariant)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_GpiQualityReportHeadingVariantNearest(benchmark::State& state) {
  Scenario scenario = GpiScenario("pr3-report-grid.toml");
  scenario.gpi.layers = GpiLayerKind::kHeading;
  scenario.gpi.lookup = GpiLookup::kNearest;
  ReportQuality(scenario, state);
}
BENCHMARK(BM_GpiQualityReportHeadingVariantNearest)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace safetrack

int main(int argc, char** argv) {
  return safetrack::RunBenchmarksWithOverrides(argc, argv);
}
