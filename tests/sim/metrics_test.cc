#include "src/sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "src/base/angles.h"

namespace safetrack {
namespace {

// Three rows with hand-computable errors against a fixed reference.
TrajectoryRecord ThreeRows() {
  TrajectoryRecord record;
  auto add = [&record](Pose pose, Pose ref, bool control, double us) {
    TrajectorySample s;
    s.step = static_cast<int>(record.samples.size());
    s.pose = pose;
    s.reference = ref;
    s.has_control = control;
    s.control = {0.5, -1.0};
    s.requested = s.control;
    s.solve_us = us;
    record.samples.push_back(s);
  };
  add({0.0, 0.0, 0.0}, {3.0, 4.0, 0.0}, true, 10.0);      // error 5
  add({1.0, 1.0, 2 * kPi}, {1.0, 1.0, 0.0}, true, 30.0);  // 0, heading 2pi
  add({2.0, 2.0, 0.5}, {2.0, 2.0, 0.0}, false, NAN);      // final row
  record.wall_seconds = 0.25;
  return record;
}

TEST(MetricsTest, PositionAndHeadingErrors) {
  const Metrics m =
      ComputeMetrics(ThreeRows(), World{}, ControlLimits{}, StageCost{});
  EXPECT_EQ(m.steps, 2);
  EXPECT_DOUBLE_EQ(m.position_error_mean, 5.0 / 3);
  EXPECT_DOUBLE_EQ(m.position_error_rms, std::sqrt(25.0 / 3));
  EXPECT_DOUBLE_EQ(m.position_error_max, 5.0);
  EXPECT_NEAR(m.heading_error_mean, 0.5 / 3, 1e-12);  // 2 pi wraps to 0
  EXPECT_DOUBLE_EQ(m.heading_error_max, 0.5);
}

TEST(MetricsTest, StarterErrorComparesTheNextStateWithThisReference) {
  const Metrics m =
      ComputeMetrics(ThreeRows(), World{}, ControlLimits{}, StageCost{});
  // ||x_1 - ref_0|| = ||(-2, -3, 2 pi)||, ||x_2 - ref_1|| = ||(1, 1, 0.5)||.
  const double first = std::sqrt(4 + 9 + 4 * kPi * kPi);
  const double second = std::sqrt(1 + 1 + 0.25);
  EXPECT_NEAR(m.starter_error, first + second, 1e-12);
  EXPECT_NEAR(m.starter_error_wrapped, std::sqrt(13.0) + second, 1e-12);
}

TEST(MetricsTest, CostsUseTheStageWeights) {
  StageCost cost;
  cost.Q = 2.0 * Eigen::Matrix2d::Identity();
  cost.q = 3.0;
  cost.R = Eigen::Matrix2d::Identity();
  cost.gamma = 0.5;
  const Metrics m = ComputeMetrics(ThreeRows(), World{}, ControlLimits{}, cost);
  const double effort = 0.25 + 1.0;
  EXPECT_DOUBLE_EQ(m.control_effort, 2 * effort);
  // Stage 0: 2 * 25 + 0 + effort; stage 1: 0 + 3 (1 - cos 2 pi)^2 ~ 0.
  EXPECT_NEAR(m.discounted_cost, (50 + effort) + 0.5 * effort, 1e-12);
}

TEST(MetricsTest, ClearanceAndCollisions) {
  World world;
  world.obstacles = {{2.0, 2.0, 0.5}};
  const Metrics m =
      ComputeMetrics(ThreeRows(), world, ControlLimits{}, StageCost{});
  EXPECT_EQ(m.collisions, 1);  // the final row sits at the obstacle centre
  EXPECT_DOUBLE_EQ(m.min_clearance, -0.5);
}

TEST(MetricsTest, SolveTimeStatisticsSkipUnmeasuredSteps) {
  const Metrics m =
      ComputeMetrics(ThreeRows(), World{}, ControlLimits{}, StageCost{});
  EXPECT_DOUBLE_EQ(m.solve_us_mean, 20.0);
  EXPECT_DOUBLE_EQ(m.solve_us_median, 20.0);
  EXPECT_DOUBLE_EQ(m.solve_us_p99, 10.0 + 0.99 * 20.0);  // numpy's linear
  EXPECT_DOUBLE_EQ(m.solve_us_max, 30.0);
  EXPECT_EQ(m.status_counts[static_cast<int>(SolverStatus::kOk)], 2);
}

TEST(MetricsTest, JsonIsFlatWithStableKeysAndNullForUnmeasured) {
  TrajectoryRecord record = ThreeRows();
  record.wall_seconds = NAN;
  Metrics m = ComputeMetrics(record, World{}, ControlLimits{}, StageCost{});
  m.controller = "p";
  const nlohmann::json json = nlohmann::json::parse(FormatMetricsJson(m));
  for (const char* key :
       {"starter_error", "starter_error_wrapped", "position_error_mean",
        "position_error_rms", "position_error_max", "heading_error_mean",
        "heading_error_max", "collisions", "min_clearance", "control_effort",
        "discounted_cost", "solve_us_mean", "solve_us_median", "solve_us_p99",
        "solve_us_max", "wall_s", "steps", "seed", "controller"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_TRUE(json["wall_s"].is_null());
  EXPECT_EQ(json["controller"], "p");
  for (const auto& item : json.items()) {
    EXPECT_FALSE(item.value().is_object() || item.value().is_array());
  }
}

// The one list of metrics: it is metrics.json, key for key in order, and
// what FormatMetricsJson writes reads back to the same numbers.
TEST(MetricsTest, FieldsAreTheJsonKeysAndRoundTrip) {
  Metrics m =
      ComputeMetrics(ThreeRows(), World{}, ControlLimits{}, StageCost{});
  m.collisions = 3;
  m.status_counts[2] = 7;
  m.seed = 12;
  m.controller = "cec";
  m.noise = "off";
  m.solve_us_p99 = NAN;  // not measured: null
  const std::string text = FormatMetricsJson(m);
  const nlohmann::ordered_json json = nlohmann::ordered_json::parse(text);
  const std::vector<MetricField>& fields = MetricFields();
  ASSERT_EQ(json.size(), fields.size() + 3);
  auto item = json.begin();
  for (const MetricField& field : fields) {
    EXPECT_EQ(item.key(), field.name);
    EXPECT_EQ(item.value().is_number_integer(), field.integer) << field.name;
    ++item;
  }
  EXPECT_EQ(item.key(), "seed");
  EXPECT_EQ(FindMetricField("status_max_iterations")->get(m), 7.0);
  EXPECT_EQ(FindMetricField("nonsense"), nullptr);

  Metrics back;
  ASSERT_TRUE(ParseMetricsJson(text, &back));
  EXPECT_EQ(FormatMetricsJson(back), text);
  EXPECT_TRUE(std::isnan(back.solve_us_p99));
  EXPECT_EQ(back.wall_s, 0.25);
  EXPECT_EQ(back.controller, "cec");
  // Not what FormatMetricsJson writes: refused.
  Metrics ignored;
  EXPECT_FALSE(ParseMetricsJson("{\"collisions\": 1}", &ignored));
  EXPECT_FALSE(ParseMetricsJson("[1, 2]", &ignored));
  EXPECT_FALSE(ParseMetricsJson("{", &ignored));
  nlohmann::ordered_json wrong = json;
  wrong["collisions"] = 1.5;
  EXPECT_FALSE(ParseMetricsJson(wrong.dump(), &ignored));
  wrong = json;
  wrong["extra"] = 1;
  EXPECT_FALSE(ParseMetricsJson(wrong.dump(), &ignored));
}

// A trajectory from elsewhere measures what it holds and no more: without
// a reference no errors, without a world no collisions or clearance,
// without requests no clipping, without solver columns no status counts.
TEST(MetricsTest, WhatTheRecordLacksIsNotMeasured) {
  TrajectoryRecord record = ThreeRows();
  record.wall_seconds = NAN;
  RecordContent content{false, true, false, false, false, false, false};
  const Metrics m = ComputeMetrics(record, World::None(), ControlLimits{},
                                   StageCost{}, content);
  for (const char* name :
       {"starter_error", "position_error_mean", "position_error_max",
        "heading_error_mean", "discounted_cost", "collisions", "min_clearance",
        "clipped_steps", "safety_interventions", "status_ok", "iterations_mean",
        "iterations_max", "wall_s"}) {
    EXPECT_FALSE(IsMeasured(*FindMetricField(name), m)) << name;
  }
  // Controls were given: their effort is u'Ru, 8 (0.25 + 1) per step.
  EXPECT_DOUBLE_EQ(m.control_effort, 2 * 8.0 * 1.25);
  EXPECT_TRUE(IsMeasured(*FindMetricField("solve_us_median"), m));
  EXPECT_EQ(m.steps, 2);
  // Written as null, and read back so.
  const std::string text = FormatMetricsJson(m);
  const nlohmann::json json = nlohmann::json::parse(text);
  EXPECT_TRUE(json["collisions"].is_null());
  EXPECT_TRUE(json["position_error_mean"].is_null());
  EXPECT_EQ(json["control_effort"], 20.0);
  Metrics back;
  ASSERT_TRUE(ParseMetricsJson(text, &back));
  EXPECT_EQ(back.unmeasured_counts, m.unmeasured_counts);
  EXPECT_EQ(FormatMetricsJson(back), text);
  // Setting a count measures it again.
  FindMetricField("collisions")->set(&back, 4);
  EXPECT_EQ(FindMetricField("collisions")->get(back), 4.0);
}

// Rows whose reference is absent (NaN) are left out of the errors rather
// than making them NaN.
TEST(MetricsTest, ErrorsOverTheRowsThatHaveAReference) {
  TrajectoryRecord record = ThreeRows();
  record.samples[1].reference = {NAN, NAN, NAN};
  const Metrics m =
      ComputeMetrics(record, World{}, ControlLimits{}, StageCost{});
  EXPECT_DOUBLE_EQ(m.position_error_mean, 5.0 / 2);  // rows 0 and 2
  EXPECT_DOUBLE_EQ(m.position_error_max, 5.0);
  EXPECT_DOUBLE_EQ(m.heading_error_mean, 0.5 / 2);
}

TEST(MetricsTest, UnitsAreDefinedOnce) {
  EXPECT_EQ(MetricUnit("position_error_mean"), "m");
  EXPECT_EQ(MetricUnit("min_clearance"), "m");
  EXPECT_EQ(MetricUnit("heading_error_max"), "rad");
  EXPECT_EQ(MetricUnit("solve_us_p99"), "µs");
  EXPECT_EQ(MetricUnit("wall_s"), "s");
  EXPECT_EQ(MetricUnit("collisions"), "steps");
  EXPECT_EQ(MetricUnit("safety_interventions"), "steps");
  EXPECT_EQ(MetricUnit("starter_error"), "");
  EXPECT_EQ(MetricUnit("controller"), "");
}

// Figures title their axes by these names: every metric has one of its own
// (not its key, and no two alike), and only the clearance may be negative.
TEST(MetricsTest, EveryMetricHasADisplayNameAndARange) {
  std::set<std::string> seen;
  for (const MetricField& field : MetricFields()) {
    const std::string display = MetricDisplayName(field.name);
    if (field.name != "steps") EXPECT_NE(display, field.name);
    EXPECT_TRUE(seen.insert(display).second) << display;
    EXPECT_EQ(IsNonNegativeMetric(field.name), field.name != "min_clearance")
        << field.name;
  }
  EXPECT_EQ(MetricDisplayName("position_error_mean"), "mean position error");
  EXPECT_EQ(MetricDisplayName("status_converged"),
            "steps solved \"converged\"");
  EXPECT_EQ(MetricDisplayName("no_such_metric"), "no_such_metric");
  EXPECT_FALSE(IsNonNegativeMetric("no_such_metric"));
}

}  // namespace
}  // namespace safetrack
