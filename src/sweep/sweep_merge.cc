#include "src/sweep/sweep_merge.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "src/base/files.h"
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

}  // namespace

MergeReport MergeShards(const std::vector<std::string>& folders,
                        const std::string& out_folder) {
  if (folders.empty()) throw InputError("merge: no shard folders given");
  std::vector<Shard> shards;
  for (const std::string& folder : folders) {
    const std::string path = (fs::path(folder) / "plan.json").string();
    std::error_code error;
    if (!fs::is_regular_file(path, error)) {
      throw InputError(folder +
                       ": no plan.json; not the output folder of "
                       "`safetrack sweep`");
    }
    Shard shard;
    shard.folder = folder;
    shard.plan = ParsePlanJson(ReadFile(path), path);
    if (!shards.empty() && shard.plan.hash != shards.front().plan.hash) {
      const Shard& first = shards.front();
      throw InputError(
          "merge: the folders hold different sweeps: " + first.folder +
          " has \"" + first.plan.plan.name + "\" (plan " +
          HashText(first.plan.hash) + "), " + folder + " has \"" +
          shard.plan.plan.name + "\" (plan " + HashText(shard.plan.hash) +
          "); shards must come from the same sweep file and options");
    }
    shard.log = ReadRecordLog((fs::path(folder) / "records.log").string(),
                              shard.plan.plan, shard.plan.shard_index,
                              shard.plan.shard_count);
    shards.push_back(std::move(shard));
  }

  const SweepPlan& plan = shards.front().plan.plan;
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
                     "given twice, or shards of different --shard counts): " +
                     ListOf(duplicated));
  }
  std::vector<std::string> missing;
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    if (owner[run] < 0) missing.push_back(RunName(plan, run));
  }
  if (!missing.empty()) {
    std::vector<std::string> incomplete;
    std::vector<bool> present(shards.front().plan.shard_count, false);
    for (const Shard& shard : shards) {
      const std::size_t expected =
          ShardRuns(plan.run_count(), shard.plan.shard_index,
                    shard.plan.shard_count)
              .size();
      if (shard.log.records.size() < expected) {
        incomplete.push_back(shard.folder + " (shard " +
                             std::to_string(shard.plan.shard_index) + "/" +
                             std::to_string(shard.plan.shard_count) + ") has " +
                             std::to_string(shard.log.records.size()) + " of " +
                             std::to_string(expected) + " runs");
      }
      if (shard.plan.shard_count == shards.front().plan.shard_count) {
        present[shard.plan.shard_index] = true;
      }
    }
    for (std::size_t i = 0; i < present.size(); ++i) {
      if (!present[i]) {
        incomplete.push_back("no folder holds shard " + std::to_string(i) +
                             "/" + std::to_string(present.size()));
      }
    }
    throw InputError("merge: " + std::to_string(missing.size()) + " of " +
                     std::to_string(plan.run_count()) + " runs are missing: " +
                     ListOf(missing) + " (" + ListOf(incomplete) +
                     "; rerun `safetrack sweep` with the same --shard and "
                     "--out to complete a shard)");
  }

  MergeReport report;
  report.plan = plan;
  for (Shard& shard : shards) {
    for (RunRecord& record : shard.log.records) {
      report.records.push_back(std::move(record));
    }
  }
  std::sort(
      report.records.begin(), report.records.end(),
      [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });

  const fs::path out(out_folder);
  const std::string out_plan = (out / "plan.json").string();
  std::error_code error;
  if (fs::exists(out_plan, error)) {
    const PlanFile existing = ParsePlanJson(ReadFile(out_plan), out_plan);
    if (existing.hash != shards.front().plan.hash) {
      throw InputError(out_folder + ": holds another sweep (\"" +
                       existing.plan.name + "\"); merge into another --out");
    }
  }
  fs::create_directories(out, error);
  if (error) {
    throw InputError(out_folder + ": cannot create folder: " + error.message());
  }
  const FolderLock lock(out_folder);
  WriteFileAtomically(out_plan, FormatPlanJson(plan, 0, 1));
  std::string records;
  for (const RunRecord& record : report.records) {
    records += FormatRecordLine(record);
  }
  WriteFileAtomically((out / "records.log").string(), records);
  report.summary_markdown = WriteSweepOutputs(out_folder, plan, report.records);
  return report;
}

}  // namespace safetrack
