#include "src/control/gpi/gpi_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "src/control/gpi/gpi_problem.h"
#include "src/model/reference.h"
#include "tests/control/gpi/circle_gpi_problem.h"

namespace safetrack {
namespace {

// x' = x + dt u + w, w ~ N(0, sigma^2), cost x^2 + u^2, discount gamma: a
// 1-D single integrator, as the heading variant with one reference heading
// (alpha = 0), one heading node, one y node and w fixed at 0.
GpiProblem SingleIntegrator(double sigma, double gamma) {
  GpiOptions options;
  options.layers = GpiLayerKind::kHeading;
  options.heading_layers = 1;
  options.error_extent_m = {2.0, 1.0};
  options.error_points = {201, 1};
  options.error_power = 1.0;
  options.heading_points = 1;
  options.v_points = 255;
  options.w_points = 1;
  options.gamma = gamma;
  options.Q = Eigen::Matrix2d::Identity();
  options.q = 0.0;
  options.R = Eigen::Matrix2d::Identity();
  options.threshold = 1e-10;
  options.evaluation_sweeps = 1;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  const CircleReference reference(ReferenceConfig{}, 0.5);
  ControlLimits limits;
  limits.v = {-2.0, 2.0};
  limits.w = {0.0, 0.0};
  return MakeGpiProblem(options, reference, World{}, limits, 0.5,
                        {sigma, 0.0, 0.0});
}

// A small phase problem: a circle of 20 steps through an obstacle.
GpiProblem SmallPhaseProblem(int evaluation_sweeps, double threshold) {
  GpiOptions options;
  options.error_extent_m = {1.2, 1.2};
  options.error_points = {15, 15};
  options.error_power = 1.5;
  options.heading_points = 12;
  options.heading_power = 1.0;
  options.v_points = 4;
  options.w_points = 5;
  options.gamma = 0.8;
  options.collision_cost = 1000.0;
  options.threshold = threshold;
  options.evaluation_sweeps = evaluation_sweeps;
  return CircleGpiProblem(options, 10.0, 0.3);
}

TEST(GpiSolverTest, SingleIntegratorMatchesTheClosedForm) {
  // V(x) = P x^2 + c with P = 1 + gamma P / (1 + gamma P dt^2) and
  // c = gamma P sigma^2 / (1 - gamma); u*(x) = -gamma P dt x / (1 + gamma P
  // dt^2).
  const double gamma = 0.9;
  const double sigma = 0.1;
  const double dt = 0.5;
  const GpiProblem problem = SingleIntegrator(sigma, gamma);
  const GpiSolution solution = SolveGpi(problem);
  ASSERT_TRUE(solution.converged);
  double p = 1.0;
  for (int i = 0; i < 200; ++i) p = 1 + gamma * p / (1 + gamma * p * dt * dt);
  const double c = gamma * p * sigma * sigma / (1 - gamma);
  const double gain = gamma * p * dt / (1 + gamma * p * dt * dt);
  for (int ix = 0; ix < problem.x_axis.size(); ++ix) {
    const double x = problem.x_axis.node(ix);
    if (std::abs(x) > 1.0) continue;
    const std::size_t s = problem.StateIndex(0, ix, 0, 0);
    // The grid adds its own interpolation variance (about h^2 / 4 with
    // h = 0.02), so V is a little above the closed form.
    EXPECT_NEAR(solution.value[s], p * x * x + c, 0.005) << "x " << x;
    EXPECT_GE(solution.value[s], p * x * x + c - 1e-6);
    EXPECT_NEAR(problem.ControlAt(solution.policy[s]).v, -gain * x, 0.02)
        << "x " << x;
  }
}

TEST(GpiSolverTest, ValueIterationAndGpiAgreeOnTheConvergedValue) {
  const GpiProblem vi = SmallPhaseProblem(1, 1e-7);
  const GpiProblem gpi = SmallPhaseProblem(15, 1e-7);
  const GpiSolution a = SolveGpi(vi);
  const GpiSolution b = SolveGpi(gpi);
  ASSERT_TRUE(a.converged);
  ASSERT_TRUE(b.converged);
  EXPECT_LE(b.iterations, a.iterations);
  // Both are within threshold * gamma / (1 - gamma) of the fixed point.
  double worst = 0.0;
  int differing = 0;
  for (std::size_t s = 0; s < a.value.size(); ++s) {
    worst = std::max(worst, std::abs(a.value[s] - b.value[s]));
    if (a.policy[s] != b.policy[s]) ++differing;
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(differing, static_cast<int>(a.value.size() / 1000));
}

TEST(GpiSolverTest, ResultIsBitIdenticalWhateverTheThreadCount) {
  const GpiProblem problem = SmallPhaseProblem(4, 1e-3);
  GpiSolveOptions options;
  options.max_iterations = 8;
  options.threads = 1;
  const GpiSolution one = SolveGpi(problem, options);
  for (int threads : {2, 3, 7}) {
    options.threads = threads;
    const GpiSolution many = SolveGpi(problem, options);
    ASSERT_EQ(many.value.size(), one.value.size());
    EXPECT_EQ(std::memcmp(many.value.data(), one.value.data(),
                          one.value.size() * sizeof(double)),
              0)
        << threads << " threads";
    EXPECT_EQ(many.policy, one.policy) << threads << " threads";
    EXPECT_EQ(many.residual, one.residual);
  }
}

TEST(GpiSolverTest, ReportsProgressOnLongSolves) {
  const GpiProblem problem = SmallPhaseProblem(1, 1e-9);
  std::ostringstream progress;
  GpiSolveOptions options;
  options.progress = &progress;
  options.progress_interval_seconds = 0.0;
  options.max_iterations = 3;
  const GpiSolution solution = SolveGpi(problem, options);
  EXPECT_EQ(solution.iterations, 3);
  EXPECT_FALSE(solution.converged);
  EXPECT_NE(progress.str().find("gpi: iteration 3, 3 sweeps, residual"),
            std::string::npos)
      << progress.str();
}

TEST(GpiSolverTest, CollisionStatesCostMore) {
  const GpiProblem problem = SmallPhaseProblem(10, 1e-3);
  const GpiSolution solution = SolveGpi(problem);
  // Layer 5: the reference is at (0, 1), inside the obstacle; an error of
  // (0, 0.6) puts the robot at (0, 1.6), clear of it.
  const int center = problem.x_axis.size() / 2;
  const int heading = problem.heading_axis.size() / 2;
  const int clear = problem.y_axis.Nearest(0.6);
  const double inside =
      solution.value[problem.StateIndex(5, center, center, heading)];
  const double outside =
      solution.value[problem.StateIndex(5, center, clear, heading)];
  EXPECT_GT(inside, problem.collision_cost);
  EXPECT_LT(outside, inside);
}

}  // namespace
}  // namespace safetrack
