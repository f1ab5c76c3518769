// Per-step solve time of the CEC controller in the warm-started closed loop
// on the default scenario (noise on, seed 10), for horizons T = 5, 10, 20,
// 40. One benchmark iteration is one whole 240-step run; the reported time
// is the summed solve time of a run, and the counters are per step over all
// runs: median_us, p99_us, max_us and iterations_mean (Ceres iterations).
// Run pinned to one core for stable figures:
//   taskset -c 1 build/bench/cec_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "controllers.h"
#include "scenario.h"
#include "simulator.h"

namespace safetrack {
namespace {

// numpy's default percentile (linear between order statistics).
double Percentile(const std::vector<double>& sorted, double percent) {
  const double position = percent / 100.0 * (sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(position);
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - below) * (sorted[above] - sorted[below]);
}

void BM_CecClosedLoopStep(benchmark::State& state) {
  Scenario scenario = DefaultScenario();
  scenario.controller = "cec";
  scenario.cec.horizon = static_cast<int>(state.range(0));
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const std::unique_ptr<Controller> controller = MakeController(scenario);
  const SimulationOptions options = MakeSimulationOptions(scenario);

  std::vector<double> solve_us;
  long iterations = 0;
  for (auto _ : state) {
    const TrajectoryRecord record = Simulate(options, *reference, *controller);
    double run_us = 0.0;
    for (const TrajectorySample& sample : record.samples) {
      if (!sample.has_control) continue;
      solve_us.push_back(sample.solve_us);
      run_us += sample.solve_us;
      iterations += sample.iterations;
    }
    state.SetIterationTime(run_us * 1e-6);
  }
  std::sort(solve_us.begin(), solve_us.end());
  state.counters["median_us"] = Percentile(solve_us, 50);
  state.counters["p99_us"] = Percentile(solve_us, 99);
  state.counters["max_us"] = solve_us.back();
  state.counters["iterations_mean"] =
      static_cast<double>(iterations) / solve_us.size();
  state.counters["steps"] = static_cast<double>(solve_us.size());
}
BENCHMARK(BM_CecClosedLoopStep)
    ->ArgName("T")
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace safetrack

BENCHMARK_MAIN();
