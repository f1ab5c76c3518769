#include "src/control/cec/cec_controller.h"

#include <ceres/gradient_checker.h>
#include <ceres/tiny_solver.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "src/base/input_error.h"
#include "src/control/cec/cec_horizon_cost.h"
#include "src/control/cec/cec_levenberg_marquardt.h"
#include "src/model/reference.h"
#include "src/scenario/controllers.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

// A straight line along +x at `speed_mps`, starting at (x0, y0).
class LineReference final : public Reference {
 public:
  LineReference(double x0, double y0, double speed_mps, double dt_seconds)
      : x0_(x0), y0_(y0), step_m_(speed_mps * dt_seconds) {}
  Pose At(int step) const override { return {x0_ + step_m_ * step, y0_, 0.0}; }
  int period_steps() const override { return 0; }

 private:
  double x0_;
  double y0_;
  double step_m_;
};

CecModel OpenModel() {
  CecModel model;
  model.world.x_limits = {-10.0, 20.0};
  model.world.y_limits = {-10.0, 10.0};
  model.position_sigma_m = 0.0;
  return model;
}

SimulationOptions NoiseFree(int steps, const Pose& start) {
  SimulationOptions options;
  options.steps = steps;
  options.start = start;
  options.noise = NoiseKind::kOff;
  options.measure_time = false;
  return options;
}

// A small horizon problem in a tight arena with two obstacles, so that
// random controls activate every kind of penalty.
CecHorizonShape PenalizedShape() {
  CecHorizonShape shape;
  shape.horizon = 6;
  shape.gamma = 0.9;
  shape.Q << 80.0, 10.0, 10.0, 40.0;
  shape.q = 7.0;
  shape.R << 2.0, 0.5, 0.5, 1.0;
  shape.terminal_weight = 3.0;
  shape.obstacle_weight = 50.0;
  shape.wall_weight = 20.0;
  shape.penalty_smoothing_m = 0.3;
  shape.lookahead_m = 0.2;
  shape.world.x_limits = {-1.0, 1.5};
  shape.world.y_limits = {-1.0, 1.0};
  shape.world.obstacles = {{0.6, 0.3, 0.4}, {0.2, -0.2, 0.3}};
  for (int s = 1; s <= shape.horizon; ++s) {
    shape.margins_m.push_back(0.05 * std::sqrt(s));
  }
  return shape;
}

TEST(CecHorizonCostTest, JacobianMatchesNumericDifferentiation) {
  const CecHorizonShape shape = PenalizedShape();
  CecHorizonCost cost(shape);
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // GradientChecker differentiates by Ridders' method; its first step must
  // stay small, as the rounded hinge's second derivative jumps.
  ceres::NumericDiffOptions numeric;
  numeric.ridders_relative_initial_step_size = 1e-5;
  const std::vector<const ceres::Manifold*> euclidean = {nullptr};
  const ceres::GradientChecker checker(&cost, &euclidean, numeric);
  int penalties_active = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Pose start{0.3 * unit(engine), 0.3 * unit(engine),
                     3.0 * unit(engine)};
    std::vector<Pose> references(shape.horizon);
    for (Pose& r : references) {
      r = {unit(engine), unit(engine), 3.0 * unit(engine)};
    }
    cost.SetStage(start, references.data());
    std::vector<double> controls(2 * shape.horizon);
    for (double& value : controls) value = unit(engine);
    const double* parameters[] = {controls.data()};
    ceres::GradientChecker::ProbeResults results;
    // 1e-5: near a hinge's rounding boundary Ridders' extrapolation loses
    // about a digit (seen at 1.02e-6 relative with the look-ahead point).
    EXPECT_TRUE(checker.Probe(parameters, 1e-5, &results))
        << "trial " << trial << ": " << results.error_log;
    for (int s = 0; s < shape.horizon; ++s) {
      if (results.residuals[s * cost.rows_per_state() + 3] != 0) {
        ++penalties_active;
      }
    }
  }
  EXPECT_GT(penalties_active, 40);  // the penalty rows were exercised
}

TEST(CecHorizonCostTest, SineControlsStayInsideTheLimitsWithTheirJacobian) {
  CecHorizonShape shape;
  shape.horizon = 4;
  shape.limits.v = {0.1, 0.3};
  shape.limits.w = {-0.2, 0.4};
  shape.world.obstacles = {{0.05, 0.05, 0.04}};
  shape.obstacle_weight = 30.0;
  shape.margins_m.assign(shape.horizon, 0.02);
  CecHorizonCost cost(shape);
  const Pose references[4] = {
      {0.1, 0, 0}, {0.2, 0, 0}, {0.3, 0, 0}, {0.4, 0, 0}};
  cost.SetStage({0.0, 0.01, 0.1}, references);
  const CecSineControlCost sine(&cost, shape.limits);
  const int n = sine.NumParameters();
  const int m = sine.NumResiduals();
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> any(-20.0, 20.0);
  std::vector<double> z(n), u(n), residuals(m), jacobian(m * n), shifted(m);
  for (int trial = 0; trial < 20; ++trial) {
    for (double& value : z) value = any(engine);
    sine.ToControls(z.data(), u.data());
    for (int s = 0; s < shape.horizon; ++s) {
      EXPECT_TRUE(shape.limits.v.Contains(u[2 * s]));
      EXPECT_TRUE(shape.limits.w.Contains(u[2 * s + 1]));
    }
    ASSERT_TRUE(sine(z.data(), residuals.data(), jacobian.data()));
    // Column-major Jacobian against central differences in z.
    for (int i = 0; i < n; ++i) {
      std::vector<double> plus = z, minus = z;
      const double h = 1e-6;
      plus[i] += h;
      minus[i] -= h;
      std::vector<double> r_plus(m), r_minus(m);
      ASSERT_TRUE(sine(plus.data(), r_plus.data(), nullptr));
      ASSERT_TRUE(sine(minus.data(), r_minus.data(), nullptr));
      for (int r = 0; r < m; ++r) {
        EXPECT_NEAR(jacobian[i * m + r], (r_plus[r] - r_minus[r]) / (2 * h),
                    1e-4 * (1 + std::abs(jacobian[i * m + r])))
            << "trial " << trial << " row " << r << " column " << i;
      }
    }
  }
  // ToUnbounded inverts ToControls inside the inset.
  const double inside[8] = {0.2, 0.1, 0.15, -0.1, 0.25, 0.3, 0.11, 0.0};
  sine.ToUnbounded(inside, z.data());
  sine.ToControls(z.data(), u.data());
  for (int i = 0; i < n; ++i) EXPECT_NEAR(u[i], inside[i], 1e-12);
}

// max |a - b| over max(1, max |b|).
double RelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TEST(CecHorizonCostTest, NormalEquationsMatchTheDenseJacobian) {
  const CecHorizonShape shape = PenalizedShape();
  CecHorizonCost cost(shape);
  const int n = 2 * shape.horizon;
  const int m = cost.num_residuals();
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int penalties_active = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Pose> references(shape.horizon);
    for (Pose& r : references) {
      r = {unit(engine), unit(engine), 3.0 * unit(engine)};
    }
    cost.SetStage({0.3 * unit(engine), 0.3 * unit(engine), 3.0 * unit(engine)},
                  references.data());
    std::vector<double> u(n);
    for (double& value : u) value = 1.5 * unit(engine);
    Eigen::VectorXd dense_residuals(m), residuals(m), gradient;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
        jacobian(m, n);
    ASSERT_TRUE(
        cost.EvaluateControls(u.data(), dense_residuals.data(), jacobian.data(),
                              CecHorizonCost::JacobianLayout::kRowMajor));
    Eigen::MatrixXd normal;
    ASSERT_TRUE(
        cost.EvaluateNormal(u.data(), residuals.data(), &normal, &gradient));
    EXPECT_EQ(residuals, dense_residuals);
    const Eigen::MatrixXd dense_normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd dense_gradient = jacobian.transpose() * residuals;
    EXPECT_LT(RelativeDifference(normal, dense_normal), 1e-12) << trial;
    EXPECT_LT(RelativeDifference(gradient, dense_gradient), 1e-12) << trial;
    EXPECT_EQ(normal, normal.transpose()) << trial;
    for (int s = 0; s < shape.horizon; ++s) {
      penalties_active += residuals[s * cost.rows_per_state() + 3] != 0;
      penalties_active += residuals[shape.horizon * 4 + 3 * s + 2] != 0;
    }
  }
  EXPECT_GT(penalties_active, 40);
}

TEST(CecHorizonCostTest, SineNormalEquationsMatchTheColumnMajorJacobian) {
  CecHorizonShape shape = PenalizedShape();
  shape.limits.v = {0.0, 1.0};
  shape.limits.w = {-1.5, 1.5};
  CecHorizonCost cost(shape);
  const std::vector<Pose> references(shape.horizon, Pose{0.5, 0.1, 0.3});
  cost.SetStage({0.0, 0.0, 0.2}, references.data());
  const CecSineControlCost sine(&cost, shape.limits);
  const int n = sine.NumParameters();
  const int m = sine.NumResiduals();
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> any(-4.0, 4.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> z(n);
    for (double& value : z) value = any(engine);
    Eigen::VectorXd residuals(m), gradient;
    Eigen::MatrixXd jacobian(m, n), normal;
    ASSERT_TRUE(sine(z.data(), residuals.data(), jacobian.data()));
    ASSERT_TRUE(
        sine.EvaluateNormal(z.data(), residuals.data(), &normal, &gradient));
    EXPECT_LT(RelativeDifference(normal, jacobian.transpose() * jacobian),
              1e-12);
    EXPECT_LT(RelativeDifference(gradient, jacobian.transpose() * residuals),
              1e-12);
  }
}

// The normal-equation LM repeats TinySolver's iterates: from the same start
// both end at the same point after the same number of steps.
TEST(CecLevenbergMarquardtTest, RepeatsTinySolver) {
  CecHorizonShape shape = PenalizedShape();
  shape.limits.v = {0.0, 1.0};
  shape.limits.w = {-1.5, 1.5};
  shape.limit_weight = 100.0;
  shape.limit_margin = 0.05;
  CecHorizonCost cost(shape);
  const CecSineControlCost sine(&cost, shape.limits);
  const int n = sine.NumParameters();
  std::mt19937_64 engine(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int steps_taken = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Pose> references(shape.horizon);
    for (int s = 0; s < shape.horizon; ++s) {
      references[s] = {0.1 * (s + 1), 0.2 * unit(engine), 0.3 * unit(engine)};
    }
    cost.SetStage({0.0, 0.1 * unit(engine), 0.5 * unit(engine)},
                  references.data());
    Eigen::VectorXd start(n);
    for (int i = 0; i < n; ++i) start[i] = unit(engine);
    const int steps = 1 + trial % 10;
    ceres::TinySolver<CecSineControlCost, Eigen::LLT<Eigen::MatrixXd>> tiny;
    tiny.options.max_num_iterations = steps + 1;
    tiny.options.function_tolerance = 1e-9;
    Eigen::VectorXd z_tiny = start;
    const auto& tiny_summary = tiny.Solve(sine, &z_tiny);
    CecLevenbergMarquardt<CecSineControlCost> lm(n, sine.NumResiduals());
    lm.options.max_iterations = steps;
    lm.options.function_tolerance = 1e-9;
    Eigen::VectorXd z_lm = start;
    const auto& lm_summary = lm.Solve(sine, &z_lm);
    const bool capped =
        tiny_summary.status == decltype(tiny)::Status::HIT_MAX_ITERATIONS;
    EXPECT_EQ(lm_summary.iterations,
              capped ? tiny_summary.iterations - 1 : tiny_summary.iterations)
        << trial;
    EXPECT_EQ(
        lm_summary.status ==
            CecLevenbergMarquardt<CecSineControlCost>::Status::kMaxIterations,
        capped)
        << trial;
    steps_taken += lm_summary.iterations;
    EXPECT_LT((z_lm - z_tiny).cwiseAbs().maxCoeff(), 1e-7) << trial;
    EXPECT_NEAR(lm_summary.final_cost, tiny_summary.final_cost,
                1e-9 * (1 + tiny_summary.final_cost))
        << trial;
  }
  EXPECT_GT(steps_taken, 40);  // the solves did iterate
}

TEST(CecControllerTest, ControlsStayInsideTheBounds) {
  for (CecSolver solver :
       {CecSolver::kNormalLm, CecSolver::kTinySolver, CecSolver::kProblem}) {
    CecModel model = OpenModel();
    model.limits.v = {0.1, 0.3};
    model.limits.w = {-0.2, 0.4};
    CecOptions options;
    options.horizon = 8;
    options.solver = solver;
    const CecController controller(options, model);
    // The reference is far faster than the limits allow and turns both ways.
    ReferenceConfig config;
    config.amplitude_x = 3.0;
    config.amplitude_y = 3.0;
    config.period_s = 20.0;
    const std::unique_ptr<Reference> reference =
        MakeReference(config, model.dt_seconds);
    const TrajectoryRecord record =
        Simulate(NoiseFree(60, {0.0, 0.0, 2.0}), *reference, controller);
    for (const TrajectorySample& sample : record.samples) {
      if (!sample.has_control) continue;
      EXPECT_TRUE(model.limits.v.Contains(sample.requested.v)) << sample.step;
      EXPECT_TRUE(model.limits.w.Contains(sample.requested.w_radians))
          << sample.step;
      ASSERT_EQ(sample.plan_controls.size(), 8u);
      for (const Control& u : sample.plan_controls) {
        EXPECT_TRUE(model.limits.v.Contains(u.v));
        EXPECT_TRUE(model.limits.w.Contains(u.w_radians));
      }
    }
  }
}

class CecSolverTest : public ::testing::TestWithParam<CecSolver> {};
INSTANTIATE_TEST_SUITE_P(AllSolvers, CecSolverTest,
                         ::testing::Values(CecSolver::kNormalLm,
                                           CecSolver::kTinySolver,
                                           CecSolver::kProblem));

TEST_P(CecSolverTest, DetoursAroundAnObstacleOnTheReference) {
  CecModel model = OpenModel();
  model.world.obstacles = {{4.0, 0.1, 0.5}};  // the line runs through it
  CecOptions options;
  options.solver = GetParam();
  const CecController controller(options, model);
  const LineReference reference(0.0, 0.0, 0.5, model.dt_seconds);
  const TrajectoryRecord record =
      Simulate(NoiseFree(40, {0.0, 0.0, 0.0}), reference, controller);
  double min_clearance = std::numeric_limits<double>::infinity();
  for (const TrajectorySample& s : record.samples) {
    min_clearance =
        std::min(min_clearance, model.world.Clearance(s.pose.x, s.pose.y));
  }
  EXPECT_GT(min_clearance, 0.02);
  const TrajectorySample& last = record.samples.back();
  EXPECT_GT(last.pose.x, 8.0);  // it got past the obstacle
  EXPECT_NEAR(last.pose.y, 0.0, 0.05);
}

// At an obstacle's edge facing its centre with the reference straight
// behind it (the report's row 13): the first step may not cut through the
// obstacle, so the controller turns in place, then goes round it without
// touching it (no safety filter here); every solver does the same.
TEST_P(CecSolverTest, TurnsInPlaceAtAnObstaclesEdgeAndGoesRoundIt) {
  CecModel model = OpenModel();
  model.world.obstacles = {{4.0, 0.0, 0.5}};
  CecOptions options;
  options.solver = GetParam();
  const CecController controller(options, model);
  const LineReference reference(6.0, 0.0, 0.0, model.dt_seconds);
  const TrajectoryRecord record =
      Simulate(NoiseFree(40, {3.5, 0.0, 0.0}), reference, controller);
  EXPECT_EQ(record.samples[0].control.v, 0.0);
  EXPECT_GT(std::abs(record.samples[0].control.w_radians), 0.5);
  for (const TrajectorySample& s : record.samples) {
    EXPECT_GE(model.world.Clearance(s.pose.x, s.pose.y), 0.0)
        << "step " << s.step;
  }
  const Pose& last = record.samples.back().pose;
  EXPECT_LT(std::hypot(last.x - 6.0, last.y), 0.1);
}

// At an obstacle's edge facing its centre, with the goal a little to one
// side of the line through it: the robot turns towards the goal's side and
// passes the obstacle there, the shorter way round.
TEST_P(CecSolverTest, TurnsTowardsTheGoalsSideOfAnObstacle) {
  CecModel model = OpenModel();
  model.world.obstacles = {{4.0, 0.0, 0.5}};
  CecOptions options;
  options.solver = GetParam();
  const CecController controller(options, model);
  for (double side : {1.0, -1.0}) {
    const LineReference reference(6.0, 0.4 * side, 0.0, model.dt_seconds);
    const TrajectoryRecord record =
        Simulate(NoiseFree(40, {3.5, 0.0, 0.0}), reference, controller);
    EXPECT_EQ(record.samples[0].control.v, 0.0) << "side " << side;
    EXPECT_GT(side * record.samples[0].control.w_radians, 0.5)
        << "side " << side;
    for (const TrajectorySample& s : record.samples) {
      EXPECT_GE(model.world.Clearance(s.pose.x, s.pose.y), 0.0)
          << "side " << side << " step " << s.step;
      if (std::abs(s.pose.x - 4.0) < 0.3) {
        EXPECT_GT(side * s.pose.y, 0.0)
            << "side " << side << " step " << s.step;
      }
    }
    const Pose& last = record.samples.back().pose;
    EXPECT_LT(std::hypot(last.x - 6.0, last.y - 0.4 * side), 0.1)
        << "side " << side;
  }
}

// Making its way back from far away, the plan keeps recovery_margin more
// clearance: pressed against a wall by a still reference 12 m ahead and
// 1 m beyond it, the robot holds off the wall by the margin, and by the
// margin and the recovery margin with it (the penalty is soft: within
// 0.02 m).
TEST_P(CecSolverTest, KeepsTheRecoveryMarginFarFromTheReference) {
  const CecModel model = OpenModel();
  const LineReference reference(12.0, model.world.y_limits.upper + 1.0, 0.0,
                                model.dt_seconds);
  // The closest the robot comes to the wall over steps 20-30, once it
  // drives along it.
  auto off_the_wall = [&](double recovery_margin_m) {
    CecOptions options;
    options.solver = GetParam();
    options.recovery_margin_m = recovery_margin_m;
    const CecController controller(options, model);
    const TrajectoryRecord record =
        Simulate(NoiseFree(30, {0.0, 9.5, 0.0}), reference, controller);
    double closest = std::numeric_limits<double>::infinity();
    for (int step = 20; step <= 30; ++step) {
      closest = std::min(
          closest, model.world.y_limits.upper - record.samples[step].pose.y);
    }
    return closest;
  };
  const double margin_m = CecOptions{}.margin_m;
  const double without = off_the_wall(0.0);
  const double with = off_the_wall(0.06);
  EXPECT_NEAR(without, margin_m, 0.02);
  EXPECT_NEAR(with, margin_m + 0.06, 0.02);
  EXPECT_GT(with - without, 0.04);
}

// Facing a wall 0.14 m away with the reference 5 m behind the robot, every
// way forward costs wall penalty before it gains tracking, and a plan that
// stays put is a local minimum; the controller also solves from turning to
// the reference and driving, so it gets there.
TEST_P(CecSolverTest, LeavesAWallItFacesForAFarReference) {
  const Scenario scenario = [] {
    Scenario s = DefaultScenario();
    s.noise = NoiseKind::kOff;
    return s;
  }();
  CecOptions options = scenario.cec;
  options.solver = GetParam();
  CecModel model = OpenModel();
  model.world = scenario.world;
  const CecController controller(options, model);
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const TrajectoryRecord record = Simulate(
      NoiseFree(80,
                {-2.636262856422257, 1.9439868374405762, 2.585458690350432}),
      *reference, controller);
  int reached = -1;
  for (const TrajectorySample& s : record.samples) {
    EXPECT_GE(scenario.world.Clearance(s.pose.x, s.pose.y), 0.0)
        << "step " << s.step;
    if (reached < 0 && PositionError(s) < 0.2) reached = s.step;
  }
  EXPECT_GE(reached, 0);
  EXPECT_LE(reached, 40);
}

TEST(CecControllerTest, NonFiniteStateGivesABoundedControl) {
  CecModel model = OpenModel();
  model.limits.v = {0.2, 1.0};
  const CecController controller(CecOptions{}, model);
  const std::unique_ptr<ControllerWorkspace> workspace =
      controller.MakeWorkspace();
  const LineReference reference(0.0, 0.0, 0.5, model.dt_seconds);
  ControlRequest request;
  request.pose = {std::nan(""), 0.0, 0.0};
  request.reference = &reference;
  request.reference_pose = reference.At(0);
  ControlDecision decision;
  controller.Compute(request, workspace.get(), &decision);
  EXPECT_EQ(decision.status, SolverStatus::kNonFiniteInput);
  EXPECT_TRUE(model.limits.v.Contains(decision.control.v));
  EXPECT_TRUE(model.limits.w.Contains(decision.control.w_radians));

  // The next finite state is solved normally.
  request.pose = {0.0, 0.1, 0.0};
  controller.Compute(request, workspace.get(), &decision);
  EXPECT_NE(decision.status, SolverStatus::kNonFiniteInput);
  EXPECT_NE(decision.status, SolverStatus::kFailed);
  EXPECT_TRUE(std::isfinite(decision.control.v));
}

TEST_P(CecSolverTest, TracksAStraightLineToNearZeroError) {
  const CecModel model = OpenModel();
  CecOptions options;
  options.solver = GetParam();
  const CecController controller(options, model);
  const LineReference reference(0.0, 0.0, 0.5, model.dt_seconds);
  const TrajectoryRecord record =
      Simulate(NoiseFree(40, {0.0, 0.3, 0.2}), reference, controller);
  for (std::size_t k = 20; k < record.samples.size(); ++k) {
    const TrajectorySample& s = record.samples[k];
    EXPECT_NEAR(s.pose.x, s.reference.x, 1e-3) << k;
    EXPECT_NEAR(s.pose.y, s.reference.y, 1e-3) << k;
  }
  EXPECT_EQ(record.samples[0].plan_poses.size(), 10u);  // T poses planned
}

// The default options are deterministic: cec.time_budget_us is off, so the
// iteration cap alone ends every solve of the default scenario and no step
// reports the time_budget status.
TEST(CecControllerTest, SameSeedGivesTheSameTrajectory) {
  Scenario scenario = DefaultScenario();
  scenario.controller = ControllerKind::kCec;
  SetSteps(40, &scenario);
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const std::unique_ptr<Controller> controller = MakeController(scenario);
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = false;
  const TrajectoryRecord record = Simulate(options, *reference, *controller);
  for (const TrajectorySample& sample : record.samples) {
    if (sample.has_control) {
      EXPECT_NE(sample.status, SolverStatus::kTimeBudget) << sample.step;
    }
  }
  const std::string first = FormatTrajectoryCsv(record);
  const std::string second =
      FormatTrajectoryCsv(Simulate(options, *reference, *controller));
  EXPECT_EQ(first, second);
  options.seed += 1;
  EXPECT_NE(first,
            FormatTrajectoryCsv(Simulate(options, *reference, *controller)));
}

// A time budget that binds ends the solve early with a bounded control and
// the time_budget status, with every solver.
TEST(CecControllerTest, BindingTimeBudgetIsReportedAndStaysBounded) {
  for (const char* solver : {"normal_lm", "tiny_solver", "problem"}) {
    Scenario scenario = DefaultScenario();
    scenario.controller = ControllerKind::kCec;
    ApplyOverride(std::string("cec.solver=") + solver, &scenario);
    ApplyOverride("cec.time_budget_us=0.001", &scenario);
    SetSteps(5, &scenario);
    const std::unique_ptr<Reference> reference =
        MakeReference(scenario.reference, scenario.dt_seconds);
    const std::unique_ptr<Controller> controller = MakeController(scenario);
    const TrajectoryRecord record =
        Simulate(MakeSimulationOptions(scenario), *reference, *controller);
    int budget_steps = 0;
    for (const TrajectorySample& sample : record.samples) {
      if (!sample.has_control) continue;
      budget_steps += sample.status == SolverStatus::kTimeBudget;
      EXPECT_TRUE(scenario.limits.v.Contains(sample.requested.v)) << solver;
      EXPECT_TRUE(scenario.limits.w.Contains(sample.requested.w_radians))
          << solver;
    }
    EXPECT_GT(budget_steps, 0) << solver;
  }
}

TEST(CecScenarioTest, KeysReadBackFromTheResolvedToml) {
  Scenario scenario = DefaultScenario();
  ApplyOverride("cec.horizon=7", &scenario);
  ApplyOverride("cec.Q=[[50, 5], [5, 30]]", &scenario);
  ApplyOverride("cec.R=0.5", &scenario);
  ApplyOverride("cec.margin=0.125", &scenario);
  ApplyOverride("cec.solver=problem", &scenario);
  ApplyOverride("cec.obstacle_lookahead=0.25", &scenario);
  ApplyOverride("cec.recovery_margin=0.1", &scenario);
  ApplyOverride("controller.kind=cec", &scenario);
  EXPECT_EQ(scenario.cec.horizon, 7);
  EXPECT_EQ(scenario.cec.Q(0, 1), 5.0);
  EXPECT_EQ(scenario.cec.margin_m, 0.125);
  EXPECT_EQ(scenario.cec.solver, CecSolver::kProblem);
  EXPECT_EQ(scenario.cec.obstacle_lookahead_m, 0.25);
  EXPECT_EQ(scenario.cec.recovery_margin_m, 0.1);
  const std::string text = FormatScenarioToml(scenario);
  Scenario read_back;
  ApplyScenarioToml(text, "resolved", "", &read_back);
  EXPECT_EQ(FormatScenarioToml(read_back), text);
  EXPECT_EQ(read_back.cec.Q, scenario.cec.Q);
  EXPECT_EQ(read_back.controller, ControllerKind::kCec);
}

TEST(CecScenarioTest, DefaultsEqualTheAssetFile) {
  const Scenario scenario = DefaultScenario();
  Scenario defaults = scenario;
  defaults.cec = CecOptions{};
  EXPECT_EQ(FormatScenarioToml(defaults), FormatScenarioToml(scenario));
}

TEST(CecScenarioTest, RefusesBadValues) {
  Scenario scenario = DefaultScenario();
  EXPECT_THROW(ApplyOverride("cec.horizon=0", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.gamma=1.5", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.Q=[[1, 2], [2, 1]]", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.R=0", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.q=-1", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.margin=-0.1", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.time_budget_us=-1", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.horizn=3", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.solver=ipopt", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("cec.obstacle_lookahead=-1", &scenario),
               InputError);
  EXPECT_THROW(ApplyOverride("cec.recovery_margin=-0.01", &scenario),
               InputError);
  std::string error;
  CecOptions options;
  options.R = Eigen::Matrix2d::Zero();
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("R"), std::string::npos);
}

TEST(CecStepCostTest, RefusesStepsThatCouldOutlastTheLimitUnlessABudgetHolds) {
  CecOptions options;
  EXPECT_TRUE(options.CheckStepCost(nullptr));
  // The default: well under a millisecond a step, even in the worst case.
  EXPECT_LT(WorstCaseStepSeconds(options), 1e-3);
  // The issue's case: 3 steps took over a minute.
  options.horizon = 500;
  options.max_iterations = 1000;
  std::string error;
  EXPECT_FALSE(options.CheckStepCost(&error));
  EXPECT_EQ(error.rfind("max_step_seconds: horizon 500 with max_iterations "
                        "1000 (solver normal_lm) could take up to 10 min a "
                        "step",
                        0),
            0u)
      << error;
  EXPECT_NE(error.find("set time_budget_us"), std::string::npos) << error;
  // A budget holds every step to it; a raised limit lets it run.
  options.time_budget_us = 1e6;
  EXPECT_TRUE(options.CheckStepCost(nullptr));
  options.time_budget_us = 0;
  options.max_step_seconds = 1e3;
  EXPECT_TRUE(options.CheckStepCost(nullptr));
  // The estimate grows with the horizon, the iterations and the solver.
  CecOptions a;
  CecOptions b = a;
  b.horizon = 2 * a.horizon;
  EXPECT_GT(WorstCaseStepSeconds(b), 4 * WorstCaseStepSeconds(a));
  b = a;
  b.max_iterations = 2 * a.max_iterations;
  EXPECT_DOUBLE_EQ(WorstCaseStepSeconds(b), 2 * WorstCaseStepSeconds(a));
  b = a;
  b.solver = CecSolver::kProblem;
  EXPECT_GT(WorstCaseStepSeconds(b), WorstCaseStepSeconds(a));
}

TEST(CecStepCostTest, ControllersAreNotMadeForACostlyStep) {
  Scenario scenario = DefaultScenario();
  ApplyOverride("cec.horizon=500", &scenario);
  ApplyOverride("cec.max_iterations=1000", &scenario);
  try {
    MakeController(scenario, nullptr);
    FAIL() << "made a controller whose step could take ten minutes";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("cec.max_step_seconds: ", 0), 0u)
        << error.what();
  }
  // Given in either order, a budget makes it acceptable.
  ApplyOverride("cec.time_budget_us=200000", &scenario);
  EXPECT_NE(MakeController(scenario, nullptr), nullptr);
}

}  // namespace
}  // namespace safetrack
