#include "src/sim/safety_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "src/model/reference.h"
#include "src/sim/controller.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

World CourseWorld() {
  World world;
  world.obstacles = {{-2.0, -2.0, 0.5}, {1.0, 2.0, 0.5}};
  return world;
}

SafetyOptions Options(double margin_m, double decay) {
  SafetyOptions options;
  options.mode = SafetyMode::kOn;
  options.margin_m = margin_m;
  options.margin_sigma_multiple = 0.0;
  options.decay = decay;
  return options;
}

// The barrier condition checked independently of the filter's closed form:
// with h_i = clearance_i - m and b_i as documented, the end of the step
// keeps h_i >= b_i + slack for every obstacle and wall, and 200 points along
// the segment stay outside every obstacle the step starts outside of.
bool SatisfiesBarrier(const World& world, double margin_m, double decay,
                      const Pose& pose, double v, double dt, double slack) {
  auto level = [decay](double h) { return h >= 0 ? (1 - decay) * h : h; };
  const double step = dt * v;
  const double ex = pose.x + step * std::cos(pose.theta_radians);
  const double ey = pose.y + step * std::sin(pose.theta_radians);
  for (const CircleObstacle& o : world.obstacles) {
    auto clearance = [&o](double x, double y) {
      return std::hypot(x - o.center_x, y - o.center_y) - o.radius;
    };
    const double h0 = clearance(pose.x, pose.y) - margin_m;
    if (clearance(ex, ey) - margin_m < level(h0) + slack) return false;
    if (clearance(pose.x, pose.y) < 0) continue;
    for (int i = 1; i <= 200; ++i) {
      const double s = step * i / 200.0;
      const double x = pose.x + s * std::cos(pose.theta_radians);
      const double y = pose.y + s * std::sin(pose.theta_radians);
      if (clearance(x, y) < slack) return false;
    }
  }
  const double walls_start[4] = {
      pose.x - world.x_limits.lower, world.x_limits.upper - pose.x,
      pose.y - world.y_limits.lower, world.y_limits.upper - pose.y};
  const double walls_end[4] = {
      ex - world.x_limits.lower, world.x_limits.upper - ex,
      ey - world.y_limits.lower, world.y_limits.upper - ey};
  for (int i = 0; i < 4; ++i) {
    if (walls_end[i] - margin_m < level(walls_start[i] - margin_m) + slack) {
      return false;
    }
  }
  return true;
}

TEST(SafetyFilterTest, ModesRoundTripThroughTheirNames) {
  for (SafetyMode mode :
       {SafetyMode::kAuto, SafetyMode::kOn, SafetyMode::kOff}) {
    SafetyMode parsed = SafetyMode::kAuto;
    ASSERT_TRUE(ParseSafetyMode(ToString(mode), &parsed));
    EXPECT_EQ(parsed, mode);
  }
  SafetyMode parsed;
  EXPECT_FALSE(ParseSafetyMode("always", &parsed));
}

TEST(SafetyFilterTest, OptionsValidateTheirRanges) {
  std::string error;
  EXPECT_TRUE(SafetyOptions{}.IsValid(&error));
  SafetyOptions options;
  options.decay = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "decay: expected a fraction in (0, 1]");
  options = SafetyOptions{};
  options.margin_m = -0.1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "margin: expected a number >= 0");
}

TEST(SafetyFilterTest, MarginAddsTheNoiseMultiple) {
  SafetyOptions options = Options(0.02, 1.0);
  options.margin_sigma_multiple = 1.5;
  const SafetyFilter filter(options, CourseWorld(), ControlLimits{}, 0.5, 0.04);
  EXPECT_DOUBLE_EQ(filter.margin_m(), 0.02 + 1.5 * 0.04);
}

// Facing a wall d away, the step may end at the margin: v <= (d - m) / dt,
// or a fraction alpha of that with decay alpha.
TEST(SafetyFilterTest, StopsAtTheMarginInFrontOfAWall) {
  const World world = CourseWorld();
  const SafetyFilter full(Options(0.02, 1.0), world, ControlLimits{}, 0.5, 0);
  const Pose facing_wall{2.95, 0.0, 0.0};
  const SafetyFilterResult result = full.Filter(facing_wall, {1.0, 0.3});
  EXPECT_NEAR(result.control.v, (0.05 - 0.02) / 0.5, 1e-12);
  EXPECT_EQ(result.control.w_radians, 0.3);
  EXPECT_TRUE(result.intervened);

  const SafetyFilter half(Options(0.02, 0.5), world, ControlLimits{}, 0.5, 0);
  EXPECT_NEAR(half.Filter(facing_wall, {1.0, 0.0}).control.v,
              0.5 * (0.05 - 0.02) / 0.5, 1e-12);
  // Facing away from the wall nothing changes.
  const SafetyFilterResult away = full.Filter({2.95, 0.0, M_PI}, {1.0, 0.0});
  EXPECT_EQ(away.control.v, 1.0);
  EXPECT_FALSE(away.intervened);
}

// Facing an obstacle's centre from distance d, the step ends at r + m.
TEST(SafetyFilterTest, StopsAtTheMarginInFrontOfAnObstacle) {
  const SafetyFilter filter(Options(0.02, 1.0), CourseWorld(), ControlLimits{},
                            0.5, 0);
  const Pose pose{-2.0, -2.8, M_PI / 2};  // 0.8 from (-2, -2), facing it
  EXPECT_NEAR(filter.Filter(pose, {1.0, 0.0}).control.v,
              (0.8 - 0.5 - 0.02) / 0.5, 1e-12);
  // At the obstacle's edge, facing its centre (the report's row 13): it may
  // only turn.
  EXPECT_EQ(filter.Filter({-2.0, -2.5, M_PI / 2}, {0.7, 1.0}).control.v, 0.0);
}

// Held back inside the margin, the robot turns towards the way out:
// at the bottom wall facing it, up; in the corner, along the diagonal;
// never past it.
TEST(SafetyFilterTest, HeldInsideTheMarginTurnsTowardsTheWayOut) {
  const SafetyFilter filter(Options(0.1, 1.0), CourseWorld(), ControlLimits{},
                            0.5, 0);
  const SafetyFilterResult wall =
      filter.Filter({0.0, -2.95, -M_PI / 2 + 0.1}, {0.5, 0.2});
  EXPECT_EQ(wall.control.v, 0.0);
  EXPECT_EQ(wall.control.w_radians, 1.0);  // the short way, pi - 0.1
  double heading = 0.0;
  ASSERT_TRUE(filter.WayOut({2.95, 2.95, 0.0}, &heading));
  EXPECT_NEAR(heading, -3 * M_PI / 4, 1e-12);
  EXPECT_FALSE(filter.WayOut({0.0, 0.0, 0.0}, &heading));
  // With a long step and fast turns it turns exactly onto the way out.
  ControlLimits fast;
  fast.w = {-3.0, 3.0};
  const SafetyFilter slow_steps(Options(0.1, 1.0), CourseWorld(), fast, 2.0, 0);
  const SafetyFilterResult onto =
      slow_steps.Filter({0.0, -2.95, -M_PI / 2 - 0.1}, {0.5, 0.0});
  EXPECT_EQ(onto.control.v, 0.0);
  EXPECT_NEAR(onto.control.w_radians, -(M_PI - 0.1) / 2.0, 1e-12);
  // Asking for nothing the filter refuses leaves w alone, inside too.
  EXPECT_EQ(
      filter.Filter({0.0, -2.95, -M_PI / 2}, {0.0, 0.3}).control.w_radians,
      0.3);
  // Out of the margin the filter never touches w.
  const SafetyFilterResult outside =
      SafetyFilter(Options(0.02, 1.0), CourseWorld(), ControlLimits{}, 0.5, 0)
          .Filter({2.95, 0.0, 0.0}, {1.0, -0.4});
  EXPECT_EQ(outside.control.w_radians, -0.4);
}

TEST(SafetyFilterTest, InsideTheMarginNoDeeperButOut) {
  const SafetyFilter filter(Options(0.1, 1.0), CourseWorld(), ControlLimits{},
                            0.5, 0);
  // 5 cm from the bottom wall, inside the 10 cm margin.
  EXPECT_EQ(filter.Filter({0.0, -2.95, -M_PI / 2}, {0.5, 0.0}).control.v, 0.0);
  EXPECT_EQ(filter.Filter({0.0, -2.95, M_PI / 2}, {0.5, 0.0}).control.v, 0.5);
  // Along the wall the clearance stays as it is: allowed.
  EXPECT_EQ(filter.Filter({0.0, -2.95, 0.0}, {0.5, 0.0}).control.v, 0.5);
}

// The property over many random states and requests: the filtered control
// satisfies the barrier condition (turning in place always does), equals
// the request whenever the request satisfies it, and no admissible v on a
// fine grid is closer to the request.
TEST(SafetyFilterTest, FilteredControlIsTheClosestAdmissibleOne) {
  const World world = CourseWorld();
  const double dt = 0.5;
  const ControlLimits limits;
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0, changed = 0, kept = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double margin = 0.2 * unit(engine);
    const double decay = 0.1 + 0.9 * unit(engine);
    const SafetyFilter filter(Options(margin, decay), world, limits, dt, 0);
    const Pose pose{coordinate(engine), coordinate(engine), heading(engine)};
    if (world.Clearance(pose.x, pose.y) < 0) continue;
    const Control requested{unit(engine), 2 * unit(engine) - 1};
    const SafetyFilterResult result = filter.Filter(pose, requested);
    ++checked;
    // w changes only where the robot is held back inside the margin.
    const bool held_inside =
        result.intervened && world.Clearance(pose.x, pose.y) < margin;
    if (!held_inside) {
      EXPECT_EQ(result.control.w_radians, requested.w_radians);
    }
    EXPECT_GE(result.control.v, 0.0);
    EXPECT_LE(result.control.v, 1.0);
    ASSERT_TRUE(SatisfiesBarrier(world, margin, decay, pose, 0.0, dt, -1e-12));
    EXPECT_TRUE(SatisfiesBarrier(world, margin, decay, pose, result.control.v,
                                 dt, -1e-9))
        << "pose (" << pose.x << ", " << pose.y << ", " << pose.theta_radians
        << ") v " << result.control.v;
    if (SatisfiesBarrier(world, margin, decay, pose, requested.v, dt, 1e-9)) {
      EXPECT_EQ(result.control.v, requested.v);
      EXPECT_FALSE(result.intervened);
      ++kept;
      continue;
    }
    ++changed;
    EXPECT_TRUE(result.intervened);
    const double change = std::abs(result.control.v - requested.v);
    for (int i = 0; i <= 400; ++i) {
      const double v = i / 400.0;
      if (SatisfiesBarrier(world, margin, decay, pose, v, dt, 1e-9)) {
        EXPECT_GE(std::abs(v - requested.v), change - 1e-9)
            << "v " << v << " is admissible and closer";
      }
    }
  }
  // Both branches were exercised often.
  EXPECT_GT(checked, 3000);
  EXPECT_GT(changed, 200);
  EXPECT_GT(kept, 1000);
}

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

// Full speed at a wall with the filter: the robot stops at the margin, the
// steps the filter changed are counted and survive a CSV round trip.
TEST(SafetyFilterTest, SimulatorAppliesTheFilterAndCountsInterventions) {
  SimulationOptions options;
  options.noise = NoiseKind::kOff;
  options.steps = 12;
  options.start = {1.0, 0.0, 0.0};
  const World world = CourseWorld();
  options.safety_filter.emplace(Options(0.02, 1.0), world, options.limits,
                                options.dt_seconds, 0.0);
  const LissajousReference reference(ReferenceConfig{}, options.dt_seconds);
  const TrajectoryRecord record =
      Simulate(options, reference, ConstantController({1.0, 0.0}));
  EXPECT_NEAR(record.samples.back().pose.x, 3.0 - 0.02, 1e-12);
  const Metrics metrics =
      ComputeMetrics(record, world, options.limits, StageCost{});
  EXPECT_EQ(metrics.collisions, 0);
  EXPECT_EQ(metrics.clipped_steps, 0);
  // Steps 0-3 reach x = 3.0 at full speed; from step 3 on it is held.
  EXPECT_EQ(metrics.safety_interventions, 12 - 3);
  EXPECT_FALSE(record.samples[2].safety_intervened);
  EXPECT_TRUE(record.samples[3].safety_intervened);
  const TrajectoryRecord back =
      ParseTrajectoryCsv(FormatTrajectoryCsv(record), "round trip");
  for (std::size_t k = 0; k < record.samples.size(); ++k) {
    EXPECT_EQ(back.samples[k].safety_intervened,
              record.samples[k].safety_intervened);
  }
  // Without the filter the same controller leaves the arena.
  options.safety_filter.reset();
  const TrajectoryRecord free_run =
      Simulate(options, reference, ConstantController({1.0, 0.0}));
  EXPECT_GT(
      ComputeMetrics(free_run, world, options.limits, StageCost{}).collisions,
      0);
}

}  // namespace
}  // namespace safetrack
