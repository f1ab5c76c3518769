// Combines the output folders of a sweep's shards (`safetrack sweep --shard
// I/N`, one per Slurm array task) into one folder with the runs.csv and
// summaries a single run of the whole sweep gives, plus its plan.json and
// records.log, so the merged folder is itself a finished sweep. Folders of
// one sweep at other seeds (seeds 1 ... 20 in one, 21 ... 40 in another,
// each whole or in shards) merge into the sweep at all their seeds, in
// ascending order. It refuses, naming them, folders of different sweeps
// (saying what differs), runs recorded in two folders, and runs no folder
// has.
#ifndef SAFETRACK_SRC_SWEEP_SWEEP_MERGE_H_
#define SAFETRACK_SRC_SWEEP_SWEEP_MERGE_H_

#include <string>
#include <vector>

#include "src/sweep/sweep_plan.h"
#include "src/sweep/sweep_records.h"

namespace safetrack {

struct MergeReport {
  SweepPlan plan;
  std::vector<RunRecord> records;  // every run, in run order
  std::string summary_markdown;
};

// Throws InputError when the folders cannot be merged; writes nothing then.
// A sweep of more than `max_runs` runs is refused before its records are
// read.
MergeReport MergeShards(const std::vector<std::string>& folders,
                        const std::string& out_folder,
                        std::size_t max_runs = kDefaultMaxSweepRuns);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_MERGE_H_
