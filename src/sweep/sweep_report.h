// What a sweep writes from its records: runs.csv (one row per case and seed,
// `case`, `seed`, then every number of metrics.json under its own name) and
// the per-case summary of the chosen metrics (mean, sample standard
// deviation, min, max and the 95% confidence interval of the mean) beside
// the reported values, as summary.csv, summary.json and summary.md (a
// Markdown table, also printed). All of them are in plan order and depend
// only on the records, so a merged sweep writes the same bytes as one run on
// one machine. Public formats, described in docs/sweeps.md.
#ifndef SAFETRACK_SRC_SWEEP_SWEEP_REPORT_H_
#define SAFETRACK_SRC_SWEEP_SWEEP_REPORT_H_

#include <string>
#include <vector>

#include "src/sweep/sweep_plan.h"
#include "src/sweep/sweep_records.h"
#include "src/sweep/sweep_stats.h"

namespace safetrack {

struct CaseSummary {
  std::size_t case_index = 0;
  std::size_t runs = 0;
  std::vector<SampleStats> stats;  // one per plan.metrics entry
  // Against the plan's baseline case, one per metric; empty for the
  // baseline itself and without one.
  std::vector<PairedStats> paired;
  // How many runs were measuring their times at once when this case's ran
  // (RunRecord::timing_jobs): the least and the most; 0 when unknown.
  int timing_jobs_min = 0;
  int timing_jobs_max = 0;
};

// `records` in run order; cases without records are left out.
std::vector<CaseSummary> Summarize(const SweepPlan& plan,
                                   const std::vector<RunRecord>& records);

// `case`, the plan's columns, `seed`, then every metric, and when the sweep
// measured time, `timing_jobs` (how many runs measured at once).
std::string FormatRunsCsv(const SweepPlan& plan,
                          const std::vector<RunRecord>& records);
std::string FormatSummaryCsv(const SweepPlan& plan,
                             const std::vector<CaseSummary>& summary);
std::string FormatSummaryJson(const SweepPlan& plan,
                              const std::vector<CaseSummary>& summary);
std::string FormatSummaryMarkdown(const SweepPlan& plan,
                                  const std::vector<CaseSummary>& summary);

// A table of text cells, as summary.md writes it and the sweep's report
// page shows it (the cells unescaped).
struct TextTable {
  std::vector<std::string> header;
  std::vector<bool> numeric;  // per column: numbers, right-aligned
  // The first columns hold text from the sweep file (case names, axis
  // values), to be escaped in Markdown; the others numbers and metric
  // names, written as they are.
  std::size_t text_columns = 0;
  std::vector<std::vector<std::string>> rows;
};
// The summary: case, the columns, runs, per metric its mean ± half-width,
// or with plan.table_statistic median its "median [Q1, Q3]" (to one
// precision per column), `reported` beside its metric and for counts the
// share of seeds at zero with its Wilson interval.
TextTable SummaryTable(const SweepPlan& plan,
                       const std::vector<CaseSummary>& summary);
// Against the plan's baseline: case, pairs, per metric the mean difference
// ± its paired half-width and Wilcoxon's p; no rows without a baseline.
TextTable PairedTable(const SweepPlan& plan,
                      const std::vector<CaseSummary>& summary);
// The sentences summary.md puts around its tables: what a cell is, what
// the paired table is, what the times were measured under ("" when the
// sweep measured none).
std::string SummaryTableCaption(TableStatistic statistic);
std::string PairedTableCaption(const SweepPlan& plan);
std::string TimingNote(const std::vector<CaseSummary>& summary);
// How many runs measured their times at once: "one run at a time", "2 runs
// at once", "1 to 2 runs at once", or "" when the records do not say.
std::string TimingLoad(const std::vector<CaseSummary>& summary);

// summary.tex: a booktabs tabular, ready to \input: case, the columns,
// runs, then per metric "mean \pm half-width" (or "median \;[Q1, Q3]") to
// one precision per column (and for counts the share of seeds at zero with
// its Wilson interval), the best mean (median) of each column in bold (the
// smallest, or the largest for min_clearance; none for solver outcomes and
// steps), units in the header.
std::string FormatSummaryLatex(const SweepPlan& plan,
                               const std::vector<CaseSummary>& summary);

// A CSV field, quoted if it holds a comma, quote or line break, and with a
// leading apostrophe if a spreadsheet would read it as a formula.
std::string CsvField(const std::string& text);

// Writes runs.csv and the four summaries into `folder` (each complete or
// absent) and returns the Markdown table.
std::string WriteSweepOutputs(const std::string& folder, const SweepPlan& plan,
                              const std::vector<RunRecord>& records);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_REPORT_H_
