// Runs a sweep plan, or one shard of it, into an output folder: every run
// not yet recorded in the folder's records.log, in parallel over worker
// threads, each record appended as soon as its run ends; then runs.csv and
// the summaries from all of the shard's records. Runs are independent and
// seeded by their plan entry, so the records, and every output, do not
// depend on the number of threads or the order runs finish in (timing
// metrics aside, which are off with plan.measure_time false). Each case's
// reference and controller are built once and shared by all its runs
// (controllers are const); GPI policies are solved once per distinct
// problem (by ProblemHash) and shared by every case that has it.
//
// The folder holds plan.json (the plan and the shard), records.log, .lock
// and the outputs; a folder with another plan or shard is refused, but for
// the same sweep at more seeds (a superset of the folder's): then the plan
// grows, the recorded runs are kept and only the new seeds run, so the
// folder ends as a sweep run at the larger size from the start would.
#ifndef SAFETRACK_SRC_SWEEP_SWEEP_RUNNER_H_
#define SAFETRACK_SRC_SWEEP_SWEEP_RUNNER_H_

#include <ostream>
#include <string>
#include <vector>

#include "src/scenario/gpi_job.h"
#include "src/sweep/sweep_plan.h"
#include "src/sweep/sweep_records.h"

namespace safetrack {

struct SweepRunOptions {
  int jobs = 0;  // worker threads; 0: every core this process may use
  // When the runs measure their times, at most this many run at once, so
  // that they do not slow each other's clocks (1: clean per-step times, at
  // the parallel speed-up's cost); 0: as many as `jobs`. Each record says
  // how many ran at once (RunRecord::timing_jobs).
  int timing_jobs = 0;
  int shard_index = 0;
  int shard_count = 1;
  // Also write each run's trajectory.csv, metrics.json and scenario.toml
  // into runs/<case number>_<seed>/ (for runs made by this invocation).
  bool keep_runs = false;
  // A progress line with the time left, redrawn in place (for terminals).
  std::ostream* progress = nullptr;
  // One-line notes: resuming, damaged records, GPI solves.
  std::ostream* log = nullptr;
  // GPI policies cached under out/gpi/ as `safetrack run` caches them;
  // off, they are solved in memory (the Python module writes only into
  // the sweep's folder).
  bool gpi_file_cache = true;
};

struct SweepRunReport {
  std::size_t shard_runs = 0;  // runs in this shard
  std::size_t recorded = 0;    // of them already in records.log
  std::size_t executed = 0;    // run by this call
  int discarded_records = 0;   // damaged, mismatched or duplicate lines
  // The seeds the folder's sweep had when this call grew it to more; 0 when
  // it did not grow.
  std::size_t grown_from_seeds = 0;
  double seconds = 0.0;            // wall time of this call
  std::vector<RunRecord> records;  // the shard's, in run order
  std::string summary_markdown;
};

// A sweep folder read back for its report: the plan, every valid record in
// run order, and how many runs the folder should hold. Throws InputError
// for a folder without plan.json, or a shard's folder (merge it first).
struct SweepFolder {
  std::string folder;
  SweepPlan plan;
  std::vector<RunRecord> records;
  int discarded_records = 0;  // damaged or foreign lines of records.log
};
// Whether `folder` is a sweep's output folder (plan.json and records.log,
// no trajectory.csv).
bool IsSweepFolder(const std::string& folder);
SweepFolder ReadSweepFolder(const std::string& folder);

// The number of cores this process may run on.
int AvailableCores();

SweepRunReport RunSweep(const ExpandedSweep& sweep, const std::string& folder,
                        const SweepRunOptions& options = {});

// Every case run again at one seed, timing off, for the sweep figures'
// trajectory panels (the records keep metrics, not trajectories): the
// cases' scenarios with that seed and their records, in plan order. GPI
// cases take their policies from `solutions`.
struct CaseTrajectories {
  std::vector<Scenario> scenarios;
  std::vector<TrajectoryRecord> records;
};
CaseTrajectories SimulateCasesAtSeed(const std::vector<Scenario>& cases,
                                     std::uint64_t seed,
                                     GpiSolutions* solutions);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_RUNNER_H_
