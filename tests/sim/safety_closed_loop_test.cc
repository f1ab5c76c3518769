// Safe from every start: the default scenario's controllers, with the noise
// off, from hand-made starts next to walls and obstacles and from random
// collision-free starts, never collide and reach the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "src/control/gpi/gpi_controller.h"
#include "src/control/gpi/gpi_solver.h"
#include "src/model/random_starts.h"
#include "src/model/reference.h"
#include "src/run/run_job.h"
#include "src/scenario/controllers.h"
#include "src/scenario/gpi_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"

namespace safetrack {
namespace {

constexpr int kSteps = 100;
constexpr int kReachWithinSteps = 80;
constexpr double kReachedM = 0.2;

Scenario NoiseFree(ControllerKind controller) {
  Scenario scenario = DefaultScenario();
  scenario.controller = controller;
  scenario.noise = NoiseKind::kOff;
  SetSteps(kSteps, &scenario);
  return scenario;
}

// The crafted starts: a corner facing the bottom wall, 6 cm from an
// obstacle, the report's row 13 (at the obstacle's edge, facing its
// centre), the report's row 14 (the corner itself), a wall 5 cm ahead, and
// the reference's first point straight behind each obstacle.
std::vector<Pose> CraftedStarts(const Scenario& scenario) {
  std::vector<Pose> starts = {{-2.81, -2.88, -1.17},  {-2.5, -1.74, 0.32},
                              {-2.0, -2.5, M_PI / 2}, {3.0, -3.0, M_PI / 2},
                              {2.95, 0.0, 0.0},       {-2.95, 2.95, 2.5}};
  const Pose r = MakeReference(scenario.reference, scenario.dt_seconds)->At(0);
  for (const CircleObstacle& o : scenario.world.obstacles) {
    const double dx = o.center_x - r.x, dy = o.center_y - r.y;
    const double d = std::hypot(dx, dy);
    starts.push_back({o.center_x + (o.radius + 0.3) * dx / d,
                      o.center_y + (o.radius + 0.3) * dy / d,
                      std::atan2(-dy, -dx)});
  }
  return starts;
}

struct Outcome {
  int collisions = 0;
  double min_clearance = 0.0;
  int reach_step = -1;
  double error_final = 0.0;  // mean position error from step 80 on
};

Outcome RunFrom(const Scenario& scenario, const Controller& controller,
                const Pose& start) {
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = false;
  options.start = start;
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const TrajectoryRecord record = Simulate(options, *reference, controller);
  const Metrics m =
      ComputeMetrics(record, scenario.world, scenario.limits, scenario.cost);
  Outcome outcome;
  outcome.collisions = m.collisions;
  outcome.min_clearance = m.min_clearance;
  double sum = 0.0;
  int rows = 0;
  for (const TrajectorySample& sample : record.samples) {
    const double error = PositionError(sample);
    if (outcome.reach_step < 0 && error < kReachedM) {
      outcome.reach_step = sample.step;
    }
    if (sample.step >= kReachWithinSteps) {
      sum += error;
      ++rows;
    }
  }
  outcome.error_final = sum / rows;
  return outcome;
}

void ExpectSafeAndReached(const Scenario& scenario,
                          const Controller& controller,
                          const std::vector<Pose>& starts) {
  for (const Pose& start : starts) {
    const Outcome o = RunFrom(scenario, controller, start);
    const std::string where = "start (" + std::to_string(start.x) + ", " +
                              std::to_string(start.y) + ", " +
                              std::to_string(start.theta_radians) + ")";
    EXPECT_EQ(o.collisions, 0)
        << where << ", min clearance " << o.min_clearance;
    EXPECT_GE(o.min_clearance, 0.0) << where;
    EXPECT_GE(o.reach_step, 0) << where;
    EXPECT_LE(o.reach_step, kReachWithinSteps) << where;
    // And then tracks: the noise-free error at the end is small.
    EXPECT_LT(o.error_final, 0.1) << where;
  }
}

TEST(SafetyClosedLoopTest, CecFromCraftedStarts) {
  const Scenario scenario = NoiseFree(ControllerKind::kCec);
  ASSERT_TRUE(SafetyFilterOn(scenario));
  ExpectSafeAndReached(scenario, *MakeController(scenario),
                       CraftedStarts(scenario));
}

// The report's rows 13 and 14 with their own weights (T 3, Q 100, q 50,
// R 8, gamma 0.9).
TEST(SafetyClosedLoopTest, CecReportRowsWithTheirWeights) {
  Scenario scenario = NoiseFree(ControllerKind::kCec);
  for (const char* assignment :
       {"cec.gamma=0.9", "cec.horizon=3", "cec.Q=100", "cec.q=50", "cec.R=8"}) {
    ApplyOverride(assignment, &scenario);
  }
  ExpectSafeAndReached(scenario, *MakeController(scenario),
                       {{-2.0, -2.5, M_PI / 2}, {3.0, -3.0, M_PI / 2}});
}

TEST(SafetyClosedLoopTest, CecFromRandomStarts) {
  const Scenario scenario = NoiseFree(ControllerKind::kCec);
  ExpectSafeAndReached(scenario, *MakeController(scenario),
                       RandomFreeStarts(scenario.world, 60, 2026));
}

// GPI on a coarser grid than the default (so the test solves it in about a
// second), with the CEC as its fallback off the grid, as MakeController
// builds it.
TEST(SafetyClosedLoopTest, GpiFromCraftedAndRandomStarts) {
  Scenario scenario = NoiseFree(ControllerKind::kGpi);
  for (const char* assignment :
       {"gpi.error_points=[25, 25]", "gpi.heading_points=16"}) {
    ApplyOverride(assignment, &scenario);
  }
  GpiProblem problem = MakeScenarioGpiProblem(scenario);
  const GpiSolution solution = SolveGpi(problem);
  const GpiController controller(std::move(problem), solution, scenario.limits,
                                 MakeCecController(scenario));
  ExpectSafeAndReached(scenario, controller, CraftedStarts(scenario));
  ExpectSafeAndReached(scenario, controller,
                       RandomFreeStarts(scenario.world, 30, 2027));
}

// Without the filter the same starts collide: the test above is not
// passing by luck of the starts.
TEST(SafetyClosedLoopTest, WithoutTheFilterTheCraftedStartsAreHard) {
  Scenario scenario = NoiseFree(ControllerKind::kGpi);
  scenario.safety.mode = SafetyMode::kOff;
  for (const char* assignment :
       {"gpi.error_points=[25, 25]", "gpi.heading_points=16"}) {
    ApplyOverride(assignment, &scenario);
  }
  GpiProblem problem = MakeScenarioGpiProblem(scenario);
  const GpiController controller(std::move(problem), SolveGpi(problem),
                                 scenario.limits);
  int colliding = 0;
  for (const Pose& start : CraftedStarts(scenario)) {
    if (RunFrom(scenario, controller, start).collisions > 0) ++colliding;
  }
  EXPECT_GE(colliding, 2);
}

// The starter's P controller is not filtered by default, so its replay of
// the Python starter stays exact; asked to, the filter keeps it safe.
TEST(SafetyClosedLoopTest, PIsUnfilteredUnlessAsked) {
  Scenario scenario = DefaultScenario();
  scenario.controller = ControllerKind::kP;
  EXPECT_FALSE(SafetyFilterOn(scenario));
  const RunOutcome automatic = RunScenario(scenario, false);
  EXPECT_EQ(automatic.metrics.safety_interventions, 0);
  scenario.safety.mode = SafetyMode::kOff;
  EXPECT_EQ(FormatTrajectoryCsv(RunScenario(scenario, false).record),
            FormatTrajectoryCsv(automatic.record));

  scenario.safety.mode = SafetyMode::kOn;
  scenario.noise = NoiseKind::kOff;
  scenario.start = {-2.0, -2.8, M_PI / 2};  // the P law drives at (-2, -2)
  const RunOutcome filtered = RunScenario(scenario, false);
  EXPECT_EQ(filtered.metrics.collisions, 0);
  EXPECT_GT(filtered.metrics.safety_interventions, 0);
}

}  // namespace
}  // namespace safetrack
