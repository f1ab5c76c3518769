// A sweep is many closed-loop runs of one scenario with its parameters
// varied and the noise seed repeated, summarized per setting. It is read from
// a sweep file (TOML, a public format):
//
//   name = "pr3-table"                  # names the default output folder
//   scenario = "../scenarios/pr3.toml"  # the base; default: the embedded one
//   set = ["controller.kind=cec"]       # --set overrides for every case
//   seeds = 100                         # 1 ... 100; or [3, 7]; or
//                                       # {first = 1, count = 100}
//   metrics = ["position_error_mean"]   # summarized (metrics.json names)
//   reported_metric = "starter_error_wrapped"  # what `reported` values are
//   notes = "..."                       # copied into the summary
//   max_runs = 1000000                  # cases x seeds allowed (default;
//                                       # at most kMaxSweepRunsCeiling)
//   columns = ["cec.gamma", "robot.start"]  # scenario keys shown as columns
//                                       # (each case's resolved value)
//   baseline = "p"                      # a case the others are compared
//                                       # with on their common seeds
//   table_statistic = "median"          # the tables' cells: "mean" (mean
//                                       # ± 95% CI, default) or "median"
//                                       # (median [Q1, Q3])
//   [figures]                           # how the figures group and look
//                                       # (src/sweep/sweep_figure_settings.h)
//
//   [[case]]                            # zero or more, in order
//   name = "1"
//   set = ["cec.horizon=3", "robot.start=[2, 0, 1.5707963267948966]"]
//   reported = 92.516                   # optional, shown beside the mean
//
//   [[grid]]                            # zero or more axes: every case is
//   key = "cec.gamma"                   # run at every point of their
//   values = [0.8, 0.9]                 # Cartesian product (the first axis
//                                       # varies slowest)
//   [[grid]]                            # an axis may set several keys
//   keys = ["cec.Q", "cec.q"]           # together, one value list per point
//   values = [[100, 50], [300, 150]]
//
// Every grid axis is a column of the outputs (its `name`, else its keys
// joined by ","), holding each case's value, and with `labels` a second
// column NAME_label; then the `columns` keys. Ambiguity is refused: two
// axes on one key, a key set twice in one `set` list, a label list of
// another length than its values, a column named twice.
// Overrides are applied in order: the base, the file's `set`, the case's,
// then each grid axis. Expanding gives the sweep plan: the resolved scenario
// of every case (a case of the file at a grid point) and the seeds; the runs
// are every case x seed, numbered case-major (run = case * seeds + seed
// index), which is the order of every output. The plan, written as
// plan.json, identifies a sweep: its hash is FNV-1a over its canonical JSON,
// so records from another sweep file, other seeds or other settings are
// never mixed in.
#ifndef SAFETRACK_SRC_SWEEP_SWEEP_PLAN_H_
#define SAFETRACK_SRC_SWEEP_SWEEP_PLAN_H_

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "src/base/name_table.h"
#include "src/scenario/scenario.h"
#include "src/sweep/sweep_figure_settings.h"

namespace safetrack {

// What the summary tables (summary.md, summary.tex, a sweep's page) show per
// metric: the mean ± the half-width of its 95% confidence interval, or the
// median with its interquartile range (for skewed metrics and outliers).
// summary.csv and summary.json hold both either way.
enum class TableStatistic { kMean, kMedian };
inline constexpr NameTable<TableStatistic, 2> kTableStatisticNames{{
    {TableStatistic::kMean, "mean"},
    {TableStatistic::kMedian, "median"},
}};

// How many runs (cases x seeds) a sweep may have unless its file's max_runs
// allows more: about an hour of the default scenario on two cores and a
// gigabyte of records. No sweep file may allow more than the ceiling, and no
// plan.json read back may hold more.
inline constexpr std::size_t kDefaultMaxSweepRuns = 1'000'000;
inline constexpr std::size_t kMaxSweepRunsCeiling = 100'000'000;
// The largest plan.json read back (10,000 cases of a few kilobytes each).
inline constexpr std::size_t kMaxPlanFileBytes = std::size_t{64} << 20;

// One varied setting of the sweep.
struct SweepCase {
  std::string name;           // the file's case name and the grid point, e.g.
                              // "1 cec.gamma=0.9"; unique within the plan
  double reported = NAN;      // the reported value, NaN if none
  std::string scenario_toml;  // the resolved scenario (FormatScenarioToml)
  // Its value in each of the plan's columns, as text ("5", "0.9", "tight",
  // "[2,0,1.5707963267948966]").
  std::vector<std::string> columns;
};

struct SweepPlan {
  std::string name;
  std::string notes;
  std::vector<SweepCase> cases;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> metrics;  // summarized, metrics.json names
  std::string reported_metric;       // "" if no case has a reported value
  bool measure_time = true;          // off: timing metrics are null
  // The columns every case has a value in: the grid axes in order (each
  // followed by its labels' column when it has labels), then the file's
  // `columns` keys.
  std::vector<std::string> column_names;
  // The case the others are compared with, paired on their common seeds
  // (the sweep file's `baseline`); "" for none.
  std::string baseline;
  // The file's [figures] table (src/sweep/sweep_figure_settings.h): in
  // plan.json when set, never in the hash.
  SweepFigureSettings figures;
  // The file's `table_statistic`: in plan.json when not the mean, never in
  // the hash (how a table is written is no reason to refuse records).
  TableStatistic table_statistic = TableStatistic::kMean;
  // The baseline's index, or cases.size() without one.
  std::size_t BaselineIndex() const {
    for (std::size_t c = 0; c < cases.size(); ++c) {
      if (!baseline.empty() && cases[c].name == baseline) return c;
    }
    return cases.size();
  }

  std::size_t run_count() const { return cases.size() * seeds.size(); }
  std::size_t case_of(std::size_t run) const { return run / seeds.size(); }
  std::uint64_t seed_of(std::size_t run) const {
    return seeds[run % seeds.size()];
  }
};

// The plan with the scenarios themselves, ready to run.
struct ExpandedSweep {
  SweepPlan plan;
  std::vector<Scenario> scenarios;  // one per case; the seed is set per run
};

struct SweepLoadOptions {
  // > 0: seeds first_seed ... first_seed + seed_count - 1 instead of the
  // file's (--seeds N, --seeds FIRST-LAST).
  int seed_count = 0;
  std::uint64_t first_seed = 1;
  bool measure_time = true;
};

// Parses --seeds: "N" (seeds 1 ... N) or "FIRST-LAST" (FIRST ... LAST), at
// most 10,000,000 seeds from 1 up; throws InputError.
void ParseSeedRange(const std::string& text, SweepLoadOptions* options);

// Reads and expands a sweep file; throws InputError naming the file, line
// and key of the first problem (including any case's invalid override).
ExpandedSweep LoadSweep(const std::string& path,
                        const SweepLoadOptions& options = {});
// The same from text; paths in it are relative to `base_folder`.
ExpandedSweep ParseSweep(const std::string& text, const std::string& source,
                         const std::string& base_folder,
                         const SweepLoadOptions& options = {});

// The scenarios of a plan's cases, read back from their resolved TOML (a
// plan read from plan.json has no Scenario objects).
std::vector<Scenario> PlanScenarios(const SweepPlan& plan);

// The summary's metrics when the file names none.
std::vector<std::string> DefaultSweepMetrics();

// plan.json: canonical JSON of the plan, its hash, and which shard of it a
// folder holds. ParsePlanJson checks the hash against the content.
std::uint64_t PlanHash(const SweepPlan& plan);
// The folder names `--keep-runs` gives each case's runs under runs/: the
// case's name with every character but letters, digits and . _ = + -
// made "_" (at most 80 of them, never starting with . or -), and "~" and
// the case's number where two cases would share one. A run's folder is
// runs/<name>-<seed>, so that runs compared read by case.
std::vector<std::string> KeptRunNames(const SweepPlan& plan);
// A run kept with --keep-runs: its case, seed and folder under runs/.
struct KeptRun {
  std::size_t case_index = 0;
  std::uint64_t seed = 0;
  std::string folder;  // "runs/<name>-<seed>"
};
// The plan's runs kept under `folder`/runs/ (folders there that are not
// a run of the plan are not listed), in run order.
std::vector<KeptRun> FindKeptRuns(const SweepPlan& plan,
                                  const std::string& folder);

// What first tells two plans apart, for a refusal to mix them, e.g. "the
// seeds differ (1 ... 20 there, 1 ... 40 here)", "timing differs (on there,
// off here: --no-timing)" or "case \"2\" differs in its scenario: there
// `horizon = 10`, here `horizon = 5` (line 41)"; "" when they are the same.
std::string PlanDifference(const SweepPlan& there, const SweepPlan& here);
// Whether two plans are one sweep at other seeds: everything but the seeds
// the same (a sweep grown by more seeds, or shards of other seed ranges).
bool SameSweepButSeeds(const SweepPlan& a, const SweepPlan& b);
// Seeds as a message names them: "1 ... 20", "3, 7", "1, 5, 9, 13, ... (40
// seeds)".
std::string SeedsText(const std::vector<std::uint64_t>& seeds);
std::string HashText(std::uint64_t hash);  // 16 hex digits
std::string FormatPlanJson(const SweepPlan& plan, int shard_index,
                           int shard_count);
struct PlanFile {
  SweepPlan plan;
  std::uint64_t hash = 0;
  int shard_index = 0;
  int shard_count = 1;
};
PlanFile ParsePlanJson(const std::string& text, const std::string& source);
// Reads and parses the plan.json at `path`, refusing one larger than
// kMaxPlanFileBytes before reading it.
PlanFile ReadPlanJson(const std::string& path);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_PLAN_H_
