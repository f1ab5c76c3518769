#include "src/control/gpi/gpi_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "src/scenario/controllers.h"
#include "src/scenario/gpi_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"

namespace safetrack {
namespace {

// The default scenario on the report's grid (a solve of about 0.1 s).
Scenario ReportGridScenario() {
  Scenario scenario = LoadScenario(SAFETRACK_SOURCE_DIR
                                   "/assets/scenarios/pr3-report-grid.toml");
  EXPECT_EQ(scenario.controller, ControllerKind::kGpi);
  return scenario;
}

struct Solved {
  std::unique_ptr<GpiController> controller;
  GpiSolution solution;
};

Solved SolveFor(const Scenario& scenario) {
  GpiProblem problem = MakeScenarioGpiProblem(scenario);
  Solved solved;
  solved.solution = SolveGpi(problem);
  EXPECT_TRUE(solved.solution.converged);
  solved.controller = std::make_unique<GpiController>(
      std::move(problem), solved.solution, scenario.limits);
  return solved;
}

Metrics RunSeed(const Scenario& base, const Controller& controller,
                std::uint64_t seed) {
  Scenario scenario = base;
  scenario.seed = seed;
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = false;
  return ComputeMetrics(Simulate(options, *reference, controller),
                        scenario.world, scenario.limits, scenario.cost);
}

// docs/gpi.md (build/bench/gpi_benchmark, QualityReportGrid): the report's
// grid with the look-ahead over seeds 1-20, the CEC as its fallback off the
// grid: mean position error 0.204 m, no collision, worst clearance 0.271 m,
// although the reference runs 0.3 m deep into the obstacle at (-2, -2).
TEST(GpiControllerTest, ClosedLoopTracksAsDocumented) {
  const Scenario scenario = ReportGridScenario();
  GpiProblem problem = MakeScenarioGpiProblem(scenario);
  const GpiSolution solution = SolveGpi(problem);
  ASSERT_TRUE(solution.converged);
  const GpiController controller(std::move(problem), solution, scenario.limits,
                                 MakeCecController(scenario));
  double error_sum = 0.0;
  double worst_clearance = 1e9;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Metrics metrics = RunSeed(scenario, controller, seed);
    EXPECT_EQ(metrics.collisions, 0) << "seed " << seed;
    error_sum += metrics.position_error_mean;
    worst_clearance = std::min(worst_clearance, metrics.min_clearance);
  }
  EXPECT_NEAR(error_sum / 20, 0.204, 0.03 * 0.204);
  EXPECT_GT(worst_clearance, 0.26);
}

TEST(GpiControllerTest, NearestLookupAppliesThePolicyAtTheNode) {
  Scenario scenario = ReportGridScenario();
  scenario.gpi.lookup = GpiLookup::kNearest;
  const Solved solved = SolveFor(scenario);
  const GpiProblem& problem = solved.controller->problem();
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const int step = 137;  // phase 37
  const Pose r = reference->At(step);
  ControlRequest request;
  request.step = step;
  request.reference_pose = r;
  request.reference = reference.get();
  // 0.31 m right, 0.58 m below and 0.6 rad left of the reference: nearest
  // nodes 0.3, -0.6 and 2 pi / 11.
  request.pose = {r.x + 0.31, r.y - 0.58, r.theta_radians + 0.6};
  ControlDecision decision;
  solved.controller->Compute(request, nullptr, &decision);
  const int layer = 37;
  EXPECT_EQ(solved.controller->LayerFor(step, r.theta_radians), layer);
  const std::size_t state = problem.StateIndex(
      layer, problem.x_axis.Nearest(0.3), problem.y_axis.Nearest(-0.6), 6);
  const Control expected = problem.ControlAt(solved.solution.policy[state]);
  EXPECT_EQ(decision.control.v, expected.v);
  EXPECT_EQ(decision.control.w_radians, expected.w_radians);
  EXPECT_EQ(decision.status, SolverStatus::kOk);
}

TEST(GpiControllerTest, LookaheadIsFiniteInsideTheLimitsAndHandlesNaN) {
  const Scenario scenario = ReportGridScenario();
  const Solved solved = SolveFor(scenario);
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  std::unique_ptr<ControllerWorkspace> workspace =
      solved.controller->MakeWorkspace();
  ControlRequest request;
  request.reference = reference.get();
  ControlDecision decision;
  for (int step = 0; step < 100; step += 7) {
    request.step = step;
    request.reference_pose = reference->At(step);
    request.pose = {request.reference_pose.x + 0.2 * std::sin(step),
                    request.reference_pose.y - 0.1,
                    request.reference_pose.theta_radians + step};
    solved.controller->Compute(request, workspace.get(), &decision);
    EXPECT_TRUE(scenario.limits.v.Contains(decision.control.v));
    EXPECT_TRUE(scenario.limits.w.Contains(decision.control.w_radians));
    EXPECT_EQ(decision.status, SolverStatus::kOk);
  }
  request.pose.x = std::nan("");
  solved.controller->Compute(request, workspace.get(), &decision);
  EXPECT_EQ(decision.status, SolverStatus::kNonFiniteInput);
  EXPECT_TRUE(std::isfinite(decision.control.v));
}

TEST(GpiControllerTest, HeadingVariantUsesTheNearestReferenceHeading) {
  Scenario scenario = ReportGridScenario();
  scenario.gpi.layers = GpiLayerKind::kHeading;
  scenario.gpi.error_points = {5, 5};
  scenario.gpi.heading_points = 5;
  const Solved solved = SolveFor(scenario);
  EXPECT_EQ(solved.controller->problem().layer_count(), 11);
  // Layer l has alpha_l = 2 pi (l - 5) / 11.
  EXPECT_EQ(solved.controller->LayerFor(3, 0.1), 5);
  EXPECT_EQ(solved.controller->LayerFor(3, 2 * 3.14159 / 11 + 0.1), 6);
  EXPECT_EQ(solved.controller->LayerFor(3, 3.1), 10);  // 10 pi / 11 = 2.86
  EXPECT_EQ(solved.controller->LayerFor(3, 3.2), 0);   // wraps to -10 pi / 11
}

}  // namespace
}  // namespace safetrack
