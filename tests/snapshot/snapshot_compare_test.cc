#include "src/snapshot/snapshot_compare.h"

#include <gtest/gtest.h>

#include "src/base/input_error.h"
#include "src/run/run_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/trajectory.h"
#include "src/snapshot/snapshot_options.h"

namespace safetrack {
namespace {

RunOutcome ShortRun(bool measure_time) {
  Scenario scenario = DefaultScenario();
  scenario.controller = ControllerKind::kP;
  SetSteps(40, &scenario);
  return RunScenario(scenario, measure_time);
}

TrajectoryComparison Compare(const TrajectoryRecord& golden,
                             const TrajectoryRecord& fresh,
                             const SnapshotOptions& options = {}) {
  return CompareTrajectoryCsv(FormatTrajectoryCsv(golden), "golden.csv",
                              FormatTrajectoryCsv(fresh), "new.csv", options);
}

const ColumnDeviation& Column(const TrajectoryComparison& c,
                              const std::string& name) {
  for (const ColumnDeviation& d : c.columns) {
    if (d.column == name) return d;
  }
  throw std::runtime_error("no column " + name);
}

TEST(SnapshotCompareTest, IdenticalTrajectoriesMatch) {
  const RunOutcome run = ShortRun(false);
  const TrajectoryComparison c = Compare(run.record, run.record);
  EXPECT_TRUE(c.matches());
  EXPECT_EQ(c.first_diverging_step, -1);
  EXPECT_EQ(c.golden_rows, 41);
}

TEST(SnapshotCompareTest, OneMillimetreFailsAndNamesStepAndColumn) {
  const RunOutcome run = ShortRun(false);
  TrajectoryRecord moved = run.record;
  moved.samples[12].pose.y += 1e-3;
  const TrajectoryComparison c = Compare(run.record, moved);
  EXPECT_FALSE(c.matches());
  EXPECT_EQ(c.first_diverging_step, 12);
  EXPECT_EQ(c.first_diverging_column, "y");
  const ColumnDeviation& y = Column(c, "y");
  EXPECT_EQ(y.largest_step, 12);
  EXPECT_NEAR(y.largest, 1e-3, 1e-12);
  EXPECT_EQ(y.exceeding_rows, 1);
  EXPECT_EQ(Column(c, "x").exceeding_rows, 0);
}

TEST(SnapshotCompareTest, DriftAtRoundingLevelPasses) {
  const RunOutcome run = ShortRun(false);
  TrajectoryRecord drifted = run.record;
  for (TrajectorySample& s : drifted.samples) {
    s.pose.x += 2e-5;
    s.pose.theta_radians -= 3e-5;
    s.control.w_radians += 1e-5;
  }
  EXPECT_TRUE(Compare(run.record, drifted).matches());
}

TEST(SnapshotCompareTest, TimingOnlyChangesPass) {
  const RunOutcome untimed = ShortRun(false);
  TrajectoryRecord timed = untimed.record;
  for (TrajectorySample& s : timed.samples) s.solve_us = 17.5 + s.step;
  EXPECT_TRUE(Compare(untimed.record, timed).matches());
  SnapshotOptions strict;
  strict.ignored_columns.clear();
  EXPECT_FALSE(Compare(untimed.record, timed, strict).matches());

  Metrics metrics = untimed.metrics;
  metrics.solve_us_mean = 12.0;
  metrics.wall_s = 0.25;
  const MetricsComparison m = CompareMetricsJson(
      FormatMetricsJson(untimed.metrics), "golden.json",
      FormatMetricsJson(metrics), "new.json", SnapshotOptions());
  EXPECT_TRUE(m.matches());
  EXPECT_EQ(m.ignored_keys, 5);
}

TEST(SnapshotCompareTest, MetricsThatMovedAreListedOldToNew) {
  const RunOutcome run = ShortRun(false);
  Metrics moved = run.metrics;
  moved.position_error_mean += 0.01;
  moved.collisions += 1;
  const MetricsComparison m = CompareMetricsJson(
      FormatMetricsJson(run.metrics), "golden.json", FormatMetricsJson(moved),
      "new.json", SnapshotOptions());
  EXPECT_FALSE(m.matches());
  ASSERT_EQ(m.changes.size(), 2u);
  EXPECT_EQ(m.changes[0].key, "position_error_mean");
  EXPECT_NEAR(m.changes[0].difference, 0.01, 1e-12);
  EXPECT_EQ(m.changes[1].key, "collisions");
  EXPECT_EQ(m.changes[1].fresh, std::to_string(moved.collisions));
}

// A long value (a manifest's list of files) is shown as one short line.
TEST(SnapshotCompareTest, LongValuesAreShownShort) {
  std::string files = "[";
  for (int i = 0; i < 40; ++i) {
    files += std::string(i ? "," : "") + "{\"path\": \"f" + std::to_string(i) +
             ".csv\", \"sha256\": \"0123456789abcdef\"}";
  }
  const std::string golden =
      R"({"files": )" + files +
      R"(], "note": "\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9"})";
  const std::string fresh = R"({"files": [], "note": "x"})";
  const MetricsComparison m =
      CompareMetricsJson(golden, "g.json", fresh, "n.json", SnapshotOptions());
  ASSERT_EQ(m.changes.size(), 2u);
  EXPECT_LT(m.changes[0].golden.size(), 100u);
  EXPECT_NE(m.changes[0].golden.find("(40 items, "), std::string::npos)
      << m.changes[0].golden;
  EXPECT_EQ(m.changes[0].fresh, "[]");
  // Cut between characters, never inside one (each \u00e9 is 2 bytes).
  const std::string& note = m.changes[1].golden;
  const std::size_t dots = note.find("...");
  ASSERT_NE(dots, std::string::npos) << note;
  EXPECT_EQ((dots - 1) % 2, 0u) << note;
}

TEST(SnapshotCompareTest, DifferentColumnsOrKeysCannotBeCompared) {
  const std::string golden = "step,x,y\n0,1,2\n";
  EXPECT_THROW(CompareTrajectoryCsv(golden, "g.csv", "step,x,z\n0,1,2\n",
                                    "n.csv", SnapshotOptions()),
               InputError);
  EXPECT_THROW(CompareTrajectoryCsv(golden, "g.csv", "step,x,y\n0,1\n", "n.csv",
                                    SnapshotOptions()),
               InputError);
  EXPECT_THROW(CompareMetricsJson(R"({"a": 1, "b": 2})", "g.json",
                                  R"({"a": 1})", "n.json", SnapshotOptions()),
               InputError);
  EXPECT_THROW(
      CompareMetricsJson("[1]", "g.json", "{}", "n.json", SnapshotOptions()),
      InputError);
}

// Foreign trajectories: columns are found by name, in any order, and rows
// are named by each file's own step column.
TEST(SnapshotCompareTest, ColumnsAreMatchedByName) {
  const std::string golden = "step,x,y,theta\n0,0,0,0\n1,1,0.5,0.1\n";
  const TrajectoryComparison same = CompareTrajectoryCsv(
      golden, "g.csv", "theta,y,step,x\n0,0,0,0\n0.1,0.5,1,1\n", "n.csv",
      SnapshotOptions());
  EXPECT_TRUE(same.matches());
  ASSERT_EQ(same.columns.size(), 4u);
  EXPECT_EQ(same.columns[1].column, "x");  // the golden's order
  const TrajectoryComparison moved =
      CompareTrajectoryCsv("step,x\n7,1\n8,2\n", "g.csv",
                           "x,step\n1,7\n2.01,8\n", "n.csv", SnapshotOptions());
  EXPECT_FALSE(moved.matches());
  EXPECT_EQ(moved.first_diverging_step, 8);  // the step cell, not the row
  EXPECT_EQ(moved.first_diverging_column, "x");
  EXPECT_NEAR(Column(moved, "x").largest, 0.01, 1e-12);
  // A spreadsheet's byte order mark is not part of the first name.
  EXPECT_TRUE(CompareTrajectoryCsv(golden, "g.csv",
                                   "\xEF\xBB\xBFstep,x,y,theta\n0,0,0,0\n1,"
                                   "1,0.5,0.1\n",
                                   "n.csv", SnapshotOptions())
                  .matches());
}

TEST(SnapshotCompareTest, ExtraColumnsAreReportedWhenAllowed) {
  const std::string golden = "x,y,speed\n0,0,1\n1,2,1\n";
  const std::string fresh = "yaw,y,x,covariance\n5,0,0,1\n6,2,1,1\n";
  try {
    CompareTrajectoryCsv(golden, "g.csv", fresh, "n.csv", SnapshotOptions());
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("cannot compare n.csv with g.csv: it has no column "
                           "'speed' (--allow-extra-columns"),
              std::string::npos)
        << message;
  }
  SnapshotOptions allow;
  allow.allow_extra_columns = true;
  const TrajectoryComparison c =
      CompareTrajectoryCsv(golden, "g.csv", fresh, "n.csv", allow);
  EXPECT_TRUE(c.matches());
  ASSERT_EQ(c.columns.size(), 2u);
  EXPECT_EQ(c.only_in_golden, std::vector<std::string>{"speed"});
  EXPECT_EQ(c.only_in_fresh, (std::vector<std::string>{"yaw", "covariance"}));
  // The common columns are still compared.
  const TrajectoryComparison moved = CompareTrajectoryCsv(
      golden, "g.csv", "yaw,y,x\n5,0,0\n6,2.5,1\n", "n.csv", allow);
  EXPECT_FALSE(moved.matches());
  EXPECT_EQ(moved.first_diverging_column, "y");
  // Nothing in common, or a column named twice, cannot be compared at all.
  EXPECT_THROW(
      CompareTrajectoryCsv(golden, "g.csv", "a,b\n1,2\n", "n.csv", allow),
      InputError);
  try {
    CompareTrajectoryCsv(golden, "g.csv", "x,y,x\n1,2,3\n", "n.csv", allow);
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "n.csv:1: the column 'x' is named twice (columns are matched by "
              "name)");
  }
}

TEST(SnapshotCompareTest, DifferentLengthsDivergeAtTheFirstExtraRow) {
  const TrajectoryComparison c = CompareTrajectoryCsv(
      "step,x\n0,1\n1,2\n", "g.csv", "step,x\n0,1\n1,2\n2,3\n", "n.csv",
      SnapshotOptions());
  EXPECT_FALSE(c.matches());
  EXPECT_EQ(c.first_diverging_step, 2);
}

TEST(SnapshotOptionsTest, TomlSetsTolerancesAndRefusesUnknownKeys) {
  SnapshotOptions options;
  ApplySnapshotToml(
      "[trajectory]\nabs = 0.01\nignore = [\"v*\"]\n"
      "[trajectory.columns.theta]\nrel = 0.5\n"
      "[metrics.keys.collisions]\nabs = 2\n"
      "[image]\npixel_threshold = 10\nmax_differing_fraction = 0.5\n",
      "snapshot.toml", &options);
  EXPECT_EQ(options.ColumnTolerance("x").abs, 0.01);
  EXPECT_EQ(options.ColumnTolerance("theta").abs, 0.01);
  EXPECT_EQ(options.ColumnTolerance("theta").rel, 0.5);
  EXPECT_TRUE(options.IgnoresColumn("v_cmd"));
  EXPECT_FALSE(options.IgnoresColumn("solve_us"));  // the list was replaced
  EXPECT_EQ(options.MetricTolerance("collisions").abs, 2);
  EXPECT_EQ(options.image.pixel_threshold, 10);
  try {
    ApplySnapshotToml("[image]\npixel_treshold = 3\n", "snapshot.toml",
                      &options);
    FAIL() << "accepted an unknown key";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "snapshot.toml:2:1: image.pixel_treshold: unknown key (did "
                 "you mean 'image.pixel_threshold'?)");
  }
  EXPECT_THROW(ApplySnapshotToml("[metrics]\nabs = -1\n", "s.toml", &options),
               InputError);
  EXPECT_THROW(ApplySnapshotToml("[image]\nmax_differing_fraction = 2\n",
                                 "s.toml", &options),
               InputError);
  EXPECT_THROW(ApplySnapshotToml("image = 3\n", "s.toml", &options),
               InputError);
}

TEST(SnapshotOptionsTest, OverridesAndPatterns) {
  SnapshotOptions options;
  ApplySnapshotOverride("trajectory.columns.x.abs=1e-2", &options);
  ApplySnapshotOverride("metrics.ignore=[]", &options);
  EXPECT_EQ(options.ColumnTolerance("x").abs, 1e-2);
  EXPECT_EQ(options.ColumnTolerance("x").rel, options.trajectory.rel);
  EXPECT_FALSE(options.IgnoresMetric("wall_s"));
  EXPECT_THROW(ApplySnapshotOverride("image.bogus=1", &options), InputError);
  EXPECT_THROW(ApplySnapshotOverride("no equals sign", &options), InputError);
  EXPECT_TRUE(MatchesPattern("solve_us_*", "solve_us_p99"));
  EXPECT_TRUE(MatchesPattern("*_max", "heading_error_max"));
  EXPECT_FALSE(MatchesPattern("solve_us_*", "solve_us"));
  EXPECT_TRUE(MatchesPattern("a*b*c", "aXbYbZc"));
}

TEST(SnapshotCompareTest, ColumnOverridesMustNameAColumn) {
  SnapshotOptions options;
  options.columns["thetta"] = Tolerance{1.0, 0.0};
  try {
    CompareTrajectoryCsv("step,theta\n0,1\n", "g.csv", "step,theta\n0,1\n",
                         "n.csv", options);
    FAIL() << "accepted an unknown column";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("did you mean 'theta'"),
              std::string::npos)
        << error.what();
  }
}

TEST(SnapshotCompareTest, GoldenCopiesCarryNoTiming) {
  const RunOutcome timed = ShortRun(true);
  const RunOutcome untimed = ShortRun(false);
  EXPECT_EQ(StripTimingFromCsv(FormatTrajectoryCsv(timed.record), "t.csv"),
            FormatTrajectoryCsv(untimed.record));
  EXPECT_EQ(
      StripTimingFromMetricsJson(FormatMetricsJson(timed.metrics), "m.json"),
      FormatMetricsJson(untimed.metrics));
}

}  // namespace
}  // namespace safetrack
