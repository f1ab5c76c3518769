#include "src/snapshot/snapshot_replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "src/base/input_error.h"
#include "src/model/reference.h"
#include "src/scenario/controllers.h"
#include "src/scenario/scenario.h"
#include "src/sim/simulator.h"

namespace safetrack {
namespace {

TrajectoryRecord RunOf(const Scenario& scenario) {
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = false;
  return Simulate(options, *reference, *MakeController(scenario));
}

Scenario Cec(int steps) {
  Scenario scenario = DefaultScenario();
  SetSteps(steps, &scenario);
  return scenario;
}

// Unchanged code replays its own run exactly: every difference is zero.
TEST(SnapshotReplayTest, ARunReplaysExactly) {
  const Scenario scenario = Cec(80);
  const ReplayResult result =
      ReplayRecord(scenario, RunOf(scenario), ReplayTolerances{});
  EXPECT_TRUE(result.matched);
  EXPECT_EQ(result.steps, 80);
  ASSERT_EQ(result.largest.size(), 7u);
  for (const ReplayDeviation& d : result.largest) {
    EXPECT_EQ(d.difference, 0.0) << d.quantity;
  }
}

// A run whose start moved by 1e-12 m is another closed loop: compared
// whole, it has drifted by far more than a snapshot allows by the end; each
// of its steps, replayed, is what the controller and model do.
TEST(SnapshotReplayTest, ANumericallyPerturbedRunDriftsButReplays) {
  const Scenario scenario = Cec(240);
  Scenario moved = scenario;
  moved.start.x += 1e-12;
  const TrajectoryRecord golden = RunOf(scenario);
  const TrajectoryRecord perturbed = RunOf(moved);
  double drift = 0.0;
  for (std::size_t k = 0; k < golden.samples.size(); ++k) {
    drift = std::max(
        drift,
        std::hypot(golden.samples[k].pose.x - perturbed.samples[k].pose.x,
                   golden.samples[k].pose.y - perturbed.samples[k].pose.y));
  }
  EXPECT_GT(drift, 5e-4);  // the whole-run check's tolerance
  EXPECT_TRUE(ReplayRecord(moved, perturbed, ReplayTolerances{}).matched);
  EXPECT_TRUE(ReplayRecord(scenario, golden, ReplayTolerances{}).matched);
}

// A golden recorded by another build differs from ours in the last bits of
// its states. Replayed with its plans as warm starts, every step still
// matches with room to spare; without them, the CEC's early-stopped solves
// carry such differences from step to step through their warm starts.
TEST(SnapshotReplayTest, LastBitDifferencesInTheGoldenStayTiny) {
  const Scenario scenario = Cec(240);
  TrajectoryRecord golden = RunOf(scenario);
  std::uint64_t bits = 1;
  for (TrajectorySample& s : golden.samples) {
    for (double* value : {&s.pose.x, &s.pose.y, &s.pose.theta_radians}) {
      bits = bits * 6364136223846793005ULL + 1442695040888963407ULL;
      *value += (bits >> 63) ? 1e-12 : -1e-12;
    }
  }
  const ReplayResult with_plans =
      ReplayRecord(scenario, golden, ReplayTolerances{});
  EXPECT_TRUE(with_plans.restored_plans);
  EXPECT_TRUE(with_plans.matched);
  for (const ReplayDeviation& d : with_plans.largest) {
    EXPECT_LT(d.difference, 1e-8) << d.quantity << " at step " << d.step;
  }
  for (TrajectorySample& s : golden.samples) s.plan_controls.clear();
  const ReplayResult without =
      ReplayRecord(scenario, golden, ReplayTolerances{});
  EXPECT_FALSE(without.restored_plans);
  double largest_control = 0.0;
  for (int q = 0; q < 4; ++q) {
    largest_control = std::max(largest_control, without.largest[q].difference);
  }
  EXPECT_GT(largest_control, 1e-6);
}

// A 1 % change of a cost weight shows in the controller at step 0.
TEST(SnapshotReplayTest, AChangedWeightFailsAtTheFirstStep) {
  const Scenario scenario = Cec(40);
  const TrajectoryRecord golden = RunOf(scenario);
  Scenario changed = scenario;
  ApplyOverride("cec.Q=101", &changed);
  const ReplayResult result = ReplayRecord(changed, golden, ReplayTolerances{});
  EXPECT_FALSE(result.matched);
  EXPECT_EQ(result.first.step, 0);
  EXPECT_EQ(result.first.quantity, "v_cmd");
}

// Another noise draw leaves the controller's step 0 alone and shows in the
// model's next state: the model, at step 1.
TEST(SnapshotReplayTest, AnotherNoiseDrawFailsInTheModel) {
  const Scenario scenario = Cec(40);
  const TrajectoryRecord golden = RunOf(scenario);
  Scenario changed = scenario;
  changed.seed += 1;
  const ReplayResult result = ReplayRecord(changed, golden, ReplayTolerances{});
  EXPECT_FALSE(result.matched);
  EXPECT_EQ(result.first.step, 1);
  EXPECT_EQ(result.first.quantity, "x");
}

// An obstacle 1 % larger changes nothing until the plan comes near it: the
// first step that moves is one whose golden plan reaches into the
// obstacle's penalty zone, and the steps before it are exact.
TEST(SnapshotReplayTest, AChangedObstacleFailsWhereItFirstActs) {
  const Scenario scenario = Cec(240);
  const TrajectoryRecord golden = RunOf(scenario);
  Scenario changed = scenario;
  ASSERT_EQ(changed.world.obstacles[0].center_x, -2.0);
  changed.world.obstacles[0].radius *= 1.01;
  const ReplayResult result = ReplayRecord(changed, golden, ReplayTolerances{});
  ASSERT_FALSE(result.matched);
  const int k = result.first.step;
  EXPECT_GT(k, 20);
  const CircleObstacle& o = scenario.world.obstacles[0];
  auto nearest = [&](int step) {
    double d = 1e9;
    const TrajectorySample& s = golden.samples[step];
    d = std::min(d, std::hypot(s.pose.x - o.center_x, s.pose.y - o.center_y));
    for (const Pose& p : s.plan_poses) {
      d = std::min(d, std::hypot(p.x - o.center_x, p.y - o.center_y));
    }
    return d - o.radius;
  };
  // Margin 0.04 + 3 sigma (0.12 m), look-ahead 0.05 m, smoothing 0.02 m,
  // and the recovery margin: the plan there is within a metre of the rim.
  EXPECT_LT(nearest(k), 1.0);
  for (int step = 0; step < k - 10; ++step) {
    EXPECT_GT(nearest(step), 0.3) << step;
  }
}

TEST(SnapshotReplayTest, ARecordThatCannotBeReplayedIsRefused) {
  const Scenario scenario = Cec(10);
  TrajectoryRecord record = RunOf(scenario);
  record.samples.erase(record.samples.begin() + 3);
  EXPECT_THROW(ReplayRecord(scenario, record, ReplayTolerances{}), InputError);
  record.samples.resize(1);
  EXPECT_THROW(ReplayRecord(scenario, record, ReplayTolerances{}), InputError);
}

}  // namespace
}  // namespace safetrack
