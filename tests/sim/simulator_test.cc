#include "src/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "src/control/p/p_controller.h"
#include "src/model/reference.h"
#include "src/sim/metrics.h"

namespace safetrack {
namespace {

class ConstantController final : public Controller {
 public:
  explicit ConstantController(Control u) : u_(u) {}
  std::string_view name() const override { return "constant"; }
  void Compute(const ControlRequest&, ControllerWorkspace*,
               ControlDecision* decision) const override {
    decision->control = u_;
  }

 private:
  Control u_;
};

SimulationOptions StarterOptions() {
  SimulationOptions options;
  options.noise = NoiseKind::kNumpyLegacy;
  options.seed = 10;
  options.measure_time = false;
  return options;
}

// States x_k of the course's Python starter (main.py) with
// np.random.seed(10), printed by tests/python/starter.py run. The noise
// stream is identical; numpy's SIMD sin/cos may differ from the C library in
// the last bit, so the states agree to rounding.
TEST(SimulatorTest, ReproducesThePythonStarterRun) {
  struct Row {
    int k;
    double x, y, theta;
  };
  const Row rows[] = {
      {1, 0x1.8da2ac937b333p+0, 0x1.5432165a6b1ddp-3, 0x1.908a973567d6ep+0},
      {2, 0x1.8dc33a8197109p+0, 0x1.4d62898830026p-2, 0x1.93527c156abd0p+0},
      {10, 0x1.6459ec4818ad5p+0, 0x1.c6f2651d82deep+0, 0x1.6d9e299e73821p+1},
      {100, 0x1.fe1935189a482p+0, -0x1.0caf3fc7fd2f9p+0, 0x1.f2427251cc81ep+2},
      {240, -0x1.1c21b4044f346p+0, 0x1.093765cb1de67p+0, 0x1.d03655f8e3873p+3},
  };
  const LissajousReference reference(ReferenceConfig{}, 0.5);
  const PController controller(PControllerOptions{});
  const TrajectoryRecord record =
      Simulate(StarterOptions(), reference, controller);
  ASSERT_EQ(record.samples.size(), 241u);
  for (const Row& row : rows) {
    const Pose& pose = record.samples[row.k].pose;
    EXPECT_NEAR(pose.x, row.x, 1e-13) << row.k;
    EXPECT_NEAR(pose.y, row.y, 1e-13) << row.k;
    EXPECT_NEAR(pose.theta_radians, row.theta, 1e-13) << row.k;
  }
  // The starter prints "Final error: 2180.503369563635" for this run.
  const Metrics metrics =
      ComputeMetrics(record, World{}, ControlLimits{}, StageCost{});
  EXPECT_NEAR(metrics.starter_error, 2180.503369563635, 1e-9);
}

TEST(SimulatorTest, NoiseOffFollowsTheClosedForm) {
  SimulationOptions options = StarterOptions();
  options.noise = NoiseKind::kOff;
  options.start = {0.0, 0.0, 0.0};
  options.steps = 4;
  const LissajousReference reference(ReferenceConfig{}, 0.5);
  const TrajectoryRecord record =
      Simulate(options, reference, ConstantController({0.5, 0.0}));
  ASSERT_EQ(record.samples.size(), 5u);
  EXPECT_DOUBLE_EQ(record.samples[4].pose.x, 4 * 0.5 * 0.5);
  EXPECT_EQ(record.samples[4].pose.y, 0.0);
  EXPECT_FALSE(record.samples[4].has_control);
  EXPECT_TRUE(record.samples[3].has_control);
  EXPECT_DOUBLE_EQ(record.samples[2].t_seconds, 1.0);
  EXPECT_EQ(record.samples[2].reference.x, reference.At(2).x);
}

TEST(SimulatorTest, ClipsControlsAndRecordsTheRequest) {
  SimulationOptions options = StarterOptions();
  options.noise = NoiseKind::kOff;
  options.steps = 2;
  const LissajousReference reference(ReferenceConfig{}, 0.5);
  const TrajectoryRecord record =
      Simulate(options, reference, ConstantController({3.0, -2.0}));
  const TrajectorySample& s = record.samples[0];
  EXPECT_EQ(s.control.v, 1.0);
  EXPECT_EQ(s.control.w_radians, -1.0);
  EXPECT_EQ(s.requested.v, 3.0);
  EXPECT_EQ(s.requested.w_radians, -2.0);
  const Metrics metrics =
      ComputeMetrics(record, World{}, ControlLimits{}, StageCost{});
  EXPECT_EQ(metrics.clipped_steps, 2);
}

TEST(SimulatorTest, NonFiniteControlIsReplacedAndMarked) {
  SimulationOptions options = StarterOptions();
  options.steps = 3;
  const LissajousReference reference(ReferenceConfig{}, 0.5);
  const TrajectoryRecord record =
      Simulate(options, reference, ConstantController({NAN, 0.5}));
  for (int k = 0; k < 3; ++k) {
    const TrajectorySample& s = record.samples[k];
    EXPECT_EQ(s.status, SolverStatus::kFailed);
    EXPECT_EQ(s.control.v, 0.0);
    EXPECT_EQ(s.control.w_radians, 0.0);
    EXPECT_TRUE(std::isfinite(record.samples[k + 1].pose.x));
  }
}

TEST(SimulatorTest, SameSeedGivesIdenticalRecordsOtherSeedDoesNot) {
  const LissajousReference reference(ReferenceConfig{}, 0.5);
  const PController controller(PControllerOptions{});
  SimulationOptions options = StarterOptions();
  options.noise = NoiseKind::kDefault;
  const std::string first =
      FormatTrajectoryCsv(Simulate(options, reference, controller));
  const std::string second =
      FormatTrajectoryCsv(Simulate(options, reference, controller));
  EXPECT_EQ(first, second);
  options.seed = 11;
  EXPECT_NE(first,
            FormatTrajectoryCsv(Simulate(options, reference, controller)));
}

TEST(SimulatorTest, MeasuresSolveTimeOnlyWhenAsked) {
  const LissajousReference reference(ReferenceConfig{}, 0.5);
  const PController controller(PControllerOptions{});
  SimulationOptions options = StarterOptions();
  options.steps = 5;
  EXPECT_TRUE(
      std::isnan(Simulate(options, reference, controller).samples[0].solve_us));
  options.measure_time = true;
  const TrajectoryRecord timed = Simulate(options, reference, controller);
  EXPECT_GE(timed.samples[0].solve_us, 0.0);
  EXPECT_GE(timed.wall_seconds, 0.0);
}

// A caller that chooses each control itself (the Python environment) and
// Simulate with a controller making the same choices give the same record.
TEST(SimulationTest, SteppingByHandEqualsSimulate) {
  const LissajousReference reference(ReferenceConfig{}, 0.5);
  const PController controller(PControllerOptions{});
  SimulationOptions options = StarterOptions();
  options.steps = 30;
  Simulation simulation(options, reference);
  EXPECT_EQ(simulation.step(), 0);
  while (!simulation.finished()) {
    const ControlRequest request = simulation.Request();
    EXPECT_EQ(request.pose.x, simulation.pose().x);
    ControlDecision decision;
    controller.Compute(request, nullptr, &decision);
    const int step = simulation.step();
    const TrajectorySample& taken = simulation.Advance(decision);
    EXPECT_EQ(taken.step, step);
    EXPECT_TRUE(taken.has_control);
    EXPECT_EQ(simulation.step(), step + 1);
  }
  EXPECT_EQ(FormatTrajectoryCsv(simulation.record()),
            FormatTrajectoryCsv(Simulate(options, reference, controller)));
}

TEST(SimulationTest, ClipsEachControlAndRefusesAStepPastTheEnd) {
  const LissajousReference reference(ReferenceConfig{}, 0.5);
  SimulationOptions options = StarterOptions();
  options.noise = NoiseKind::kOff;
  options.steps = 1;
  Simulation simulation(options, reference);
  ControlDecision decision;
  decision.control = {5.0, -3.0};
  const TrajectorySample& taken = simulation.Advance(decision);
  EXPECT_EQ(taken.requested.v, 5.0);
  EXPECT_EQ(taken.control.v, 1.0);
  EXPECT_EQ(taken.control.w_radians, -1.0);
  EXPECT_TRUE(simulation.finished());
  EXPECT_THROW(simulation.Advance(decision), std::logic_error);
  EXPECT_EQ(simulation.TakeRecord().samples.size(), 2u);
}

}  // namespace
}  // namespace safetrack
