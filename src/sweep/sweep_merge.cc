#include "src/sweep/sweep_merge.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "src/base/files.h"
#include "src/base/folder_lock.h"
#include "src/base/input_error.h"
#include "src/sweep/sweep_report.h"
#include "src/sweep/sweep_shard.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kNamedAtMost = 10;

std::string RunName(const SweepPlan& plan, std::size_t run) {
  return "case \"" + plan.cases[plan.case_of(run)].name + "\" seed " +
         std::to_string(plan.seed_of(run));
}

std::string ListOf(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < kNamedAtMost; ++i) {
    out += (i > 0 ? "; " : "") + items[i];
  }
  if (items.size() > kNamedAtMost) {
    out += "; and " + std::to_string(items.size() - kNamedAtMost) + " more";
  }
  return out;
}

struct Shard {
  std::string folder;
  PlanFile plan;
  RecordLog log;
};

// The plan.json of a shard folder, failing when the folder has none.
PlanFile ReadShardPlan(const std::string& folder) {
  const std::string path = (fs::path(folder) / "plan.json").string();
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw InputError(folder +
                     ": no plan.json; not the output folder of "
                     "`safetrack sweep`");
  }
  return ReadPlanJson(path);
}

// Fails when `plan`, read from `folder`, is another sweep than the first
// shard's.
void CheckSameSweep(const Shard& first, const std::string& folder,
                    const PlanFile& plan) {
  if (plan.hash != first.plan.hash &&
      !SameSweepButSeeds(first.plan.plan, plan.plan)) {
    throw InputError(
        "merge: the folders hold different sweeps: " + first.folder +
        " has \"" + first.plan.plan.name + "\" (plan " +
        HashText(first.plan.hash) + "), " + folder + " has \"" +
        plan.plan.name + "\" (plan " + HashText(plan.hash) +
        "): " + PlanDifference(first.plan.plan, plan.plan) +
        " (there: " + first.folder + ", here: " + folder +
        "); shards must come from the same sweep file and options");
  }
}

// Fails before any record is read when the plan has more runs than a merge
// is allowed to hold.
void CheckRunCount(const std::string& folder, const SweepPlan& plan,
                   std::size_t max_runs) {
  if (plan.run_count() <= max_runs) return;
  throw InputError(folder + ": the sweep has " +
                   std::to_string(plan.run_count()) + " runs (" +
                   std::to_string(plan.cases.size()) + " cases x " +
                   std::to_string(plan.seeds.size()) +
                   " seeds), more than --max-runs " + std::to_string(max_runs) +
                   "; a sweep whose file raised max_runs is merged with the "
                   "same --max-runs");
}

// Every folder's plan, in the order given, each checked against the first.
std::vector<Shard> ReadShardPlans(const std::vector<std::string>& folders) {
  std::vector<Shard> shards;
  for (const std::string& folder : folders) {
    Shard shard;
    shard.folder = folder;
    shard.plan = ReadShardPlan(folder);
    if (!shards.empty()) CheckSameSweep(shards.front(), folder, shard.plan);
    shards.push_back(std::move(shard));
  }
  return shards;
}

// The merged sweep's plan: the shards' own when they all have it; else, for
// shards of other seed ranges, the plan at every seed any of them has, in
// ascending order (so the merge does not depend on the folders' order, and
// seeds 1 ... 20 merged with 21 ... 40 are the sweep at --seeds 40).
SweepPlan MergedPlan(const std::vector<Shard>& shards) {
  SweepPlan plan = shards.front().plan.plan;
  const bool same =
      std::all_of(shards.begin(), shards.end(), [&](const Shard& shard) {
        return shard.plan.hash == shards.front().plan.hash;
      });
  if (same) return plan;
  std::set<std::uint64_t> seeds;
  for (const Shard& shard : shards) {
    seeds.insert(shard.plan.plan.seeds.begin(), shard.plan.plan.seeds.end());
  }
  plan.seeds.assign(seeds.begin(), seeds.end());
  return plan;
}

// Reads every folder's records against its own plan and numbers them as
// runs of the merged plan.
void ReadShardRecords(const SweepPlan& merged, std::vector<Shard>* shards) {
  std::map<std::uint64_t, std::size_t> seed_index;
  for (std::size_t i = 0; i < merged.seeds.size(); ++i) {
    seed_index.emplace(merged.seeds[i], i);
  }
  for (Shard& shard : *shards) {
    const SweepPlan& own = shard.plan.plan;
    shard.log =
        ReadRecordLog((fs::path(shard.folder) / "records.log").string(), own,
                      shard.plan.shard_index, shard.plan.shard_count);
    for (RunRecord& record : shard.log.records) {
      record.run = own.case_of(record.run) * merged.seeds.size() +
                   seed_index.at(record.seed);
    }
  }
}

// Per run of the merged plan, the index of the shard that holds it (-1:
// none); fails when a run is in more than one folder.
std::vector<int> RunOwners(const std::vector<Shard>& shards,
                           const SweepPlan& plan) {
  std::vector<int> owner(plan.run_count(), -1);
  std::vector<std::string> duplicated;
  for (std::size_t s = 0; s < shards.size(); ++s) {
    for (const RunRecord& record : shards[s].log.records) {
      int& first = owner[record.run];
      if (first >= 0) {
        duplicated.push_back(RunName(plan, record.run) + " in " +
                             shards[first].folder + " and " + shards[s].folder);
      } else {
        first = static_cast<int>(s);
      }
    }
  }
  if (!duplicated.empty()) {
    throw InputError("merge: " + std::to_string(duplicated.size()) +
                     " run(s) are in more than one folder (the same shard "
                     "given twice, shards of different --shard counts, or "
                     "seed ranges that overlap): " +
                     ListOf(duplicated));
  }
  return owner;
}

// Why runs are missing, for the error: the shards with fewer records than
// runs, then the shards that no folder holds (of the count of the first
// folder at the same seeds).
std::vector<std::string> IncompleteShards(const std::vector<Shard>& shards) {
  std::vector<std::string> incomplete;
  // Per distinct plan, in the order first given: the shards present of the
  // count its first folder has.
  std::vector<std::pair<std::uint64_t, std::vector<bool>>> present;
  for (const Shard& shard : shards) {
    const SweepPlan& own = shard.plan.plan;
    const std::size_t expected =
        ShardRuns(own.run_count(), shard.plan.shard_index,
                  shard.plan.shard_count)
            .size();
    if (shard.log.records.size() < expected) {
      incomplete.push_back(shard.folder + " (shard " +
                           std::to_string(shard.plan.shard_index) + "/" +
                           std::to_string(shard.plan.shard_count) + ") has " +
                           std::to_string(shard.log.records.size()) + " of " +
                           std::to_string(expected) + " runs");
    }
    auto group = std::find_if(
        present.begin(), present.end(),
        [&](const auto& entry) { return entry.first == shard.plan.hash; });
    if (group == present.end()) {
      present.emplace_back(
          shard.plan.hash,
          std::vector<bool>(static_cast<std::size_t>(shard.plan.shard_count)));
      group = present.end() - 1;
    }
    if (group->second.size() ==
        static_cast<std::size_t>(shard.plan.shard_count)) {
      group->second[shard.plan.shard_index] = true;
    }
  }
  for (const auto& [hash, held] : present) {
    for (std::size_t i = 0; i < held.size(); ++i) {
      if (!held[i]) {
        incomplete.push_back("no folder holds shard " + std::to_string(i) +
                             "/" + std::to_string(held.size()) +
                             (present.size() > 1 ? " of plan " + HashText(hash)
                                                 : std::string()));
      }
    }
  }
  return incomplete;
}

// Fails, naming the runs and the incomplete shards, when no shard holds some
// run.
void CheckNoRunMissing(const std::vector<Shard>& shards, const SweepPlan& plan,
                       const std::vector<int>& owner) {
  std::vector<std::string> missing;
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    if (owner[run] < 0) missing.push_back(RunName(plan, run));
  }
  if (missing.empty()) return;
  throw InputError("merge: " + std::to_string(missing.size()) + " of " +
                   std::to_string(plan.run_count()) + " runs are missing: " +
                   ListOf(missing) + " (" + ListOf(IncompleteShards(shards)) +
                   "; rerun `safetrack sweep` with the same --shard and "
                   "--out to complete a shard)");
}

// Moves every shard's records out, sorted by run.
std::vector<RunRecord> RecordsInRunOrder(std::vector<Shard>* shards) {
  std::vector<RunRecord> records;
  for (Shard& shard : *shards) {
    for (RunRecord& record : shard.log.records) {
      records.push_back(std::move(record));
    }
  }
  std::sort(
      records.begin(), records.end(),
      [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
  return records;
}

// Writes the whole sweep's plan.json, records.log and outputs into
// `out_folder` under its lock, failing first when the folder holds another
// sweep; returns the summary's Markdown.
std::string WriteMergedFolder(const std::string& out_folder,
                              const SweepPlan& plan, std::uint64_t plan_hash,
                              const std::vector<RunRecord>& records) {
  const fs::path out(out_folder);
  const std::string out_plan = (out / "plan.json").string();
  std::error_code error;
  if (fs::exists(out_plan, error)) {
    const PlanFile existing = ReadPlanJson(out_plan);
    if (existing.hash != plan_hash) {
      throw InputError(out_folder + ": holds another sweep (\"" +
                       existing.plan.name + "\"); merge into another --out");
    }
  }
  fs::create_directories(out, error);
  if (error) {
    throw InputError(out_folder + ": cannot create folder: " + error.message());
  }
  const FolderLock lock(out_folder, "merge");
  WriteFileAtomically(out_plan, FormatPlanJson(plan, 0, 1));
  std::string lines;
  for (const RunRecord& record : records) lines += FormatRecordLine(record);
  WriteFileAtomically((out / "records.log").string(), lines);
  return WriteSweepOutputs(out_folder, plan, records);
}

}  // namespace

MergeReport MergeShards(const std::vector<std::string>& folders,
                        const std::string& out_folder, std::size_t max_runs) {
  if (folders.empty()) throw InputError("merge: no shard folders given");
  std::vector<Shard> shards = ReadShardPlans(folders);
  const SweepPlan plan = MergedPlan(shards);
  CheckRunCount(folders.front(), plan, max_runs);
  ReadShardRecords(plan, &shards);
  CheckNoRunMissing(shards, plan, RunOwners(shards, plan));
  MergeReport report;
  report.plan = plan;
  report.records = RecordsInRunOrder(&shards);
  report.summary_markdown =
      WriteMergedFolder(out_folder, plan, PlanHash(plan), report.records);
  return report;
}

}  // namespace safetrack
