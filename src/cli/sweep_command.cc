// `safetrack sweep` and `safetrack merge`. A whole sweep (not a shard of
// one) ends with its figures: each case is simulated again at the figures'
// seed, since the records keep metrics and not trajectories, and drawn with
// the records (render/figures/sweep_figures_output.h).
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "render/figures/sweep_figures_output.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/run/run_job.h"
#include "src/sweep/sweep_merge.h"
#include "src/sweep/sweep_plan.h"
#include "src/sweep/sweep_runner.h"
#include "src/sweep/sweep_shard.h"

namespace safetrack {
namespace {

// "seeds 3, 7", or "100 seeds: 1, 2, 3, ..., 100".
std::string SeedList(const std::vector<std::uint64_t>& seeds) {
  auto joined = [&](std::size_t from, std::size_t to) {
    std::string text;
    for (std::size_t i = from; i < to; ++i) {
      text += (text.empty() ? "" : ", ") + std::to_string(seeds[i]);
    }
    return text;
  };
  if (seeds.size() <= 6) return "seeds " + joined(0, seeds.size());
  return std::to_string(seeds.size()) + " seeds: " + joined(0, 3) + ", ..., " +
         std::to_string(seeds.back());
}

}  // namespace

void CheckFigureFlags(const SweepPlan& plan, const SweepFigureFlags& flags) {
  CheckSweepFigureMetrics(plan, flags.metrics, "--figure-metric");
  if (flags.seed >= 0 &&
      std::find(plan.seeds.begin(), plan.seeds.end(),
                static_cast<std::uint64_t>(flags.seed)) == plan.seeds.end()) {
    throw InputError("--figure-seed: " + std::to_string(flags.seed) +
                     " is not a seed of sweep \"" + plan.name + "\" (" +
                     SeedList(plan.seeds) + ")");
  }
  flags.style.Style();
}

SweepFigureRequest SweepFiguresOf(const SweepPlan& plan,
                                  const std::vector<Scenario>& cases,
                                  const std::vector<RunRecord>& records,
                                  const SweepFigureFlags& flags,
                                  CaseTrajectories* runs) {
  SweepFigureRequest request;
  request.plan = &plan;
  request.records = &records;
  request.metrics = SweepFigureMetrics(plan, flags.metrics);
  request.style = flags.style.Style();
  request.seed = flags.seed >= 0 ? static_cast<std::uint64_t>(flags.seed)
                                 : plan.seeds.front();
  GpiSolutions solutions(nullptr);
  *runs = SimulateCasesAtSeed(cases, request.seed, &solutions);
  for (std::size_t c = 0; c < runs->scenarios.size(); ++c) {
    request.trajectories.push_back({&runs->scenarios[c], &runs->records[c]});
  }
  return request;
}

namespace {

// Simulates every case at the figures' seed and writes the figures; prints
// what it wrote unless quiet.
void WriteFigures(const SweepPlan& plan, const std::vector<Scenario>& cases,
                  const std::vector<RunRecord>& records,
                  const SweepFigureFlags& flags, const std::string& folder,
                  bool quiet) {
  if (flags.none) return;
  CaseTrajectories runs;
  const SweepFigureRequest request =
      SweepFiguresOf(plan, cases, records, flags, &runs);
  const SweepFiguresReport report = WriteSweepFigures(request, folder);
  if (quiet) return;
  std::string metrics;
  for (const std::string& metric : request.metrics) {
    metrics += (metrics.empty() ? "" : ", ") + metric;
  }
  std::cout << "\nfigures of " << metrics << ", trajectories at seed "
            << request.seed << " -> " << folder << "/figures/:";
  for (const std::string& name : report.written) std::cout << " " << name;
  std::cout << "\n";
  for (const std::string& note : report.notes) {
    std::cout << "  " << note << "\n";
  }
}

}  // namespace

int RunSweepCommand(const SweepFlags& flags) {
  SweepLoadOptions load;
  if (!flags.seeds.empty()) ParseSeedRange(flags.seeds, &load);
  load.measure_time = !flags.no_timing;
  const ExpandedSweep sweep = LoadSweep(flags.file, load);
  CheckFigureFlags(sweep.plan, flags.figures);

  SweepRunOptions options;
  options.jobs = flags.jobs;
  options.timing_jobs = flags.timing_jobs;
  options.keep_runs = flags.keep_runs;
  bool sharded = false;
  if (!flags.shard.empty()) {
    ParseShard(flags.shard, &options.shard_index, &options.shard_count);
    sharded = true;
  } else {
    sharded = SlurmArrayShard(std::getenv("SLURM_ARRAY_TASK_ID"),
                              std::getenv("SLURM_ARRAY_TASK_COUNT"),
                              std::getenv("SLURM_ARRAY_TASK_MIN"),
                              std::getenv("SLURM_ARRAY_TASK_STEP"),
                              &options.shard_index, &options.shard_count);
  }
  std::string folder = flags.out;
  if (folder.empty()) {
    folder = "out/sweep-" + sweep.plan.name;
    if (sharded) {
      folder += "/shard-" + std::to_string(options.shard_index) + "-of-" +
                std::to_string(options.shard_count);
    }
  }
  if (!flags.quiet) {
    options.log = &std::cerr;
    if (::isatty(STDERR_FILENO)) options.progress = &std::cerr;
  }
  const SweepRunReport report = RunSweep(sweep, folder, options);
  if (!flags.quiet) {
    std::cout << "safetrack sweep: " << sweep.plan.name << ": "
              << sweep.plan.cases.size() << " cases x "
              << sweep.plan.seeds.size() << " seeds";
    if (sharded) {
      std::cout << ", shard " << options.shard_index << "/"
                << options.shard_count << " (" << report.shard_runs << " runs)";
    }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f", report.seconds);
    std::cout << " -> " << folder << "/\n  " << report.executed << " runs in "
              << seconds << " s";
    if (report.recorded > 0) {
      std::cout << " (" << report.recorded << " were already recorded)";
    }
    std::cout << "\n\n" << report.summary_markdown;
  }
  if (!sharded) {
    WriteFigures(sweep.plan, sweep.scenarios, report.records, flags.figures,
                 folder, flags.quiet);
  } else if (!flags.quiet && !flags.figures.none) {
    std::cout << "\nno figures for a shard: `safetrack merge` draws them for "
                 "the whole sweep\n";
  }
  return 0;
}

int RunMergeCommand(const MergeFlags& flags) {
  // The figure flags are checked against the first folder's plan before
  // anything is written; MergeShards refuses a folder without one itself.
  const std::string first_plan =
      (std::filesystem::path(flags.folders.front()) / "plan.json").string();
  if (std::filesystem::is_regular_file(first_plan)) {
    CheckFigureFlags(ReadPlanJson(first_plan).plan, flags.figures);
  }
  const MergeReport report =
      MergeShards(flags.folders, flags.out, flags.max_runs);
  if (!flags.quiet) {
    std::cout << "safetrack merge: " << report.plan.name << ": "
              << flags.folders.size() << " folders, " << report.records.size()
              << " runs -> " << flags.out << "/\n\n"
              << report.summary_markdown;
  }
  WriteFigures(report.plan, PlanScenarios(report.plan), report.records,
               flags.figures, flags.out, flags.quiet);
  return 0;
}

}  // namespace safetrack
