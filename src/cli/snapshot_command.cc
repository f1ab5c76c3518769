#include <filesystem>
#include <iostream>

#include "render/snapshot/snapshot_image_files.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/snapshot/snapshot_check.h"
#include "src/snapshot/snapshot_report.h"

namespace safetrack {
namespace fs = std::filesystem;
namespace {

void AddFolders(CLI::App* command, SnapshotFlags* flags) {
  command
      ->add_option("golden", flags->golden,
                   "Golden folder (or one golden file)")
      ->required();
  command
      ->add_option("run", flags->run,
                   "Run folder (or one file) to compare with it")
      ->required();
}

SnapshotOptions ResolveOptions(const SnapshotFlags& flags) {
  const fs::path golden(flags.golden);
  SnapshotOptions options = LoadSnapshotOptions(
      fs::is_directory(golden) ? golden.string()
                               : golden.parent_path().string());
  for (const std::string& assignment : flags.overrides) {
    ApplySnapshotOverride(assignment, &options);
  }
  if (flags.abs >= 0) options.trajectory.abs = options.metrics.abs = flags.abs;
  if (flags.rel >= 0) options.trajectory.rel = options.metrics.rel = flags.rel;
  for (const std::string& name : flags.ignore) {
    options.ignored_columns.push_back(name);
    options.ignored_metrics.push_back(name);
  }
  if (flags.pixel_threshold >= 0) {
    options.image.pixel_threshold = flags.pixel_threshold;
  }
  if (flags.max_fraction >= 0) {
    options.image.max_differing_fraction = flags.max_fraction;
  }
  return options;
}

int RunCheck(const SnapshotFlags& flags) {
  SnapshotCheckOptions options;
  options.tolerances = ResolveOptions(flags);
  options.diff_folder = flags.diff_folder;
  options.write_diffs = !flags.no_diff;
  const SnapshotCheckResult result =
      CheckSnapshot(flags.golden, flags.run, options, SnapshotImageFiles());
  const std::string report = FormatSnapshotReport(result, flags.verbose);
  if (!flags.junit.empty()) {
    WriteFileAtomically(flags.junit,
                        FormatJunitXml(result, "snapshot " + result.golden));
  }
  if (!result.diff_folder.empty()) {
    WriteFileAtomically((fs::path(result.diff_folder) / "report.txt").string(),
                        report);
  }
  const SnapshotStatus status = result.status();
  if (!flags.quiet || status != SnapshotStatus::kMatch) std::cout << report;
  for (const SnapshotFileResult& file : result.files) {
    if (file.status == SnapshotStatus::kError) {
      std::cerr << "safetrack: error: " << file.summary << "\n";
    }
  }
  switch (status) {
    case SnapshotStatus::kMatch:
      return 0;
    case SnapshotStatus::kDiffer:
      return 1;
    case SnapshotStatus::kError:
      return 2;
  }
  return 2;
}

int RunUpdate(const SnapshotFlags& flags) {
  const std::vector<std::string> written =
      UpdateSnapshot(flags.golden, flags.run);
  if (!flags.quiet) {
    std::cout << "safetrack snapshot update: " << flags.golden << " <- "
              << flags.run << " (" << written.size()
              << " files, timing data removed)\n";
    for (const std::string& name : written) std::cout << "  " << name << "\n";
  }
  return 0;
}

}  // namespace

CLI::App* AddSnapshotCommand(CLI::App* app, SnapshotFlags* flags) {
  CLI::App* snapshot = app->add_subcommand(
      "snapshot",
      "Compare run folders with golden copies (trajectory.csv by column, "
      "metrics.json by key, PNG and GIF images by pixel) or update them");
  snapshot->require_subcommand(1);

  flags->check = snapshot->add_subcommand(
      "check",
      "Compare RUN with GOLDEN; exit 0 when they match within tolerance, 1 "
      "when they differ (diff figures in RUN.snapshot-diff/), 2 when "
      "something cannot be compared. Tolerances come from "
      "GOLDEN/snapshot.toml, then --set, then the shorthand flags");
  AddFolders(flags->check, flags);
  flags->check->add_option("--junit", flags->junit,
                           "Also write a JUnit XML report to FILE");
  flags->check->add_option("--diff-dir", flags->diff_folder,
                           "Folder for the diff figures (default: "
                           "RUN.snapshot-diff beside the run)");
  flags->check->add_flag("--no-diff", flags->no_diff,
                         "Do not write diff figures");
  flags->check
      ->add_option("--set", flags->overrides,
                   "Set a snapshot.toml key: --set "
                   "trajectory.columns.x.abs=1e-4 (repeatable)")
      ->allow_extra_args(false);
  flags->check
      ->add_option("--abs", flags->abs,
                   "Absolute tolerance of every column and metric "
                   "(trajectory.abs, metrics.abs)")
      ->check(CLI::NonNegativeNumber);
  flags->check
      ->add_option("--rel", flags->rel,
                   "Relative tolerance of every column and metric "
                   "(trajectory.rel, metrics.rel)")
      ->check(CLI::NonNegativeNumber);
  flags->check
      ->add_option("--ignore", flags->ignore,
                   "Do not compare columns or metrics matching NAME "
                   "(* matches anything; repeatable)")
      ->allow_extra_args(false);
  flags->check
      ->add_option("--pixel-threshold", flags->pixel_threshold,
                   "A pixel differs when a channel moves more than "
                   "this, 0-255 (image.pixel_threshold)")
      ->check(CLI::Range(0, 255));
  flags->check
      ->add_option("--max-differing-fraction", flags->max_fraction,
                   "Largest share of differing pixels that still "
                   "matches (image.max_differing_fraction)")
      ->check(CLI::Range(0.0, 1.0));
  flags->check->add_flag("-v,--verbose", flags->verbose,
                         "Print details of matching files too");
  flags->check->add_flag("-q,--quiet", flags->quiet,
                         "Print nothing when everything matches");

  flags->update = snapshot->add_subcommand(
      "update",
      "Make GOLDEN hold RUN's compared files (.csv, .json, .png, .gif) with "
      "timing data removed, replacing the folder in one step; other files "
      "in GOLDEN (snapshot.toml) are kept");
  AddFolders(flags->update, flags);
  flags->update->add_flag("-q,--quiet", flags->quiet,
                          "Print nothing on success");
  return snapshot;
}

int RunSnapshotCommand(const SnapshotFlags& flags) {
  if (flags.update != nullptr && flags.update->parsed()) {
    return RunUpdate(flags);
  }
  return RunCheck(flags);
}

}  // namespace safetrack
