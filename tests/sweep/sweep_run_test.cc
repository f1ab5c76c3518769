// The sweep runner, its records and resuming, the summaries, and merging
// shards, on small sweeps of short runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/number_format.h"
#include "src/run/run_job.h"
#include "src/sweep/sweep_merge.h"
#include "src/sweep/sweep_report.h"
#include "src/sweep/sweep_runner.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

// Three cases x 4 seeds of 30-step runs; the CEC time budget is lifted so
// the results do not depend on the machine's load.
constexpr const char* kSmallSweep = R"(
name = "small"
set = ["time.duration=15", "cec.time_budget_us=1e9", "cec.horizon=4"]
seeds = [3, 1, 4, 7]
metrics = ["starter_error_wrapped", "position_error_mean", "collisions"]
reported_metric = "starter_error_wrapped"

[[case]]
name = "p"
set = ["controller.kind=p"]
reported = 12.5

[[case]]
name = "p, slow"
set = ["controller.kind=p", "p.k_v=0.3"]

[[case]]
name = "cec"
set = ["controller.kind=cec"]
)";

// The small sweep at seeds first ... first + seeds - 1 (0: the file's).
ExpandedSweep Small(int seeds = 0, std::uint64_t first = 1,
                    bool measure_time = false) {
  SweepLoadOptions options;
  options.measure_time = measure_time;
  options.seed_count = seeds;
  options.first_seed = first;
  return ParseSweep(kSmallSweep, "small.toml", "", options);
}

constexpr const char* kSummaryFiles[] = {"runs.csv",     "summary.csv",
                                         "summary.json", "summary.md",
                                         "summary.tex",  "plan.json"};

class SweepRunTest : public testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("safetrack_sweep_test_" + std::to_string(::getpid()) + "_" +
             testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Dir(const std::string& name) const {
    return (root_ / name).string();
  }
  static std::string Read(const std::string& folder, const char* file) {
    return ReadFile((fs::path(folder) / file).string());
  }
  static std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  fs::path root_;
};

TEST_F(SweepRunTest, RunsEveryCaseAndSeedAsRunDoes) {
  const ExpandedSweep sweep = Small();
  SweepRunOptions options;
  options.jobs = 2;
  const SweepRunReport report = RunSweep(sweep, Dir("a"), options);
  EXPECT_EQ(report.shard_runs, 12u);
  EXPECT_EQ(report.executed, 12u);
  EXPECT_EQ(report.recorded, 0u);
  const std::vector<std::string> rows = Lines(Read(Dir("a"), "runs.csv"));
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0].rfind("case,seed,starter_error,starter_error_wrapped,", 0),
            0u);
  EXPECT_EQ(rows[0].find(",seed,", 10), std::string::npos);
  // Case-major in the file's order, seeds in the file's order; a name with
  // a comma is quoted.
  EXPECT_EQ(rows[1].rfind("p,3,", 0), 0u);
  EXPECT_EQ(rows[2].rfind("p,1,", 0), 0u);
  EXPECT_EQ(rows[5].rfind("\"p, slow\",3,", 0), 0u);
  EXPECT_EQ(rows[12].rfind("cec,7,", 0), 0u);
  // Each row holds the metrics `safetrack run` computes for that scenario.
  for (std::size_t run : {0u, 3u, 8u, 11u}) {
    Scenario scenario = sweep.scenarios[sweep.plan.case_of(run)];
    scenario.seed = sweep.plan.seed_of(run);
    const Metrics expected = RunScenario(scenario, false).metrics;
    const std::string prefix = sweep.plan.cases[sweep.plan.case_of(run)].name +
                               "," + std::to_string(scenario.seed) + "," +
                               FormatDouble(expected.starter_error) + "," +
                               FormatDouble(expected.starter_error_wrapped) +
                               ",";
    EXPECT_EQ(rows[run + 1].rfind(prefix, 0), 0u) << rows[run + 1];
  }
  for (const char* file : {"summary.csv", "summary.json", "summary.md",
                           "plan.json", "records.log"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(Dir("a")) / file)) << file;
  }
  const std::vector<std::string> summary = Lines(Read(Dir("a"), "summary.csv"));
  ASSERT_EQ(summary.size(), 4u);
  EXPECT_EQ(summary[0].rfind("case,runs,starter_error_wrapped_mean,"
                             "starter_error_wrapped_std,"
                             "starter_error_wrapped_min,"
                             "starter_error_wrapped_max,"
                             "starter_error_wrapped_ci95_low,"
                             "starter_error_wrapped_ci95_high,",
                             0),
            0u);
  EXPECT_EQ(summary[0].substr(summary[0].size() - 9), ",reported");
  EXPECT_EQ(summary[1].substr(summary[1].size() - 5), ",12.5");
  EXPECT_EQ(summary[2].back(), ',');  // no reported value
}

TEST_F(SweepRunTest, ResultsDoNotDependOnTheNumberOfJobs) {
  const ExpandedSweep sweep = Small();
  SweepRunOptions one;
  one.jobs = 1;
  SweepRunOptions four;
  four.jobs = 4;
  RunSweep(sweep, Dir("one"), one);
  RunSweep(sweep, Dir("four"), four);
  for (const char* file :
       {"runs.csv", "summary.csv", "summary.json", "summary.md", "plan.json"}) {
    EXPECT_EQ(Read(Dir("one"), file), Read(Dir("four"), file)) << file;
  }
}

TEST_F(SweepRunTest, KilledSweepResumesWithoutRerunningOrDuplicates) {
  const ExpandedSweep sweep = Small();
  const SweepRunReport full = RunSweep(sweep, Dir("full"));
  const std::string expected_runs = Read(Dir("full"), "runs.csv");
  const std::vector<std::string> lines =
      Lines(Read(Dir("full"), "records.log"));
  ASSERT_EQ(lines.size(), 12u);

  // What a kill leaves: five finished records, one of them damaged on disk,
  // and the next one half written.
  fs::create_directories(Dir("killed"));
  fs::copy_file(fs::path(Dir("full")) / "plan.json",
                fs::path(Dir("killed")) / "plan.json");
  std::string log;
  for (int i = 0; i < 5; ++i) log += lines[i] + "\n";
  const std::size_t digit = log.find("\"seed\":", lines[0].size() + 1) + 7;
  log[digit] = log[digit] == '9' ? '8' : '9';  // damages the second line
  log += lines[5].substr(0, lines[5].size() / 2);
  {
    std::ofstream out(fs::path(Dir("killed")) / "records.log",
                      std::ios::binary);
    out << log;
  }
  const SweepRunReport resumed = RunSweep(sweep, Dir("killed"));
  EXPECT_EQ(resumed.recorded, 4u);
  EXPECT_EQ(resumed.discarded_records, 2);
  EXPECT_EQ(resumed.executed, 8u);
  EXPECT_EQ(Read(Dir("killed"), "runs.csv"), expected_runs);
  const std::vector<std::string> after =
      Lines(Read(Dir("killed"), "records.log"));
  EXPECT_EQ(after.size(), 12u);
  std::set<std::size_t> runs;
  for (const std::string& line : after) {
    RunRecord record;
    ASSERT_TRUE(ParseRecordLine(line, &record)) << line;
    runs.insert(record.run);
  }
  EXPECT_EQ(runs.size(), 12u);
  // Once finished, running again runs nothing and writes the same files.
  const SweepRunReport again = RunSweep(sweep, Dir("killed"));
  EXPECT_EQ(again.executed, 0u);
  EXPECT_EQ(again.recorded, 12u);
  EXPECT_EQ(Read(Dir("killed"), "runs.csv"), expected_runs);
  EXPECT_EQ(full.executed, 12u);
}

TEST_F(SweepRunTest, RefusesAFolderOfAnotherSweepOrShard) {
  RunSweep(Small(), Dir("a"));
  try {
    RunSweep(Small(0, 1, /*measure_time=*/true), Dir("a"));
    FAIL() << "another plan was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("holds another sweep"),
              std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("timing differs"),
              std::string::npos)
        << error.what();
  }
  // The same sweep at seeds that leave some of the folder's out: a folder
  // only grows, so nothing recorded is dropped.
  try {
    RunSweep(Small(2), Dir("a"));
    FAIL() << "fewer seeds were accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("holds this sweep at seeds 3, 1, 4, 7, and this one "
                        "leaves out seeds 3, 4, 7"),
              std::string::npos)
        << error.what();
  }
  SweepRunOptions shard;
  shard.shard_index = 1;
  shard.shard_count = 2;
  EXPECT_THROW(RunSweep(Small(), Dir("a"), shard), InputError);
}

TEST_F(SweepRunTest, MergedShardsEqualASingleRun) {
  const ExpandedSweep sweep = Small();
  RunSweep(sweep, Dir("single"));
  std::vector<std::string> shards;
  std::set<std::size_t> seen;
  for (int i = 0; i < 3; ++i) {
    SweepRunOptions options;
    options.shard_index = i;
    options.shard_count = 3;
    options.jobs = 1 + i;
    const SweepRunReport report =
        RunSweep(sweep, Dir("shard" + std::to_string(i)), options);
    EXPECT_EQ(report.executed, 4u);
    for (const RunRecord& record : report.records) {
      EXPECT_TRUE(seen.insert(record.run).second);
    }
    shards.push_back(Dir("shard" + std::to_string(i)));
  }
  const MergeReport merged = MergeShards(shards, Dir("merged"));
  EXPECT_EQ(merged.records.size(), 12u);
  for (const char* file :
       {"runs.csv", "summary.csv", "summary.json", "summary.md", "plan.json"}) {
    EXPECT_EQ(Read(Dir("merged"), file), Read(Dir("single"), file)) << file;
  }
  // The merged folder is a finished sweep.
  EXPECT_EQ(RunSweep(sweep, Dir("merged")).executed, 0u);
}

// The message MergeShards refuses the folders with, or "no error".
std::string MergeErrorOf(const std::vector<std::string>& folders,
                         const std::string& out);

TEST_F(SweepRunTest, AGrownSweepRunsOnlyTheNewSeedsAndEqualsTheLargerOne) {
  RunSweep(Small(4), Dir("scratch"));
  RunSweep(Small(2), Dir("grown"));
  const SweepRunReport grown = RunSweep(Small(4), Dir("grown"));
  EXPECT_EQ(grown.grown_from_seeds, 2u);
  EXPECT_EQ(grown.recorded, 6u);  // 3 cases x seeds 1, 2
  EXPECT_EQ(grown.executed, 6u);  // 3 cases x seeds 3, 4
  EXPECT_EQ(grown.discarded_records, 0);
  for (const char* file : kSummaryFiles) {
    EXPECT_EQ(Read(Dir("grown"), file), Read(Dir("scratch"), file)) << file;
  }
  // Every record numbered as a run of the larger plan.
  std::set<std::size_t> runs;
  for (const std::string& line : Lines(Read(Dir("grown"), "records.log"))) {
    RunRecord record;
    ASSERT_TRUE(ParseRecordLine(line, &record)) << line;
    EXPECT_EQ(record.seed, Small(4).plan.seed_of(record.run)) << line;
    runs.insert(record.run);
  }
  EXPECT_EQ(runs.size(), 12u);
  EXPECT_EQ(RunSweep(Small(4), Dir("grown")).executed, 0u);
  // Growing by a seed range that is not 1 ... N works the same way.
  RunSweep(Small(1, 2), Dir("two"));
  EXPECT_EQ(RunSweep(Small(3, 2), Dir("two")).executed, 6u);
}

TEST_F(SweepRunTest, AGrowthKilledBeforeItsRecordsWereRenumberedLosesNone) {
  RunSweep(Small(2), Dir("small"));
  RunSweep(Small(4), Dir("scratch"));
  // The larger plan written, the records still numbered as the smaller
  // plan's runs.
  fs::create_directories(Dir("killed"));
  fs::copy_file(fs::path(Dir("scratch")) / "plan.json",
                fs::path(Dir("killed")) / "plan.json");
  fs::copy_file(fs::path(Dir("small")) / "records.log",
                fs::path(Dir("killed")) / "records.log");
  const SweepRunReport resumed = RunSweep(Small(4), Dir("killed"));
  EXPECT_EQ(resumed.recorded, 6u);
  EXPECT_EQ(resumed.executed, 6u);
  EXPECT_EQ(resumed.discarded_records, 0);
  EXPECT_EQ(Read(Dir("killed"), "runs.csv"), Read(Dir("scratch"), "runs.csv"));
}

TEST_F(SweepRunTest, AShardFolderDoesNotGrow) {
  SweepRunOptions shard;
  shard.shard_index = 0;
  shard.shard_count = 2;
  RunSweep(Small(2), Dir("s"), shard);
  try {
    RunSweep(Small(4), Dir("s"), shard);
    FAIL() << "a shard grew";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("a shard's folder cannot grow"),
              std::string::npos)
        << error.what();
  }
}

TEST_F(SweepRunTest, FoldersOfOtherSeedRangesMergeIntoTheWholeSweep) {
  RunSweep(Small(4), Dir("scratch"));
  RunSweep(Small(2), Dir("low"));
  std::vector<std::string> folders;
  for (int i = 0; i < 2; ++i) {
    SweepRunOptions options;
    options.shard_index = i;
    options.shard_count = 2;
    RunSweep(Small(2, 3), Dir("high" + std::to_string(i)), options);
  }
  // In any order: the seeds are merged in ascending order.
  const MergeReport merged =
      MergeShards({Dir("high1"), Dir("low"), Dir("high0")}, Dir("merged"));
  EXPECT_EQ(merged.records.size(), 12u);
  for (const char* file : kSummaryFiles) {
    EXPECT_EQ(Read(Dir("merged"), file), Read(Dir("scratch"), file)) << file;
  }
  EXPECT_EQ(RunSweep(Small(4), Dir("merged")).executed, 0u);
  // A shard of the upper range missing is named with its plan.
  const std::string missing = MergeErrorOf({Dir("low"), Dir("high0")}, "x");
  EXPECT_NE(missing.find("3 of 12 runs are missing"), std::string::npos)
      << missing;
  EXPECT_NE(missing.find("no folder holds shard 1/2 of plan "),
            std::string::npos)
      << missing;
}

TEST_F(SweepRunTest, RecordsSayHowManyRunsMeasuredTimeAtOnce) {
  SweepRunOptions options;
  options.jobs = 2;
  RunSweep(Small(2, 1, /*measure_time=*/true), Dir("two"), options);
  options.timing_jobs = 1;
  RunSweep(Small(2, 1, /*measure_time=*/true), Dir("one"), options);
  RunSweep(Small(2), Dir("untimed"), options);
  auto jobs_of = [&](const std::string& folder) {
    std::set<int> jobs;
    for (const std::string& line : Lines(Read(folder, "records.log"))) {
      RunRecord record;
      EXPECT_TRUE(ParseRecordLine(line, &record)) << line;
      jobs.insert(record.timing_jobs);
    }
    return jobs;
  };
  EXPECT_EQ(jobs_of(Dir("two")), std::set<int>{2});
  EXPECT_EQ(jobs_of(Dir("one")), std::set<int>{1});
  EXPECT_EQ(jobs_of(Dir("untimed")), std::set<int>{0});
  EXPECT_EQ(Read(Dir("untimed"), "records.log").find("timing_jobs"),
            std::string::npos);
  EXPECT_NE(Read(Dir("one"), "summary.md")
                .find("Solve times: measured one run at a time"),
            std::string::npos);
  EXPECT_NE(Read(Dir("two"), "summary.md")
                .find("Solve times: measured with 2 runs at once"),
            std::string::npos);
  EXPECT_EQ(Read(Dir("untimed"), "summary.md").find("Solve times"),
            std::string::npos);
}

TEST_F(SweepRunTest, SeedRangesParseAsTheCommandLineGivesThem) {
  SweepLoadOptions options;
  ParseSeedRange("40", &options);
  EXPECT_EQ(options.first_seed, 1u);
  EXPECT_EQ(options.seed_count, 40);
  ParseSeedRange("21-40", &options);
  EXPECT_EQ(options.first_seed, 21u);
  EXPECT_EQ(options.seed_count, 20);
  ParseSeedRange("7-7", &options);
  EXPECT_EQ(options.seed_count, 1);
  for (const char* bad : {"", "0", "-3", "5-3", "1-", "x", "2.5", "1-20000000",
                          "3 - 5", "99999999999999"}) {
    EXPECT_THROW(ParseSeedRange(bad, &options), InputError) << bad;
  }
}

std::string MergeErrorOf(const std::vector<std::string>& folders,
                         const std::string& out) {
  try {
    MergeShards(folders, out);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST_F(SweepRunTest, MergeRefusesBadShardSetsNamingThem) {
  const ExpandedSweep sweep = Small();
  for (int i = 0; i < 2; ++i) {
    SweepRunOptions options;
    options.shard_index = i;
    options.shard_count = 2;
    RunSweep(sweep, Dir("s" + std::to_string(i)), options);
  }
  SweepRunOptions other;
  other.shard_index = 1;
  other.shard_count = 2;
  RunSweep(Small(0, 1, /*measure_time=*/true), Dir("other"), other);

  const std::string missing = MergeErrorOf({Dir("s0")}, Dir("out"));
  EXPECT_NE(missing.find("6 of 12 runs are missing"), std::string::npos)
      << missing;
  EXPECT_NE(missing.find("case \"p\" seed 1"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no folder holds shard 1/2"), std::string::npos)
      << missing;
  const std::string duplicated =
      MergeErrorOf({Dir("s0"), Dir("s1"), Dir("s0")}, Dir("out"));
  EXPECT_NE(duplicated.find("in more than one folder"), std::string::npos)
      << duplicated;
  EXPECT_NE(duplicated.find("case \"p\" seed 3 in " + Dir("s0") + " and " +
                            Dir("s0")),
            std::string::npos)
      << duplicated;
  const std::string different =
      MergeErrorOf({Dir("s0"), Dir("other")}, Dir("out"));
  EXPECT_NE(different.find("different sweeps"), std::string::npos) << different;
  EXPECT_NE(different.find("timing differs"), std::string::npos) << different;
  EXPECT_NE(different.find(Dir("other")), std::string::npos) << different;
  // Seed ranges that overlap: their common runs are in two folders.
  RunSweep(Small(3), Dir("first3"));
  RunSweep(Small(3, 3), Dir("from3"));
  const std::string overlap =
      MergeErrorOf({Dir("first3"), Dir("from3")}, Dir("out"));
  EXPECT_NE(overlap.find("seed ranges that overlap"), std::string::npos)
      << overlap;
  EXPECT_NE(overlap.find("case \"p\" seed 3 in " + Dir("first3") + " and " +
                         Dir("from3")),
            std::string::npos)
      << overlap;
  EXPECT_FALSE(fs::exists(Dir("out")));

  // A damaged record leaves its run missing, by name.
  const fs::path log = fs::path(Dir("s1")) / "records.log";
  std::string text = ReadFile(log.string());
  text[20] = text[20] == '1' ? '2' : '1';
  WriteFileAtomically(log.string(), text);
  const std::string damaged = MergeErrorOf({Dir("s0"), Dir("s1")}, Dir("out"));
  EXPECT_NE(damaged.find("1 of 12 runs are missing"), std::string::npos)
      << damaged;
  EXPECT_NE(damaged.find("has 5 of 6 runs"), std::string::npos) << damaged;
}

// Case names, the sweep's name and its notes come from the sweep file: in
// summary.md they are text, never HTML, and in runs.csv never a formula.
TEST_F(SweepRunTest, NamesFromTheSweepFileAreTextInEveryOutput) {
  SweepPlan plan;
  plan.name = "<script>alert(1)</script>";
  plan.notes = "<img src=x onerror=alert(1)>";
  plan.seeds = {1};
  plan.metrics = {"collisions"};
  plan.cases = {{"=HYPERLINK(\"http://x\")", NAN, "", {}},
                {"-2+3", NAN, "", {}}};
  std::vector<RunRecord> records;
  for (std::size_t run = 0; run < 2; ++run) {
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[run].name;
    record.seed = 1;
    records.push_back(record);
  }
  const std::string markdown =
      FormatSummaryMarkdown(plan, Summarize(plan, records));
  // Every < is escaped (a backslash before it), so none opens a tag.
  for (std::size_t at = markdown.find('<'); at != std::string::npos;
       at = markdown.find('<', at + 1)) {
    EXPECT_TRUE(at > 0 && markdown[at - 1] == '\\') << markdown;
  }
  EXPECT_NE(markdown.find("\\<script"), std::string::npos) << markdown;
  const std::vector<std::string> runs = Lines(FormatRunsCsv(plan, records));
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[1].substr(0, 13), "\"'=HYPERLINK(");
  EXPECT_EQ(runs[2].substr(0, 6), "'-2+3,");
}

// With a baseline, each other case is compared on the seeds both ran: b's
// differences from a are 0.9, 0.8, 0.4 in position error (mean 0.7, all
// positive: exact Wilcoxon p = 2 / 8) and 3, 2, 1 in collisions; a seed
// only one case ran is left out.
TEST_F(SweepRunTest, CasesArePairedWithTheBaselineOnTheirCommonSeeds) {
  SweepPlan plan;
  plan.name = "paired";
  plan.seeds = {1, 2, 3, 4};
  plan.metrics = {"position_error_mean", "collisions"};
  plan.baseline = "a";
  plan.cases = {{"a", NAN, "", {}}, {"b", NAN, "", {}}};
  const double values[8] = {0.1, 0.2, 0.6, 0.5, 1.0, 1.0, 1.0, 0.0};
  const int collisions[8] = {0, 1, 2, 0, 3, 3, 3, 0};
  std::vector<RunRecord> records;
  for (std::size_t run = 0; run < 8; ++run) {
    if (run == 3) continue;  // a did not run seed 4
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[plan.case_of(run)].name;
    record.seed = plan.seed_of(run);
    record.metrics.position_error_mean = values[run];
    record.metrics.collisions = collisions[run];
    records.push_back(record);
  }
  const std::vector<CaseSummary> summary = Summarize(plan, records);
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_TRUE(summary[0].paired.empty());
  ASSERT_EQ(summary[1].paired.size(), 2u);
  EXPECT_EQ(summary[1].paired[0].count, 3u);
  EXPECT_NEAR(summary[1].paired[0].mean_diff, 0.7, 1e-15);
  EXPECT_DOUBLE_EQ(summary[1].paired[0].wilcoxon_p, 2.0 / 8);
  EXPECT_DOUBLE_EQ(summary[1].paired[1].mean_diff, 2.0);
  const nlohmann::json json =
      nlohmann::json::parse(FormatSummaryJson(plan, summary));
  EXPECT_EQ(json["baseline"], "a");
  EXPECT_DOUBLE_EQ(
      json["cases"][1]["metrics"]["collisions"]["vs_baseline"]["diff_mean"]
          .get<double>(),
      2.0);
  EXPECT_FALSE(
      json["cases"][0]["metrics"]["collisions"].contains("vs_baseline"));
  // b's collision-free share: 1 of 4 seeds.
  EXPECT_DOUBLE_EQ(
      json["cases"][1]["metrics"]["collisions"]["zero_share"].get<double>(),
      0.25);
  const std::string markdown = FormatSummaryMarkdown(plan, summary);
  EXPECT_NE(markdown.find("Against the baseline a"), std::string::npos);
  EXPECT_NE(markdown.find("| b | 3 |"), std::string::npos) << markdown;
}

// summary.tex parses as a tabular: balanced environments and braces, every
// row with the spec's column count, names escaped, the best means bold.
// How the tables and figures are written is no reason to refuse a folder's
// records, and a resumed sweep writes them as the file now asks: plan.json
// too, which `merge` and `report` read.
TEST_F(SweepRunTest, AFinishedSweepTakesTheFilesNewTableStatistic) {
  ExpandedSweep sweep = Small();
  SweepRunOptions options;
  options.jobs = 2;
  RunSweep(sweep, Dir("a"), options);
  sweep.plan.table_statistic = TableStatistic::kMedian;
  sweep.plan.figures.style.preset = FigureStylePreset::kColumn;
  const SweepRunReport again = RunSweep(sweep, Dir("a"), options);
  EXPECT_EQ(again.executed, 0u);
  EXPECT_NE(Read(Dir("a"), "summary.md").find("median over seeds"),
            std::string::npos);
  const PlanFile file = ReadPlanJson(Dir("a") + "/plan.json");
  EXPECT_EQ(file.plan.table_statistic, TableStatistic::kMedian);
  EXPECT_EQ(file.plan.figures.style.preset, FigureStylePreset::kColumn);
  // And back: the plan as a fresh sweep writes it.
  const ExpandedSweep plain = Small();
  RunSweep(plain, Dir("a"), options);
  RunSweep(plain, Dir("b"), options);
  for (const char* name : kSummaryFiles) {
    EXPECT_EQ(Read(Dir("a"), name), Read(Dir("b"), name)) << name;
  }
}

TEST_F(SweepRunTest, TheLatexTableIsWellFormed) {
  SweepPlan plan;
  plan.name = "tex_100%";
  plan.seeds = {1, 2};
  plan.metrics = {"position_error_mean", "min_clearance", "collisions"};
  plan.reported_metric = "position_error_mean";
  plan.column_names = {"cec.horizon"};
  plan.cases = {{"T=5 & more", 0.25, "", {"5"}}, {"T_10", NAN, "", {"10"}}};
  const double errors[4] = {0.1, 0.2, 0.3, 0.5};
  const double clearances[4] = {0.1, 0.3, 0.4, 0.4};
  std::vector<RunRecord> records;
  for (std::size_t run = 0; run < 4; ++run) {
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[plan.case_of(run)].name;
    record.seed = plan.seed_of(run);
    record.metrics.position_error_mean = errors[run];
    record.metrics.min_clearance = clearances[run];
    records.push_back(record);
  }
  // Balanced braces, one tabular, as many cells in every row as columns.
  auto expect_well_formed = [](const std::string& tex) {
    int depth = 0;
    for (const char c : tex) {
      depth += c == '{' ? 1 : c == '}' ? -1 : 0;
      ASSERT_GE(depth, 0) << tex;
    }
    EXPECT_EQ(depth, 0);
    const std::size_t begin = tex.find("\\begin{tabular}{");
    ASSERT_NE(begin, std::string::npos);
    EXPECT_NE(tex.find("\\end{tabular}"), std::string::npos);
    const std::size_t spec_start =
        begin + std::string("\\begin{tabular}{").size();
    const std::string spec =
        tex.substr(spec_start, tex.find('}', spec_start) - spec_start);
    // case, horizon, runs, 3 metrics, reported, the collision-free share
    EXPECT_EQ(spec, "llrrrrrr");
    int rows = 0;
    std::istringstream lines(tex);
    for (std::string line; std::getline(lines, line);) {
      if (line.size() < 3 || line.compare(line.size() - 3, 3, " \\\\") != 0) {
        continue;
      }
      ++rows;
      std::size_t cells = 1;
      for (std::size_t i = 0; i < line.size(); ++i) {
        cells += line[i] == '&' && (i == 0 || line[i - 1] != '\\');
      }
      EXPECT_EQ(cells, spec.size()) << line;
    }
    EXPECT_EQ(rows, 3);  // the header and two cases
  };
  const std::string tex = FormatSummaryLatex(plan, Summarize(plan, records));
  expect_well_formed(tex);
  EXPECT_NE(tex.find("T=5 \\& more & 5 & 2"), std::string::npos) << tex;
  EXPECT_NE(tex.find("T\\_10"), std::string::npos);
  EXPECT_NE(tex.find("position\\_error\\_mean (m)"), std::string::npos);
  // The smaller error and the larger clearance are the best.
  EXPECT_NE(tex.find("$\\mathbf{0.15 \\pm"), std::string::npos) << tex;
  EXPECT_NE(tex.find("$\\mathbf{0.4}$"), std::string::npos) << tex;
  // Counts all at zero: whole numbers, both best; every seed at zero, 2 of
  // 2 with Wilson's interval from 1 / (1 + z^2 / 2) = 34%.
  EXPECT_NE(tex.find("& $\\mathbf{0}$ & 100\\% (34--100\\%) \\\\\nT\\_10"),
            std::string::npos)
      << tex;
  EXPECT_NE(tex.find("collisions $= 0$ \\\\"), std::string::npos) << tex;
  EXPECT_NE(tex.find("% Sweep tex\\_100\\%"), std::string::npos);
  // Medians and quartiles: as well formed, the best median in bold (T=5's
  // errors 0.1 and 0.2: median 0.15, quartiles 0.125 and 0.175).
  plan.table_statistic = TableStatistic::kMedian;
  const std::string medians =
      FormatSummaryLatex(plan, Summarize(plan, records));
  expect_well_formed(medians);
  EXPECT_NE(medians.find("$\\mathbf{0.150\\;[0.125, 0.175]}$"),
            std::string::npos)
      << medians;
  EXPECT_NE(medians.find("the best median of a column in bold"),
            std::string::npos);
}

TEST_F(SweepRunTest, SummaryOfHandMadeRecords) {
  SweepPlan plan;
  plan.name = "hand";
  plan.seeds = {1, 2, 3};
  plan.metrics = {"position_error_mean", "collisions"};
  plan.reported_metric = "position_error_mean";
  plan.cases = {{"a", 0.25, "", {}}, {"b", NAN, "", {}}};
  const double values[6] = {0.1, 0.2, 0.6, 1.0, 1.0, 1.0};
  const int collisions[6] = {0, 1, 2, 3, 3, 3};
  std::vector<RunRecord> records;
  for (std::size_t run = 0; run < 6; ++run) {
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[plan.case_of(run)].name;
    record.seed = plan.seed_of(run);
    record.metrics.position_error_mean = values[run];
    record.metrics.collisions = collisions[run];
    record.metrics.seed = record.seed;
    record.metrics.controller = "cec";
    record.metrics.noise = "default";
    record.timing_jobs = run == 2 ? 1 : 2;  // a resumed case's runs
    records.push_back(record);
  }
  const std::vector<CaseSummary> summary = Summarize(plan, records);
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].timing_jobs_min, 1);
  EXPECT_EQ(summary[0].timing_jobs_max, 2);
  EXPECT_EQ(summary[1].timing_jobs_min, 2);
  // Case a: 0.1, 0.2, 0.6: mean 0.3, variance (0.04 + 0.01 + 0.09) / 2.
  EXPECT_NEAR(summary[0].stats[0].mean, 0.3, 1e-15);
  EXPECT_NEAR(summary[0].stats[0].std, std::sqrt(0.07), 1e-15);
  EXPECT_DOUBLE_EQ(summary[0].stats[0].min, 0.1);
  EXPECT_DOUBLE_EQ(summary[0].stats[0].max, 0.6);
  EXPECT_NEAR(summary[0].stats[0].ci95_high - 0.3,
              4.302652729749464 * std::sqrt(0.07 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(summary[0].stats[1].mean, 1.0);
  EXPECT_DOUBLE_EQ(summary[1].stats[0].std, 0.0);
  // Every metric in metrics.json's order, counts as integers, values not
  // measured (the solve times here) empty.
  const std::vector<std::string> runs = Lines(FormatRunsCsv(plan, records));
  ASSERT_EQ(runs.size(), 7u);
  EXPECT_EQ(runs[0],
            "case,seed,starter_error,starter_error_wrapped,position_error_mean,"
            "position_error_rms,position_error_max,heading_error_mean,"
            "heading_error_max,collisions,min_clearance,control_effort,"
            "discounted_cost,clipped_steps,safety_interventions,status_ok,"
            "status_converged,status_max_iterations,status_time_budget,"
            "status_failed,status_non_finite_input,iterations_mean,"
            "iterations_max,solve_us_mean,solve_us_median,solve_us_p99,"
            "solve_us_max,wall_s,steps,controller,noise,timing_jobs");
  EXPECT_EQ(runs[3],
            "a,3,0,0,0.6,0,0,0,0,2,0,0,0,0,0,0,0,0,0,0,0,0,0,,,,,,0,"
            "cec,default,1");
  const std::vector<std::string> csv = Lines(FormatSummaryCsv(plan, summary));
  EXPECT_EQ(csv[1].rfind("a,3,0.3,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[1].substr(csv[1].size() - 9), ",0.25,1-2");
  EXPECT_EQ(csv[2].substr(csv[2].size() - 3), ",,2");
  EXPECT_NE(FormatSummaryJson(plan, summary)
                .find("\"timing_jobs\": {\n        \"min\": 1,\n        "
                      "\"max\": 2\n      }"),
            std::string::npos)
      << FormatSummaryJson(plan, summary);
  const std::string markdown = FormatSummaryMarkdown(plan, summary);
  EXPECT_NE(markdown.find("| case | runs | position_error_mean | reported | "
                          "collisions | collisions = 0 |"),
            std::string::npos)
      << markdown;
  // a: 1 of 3 seeds without a collision; Wilson's interval (p + z^2/2n -+
  // z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n) = 0.0615 ... 0.7923.
  EXPECT_NE(
      markdown.find("| a | 3 | 0.30 ± 0.66 | 0.25 | 1.0 ± 2.5 | 33% (6–79%) |"),
      std::string::npos)
      << markdown;
  // One precision per column: b's exact means to a's decimals; no seed of
  // b at zero: 0 ... z^2/n / (1 + z^2/n) = 0.5615.
  EXPECT_NE(markdown.find("| b | 3 | 1.00 |  | 3.0 | 0% (0–56%) |"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("Solve times: measured with 1 to 2 runs at once"),
            std::string::npos)
      << markdown;
  // The median and quartiles instead, as a file's table_statistic asks:
  // a's 0.1, 0.2, 0.6 have the median 0.2 and, by numpy's linear rule, the
  // quartiles 0.15 and 0.4; the column's decimals are two significant
  // digits of half the smallest interquartile range; b's IQR is empty.
  plan.table_statistic = TableStatistic::kMedian;
  const std::string medians = FormatSummaryMarkdown(plan, summary);
  EXPECT_NE(medians.find("each cell is the median over seeds [the first "
                         "quartile, the third quartile]"),
            std::string::npos)
      << medians;
  EXPECT_NE(medians.find("| a | 3 | 0.20 [0.15, 0.40] | 0.25 | "
                         "1.00 [0.50, 1.50] | 33% (6–79%) |"),
            std::string::npos)
      << medians;
  EXPECT_NE(medians.find("| b | 3 | 1.00 |  | 3.00 | 0% (0–56%) |"),
            std::string::npos)
      << medians;
  // summary.csv holds both either way.
  EXPECT_EQ(Lines(FormatSummaryCsv(plan, summary)), csv);
}

}  // namespace
}  // namespace safetrack
