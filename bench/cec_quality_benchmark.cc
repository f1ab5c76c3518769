// Tracking quality of the CEC controller on the default scenario over seeds
// 1-20, reported as counters (each case runs once):
//   NoiseOn       position_error_mean (averaged over seeds), collisions
//                 (summed), seeds_with_collisions, min_clearance (worst),
//                 starter_error_wrapped (averaged)
//   ReportConfig  the same with the project report's first configuration
//                 (gamma 0.9, T 3, Q 100, q 50, R 8)
//   NoiseOff      position_error_mean of the single noise-free run
// Scenario overrides may be given before the benchmark flags, as
//   cec_quality_benchmark --set cec.horizon=12 --set cec.q=10
// and other seeds than 1-20 (to check settings on seeds they were not tuned
// on) with SAFETRACK_QUALITY_SEEDS=FIRST-LAST in the environment.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "bench/scenario_overrides.h"
#include "src/run/run_job.h"
#include "src/scenario/scenario.h"

namespace safetrack {
namespace {

Scenario CecScenario() {
  Scenario scenario = DefaultScenario();
  scenario.controller = ControllerKind::kCec;
  ApplyBenchmarkOverrides(&scenario);
  return scenario;
}

// The seeds to average over: 1-20, or SAFETRACK_QUALITY_SEEDS=FIRST-LAST.
std::pair<std::uint64_t, std::uint64_t> SeedRange() {
  const char* text = std::getenv("SAFETRACK_QUALITY_SEEDS");
  unsigned long long first = 1, last = 20;
  if (text != nullptr &&
      (std::sscanf(text, "%llu-%llu", &first, &last) != 2 || first > last)) {
    std::fprintf(stderr, "SAFETRACK_QUALITY_SEEDS: expected FIRST-LAST\n");
    std::exit(2);
  }
  return {first, last};
}

void ReportOverSeeds(const Scenario& base, benchmark::State& state) {
  double error_sum = 0.0;
  double starter_sum = 0.0;
  double min_clearance = 1e9;
  int collisions = 0;
  int seeds_with_collisions = 0;
  int seeds = 0;
  for (auto _ : state) {
    const auto [first_seed, last_seed] = SeedRange();
    for (std::uint64_t seed = first_seed; seed <= last_seed; ++seed) {
      Scenario scenario = base;
      scenario.seed = seed;
      const Metrics m = RunScenario(scenario, false).metrics;
      error_sum += m.position_error_mean;
      starter_sum += m.starter_error_wrapped;
      min_clearance = std::min(min_clearance, m.min_clearance);
      collisions += m.collisions;
      if (m.collisions > 0) ++seeds_with_collisions;
      ++seeds;
    }
  }
  state.counters["position_error_mean"] = error_sum / seeds;
  state.counters["starter_error_wrapped"] = starter_sum / seeds;
  state.counters["collisions"] = collisions;
  state.counters["seeds_with_collisions"] = seeds_with_collisions;
  state.counters["min_clearance"] = min_clearance;
}

void BM_CecQualityNoiseOn(benchmark::State& state) {
  ReportOverSeeds(CecScenario(), state);
}
BENCHMARK(BM_CecQualityNoiseOn)->Iterations(1)->Unit(benchmark::kSecond);

void BM_CecQualityReportConfig(benchmark::State& state) {
  Scenario scenario = CecScenario();
  for (const char* assignment :
       {"cec.gamma=0.9", "cec.horizon=3", "cec.Q=100", "cec.q=50", "cec.R=8"}) {
    ApplyOverride(assignment, &scenario);
  }
  ReportOverSeeds(scenario, state);
}
BENCHMARK(BM_CecQualityReportConfig)->Iterations(1)->Unit(benchmark::kSecond);

void BM_CecQualityNoiseOff(benchmark::State& state) {
  Scenario scenario = CecScenario();
  scenario.noise = NoiseKind::kOff;
  Metrics metrics;
  for (auto _ : state) metrics = RunScenario(scenario, false).metrics;
  state.counters["position_error_mean"] = metrics.position_error_mean;
  state.counters["starter_error_wrapped"] = metrics.starter_error_wrapped;
  state.counters["collisions"] = metrics.collisions;
  state.counters["min_clearance"] = metrics.min_clearance;
}
BENCHMARK(BM_CecQualityNoiseOff)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace safetrack

int main(int argc, char** argv) {
  return safetrack::RunBenchmarksWithOverrides(argc, argv);
}
