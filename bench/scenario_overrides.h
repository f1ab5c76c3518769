// A `main` for benchmark binaries that accept scenario overrides:
//   build/bench/cec_quality_benchmark --set cec.horizon=20
//   --benchmark_filter=...
// The --set assignments are taken out of argv before Google Benchmark reads
// it and applied by ApplyBenchmarkOverrides.
#ifndef SAFETRACK_BENCH_SCENARIO_OVERRIDES_H_
#define SAFETRACK_BENCH_SCENARIO_OVERRIDES_H_

#include <benchmark/benchmark.h>

#include <cstring>
#include <string>
#include <vector>

#include "src/scenario/scenario.h"

namespace safetrack {

inline std::vector<std::string>& BenchmarkOverrides() {
  static std::vector<std::string> overrides;
  return overrides;
}

inline void ApplyBenchmarkOverrides(Scenario* scenario) {
  for (const std::string& assignment : BenchmarkOverrides()) {
    ApplyOverride(assignment, scenario);
  }
}

inline int RunBenchmarksWithOverrides(int argc, char** argv) {
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--set") == 0 && i + 1 < argc) {
      BenchmarkOverrides().push_back(argv[++i]);
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_count = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_count, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_count, rest.data())) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace safetrack

#endif  // SAFETRACK_BENCH_SCENARIO_OVERRIDES_H_
