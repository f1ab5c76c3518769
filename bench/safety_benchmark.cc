// Safety from every start: the default scenario driven by a controller from
// many collision-free starts, reported as counters (each case runs once).
//
//   BM_SafetyRandomStarts/<controller>/<noise>   1,000 starts uniform over
//       the free space with a uniform heading (RandomFreeStarts, seed 1),
//       100 steps each (the noise seed is the start's index + 1):
//     collision_steps, runs_with_collisions   rows inside an obstacle or
//                                              outside the arena
//     deepest_m            the deepest penetration over all runs (0 if none)
//     far_collisions       colliding runs whose start was more than 0.15 m
//                          from every obstacle and wall
//     unreached_80         runs that never came within 0.2 m of the
//                          reference in the first 80 steps
//     reach_median, reach_max   the first step within 0.2 m
//     interventions_per_run     the safety filter's changes, averaged
//     tracking_error_after      mean position error after reaching, over
//                               the reached runs
//   BM_SafetyCraftedStarts/<controller>   the hand-made starts of
//       CraftedStarts() with the noise off: the same counters.
//   BM_SafetyFineStep   CEC with time.dt = 0.1 (1,200 steps; the horizon,
//       margin growth and look-ahead scaled to the step as a scenario that
//       sets time.dt gets them) and the noise on, seeds 1-20:
//       collision_steps_per_1000, deepest_m. (GPI's phase layers would
//       number 500 at this step.)
//
// Scenario overrides may be given before the benchmark flags, as
//   safety_benchmark --set safety.decay=0.3 --benchmark_filter=Crafted
// the number of random starts with SAFETRACK_SAFETY_STARTS=N and their
// seed (1 by default; others check settings on starts they were not chosen
// on) with SAFETRACK_SAFETY_START_SEED=S.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench/scenario_overrides.h"
#include "src/model/random_starts.h"
#include "src/model/reference.h"
#include "src/scenario/controllers.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"

namespace safetrack {
namespace {

constexpr double kReachedM = 0.2;
constexpr double kNearM = 0.15;

int StartCount() {
  const char* text = std::getenv("SAFETRACK_SAFETY_STARTS");
  if (text == nullptr) return 1000;
  const int count = std::atoi(text);
  if (count < 1) {
    std::fprintf(stderr, "SAFETRACK_SAFETY_STARTS: expected a count >= 1\n");
    std::exit(2);
  }
  return count;
}

std::uint64_t StartSeed() {
  const char* text = std::getenv("SAFETRACK_SAFETY_START_SEED");
  if (text == nullptr) return 1;
  const long long seed = std::atoll(text);
  if (seed < 1) {
    std::fprintf(stderr, "SAFETRACK_SAFETY_START_SEED: expected a seed >= 1\n");
    std::exit(2);
  }
  return static_cast<std::uint64_t>(seed);
}

struct StartRun {
  Pose start;
  std::uint64_t seed = 1;
};

struct RunSummary {
  int collision_steps = 0;
  double min_clearance = 0.0;
  double start_clearance = 0.0;
  int reach_step = -1;  // first step within kReachedM, -1 if never
  double error_after = 0.0;
  int interventions = 0;
  int steps = 0;
};

RunSummary Summarize(const Scenario& scenario, const TrajectoryRecord& record,
                     const Pose& start) {
  const Metrics m =
      ComputeMetrics(record, scenario.world, scenario.limits, scenario.cost);
  RunSummary s;
  s.collision_steps = m.collisions;
  s.min_clearance = m.min_clearance;
  s.start_clearance = scenario.world.Clearance(start.x, start.y);
  s.interventions = m.safety_interventions;
  s.steps = m.steps;
  double after = 0.0;
  int after_rows = 0;
  for (const TrajectorySample& sample : record.samples) {
    const double error = PositionError(sample);
    if (s.reach_step < 0 && error < kReachedM) s.reach_step = sample.step;
    if (s.reach_step >= 0) {
      after += error;
      ++after_rows;
    }
  }
  if (after_rows > 0) s.error_after = after / after_rows;
  return s;
}

// Runs every start on two threads (controllers are const; the simulator
// owns each run's state), results in start order.
std::vector<RunSummary> RunStarts(const Scenario& scenario,
                                  const std::vector<StartRun>& runs) {
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const std::unique_ptr<Controller> controller = MakeController(scenario);
  const SimulationOptions base = MakeSimulationOptions(scenario);
  std::vector<RunSummary> out(runs.size());
  auto work = [&](std::size_t first, std::size_t stride) {
    for (std::size_t i = first; i < runs.size(); i += stride) {
      SimulationOptions options = base;
      options.measure_time = false;
      options.start = runs[i].start;
      options.seed = runs[i].seed;
      out[i] = Summarize(scenario, Simulate(options, *reference, *controller),
                         runs[i].start);
    }
  };
  std::thread helper(work, 1, 2);
  work(0, 2);
  helper.join();
  return out;
}

// With SAFETRACK_SAFETY_VERBOSE set, one line per run that collided or did
// not reach the reference.
void PrintProblems(const std::vector<StartRun>& starts,
                   const std::vector<RunSummary>& runs) {
  if (std::getenv("SAFETRACK_SAFETY_VERBOSE") == nullptr) return;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSummary& r = runs[i];
    if (r.collision_steps == 0 && r.reach_step >= 0 && r.reach_step <= 80) {
      continue;
    }
    std::fprintf(
        stderr,
        "  start [%.17g, %.17g, %.17g] seed %llu: %d collision "
        "steps, min clearance %.4f m, reached at %d, start clearance %.3f m\n",
        starts[i].start.x, starts[i].start.y, starts[i].start.theta_radians,
        static_cast<unsigned long long>(starts[i].seed), r.collision_steps,
        r.min_clearance, r.reach_step, r.start_clearance);
  }
}

void Report(const std::vector<RunSummary>& runs, benchmark::State& state) {
  int collision_steps = 0, runs_with_collisions = 0, far_collisions = 0;
  int unreached = 0, interventions = 0, reached = 0;
  double deepest = 0.0, error_after = 0.0;
  std::vector<int> reach;
  for (const RunSummary& r : runs) {
    collision_steps += r.collision_steps;
    if (r.collision_steps > 0) {
      ++runs_with_collisions;
      if (r.start_clearance > kNearM) ++far_collisions;
    }
    deepest = std::max(deepest, -r.min_clearance);
    interventions += r.interventions;
    if (r.reach_step < 0 || r.reach_step > 80) ++unreached;
    if (r.reach_step >= 0) {
      reach.push_back(r.reach_step);
      error_after += r.error_after;
      ++reached;
    }
  }
  std::sort(reach.begin(), reach.end());
  state.counters["runs"] = static_cast<double>(runs.size());
  state.counters["collision_steps"] = collision_steps;
  state.counters["runs_with_collisions"] = runs_with_collisions;
  state.counters["far_collisions"] = far_collisions;
  state.counters["deepest_m"] = deepest;
  state.counters["unreached_80"] = unreached;
  state.counters["reach_median"] =
      reach.empty() ? NAN : reach[(reach.size() - 1) / 2];
  state.counters["reach_max"] = reach.empty() ? NAN : reach.back();
  state.counters["interventions_per_run"] =
      static_cast<double>(interventions) / runs.size();
  state.counters["tracking_error_after"] =
      reached > 0 ? error_after / reached : NAN;
}

// `dt` as a --set value ("" keeps the default's): through the scenario's
// own path, so the CEC's step-counted defaults follow it.
Scenario BaseScenario(ControllerKind controller, bool noise, int steps,
                      const std::string& dt = "") {
  Scenario scenario = DefaultScenario();
  scenario.controller = controller;
  if (!noise) scenario.noise = NoiseKind::kOff;
  if (!dt.empty()) ApplyOverride("time.dt=" + dt, &scenario);
  SetSteps(steps, &scenario);
  ApplyBenchmarkOverrides(&scenario);
  return scenario;
}

ControllerKind KindOf(int index) {
  return index == 0 ? ControllerKind::kCec : ControllerKind::kGpi;
}

void BM_SafetyRandomStarts(benchmark::State& state) {
  const Scenario scenario =
      BaseScenario(KindOf(state.range(0)), state.range(1) != 0, 100);
  std::vector<StartRun> runs;
  const std::vector<Pose> starts =
      RandomFreeStarts(scenario.world, StartCount(), StartSeed());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    runs.push_back({starts[i], i + 1});
  }
  std::vector<RunSummary> summaries;
  for (auto _ : state) summaries = RunStarts(scenario, runs);
  PrintProblems(runs, summaries);
  Report(summaries, state);
}
BENCHMARK(BM_SafetyRandomStarts)
    ->ArgNames({"gpi", "noise"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// The starts of the issue that asked for the filter, the report's rows 13
// and 14, a wall 5 cm ahead, and the reference straight behind an obstacle.
std::vector<Pose> CraftedStarts(const Scenario& scenario) {
  std::vector<Pose> starts = {
      {-2.81, -2.88, -1.17},   // a corner, facing the bottom wall
      {-2.5, -1.74, 0.32},     // 6 cm from the obstacle at (-2, -2)
      {-2.0, -2.5, M_PI / 2},  // row 13: its edge, facing its centre
      {3.0, -3.0, M_PI / 2},   // row 14: the corner itself
      {2.95, 0.0, 0.0},        // facing the right wall at 5 cm
      {-2.95, 2.95, 2.5},      // facing out of the top-left corner
  };
  // Behind each obstacle, seen from the reference's first point, facing it.
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const Pose r = reference->At(0);
  for (const CircleObstacle& o : scenario.world.obstacles) {
    const double dx = o.center_x - r.x, dy = o.center_y - r.y;
    const double d = std::hypot(dx, dy);
    const double gap = o.radius + 0.3;
    const Pose start{o.center_x + gap * dx / d, o.center_y + gap * dy / d,
                     std::atan2(-dy, -dx)};
    if (scenario.world.Clearance(start.x, start.y) >= 0)
      starts.push_back(start);
  }
  return starts;
}

void BM_SafetyCraftedStarts(benchmark::State& state) {
  const Scenario scenario = BaseScenario(KindOf(state.range(0)), false, 100);
  std::vector<StartRun> runs;
  for (const Pose& start : CraftedStarts(scenario)) runs.push_back({start, 1});
  std::vector<RunSummary> summaries;
  for (auto _ : state) summaries = RunStarts(scenario, runs);
  Report(summaries, state);
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    std::fprintf(stderr,
                 "%s start %zu (%.3f, %.3f, %.3f): collisions %d, min "
                 "clearance %.4f m, reached at %d, interventions %d\n",
                 std::string(ToString(KindOf(state.range(0)))).c_str(), i,
                 runs[i].start.x, runs[i].start.y, runs[i].start.theta_radians,
                 summaries[i].collision_steps, summaries[i].min_clearance,
                 summaries[i].reach_step, summaries[i].interventions);
  }
}
BENCHMARK(BM_SafetyCraftedStarts)
    ->ArgName("gpi")
    ->DenseRange(0, 1)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_SafetyFineStep(benchmark::State& state) {
  const Scenario scenario =
      BaseScenario(ControllerKind::kCec, true, 1200, "0.1");
  std::vector<StartRun> runs;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    runs.push_back({scenario.start, seed});
  }
  std::vector<RunSummary> summaries;
  for (auto _ : state) summaries = RunStarts(scenario, runs);
  int collision_steps = 0, steps = 0;
  double deepest = 0.0, error = 0.0;
  for (const RunSummary& r : summaries) {
    collision_steps += r.collision_steps;
    steps += r.steps;
    deepest = std::max(deepest, -r.min_clearance);
    error += r.error_after;
  }
  state.counters["collision_steps_per_1000"] = 1000.0 * collision_steps / steps;
  state.counters["deepest_m"] = deepest;
  state.counters["tracking_error_after"] = error / summaries.size();
}
BENCHMARK(BM_SafetyFineStep)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace safetrack

int main(int argc, char** argv) {
  return safetrack::RunBenchmarksWithOverrides(argc, argv);
}
