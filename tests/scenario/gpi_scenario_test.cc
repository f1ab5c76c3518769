#include <gtest/gtest.h>

#include <string>

#include "src/base/input_error.h"
#include "src/control/gpi/gpi_problem.h"
#include "src/scenario/gpi_job.h"
#include "src/scenario/scenario.h"

namespace safetrack {
namespace {

std::string RefusedOverride(const std::string& assignment) {
  Scenario scenario = DefaultScenario();
  try {
    ApplyOverride(assignment, &scenario);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << assignment << " was accepted";
  return "";
}

TEST(GpiScenarioTest, DefaultsEqualTheEmbeddedScenario) {
  const GpiOptions defaults;
  const GpiOptions& embedded = DefaultScenario().gpi;
  EXPECT_EQ(embedded.layers, defaults.layers);
  EXPECT_EQ(embedded.error_extent_m, defaults.error_extent_m);
  EXPECT_EQ(embedded.error_points, defaults.error_points);
  EXPECT_EQ(embedded.error_power, defaults.error_power);
  EXPECT_EQ(embedded.heading_points, defaults.heading_points);
  EXPECT_EQ(embedded.heading_power, defaults.heading_power);
  EXPECT_EQ(embedded.v_points, defaults.v_points);
  EXPECT_EQ(embedded.w_points, defaults.w_points);
  EXPECT_EQ(embedded.gamma, defaults.gamma);
  EXPECT_EQ(embedded.Q, defaults.Q);
  EXPECT_EQ(embedded.q, defaults.q);
  EXPECT_EQ(embedded.R, defaults.R);
  EXPECT_EQ(embedded.collision_cost, defaults.collision_cost);
  EXPECT_EQ(embedded.collision_margin_m, defaults.collision_margin_m);
  EXPECT_EQ(embedded.threshold, defaults.threshold);
  EXPECT_EQ(embedded.evaluation_sweeps, defaults.evaluation_sweeps);
  EXPECT_EQ(embedded.max_iterations, defaults.max_iterations);
  EXPECT_EQ(embedded.lookup, defaults.lookup);
  EXPECT_EQ(embedded.lookahead_v_points, defaults.lookahead_v_points);
  EXPECT_EQ(embedded.lookahead_w_points, defaults.lookahead_w_points);
  EXPECT_EQ(embedded.policy_path, "");
}

TEST(GpiScenarioTest, ResolvedScenarioReadsBackToTheSameProblem) {
  Scenario scenario = DefaultScenario();
  for (const char* assignment :
       {"controller.kind=gpi", "gpi.layers=heading", "gpi.heading_layers=7",
        "gpi.error_extent=[2.5, 1.25]", "gpi.error_points=[15, 9]",
        "gpi.error_power=1.5", "gpi.Q=[[100, 10], [10, 50]]",
        "gpi.lookup=nearest", "gpi.policy=\"some/where.policy\"",
        "gpi.collision_margin=0.125"}) {
    ApplyOverride(assignment, &scenario);
  }
  Scenario read = DefaultScenario();
  ApplyScenarioToml(FormatScenarioToml(scenario), "resolved.toml", "", &read);
  EXPECT_EQ(FormatScenarioToml(read), FormatScenarioToml(scenario));
  EXPECT_EQ(read.controller, ControllerKind::kGpi);
  EXPECT_EQ(read.gpi.layers, GpiLayerKind::kHeading);
  EXPECT_EQ(read.gpi.error_points[1], 9);
  EXPECT_EQ(read.gpi.Q(0, 1), 10.0);
  EXPECT_EQ(read.gpi.lookup, GpiLookup::kNearest);
  EXPECT_EQ(read.gpi.policy_path, "some/where.policy");
  EXPECT_EQ(ProblemHash(MakeScenarioGpiProblem(read)),
            ProblemHash(MakeScenarioGpiProblem(scenario)));
}

TEST(GpiScenarioTest, RefusesBadValues) {
  EXPECT_NE(RefusedOverride("gpi.gamma=1").find("(0, 1)"), std::string::npos);
  EXPECT_NE(RefusedOverride("gpi.error_points=[21.5, 21]")
                .find("expected two whole numbers"),
            std::string::npos);
  EXPECT_NE(RefusedOverride("gpi.v_points=300").find("gpi.v_points"),
            std::string::npos);
  EXPECT_NE(RefusedOverride("gpi.layers=time").find("phase"),
            std::string::npos);
  EXPECT_NE(
      RefusedOverride("gpi.evaluation_sweep=3").find("gpi.evaluation_sweeps"),
      std::string::npos);
  EXPECT_NE(RefusedOverride("gpi.error_extent=[0, 1]").find("positive"),
            std::string::npos);
}

TEST(GpiScenarioTest, PhaseLayersNeedAPeriodicReference) {
  Scenario scenario = DefaultScenario();
  ApplyOverride("reference.kind=circle", &scenario);
  ApplyOverride("reference.period_s=10.2", &scenario);  // 20.4 steps
  try {
    MakeScenarioGpiProblem(scenario);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("layers = \"heading\""),
              std::string::npos)
        << error.what();
  }
}

TEST(GpiScenarioTest, NoNoiseMeansNoSmoothingAndAnotherHash) {
  Scenario scenario = DefaultScenario();
  const GpiProblem noisy = MakeScenarioGpiProblem(scenario);
  scenario.noise = NoiseKind::kOff;
  const GpiProblem quiet = MakeScenarioGpiProblem(scenario);
  EXPECT_EQ(quiet.sigma[0], 0.0);
  EXPECT_EQ(noisy.sigma[0], 0.04);
  EXPECT_EQ(noisy.layer_count(), 100);
  EXPECT_NE(ProblemHash(noisy), ProblemHash(quiet));
  EXPECT_NE(GpiCachePath(scenario, noisy), GpiCachePath(scenario, quiet));
}

}  // namespace
}  // namespace safetrack
