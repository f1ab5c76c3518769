// Shards: a sweep's runs split into N disjoint, deterministic slices, one
// per machine or Slurm array task (`safetrack sweep --shard I/N`), whose
// output folders `safetrack merge` combines. Shard I holds every N-th run
// from run I, so shards differ in size by at most one run and each mixes
// expensive and cheap cases.
#ifndef SAFETRACK_SRC_SWEEP_SWEEP_SHARD_H_
#define SAFETRACK_SRC_SWEEP_SWEEP_SHARD_H_

#include <cstddef>
#include <string>
#include <vector>

namespace safetrack {

// The runs of shard `index` of `count`: every count-th run from `index`, so
// shards are disjoint, cover the plan and mix expensive and cheap cases.
std::vector<std::size_t> ShardRuns(std::size_t run_count, int index, int count);
// Parses "I/N" (0 <= I < N); throws InputError.
void ParseShard(const std::string& text, int* index, int* count);
// The shard of a Slurm array task from the values of SLURM_ARRAY_TASK_ID,
// _COUNT, _MIN and _STEP (nullptr when unset): (ID - MIN) / STEP of COUNT.
// False when ID is unset; throws InputError when the values do not make a
// shard (for example an array with gaps).
bool SlurmArrayShard(const char* id, const char* count, const char* min,
                     const char* step, int* index, int* shard_count);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_SHARD_H_
