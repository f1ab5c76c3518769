#include <filesystem>
#include <iostream>

#include "render/snapshot/snapshot_image_files.h"
#include "render/snapshot/snapshot_page.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/run/run_folder.h"
#include "src/scenario/scenario.h"
#include "src/snapshot/snapshot_check.h"
#include "src/snapshot/snapshot_replay.h"
#include "src/snapshot/snapshot_report.h"

namespace safetrack {
namespace fs = std::filesystem;
namespace {

SnapshotOptions ResolveOptions(const SnapshotFlags& flags) {
  SnapshotOptions options = LoadSnapshotOptions(flags.golden);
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
  if (flags.include_timing) options.IncludeTiming();
  if (flags.allow_extra_columns) options.allow_extra_columns = true;
  return options;
}

int RunCheck(const SnapshotFlags& flags) {
  SnapshotCheckOptions options;
  options.tolerances = ResolveOptions(flags);
  options.diff_folder = flags.diff_folder;
  options.write_diffs = !flags.no_diff;
  options.keep_figures = !flags.html_folder.empty();
  const SnapshotCheckResult result =
      CheckSnapshot(flags.golden, flags.run, options, SnapshotImageFiles());
  const std::string report = FormatSnapshotReport(result, flags.verbose);
  const std::string page =
      flags.html_folder.empty()
          ? ""
          : (fs::path(flags.html_folder) / "index.html").string();
  if (!page.empty()) WriteFileAtomically(page, FormatSnapshotPage(result));
  if (!flags.junit.empty()) {
    WriteFileAtomically(
        flags.junit, FormatJunitXml(result, "snapshot " + result.golden, page));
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
  // A golden that does not exist yet has no snapshot.toml of its own.
  SnapshotOptions options = fs::exists(flags.golden)
                                ? LoadSnapshotOptions(flags.golden)
                                : SnapshotOptions{};
  if (flags.include_timing) options.IncludeTiming();
  const std::vector<std::string> written =
      UpdateSnapshot(flags.golden, flags.run, options);
  if (!flags.quiet) {
    std::cout << "safetrack snapshot update: " << flags.golden << " <- "
              << flags.run << " (" << written.size() << " files, "
              << (options.StripsTiming() ? "timing data removed"
                                         : "timing data kept")
              << ")\n";
    for (const std::string& name : written) std::cout << "  " << name << "\n";
  }
  return 0;
}

}  // namespace

int RunReplay(const SnapshotFlags& flags) {
  const fs::path golden(flags.golden);
  const fs::path csv =
      fs::is_directory(golden) ? golden / "trajectory.csv" : golden;
  const std::string scenario_path =
      !flags.scenario.empty() ? flags.scenario
                              : (csv.parent_path() / "scenario.toml").string();
  if (!fs::is_regular_file(scenario_path)) {
    throw InputError(scenario_path +
                     ": no scenario to replay with (a golden made by "
                     "`snapshot update` from a run folder has one; else "
                     "give --scenario)");
  }
  Scenario scenario = LoadScenario(scenario_path);
  ApplyOverrides(flags.scenario_overrides, &scenario);
  ReplayTolerances tolerances;
  tolerances.control = flags.control_tolerance;
  tolerances.state = flags.state_tolerance;
  // With plan.csv beside it, when there is one: the warm starts.
  const ReplayResult result =
      ReplayRecord(scenario, LoadTrajectoryWithPlans(csv.string()), tolerances);
  if (!flags.quiet || !result.matched) {
    std::cout << FormatReplayReport(result, tolerances, flags.golden);
  }
  return result.matched ? 0 : 1;
}

int RunSnapshotCommand(const SnapshotFlags& flags) {
  if (flags.replay) return RunReplay(flags);
  return flags.update ? RunUpdate(flags) : RunCheck(flags);
}

}  // namespace safetrack
