// The documented quality of the default scenario with the noise on, held
// by the suite: the CEC's tracking and safety on held-out seeds (docs/cec.md,
// docs/safety.md) and its detour round an obstacle under noise. The unit
// tests of the controllers zero the noise; these runs exercise the margin
// that grows with it (margin + 3 sigma), which the noise-free runs never
// need.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "src/model/reference.h"
#include "src/scenario/controllers.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"

namespace safetrack {
namespace {

// docs/cec.md: the default scenario on seeds 21-40 (SAFETRACK_QUALITY_SEEDS=
// 21-40 build/bench/cec_quality_benchmark): mean position error 0.0923 m,
// no collision.
constexpr double kDocumentedErrorSeeds21To40M = 0.0923;

TrajectoryRecord Simulated(const Scenario& scenario,
                           const Controller& controller, std::uint64_t seed,
                           const Pose* start = nullptr) {
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = false;
  options.seed = seed;
  if (start != nullptr) options.start = *start;
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  return Simulate(options, *reference, controller);
}

Metrics RunSeed(const Scenario& scenario, const Controller& controller,
                std::uint64_t seed) {
  return ComputeMetrics(Simulated(scenario, controller, seed), scenario.world,
                        scenario.limits, scenario.cost);
}

TEST(NoisyClosedLoopTest, CecTracksHeldOutSeedsAsDocumented) {
  const Scenario scenario = DefaultScenario();
  ASSERT_EQ(scenario.controller, ControllerKind::kCec);
  ASSERT_EQ(scenario.steps(), 240);
  const std::unique_ptr<Controller> controller = MakeController(scenario);
  double error_sum = 0.0;
  for (std::uint64_t seed = 21; seed <= 40; ++seed) {
    const Metrics m = RunSeed(scenario, *controller, seed);
    EXPECT_EQ(m.collisions, 0) << "seed " << seed;
    EXPECT_GT(m.min_clearance, 0.0) << "seed " << seed;
    error_sum += m.position_error_mean;
  }
  const double mean = error_sum / 20;
  // Within 3 % of the documented figure either way: better tracking means
  // the docs are out of date too.
  EXPECT_NEAR(mean, kDocumentedErrorSeeds21To40M,
              0.03 * kDocumentedErrorSeeds21To40M);
}

// The reference's first point straight behind an obstacle, 0.3 m beyond its
// edge, facing it: the plan must go round with the noise walking it.
TEST(NoisyClosedLoopTest, CecGoesRoundAnObstacleUnderNoise) {
  Scenario scenario = DefaultScenario();
  SetSteps(100, &scenario);
  const std::unique_ptr<Controller> controller = MakeController(scenario);
  const Pose r = MakeReference(scenario.reference, scenario.dt_seconds)->At(0);
  for (const CircleObstacle& o : scenario.world.obstacles) {
    const double dx = o.center_x - r.x, dy = o.center_y - r.y;
    const double d = std::hypot(dx, dy);
    const Pose start{o.center_x + (o.radius + 0.3) * dx / d,
                     o.center_y + (o.radius + 0.3) * dy / d,
                     std::atan2(-dy, -dx)};
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const TrajectoryRecord record =
          Simulated(scenario, *controller, seed, &start);
      const Metrics m = ComputeMetrics(record, scenario.world, scenario.limits,
                                       scenario.cost);
      const std::string where = "obstacle (" + std::to_string(o.center_x) +
                                ", " + std::to_string(o.center_y) + "), seed " +
                                std::to_string(seed);
      EXPECT_EQ(m.collisions, 0) << where << ": " << m.min_clearance;
      // Round the obstacle and back on the reference (within 0.2 m) by step
      // 80, as from every start with the noise off (docs/safety.md), and
      // tracking from then on.
      int reached = -1;
      double error_after = 0.0;
      for (const TrajectorySample& sample : record.samples) {
        const double error = PositionError(sample);
        if (reached < 0 && error < 0.2) reached = sample.step;
        if (reached >= 0) error_after += error;
      }
      ASSERT_GE(reached, 0) << where;
      EXPECT_LE(reached, 80) << where;
      EXPECT_LT(error_after / (record.samples.size() - reached), 0.15) << where;
    }
  }
}

}  // namespace
}  // namespace safetrack
