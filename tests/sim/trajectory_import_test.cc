#include "src/sim/trajectory_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "src/base/input_error.h"
#include "src/run/run_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"

namespace safetrack {
namespace {

constexpr double kPi = 3.14159265358979323846;

ImportedTrajectory Csv(const std::string& text,
                       TrajectoryImportOptions options = {}) {
  return ParseTrajectory(text, "log.csv", TrajectoryFormat::kCsv, options);
}

std::string ErrorOf(const std::string& text,
                    TrajectoryFormat format = TrajectoryFormat::kCsv) {
  try {
    ParseTrajectory(text, "log.csv", format, {});
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(TrajectoryImportTest, ColumnsAreFoundByNameAndAlias) {
  const ImportedTrajectory in =
      Csv("battery,yaw,time,y,x\n12.5,0.25,10.0,2,1\n12.4,0.5,10.2,3,1.5\n");
  ASSERT_EQ(in.record.samples.size(), 2u);
  EXPECT_TRUE(in.has_heading);
  EXPECT_TRUE(in.has_time);
  EXPECT_FALSE(in.content.reference);
  EXPECT_FALSE(in.content.controls);
  const TrajectorySample& s = in.record.samples[1];
  EXPECT_EQ(s.step, 1);
  EXPECT_EQ(s.t_seconds, 10.2);
  EXPECT_EQ(s.pose.x, 1.5);
  EXPECT_EQ(s.pose.y, 3.0);
  EXPECT_EQ(s.pose.theta_radians, 0.5);
  EXPECT_TRUE(std::isnan(s.reference.x));
  EXPECT_FALSE(s.has_control);
  ASSERT_EQ(in.extra.size(), 1u);
  EXPECT_EQ(in.extra[0].name, "battery");
  EXPECT_EQ(in.extra[0].values[1], 12.4);
  // Degrees, and a tab-separated file.
  TrajectoryImportOptions degrees;
  degrees.degrees = true;
  const ImportedTrajectory tsv = ParseTrajectory(
      "x\ty\theading\n0\t0\t90\n", "log.tsv", TrajectoryFormat::kTsv, degrees);
  EXPECT_NEAR(tsv.record.samples[0].pose.theta_radians, kPi / 2, 1e-15);
  EXPECT_EQ(TrajectoryFormatOf("a/b.TSV"), TrajectoryFormat::kTsv);
  EXPECT_EQ(TrajectoryFormatOf("a/b.jsonl"), TrajectoryFormat::kJsonLines);
  EXPECT_EQ(TrajectoryFormatOf("a/b.txt"), TrajectoryFormat::kTum);
  EXPECT_EQ(TrajectoryFormatOf("a/b.csv"), TrajectoryFormat::kCsv);
}

// Without a heading column the heading is the direction of motion: on a
// circle sampled evenly, exactly the tangent (the chord through the two
// neighbours is parallel to it), continuous through full turns; held where
// the robot stands still.
TEST(TrajectoryImportTest, HeadingFromMotionIsTheTangent) {
  std::string text = "x,y\n";
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / 40;  // two and a half turns
    text += std::to_string(3 + 2 * std::cos(a)) + "," +
            std::to_string(-1 + 2 * std::sin(a)) + "\n";
  }
  // Printed with 6 decimals: the tangent within what they keep.
  const ImportedTrajectory in = Csv(text);
  EXPECT_FALSE(in.has_heading);
  for (int k = 1; k + 1 < n; ++k) {
    const double a = 2 * kPi * k / 40;
    EXPECT_NEAR(in.record.samples[k].pose.theta_radians, a + kPi / 2, 1e-5)
        << k;
  }
  const ImportedTrajectory still = Csv("x,y\n0,0\n1,1\n1,1\n1,1\n1,2\n");
  const auto heading = [&](int k) {
    return still.record.samples[k].pose.theta_radians;
  };
  EXPECT_DOUBLE_EQ(heading(0), kPi / 4);
  EXPECT_DOUBLE_EQ(heading(2), heading(1));  // stood still: held
  EXPECT_DOUBLE_EQ(heading(4), kPi / 2);
}

TEST(TrajectoryImportTest, TimeFromTheFileStepsOrRows) {
  // Non-uniform times are kept as they are.
  const ImportedTrajectory timed = Csv("t,x,y\n0,0,0\n0.1,1,0\n0.35,2,0\n");
  EXPECT_EQ(timed.record.samples[2].t_seconds, 0.35);
  TrajectoryImportOptions options;
  options.dt_seconds = 0.1;
  const ImportedTrajectory stepped = Csv("step,x,y\n10,0,0\n12,1,0\n", options);
  EXPECT_DOUBLE_EQ(stepped.record.samples[1].t_seconds, 1.2);
  EXPECT_EQ(stepped.record.samples[1].step, 1);  // rows count from 0
  const ImportedTrajectory rows = Csv("x,y\n0,0\n1,0\n2,0\n", options);
  EXPECT_FALSE(rows.has_time);
  EXPECT_DOUBLE_EQ(rows.record.samples[2].t_seconds, 0.2);
}

TEST(TrajectoryImportTest, ReferenceAndControls) {
  const ImportedTrajectory in =
      Csv("x,y,x_ref,y_ref,v,w\n0,0,0,1,0.5,0.1\n1,0,1,1,0.4,0.2\n2,0,2,1,,\n");
  EXPECT_TRUE(in.content.reference);
  EXPECT_TRUE(in.content.controls);
  EXPECT_EQ(in.record.samples[1].reference.y, 1.0);
  // theta_ref from the reference's motion.
  EXPECT_DOUBLE_EQ(in.record.samples[1].reference.theta_radians, 0.0);
  EXPECT_TRUE(in.record.samples[1].has_control);
  EXPECT_EQ(in.record.samples[1].control.w_radians, 0.2);
  EXPECT_FALSE(in.record.samples[2].has_control);
}

TEST(TrajectoryImportTest, TumPosesAsEvoReadsThem) {
  const double yaw = 0.7;
  const std::string qz = std::to_string(std::sin(yaw / 2));
  const std::string qw = std::to_string(std::cos(yaw / 2));
  const ImportedTrajectory in = ParseTrajectory(
      "# timestamp tx ty tz qx qy qz qw\n"
      "1700000000.0 1.0 2.0 9.0 0 0 " +
          qz + " " + qw +
          "\n"
          "1700000000.5  1.5  2.5  9.0  0 0 " +
          qz + " " + qw + "\n",
      "run.tum", TrajectoryFormat::kTum, {});
  ASSERT_EQ(in.record.samples.size(), 2u);
  EXPECT_DOUBLE_EQ(in.record.samples[1].t_seconds, 1700000000.5);
  EXPECT_EQ(in.record.samples[1].pose.x, 1.5);
  EXPECT_NEAR(in.record.samples[1].pose.theta_radians, yaw, 1e-6);
  EXPECT_EQ(ErrorOf("1 2 3\n", TrajectoryFormat::kTum),
            "log.csv:1: expected 8 fields (timestamp tx ty tz qx qy qz qw), "
            "found 3");
}

TEST(TrajectoryImportTest, JsonLinesWithTheCsvKeys) {
  const ImportedTrajectory in = ParseTrajectory(
      "{\"t\": 0, \"x\": 1, \"y\": 2, \"theta\": 0.5}\n"
      "{\"y\": 3, \"x\": 1.5, \"t\": 0.25, \"theta\": 0.75, \"note\": "
      "\"ok\"}\n",
      "log.jsonl", TrajectoryFormat::kJsonLines, {});
  ASSERT_EQ(in.record.samples.size(), 2u);
  EXPECT_EQ(in.record.samples[1].pose.y, 3.0);
  EXPECT_EQ(in.record.samples[1].t_seconds, 0.25);
  EXPECT_EQ(
      ErrorOf("{\"x\": 1, \"y\": \"up\"}\n", TrajectoryFormat::kJsonLines),
      "log.csv:1: key 'y': expected a number, found 'up'");
  // Found by trajectory_import_fuzzer: a reference absent from a row got a
  // heading from motion (0), so it did not read back as absent.
  const ImportedTrajectory gap =
      Csv("x,y,x_ref,y_ref\n0,0,,10\n1,0,1,1\n2,0,2,1\n");
  EXPECT_TRUE(std::isnan(gap.record.samples[0].reference.theta_radians));
  EXPECT_DOUBLE_EQ(gap.record.samples[1].reference.theta_radians, 0.0);
  const std::string written = FormatTrajectoryCsv(gap.record);
  EXPECT_EQ(FormatTrajectoryCsv(Csv(written).record), written);
  // Found by trajectory_import_fuzzer: a number JSON cannot hold threw
  // nlohmann's out_of_range, not a message.
  EXPECT_NE(ErrorOf("{\"u\": 1e3080, \"x\": 1, \"y\": 2}\n",
                    TrajectoryFormat::kJsonLines)
                .find("log.csv:1: not a JSON object: "),
            std::string::npos);
}

TEST(TrajectoryImportTest, BadInputsNameTheLineAndColumn) {
  EXPECT_EQ(ErrorOf("y,theta\n0,0\n"),
            "log.csv:1: no column 'x' (a trajectory needs at least x and y; "
            "found 2 columns)");
  EXPECT_EQ(ErrorOf("x,y,x\n0,0,0\n"),
            "log.csv:1: the column 'x' appears twice");
  EXPECT_EQ(ErrorOf("x,y,theta,yaw\n0,0,0,0\n"),
            "log.csv:1: the columns 'theta' and 'yaw' both say the same "
            "thing; keep one");
  EXPECT_EQ(ErrorOf("x,y\n0,0\n1,zero\n"),
            "log.csv:3: column 2 ('y'): expected a number, found 'zero'");
  EXPECT_EQ(ErrorOf("t,x,y\n1,0,0\n0.5,1,0\n"),
            "log.csv:3: column 1 ('t'): time runs backwards (rows must be in "
            "time order)");
  EXPECT_EQ(ErrorOf("x,y,x_ref\n0,0,0\n"),
            "log.csv:1: a reference needs both x_ref and y_ref");
  EXPECT_EQ(ErrorOf("x,y\n"), "log.csv: no rows after the header");
  EXPECT_EQ(ErrorOf("x,y\n0,0,1\n"),
            "log.csv:2: expected 2 fields as in the header, found 3");
  EXPECT_EQ(ErrorOf("x,y\n0,inf\n"),
            "log.csv:2: column 2 ('y'): expected a finite number");
}

// Every trajectory safetrack writes reads back unchanged.
TEST(TrajectoryImportTest, SafetracksOwnTrajectoriesReadBackUnchanged) {
  for (ControllerKind kind : {ControllerKind::kP, ControllerKind::kCec}) {
    Scenario scenario = DefaultScenario();
    scenario.controller = kind;
    SetSteps(60, &scenario);
    const RunOutcome run = RunScenario(scenario, true);
    const std::string text = FormatTrajectoryCsv(run.record);
    const ImportedTrajectory in =
        ParseTrajectory(text, "trajectory.csv", TrajectoryFormat::kCsv, {});
    EXPECT_EQ(FormatTrajectoryCsv(in.record), text);
    EXPECT_TRUE(in.has_heading && in.has_time && in.content.reference &&
                in.content.controls && in.content.requested &&
                in.content.safety && in.content.solver);
    EXPECT_TRUE(in.extra.empty());
    // Its metrics from the file alone are the run's own, but for what only
    // the run knew (its limits) and could not have measured (wall time).
    RecordContent content = in.content;
    content.limits = true;
    Metrics from_file = ComputeMetrics(in.record, scenario.world,
                                       scenario.limits, scenario.cost, content);
    from_file.seed = run.metrics.seed;
    from_file.controller = run.metrics.controller;
    from_file.noise = run.metrics.noise;
    Metrics expected = run.metrics;
    expected.wall_s = NAN;
    EXPECT_EQ(FormatMetricsJson(from_file), FormatMetricsJson(expected));
  }
}

}  // namespace
}  // namespace safetrack
