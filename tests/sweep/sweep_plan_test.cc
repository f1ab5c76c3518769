#include "src/sweep/sweep_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "src/base/input_error.h"
#include "src/sweep/sweep_report.h"
#include "src/sweep/sweep_shard.h"

namespace safetrack {
namespace {

ExpandedSweep Parse(const std::string& text,
                    const SweepLoadOptions& options = {}) {
  return ParseSweep(text, "test.toml", "", options);
}

std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

constexpr const char* kGridSweep = R"(
name = "grid"
set = ["controller.kind=p", "time.duration=5"]
seeds = [4, 2, 9]

[[case]]
name = "slow"
set = ["p.k_v=0.3"]

[[case]]
name = "fast"
set = ["p.k_v=0.9"]

[[grid]]
key = "p.k_w"
values = [0.5, 1, 2]

[[grid]]
keys = ["noise.stream", "robot.start"]
values = [["off", [1, 0, 0]], ["default", [2, 0, 0.5]]]
labels = ["quiet", "noisy"]
)";

TEST(SweepPlanTest, ExpandsCasesTimesGridTimesSeedsInOrder) {
  const ExpandedSweep sweep = Parse(kGridSweep);
  const SweepPlan& plan = sweep.plan;
  ASSERT_EQ(plan.cases.size(), 2u * 3u * 2u);
  ASSERT_EQ(sweep.scenarios.size(), plan.cases.size());
  EXPECT_EQ(plan.seeds, (std::vector<std::uint64_t>{4, 2, 9}));
  EXPECT_EQ(plan.run_count(), 36u);
  // File cases slowest, then the first axis, then the second.
  const std::vector<std::string> names = {
      "slow p.k_w=0.5 quiet", "slow p.k_w=0.5 noisy", "slow p.k_w=1 quiet",
      "slow p.k_w=1 noisy",   "slow p.k_w=2 quiet",   "slow p.k_w=2 noisy",
      "fast p.k_w=0.5 quiet", "fast p.k_w=0.5 noisy", "fast p.k_w=1 quiet",
      "fast p.k_w=1 noisy",   "fast p.k_w=2 quiet",   "fast p.k_w=2 noisy"};
  for (std::size_t c = 0; c < names.size(); ++c) {
    EXPECT_EQ(plan.cases[c].name, names[c]);
  }
  // The overrides reached each case's scenario.
  const Scenario& first = sweep.scenarios[0];
  EXPECT_EQ(first.controller, ControllerKind::kP);
  EXPECT_EQ(first.steps(), 10);
  EXPECT_DOUBLE_EQ(first.p.k_v, 0.3);
  EXPECT_DOUBLE_EQ(first.p.k_w, 0.5);
  EXPECT_EQ(first.noise, NoiseKind::kOff);
  EXPECT_DOUBLE_EQ(first.start.x, 1.0);
  const Scenario& last = sweep.scenarios[11];
  EXPECT_DOUBLE_EQ(last.p.k_v, 0.9);
  EXPECT_DOUBLE_EQ(last.p.k_w, 2.0);
  EXPECT_EQ(last.noise, NoiseKind::kDefault);
  EXPECT_DOUBLE_EQ(last.start.x, 2.0);
  EXPECT_DOUBLE_EQ(last.start.theta_radians, 0.5);
  // Runs are case-major, seeds in the file's order.
  EXPECT_EQ(plan.case_of(0), 0u);
  EXPECT_EQ(plan.seed_of(0), 4u);
  EXPECT_EQ(plan.seed_of(1), 2u);
  EXPECT_EQ(plan.case_of(5), 1u);
  EXPECT_EQ(plan.seed_of(5), 9u);
  EXPECT_EQ(plan.case_of(35), 11u);
}

TEST(SweepPlanTest, SeedsAsCountOrRangeAndTheSeedsFlag) {
  EXPECT_EQ(Parse("seeds = 3").plan.seeds,
            (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(Parse("seeds = {first = 10, count = 2}").plan.seeds,
            (std::vector<std::uint64_t>{10, 11}));
  SweepLoadOptions options;
  options.seed_count = 4;
  EXPECT_EQ(Parse("seeds = [7]", options).plan.seeds,
            (std::vector<std::uint64_t>{1, 2, 3, 4}));
  // No cases and no grid: one case named after the sweep.
  const ExpandedSweep single = Parse("name = \"solo\"\nseeds = 2");
  ASSERT_EQ(single.plan.cases.size(), 1u);
  EXPECT_EQ(single.plan.cases[0].name, "solo");
}

TEST(SweepPlanTest, RefusesBadFilesNamingTheLineAndKey) {
  EXPECT_NE(ErrorOf("sedes = 3").find("did you mean"), std::string::npos);
  EXPECT_NE(ErrorOf("seeds = [1, 2, 1]").find("seed 1 is listed twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf("metrics = [\"position_eror_mean\"]")
                .find("did you mean \"position_error_mean\""),
            std::string::npos);
  const std::string bad_set =
      ErrorOf("[[case]]\nname = \"a\"\nset = [\"time.dt=-1\"]");
  EXPECT_NE(bad_set.find("test.toml:3:"), std::string::npos) << bad_set;
  EXPECT_NE(bad_set.find("time.dt: expected a positive number"),
            std::string::npos)
      << bad_set;
  EXPECT_NE(ErrorOf("[[case]]\nname = \"a\"\n[[case]]\nname = \"a\"")
                .find("two cases are named \"a\""),
            std::string::npos);
  EXPECT_NE(ErrorOf("[[case]]\nname = \"a\"\nreported = 3")
                .find("needs reported_metric"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[[grid]]\nkeys = [\"p.k_v\", \"p.k_w\"]\nvalues = [1]")
                .find("expected an array of 2 values"),
            std::string::npos);
  EXPECT_NE(ErrorOf("set = [\"noise.stream=numpy-legacy\"]\n"
                    "seeds = [5000000000]")
                .find("takes seeds up to 4294967295"),
            std::string::npos);
}

// A few hundred bytes of grid expanded into 10^8 resolved scenarios
// (minutes, then out of memory), and 64 axes of 2 values overflowed the
// point count to 0, accepting a plan without cases; the first timed out
// sweep_fuzzer, the second failed its check that a plan has cases. (The
// keys are told apart: one key on two axes is refused on its own; the size
// is checked before any key is applied.)
TEST(SweepPlanTest, RefusesGridsOfMoreThanTenThousandCases) {
  auto grid = [](int axes, const std::string& values) {
    std::string text;
    for (int a = 0; a < axes; ++a) {
      text += "[[grid]]\nname = \"a" + std::to_string(a) + "\"\nkey = \"p.k_v" +
              std::to_string(a) + "\"\nvalues = " + values + "\n";
    }
    return text;
  };
  const std::string ten = "[0, 1, 2, 3, 4, 5, 6, 7, 8, 9]";
  for (const std::string& text :
       {grid(8, ten), grid(64, "[0, 1]"),
        "[[case]]\nname = \"a\"\n[[case]]\nname = \"b\"\n" + grid(4, ten)}) {
    EXPECT_NE(ErrorOf(text).find("more than 10000 cases"), std::string::npos)
        << ErrorOf(text);
  }
}

TEST(SweepPlanTest, ReportTableFileHasTheReportsFourteenRows) {
  const ExpandedSweep sweep = LoadSweep(std::string(SAFETRACK_SOURCE_DIR) +
                                        "/assets/sweeps/pr3-table.toml");
  const SweepPlan& plan = sweep.plan;
  ASSERT_EQ(plan.cases.size(), 14u);
  EXPECT_EQ(plan.seeds.size(), 100u);
  EXPECT_EQ(plan.reported_metric, "starter_error_wrapped");
  EXPECT_NE(std::find(plan.metrics.begin(), plan.metrics.end(),
                      "position_error_mean"),
            plan.metrics.end());
  struct Row {
    double gamma;
    int horizon;
    double Q, q, R, x0, y0, reported;
  };
  const Row rows[14] = {{0.9, 3, 100, 50, 8, 1.5, 0, 92.516},
                        {0.9, 5, 100, 50, 8, 1.5, 0, 108},
                        {0.9, 7, 100, 50, 8, 1.5, 0, 110.57},
                        {0.9, 10, 100, 50, 8, 1.5, 0, 111.96},
                        {0.9, 3, 1, 50, 8, 1.5, 0, 364},
                        {0.9, 3, 100, 1, 8, 1.5, 0, 969},
                        {0.9, 3, 100, 50, 1, 1.5, 0, 107},
                        {0.9, 3, 300, 150, 24, 1.5, 0, 94},
                        {0.95, 3, 100, 50, 8, 1.5, 0, 94},
                        {1, 3, 100, 50, 8, 1.5, 0, 96.59},
                        {0.8, 3, 100, 50, 8, 1.5, 0, 88},
                        {0.9, 3, 100, 50, 8, 2, 0, 91.103},
                        {0.9, 3, 100, 50, 8, -2, -2.5, 107},
                        {0.9, 3, 100, 50, 8, 3, -3, 107}};
  for (int i = 0; i < 14; ++i) {
    SCOPED_TRACE(i + 1);
    const Scenario& s = sweep.scenarios[i];
    EXPECT_EQ(plan.cases[i].name, std::to_string(i + 1));
    EXPECT_EQ(s.controller, ControllerKind::kCec);
    EXPECT_DOUBLE_EQ(s.cec.gamma, rows[i].gamma);
    EXPECT_EQ(s.cec.horizon, rows[i].horizon);
    EXPECT_DOUBLE_EQ(s.cec.Q(0, 0), rows[i].Q);
    EXPECT_DOUBLE_EQ(s.cec.Q(1, 1), rows[i].Q);
    EXPECT_DOUBLE_EQ(s.cec.q, rows[i].q);
    EXPECT_DOUBLE_EQ(s.cec.R(0, 0), rows[i].R);
    EXPECT_DOUBLE_EQ(s.start.x, rows[i].x0);
    EXPECT_DOUBLE_EQ(s.start.y, rows[i].y0);
    EXPECT_DOUBLE_EQ(plan.cases[i].reported, rows[i].reported);
  }
}

TEST(SweepPlanTest, ControllerComparisonFileParses) {
  const ExpandedSweep sweep = LoadSweep(std::string(SAFETRACK_SOURCE_DIR) +
                                        "/assets/sweeps/controllers.toml");
  std::set<std::string> controllers;
  for (const Scenario& s : sweep.scenarios) {
    controllers.insert(std::string(ToString(s.controller)));
  }
  EXPECT_EQ(controllers, (std::set<std::string>{"p", "cec", "gpi"}));
}

TEST(SweepPlanTest, ShardsAreDisjointAndCoverEveryRun) {
  for (std::size_t runs : {0u, 1u, 7u, 36u, 1400u}) {
    for (int count : {1, 2, 3, 4, 7, 50}) {
      std::vector<int> owners(runs, 0);
      for (int index = 0; index < count; ++index) {
        const std::vector<std::size_t> shard = ShardRuns(runs, index, count);
        EXPECT_TRUE(std::is_sorted(shard.begin(), shard.end()));
        for (std::size_t run : shard) {
          ASSERT_LT(run, runs);
          ++owners[run];
        }
        // Balanced: sizes differ by at most one.
        EXPECT_LE(shard.size(), runs / count + 1);
        EXPECT_GE(shard.size(), runs / count);
      }
      for (std::size_t run = 0; run < runs; ++run) {
        EXPECT_EQ(owners[run], 1) << runs << " runs, " << count << " shards";
      }
    }
  }
}

TEST(SweepPlanTest, ParsesShardsAndSlurmArrays) {
  int index = -1;
  int count = -1;
  ParseShard("2/4", &index, &count);
  EXPECT_EQ(index, 2);
  EXPECT_EQ(count, 4);
  for (const char* bad : {"4/4", "-1/3", "1/0", "1", "a/b", "1/2x", "/2"}) {
    EXPECT_THROW(ParseShard(bad, &index, &count), InputError) << bad;
  }
  EXPECT_FALSE(SlurmArrayShard(nullptr, "4", nullptr, nullptr, &index, &count));
  ASSERT_TRUE(SlurmArrayShard("3", "4", "0", "1", &index, &count));
  EXPECT_EQ(index, 3);
  EXPECT_EQ(count, 4);
  ASSERT_TRUE(SlurmArrayShard("5", "4", "2", nullptr, &index, &count));
  EXPECT_EQ(index, 3);
  ASSERT_TRUE(SlurmArrayShard("4", "3", "0", "2", &index, &count));
  EXPECT_EQ(index, 2);
  EXPECT_THROW(SlurmArrayShard("3", nullptr, nullptr, nullptr, &index, &count),
               InputError);
  EXPECT_THROW(SlurmArrayShard("9", "4", "0", "1", &index, &count), InputError);
}

TEST(SweepPlanTest, PlanJsonRoundTripsAndDetectsChanges) {
  const SweepPlan plan = Parse(kGridSweep).plan;
  const std::string text = FormatPlanJson(plan, 1, 3);
  const PlanFile file = ParsePlanJson(text, "plan.json");
  EXPECT_EQ(file.hash, PlanHash(plan));
  EXPECT_EQ(file.shard_index, 1);
  EXPECT_EQ(file.shard_count, 3);
  EXPECT_EQ(FormatPlanJson(file.plan, 1, 3), text);
  std::string changed = text;
  changed.replace(changed.find("\"slow p.k_w=0.5 quiet\""), 6, "\"SLOW");
  EXPECT_THROW(ParsePlanJson(changed, "plan.json"), InputError);
  // Any change to the file gives another plan.
  SweepLoadOptions options;
  options.seed_count = 2;
  EXPECT_NE(PlanHash(Parse(kGridSweep, options).plan), PlanHash(plan));
  options = {};
  options.measure_time = false;
  EXPECT_NE(PlanHash(Parse(kGridSweep, options).plan), PlanHash(plan));
}

TEST(SweepPlanTest, RefusesMoreRunsThanMaxRunsSayingWhatTheyCost) {
  const std::string grid =
      "[[grid]]\nkey = \"p.k_v\"\nvalues = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, "
      "0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 2]\n";
  const std::string big = "name = \"big\"\nseeds = 100000\n";
  const std::string error = ErrorOf(big + grid);
  EXPECT_NE(error.find("test.toml:2:9: seeds: 20 cases x 100000 seeds are "
                       "2000000 runs (about 4.8e+08 simulated steps), more "
                       "than max_runs = 1000000"),
            std::string::npos)
      << error;
  // The file may allow more, up to the ceiling.
  const ExpandedSweep allowed =
      Parse("name = \"big\"\nmax_runs = 2000000\nseeds = 100000\n" + grid);
  EXPECT_EQ(allowed.plan.run_count(), 2'000'000u);
  EXPECT_NE(ErrorOf("name = \"big\"\nmax_runs = 1000000000\nseeds = 2\n")
                .find("max_runs"),
            std::string::npos);
  // max_runs is not part of the plan: raising it changes no hash.
  EXPECT_EQ(PlanHash(Parse("name = \"s\"\nmax_runs = 5\nseeds = 2\n").plan),
            PlanHash(Parse("name = \"s\"\nseeds = 2\n").plan));
}

TEST(SweepPlanTest, APlanJsonOfMoreRunsThanASweepMayHaveIsRefused) {
  // A forged plan.json with a correct hash (it is easy to recompute) must
  // not make a merge size anything by its runs.
  auto plan_of = [](std::size_t cases, std::size_t seeds) {
    SweepPlan plan;
    plan.name = "forged";
    plan.metrics = {"collisions"};
    for (std::size_t c = 0; c < cases; ++c) {
      plan.cases.push_back({std::to_string(c), NAN, "", {}});
    }
    for (std::size_t s = 1; s <= seeds; ++s) plan.seeds.push_back(s);
    return FormatPlanJson(plan, 0, 1);
  };
  for (const std::string& text :
       {plan_of(10'001, 1), plan_of(10'000, 10'001)}) {
    try {
      ParsePlanJson(text, "plan.json");
      FAIL() << "accepted a plan of more runs than a sweep may have";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("more than a sweep may have"),
                std::string::npos)
          << error.what();
    }
  }
  EXPECT_NO_THROW(ParsePlanJson(plan_of(3, 4), "plan.json"));
}

TEST(SweepPlanTest, APlanJsonSeedOrShardThatIsNotAnUnsignedIntegerIsRefused) {
  // The fuzzer's finding: nlohmann converted the float 2e106 to an integer
  // without a check (undefined behaviour).
  const std::string text = FormatPlanJson(Parse(kGridSweep).plan, 0, 1);
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\n    4,", "\n    2e106,"},
        {"\n    4,", "\n    -4,"},
        {"\"index\": 0", "\"index\": 0.5"},
        {"\"count\": 1", "\"count\": 1e300"}}) {
    std::string changed = text;
    ASSERT_NE(changed.find(from), std::string::npos) << from;
    changed.replace(changed.find(from), from.size(), to);
    EXPECT_THROW(ParsePlanJson(changed, "plan.json"), InputError) << to;
  }
}

// A column per grid axis (and its labels' column), then the file's
// `columns` keys read from each case's resolved scenario; kept through
// plan.json and out of the hash of plans without columns.
TEST(SweepPlanTest, GridAxesAndNamedKeysAreColumns) {
  const ExpandedSweep sweep = Parse(
      "columns = [\"cec.gamma\", \"robot.start\"]\n"
      "[[case]]\nname = \"a\"\nset = [\"cec.gamma=0.8\"]\n"
      "[[case]]\nname = \"b\"\n"
      "[[grid]]\nkey = \"cec.horizon\"\nvalues = [4, 6]\n"
      "[[grid]]\nname = \"margin\"\nkey = \"cec.margin\"\n"
      "values = [0.02, 0.1]\nlabels = [\"tight\", \"wide\"]\n");
  const SweepPlan& plan = sweep.plan;
  EXPECT_EQ(plan.column_names,
            (std::vector<std::string>{"cec.horizon", "margin", "margin_label",
                                      "cec.gamma", "robot.start"}));
  ASSERT_EQ(plan.cases.size(), 8u);
  EXPECT_EQ(plan.cases[0].name, "a cec.horizon=4 tight");
  EXPECT_EQ(plan.cases[0].columns,
            (std::vector<std::string>{"4", "0.02", "tight", "0.8",
                                      "[1.5,0,1.5707963267948966]"}));
  EXPECT_EQ(plan.cases[7].columns[0], "6");
  EXPECT_EQ(plan.cases[7].columns[2], "wide");
  EXPECT_EQ(plan.cases[7].columns[3], "0.95");  // b keeps the default gamma
  const PlanFile back = ParsePlanJson(FormatPlanJson(plan, 0, 1), "plan.json");
  EXPECT_EQ(back.plan.column_names, plan.column_names);
  EXPECT_EQ(back.plan.cases[5].columns, plan.cases[5].columns);
  // In summary.json as numbers where they are numbers.
  std::vector<RunRecord> records;
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    RunRecord record;
    record.run = c;
    record.case_name = plan.cases[c].name;
    records.push_back(record);
  }
  const nlohmann::json summary =
      nlohmann::json::parse(FormatSummaryJson(plan, Summarize(plan, records)));
  EXPECT_EQ(summary["cases"][0]["columns"]["cec.horizon"], 4.0);
  EXPECT_EQ(summary["cases"][0]["columns"]["margin_label"], "tight");
  EXPECT_EQ(summary["cases"][0]["columns"]["robot.start"],
            "[1.5,0,1.5707963267948966]");
  // Without columns, plan.json is as before (its hash unchanged).
  const SweepPlan plain = Parse("[[case]]\nname = \"a\"\n").plan;
  EXPECT_TRUE(plain.column_names.empty());
  EXPECT_EQ(FormatPlanJson(plain, 0, 1).find("columns"), std::string::npos);
}

// What would be silently ambiguous is refused, naming the line.
TEST(SweepPlanTest, RefusesTheAmbiguous) {
  EXPECT_EQ(ErrorOf("[[grid]]\nkey = \"cec.horizon\"\nvalues = [5]\n"
                    "[[grid]]\nkey = \"cec.horizon\"\nvalues = [10]\n"),
            "test.toml:5:7: grid[2].key: cec.horizon is already varied by "
            "grid[1]; give each key one axis (an axis may set several keys "
            "together with keys = [...])");
  EXPECT_EQ(ErrorOf("[[case]]\nname = \"a\"\n"
                    "set = [\"cec.horizon=3\", \"cec.horizon = 5\"]\n"),
            "test.toml:3:25: case[1].set: cec.horizon is set twice in this "
            "list; set each key once");
  EXPECT_EQ(
      ErrorOf("set = [\"cec.R=1\", \"cec.R=2\"]\n").find("cec.R is set twice"),
      0u + std::string("test.toml:1:20: set: ").size());
  EXPECT_NE(ErrorOf("[[grid]]\nkey = \"cec.horizon\"\nvalues = [5, 6]\n"
                    "labels = [\"five\"]\n")
                .find("expected 2 strings, one per value"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("columns = [\"cec.horizon\"]\n[[grid]]\n"
                    "key = \"cec.horizon\"\nvalues = [5, 6]\n"),
            "test.toml:1:11: columns: the column cec.horizon is named twice (a "
            "grid axis is a column already)");
  EXPECT_EQ(ErrorOf("baseline = \"q\"\n[[case]]\nname = \"p\"\n"),
            "test.toml:1:12: baseline: no case is named \"q\" (the cases: p)");
  EXPECT_NE(ErrorOf("columns = [\"cec.nonsense\"]\n")
                .find("columns: cec.nonsense: not a scenario key with a value"),
            std::string::npos);
}

// A refusal to mix two sweeps says what differs, not only two hashes.
TEST(SweepPlanTest, PlanDifferenceSaysWhatDiffers) {
  const std::string base =
      "seeds = 20\n[[case]]\nname = \"a\"\nset = [\"cec.horizon=5\"]\n";
  const SweepPlan plan = Parse(base).plan;
  EXPECT_EQ(PlanDifference(plan, Parse(base).plan), "");
  SweepLoadOptions more;
  more.seed_count = 40;
  EXPECT_EQ(PlanDifference(plan, Parse(base, more).plan),
            "the seeds differ (1 ... 20 there, 1 ... 40 here)");
  SweepPlan untimed = plan;
  untimed.measure_time = false;
  EXPECT_EQ(PlanDifference(plan, untimed),
            "timing differs (on there, off here: --no-timing)");
  const SweepPlan other =
      Parse("seeds = 20\n[[case]]\nname = \"a\"\nset = [\"cec.horizon=6\"]\n")
          .plan;
  const std::string difference = PlanDifference(plan, other);
  EXPECT_EQ(difference.rfind("case \"a\" differs in its scenario at line ", 0),
            0u)
      << difference;
  EXPECT_NE(difference.find("`horizon = 5` there, `horizon = 6` here"),
            std::string::npos)
      << difference;
}

// --keep-runs names the runs' folders by case, safely and uniquely.
TEST(SweepPlanTest, KeptRunsAreNamedByCase) {
  SweepPlan plan;
  plan.cases = {{"p", NAN, "", {}},
                {"cec.horizon=5 tight", NAN, "", {}},
                {"cec.horizon=5/tight", NAN, "", {}},
                {"../up", NAN, "", {}},
                {std::string(100, 'x'), NAN, "", {}}};
  EXPECT_EQ(KeptRunNames(plan),
            (std::vector<std::string>{"p", "cec.horizon=5_tight",
                                      "cec.horizon=5_tight~2", "_.._up",
                                      std::string(80, 'x')}));
}

// A grid of two axes, the second labelled, with a [figures] table after
// (its first key on line 12).
std::string FiguresSweep(const std::string& figures) {
  return "set = [\"controller.kind=p\", \"time.duration=5\"]\n"
         "seeds = 2\n"
         "metrics = [\"position_error_mean\", \"collisions\"]\n"
         "[[grid]]\nkey = \"cec.horizon\"\nvalues = [5, 10]\n"
         "[[grid]]\nkey = \"cec.margin\"\nvalues = [0.04, 0.08]\n"
         "labels = [\"tight\", \"loose\"]\n"
         "[figures]\n" +
         figures;
}

TEST(SweepPlanTest, AFiguresTableGroupsAndStylesTheFigures) {
  const SweepPlan plan =
      Parse(FiguresSweep("metrics = [\"collisions\"]\n"
                         "x = \"cec.margin_label\"\nseries = \"cec.horizon\"\n"
                         "style = \"column\"\nwidth = \"3.3in\"\n"
                         "height = 180\nfont_size = 7.5\ndpi = 600\n"
                         "text_as_text = true\n"))
          .plan;
  const SweepFigureSettings& f = plan.figures;
  EXPECT_EQ(f.metrics, (std::vector<std::string>{"collisions"}));
  EXPECT_EQ(f.x, "cec.margin_label");
  EXPECT_EQ(FigureAxisColumn(f.x, plan.column_names), "cec.margin");
  EXPECT_EQ(f.series, "cec.horizon");
  EXPECT_TRUE(f.facet.empty());
  EXPECT_EQ(f.style.preset, FigureStylePreset::kColumn);
  EXPECT_NEAR(*f.style.width_pt, 237.6, 1e-9);
  EXPECT_EQ(f.style.height_pt, 180.0);
  EXPECT_EQ(f.style.font_size_pt, 7.5);
  EXPECT_EQ(f.style.dpi, 600.0);
  EXPECT_EQ(f.style.text_as_text, true);
  EXPECT_EQ(Parse(FiguresSweep("metrics = \"all\"\n")).plan.figures.metrics,
            plan.metrics);
}

TEST(SweepPlanTest, AFiguresTableRefusesWhatItCannotDraw) {
  struct Bad {
    const char* figures;
    const char* message;
  };
  for (const Bad& bad : {
           Bad{"x = \"cec.horizn\"\n",
               "test.toml:12:5: figures.x: no column \"cec.horizn\" (the "
               "columns: cec.horizon, cec.margin, cec.margin_label); did you "
               "mean \"cec.horizon\"?"},
           Bad{"x = \"cec.margin\"\nseries = \"cec.margin_label\"\n",
               "test.toml:13:10: figures.series: \"cec.margin_label\" is the "
               "axis `x` already names"},
           Bad{"metrics = [\"position_error_rms\"]\n",
               "test.toml:12:12: figures.metrics: no summarized metric "
               "\"position_error_rms\" (the summarized metrics: "
               "position_error_mean, collisions)"},
           Bad{"metrics = []\n",
               "figures.metrics: expected \"all\" or a "
               "non-empty array"},
           Bad{"width = \"3.5 in\"\n",
               "test.toml:12:9: figures.width: expected a length such as "
               "\"3.5in\""},
           Bad{"width = \"0.2in\"\n",
               "test.toml:12:9: figures.width: expected a length from 36 pt "
               "(0.5 in) to 2880 pt (40 in), found the string \"0.2in\""},
           Bad{"dpi = 5\n",
               "test.toml:12:7: figures.dpi: expected a number "
               "from 10 to 1200, found 5"},
           Bad{"style = \"poster\"\n", "figures.style"},
           Bad{"colour = \"red\"\n", "figures.colour"},
       }) {
    const std::string error = ErrorOf(FiguresSweep(bad.figures));
    EXPECT_NE(error.find(bad.message), std::string::npos)
        << bad.figures << " -> " << error;
  }
}

// The settings survive plan.json, which merge reads, but are not in the
// hash: drawing a sweep otherwise keeps its records. A plan without them
// writes no "figures" at all.
TEST(SweepPlanTest, FigureSettingsSurvivePlanJsonOutsideTheHash) {
  const SweepPlan plain = Parse(FiguresSweep("")).plan;
  EXPECT_TRUE(plain.figures.empty());
  EXPECT_EQ(FormatPlanJson(plain, 0, 1).find("\"figures\""), std::string::npos);
  const SweepPlan styled =
      Parse(FiguresSweep("x = \"cec.margin\"\nstyle = \"page\"\n"
                         "width = \"6in\"\n"))
          .plan;
  EXPECT_EQ(PlanHash(styled), PlanHash(plain));
  EXPECT_EQ(PlanDifference(plain, styled), "");
  const std::string text = FormatPlanJson(styled, 0, 1);
  const PlanFile file = ParsePlanJson(text, "plan.json");
  EXPECT_EQ(file.plan.figures.x, "cec.margin");
  EXPECT_EQ(file.plan.figures.style.preset, FigureStylePreset::kPage);
  EXPECT_EQ(file.plan.figures.style.width_pt, 432.0);
  EXPECT_EQ(FormatPlanJson(file.plan, 0, 1), text);
  // A plan.json whose figures are out of range is refused as a file is.
  nlohmann::ordered_json json = nlohmann::ordered_json::parse(text);
  json["figures"]["width_pt"] = 1.0;
  try {
    ParsePlanJson(json.dump(), "plan.json");
    ADD_FAILURE() << "a 1 pt figure width was read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("plan.json: figures.width"),
              std::string::npos)
        << error.what();
  }
  json["figures"]["width_pt"] = 300.0;
  json["figures"]["x"] = "nope";
  EXPECT_THROW(ParsePlanJson(json.dump(), "plan.json"), InputError);
}

// table_statistic: the tables' cells, checked with the file's line, kept in
// plan.json only when not the mean, and outside the hash as [figures] is.
TEST(SweepPlanTest, TheTableStatisticIsAChoiceOutsideTheHash) {
  const std::string base =
      "set = [\"controller.kind=p\", \"time.duration=5\"]\nseeds = 2\n"
      "[[case]]\nname = \"a\"\n";
  const SweepPlan mean = Parse(base).plan;
  EXPECT_EQ(mean.table_statistic, TableStatistic::kMean);
  EXPECT_EQ(FormatPlanJson(mean, 0, 1).find("table_statistic"),
            std::string::npos);
  const SweepPlan median = Parse("table_statistic = \"median\"\n" + base).plan;
  EXPECT_EQ(median.table_statistic, TableStatistic::kMedian);
  EXPECT_EQ(PlanHash(median), PlanHash(mean));
  const std::string text = FormatPlanJson(median, 0, 1);
  const PlanFile file = ParsePlanJson(text, "plan.json");
  EXPECT_EQ(file.plan.table_statistic, TableStatistic::kMedian);
  EXPECT_EQ(FormatPlanJson(file.plan, 0, 1), text);
  const std::string error = ErrorOf("table_statistic = \"mode\"\n" + base);
  EXPECT_NE(error.find("test.toml:1:19: table_statistic"), std::string::npos)
      << error;
  EXPECT_NE(error.find("median"), std::string::npos) << error;
  nlohmann::ordered_json json = nlohmann::ordered_json::parse(text);
  json["table_statistic"] = 3;
  try {
    ParsePlanJson(json.dump(), "plan.json");
    ADD_FAILURE() << "a numeric table_statistic was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "plan.json: table_statistic: expected \"mean\" or "
                  "\"median\""),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace safetrack
