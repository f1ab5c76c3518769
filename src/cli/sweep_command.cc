// `safetrack sweep` and `safetrack merge`.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "commands.h"
#include "sweep_merge.h"
#include "sweep_plan.h"
#include "sweep_runner.h"
#include "sweep_shard.h"

namespace safetrack {

CLI::App* AddSweepCommand(CLI::App* app, SweepFlags* flags) {
  CLI::App* sweep = app->add_subcommand(
      "sweep",
      "Run every case x seed of a sweep file in parallel; writes runs.csv, "
      "summary.csv, summary.json and summary.md and prints the summary. "
      "Resumes where an interrupted sweep into the same folder stopped");
  sweep->add_option("file", flags->file, "Sweep TOML file")->required();
  sweep->add_option("--out", flags->out,
                    "Output folder (default: out/sweep-<name>, or "
                    "out/sweep-<name>/shard-I-of-N)");
  sweep
      ->add_option("--jobs", flags->jobs,
                   "Worker threads (default: every core)")
      ->check(CLI::Range(1, 4096));
  sweep
      ->add_option("--seeds", flags->seeds,
                   "Run seeds 1..N instead of the file's seeds")
      ->check(CLI::Range(1, 10'000'000));
  sweep->add_option("--shard", flags->shard,
                    "Run only the I-th of N disjoint slices (I from 0; "
                    "default from SLURM_ARRAY_TASK_ID and "
                    "SLURM_ARRAY_TASK_COUNT)");
  sweep->add_flag("--keep-runs", flags->keep_runs,
                  "Also write each run's trajectory.csv, metrics.json and "
                  "scenario.toml under runs/<case>-<seed>/");
  sweep->add_flag("--no-timing", flags->no_timing,
                  "Do not measure solve times (output is byte-reproducible)");
  sweep->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return sweep;
}

int RunSweepCommand(const SweepFlags& flags) {
  SweepLoadOptions load;
  load.seed_count = flags.seeds;
  load.measure_time = !flags.no_timing;
  const ExpandedSweep sweep = LoadSweep(flags.file, load);

  SweepRunOptions options;
  options.jobs = flags.jobs;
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
  return 0;
}

CLI::App* AddMergeCommand(CLI::App* app, MergeFlags* flags) {
  CLI::App* merge = app->add_subcommand(
      "merge",
      "Combine the output folders of a sweep's shards into the runs.csv and "
      "summaries of the whole sweep");
  merge->add_option("folders", flags->folders, "Shard output folders")
      ->required();
  merge->add_option("--out", flags->out, "Output folder")->required();
  merge->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return merge;
}

int RunMergeCommand(const MergeFlags& flags) {
  const MergeReport report = MergeShards(flags.folders, flags.out);
  if (!flags.quiet) {
    std::cout << "safetrack merge: " << report.plan.name << ": "
              << flags.folders.size() << " folders, " << report.records.size()
              << " runs -> " << flags.out << "/\n\n"
              << report.summary_markdown;
  }
  return 0;
}

}  // namespace safetrack
