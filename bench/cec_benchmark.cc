// Per-step solve time of the CEC controller in the warm-started closed loop
// on the default scenario (noise on, seed 10), for horizons T = 5, 10, 20,
// 40. One benchmark iteration is one whole 240-step run; the reported time
// is the summed solve time of a run, and the counters are per step over all
// runs: median_us, p99_us, max_us (wall clock, as the simulator records
// it), cpu_median_us, cpu_p99_us, cpu_max_us (the thread's CPU time,
// CLOCK_THREAD_CPUTIME_ID, around the same call: on a shared machine the
// wall figures include time the thread spent preempted) and
// iterations_mean (solver iterations). The second argument picks the
// solver: 0 the normal-equation LM (the default), 1 ceres::TinySolver.
// Run pinned to one core for stable figures:
//   taskset -c 1 build/bench/cec_benchmark
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "src/scenario/controllers.h"
#include "src/scenario/scenario.h"
#include "src/sim/simulator.h"
#include "src/snapshot/snapshot_replay.h"

namespace safetrack {
namespace {

// numpy's default percentile (linear between order statistics).
double Percentile(const std::vector<double>& sorted, double percent) {
  const double position = percent / 100.0 * (sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(position);
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - below) * (sorted[above] - sorted[below]);
}

double ThreadCpuMicroseconds() {
  timespec now;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return now.tv_sec * 1e6 + now.tv_nsec * 1e-3;
}

// Forwards to a controller and records the thread CPU time of each Compute.
class CpuTimedController final : public Controller {
 public:
  explicit CpuTimedController(const Controller* inner) : inner_(inner) {}
  std::string_view name() const override { return inner_->name(); }
  std::unique_ptr<ControllerWorkspace> MakeWorkspace() const override {
    return inner_->MakeWorkspace();
  }
  void Compute(const ControlRequest& request, ControllerWorkspace* workspace,
               ControlDecision* decision) const override {
    const double start = ThreadCpuMicroseconds();
    inner_->Compute(request, workspace, decision);
    cpu_us_.push_back(ThreadCpuMicroseconds() - start);
  }
  std::vector<double>& cpu_us() const { return cpu_us_; }

 private:
  const Controller* inner_;
  mutable std::vector<double> cpu_us_;
};

void BM_CecClosedLoopStep(benchmark::State& state) {
  Scenario scenario = DefaultScenario();
  scenario.controller = ControllerKind::kCec;
  scenario.cec.horizon = static_cast<int>(state.range(0));
  scenario.cec.solver =
      state.range(1) == 1 ? CecSolver::kTinySolver : CecSolver::kNormalLm;
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const std::unique_ptr<Controller> inner = MakeController(scenario);
  const CpuTimedController controller(inner.get());
  const SimulationOptions options = MakeSimulationOptions(scenario);

  std::vector<double> solve_us;
  long iterations = 0;
  for (auto _ : state) {
    const TrajectoryRecord record = Simulate(options, *reference, controller);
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
  std::vector<double>& cpu_us = controller.cpu_us();
  std::sort(cpu_us.begin(), cpu_us.end());
  state.counters["cpu_median_us"] = Percentile(cpu_us, 50);
  state.counters["cpu_p99_us"] = Percentile(cpu_us, 99);
  state.counters["cpu_max_us"] = cpu_us.back();
  state.counters["iterations_mean"] =
      static_cast<double>(iterations) / solve_us.size();
  state.counters["steps"] = static_cast<double>(solve_us.size());
}
BENCHMARK(BM_CecClosedLoopStep)
    ->ArgNames({"T", "tiny"})
    ->ArgsProduct({{5, 10, 20, 40}, {0, 1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// `snapshot replay` of a 240-step CEC run (T = 10, the default scenario)
// against that run's own solve time: each iteration simulates the run, sums
// its recorded solve times, then replays the record (plans restored, every
// step's control and next state compared). The reported time is the
// replay's wall time; solve_ms, replay_ms and replay_over_solve are the
// medians over the iterations (replay_over_solve pairs each replay with
// its own run, so a drift in the machine's speed cancels).
void BM_SnapshotReplay240(benchmark::State& state) {
  Scenario scenario = DefaultScenario();
  scenario.controller = ControllerKind::kCec;
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const std::unique_ptr<Controller> controller = MakeController(scenario);
  const SimulationOptions options = MakeSimulationOptions(scenario);
  std::vector<double> solve_ms, replay_ms, ratios;
  for (auto _ : state) {
    const TrajectoryRecord record = Simulate(options, *reference, *controller);
    double run_us = 0.0;
    for (const TrajectorySample& sample : record.samples) {
      if (sample.has_control) run_us += sample.solve_us;
    }
    const auto start = std::chrono::steady_clock::now();
    const ReplayResult result =
        ReplayRecord(scenario, record, ReplayTolerances());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    if (!result.matched || !result.restored_plans) {
      state.SkipWithError("the replay of the run's own record did not match");
      return;
    }
    state.SetIterationTime(seconds);
    solve_ms.push_back(run_us * 1e-3);
    replay_ms.push_back(seconds * 1e3);
    ratios.push_back(seconds * 1e6 / run_us);
  }
  for (std::vector<double>* v : {&solve_ms, &replay_ms, &ratios}) {
    std::sort(v->begin(), v->end());
  }
  state.counters["solve_ms"] = Percentile(solve_ms, 50);
  state.counters["replay_ms"] = Percentile(replay_ms, 50);
  state.counters["replay_over_solve"] = Percentile(ratios, 50);
}
BENCHMARK(BM_SnapshotReplay240)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace safetrack

BENCHMARK_MAIN();
