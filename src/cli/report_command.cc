// `safetrack report`: the figures and report page of a run folder, or of
// several run folders compared side by side. The work is WriteReport
// (render/report/report_output.h); this file only maps flags onto its request.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "render/report/report_output.h"
#include "render/report/sweep_report_page.h"
#include "src/base/folder_lock.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/run/run_folder.h"
#include "src/run/run_manifest.h"
#include "src/scenario/gpi_job.h"

namespace safetrack {

namespace {

// A report written into a complete run folder becomes part of that run:
// its manifest is checked first (a report must not bless changed files) and
// rewritten with the new report files in place of the old ones.
bool IsReportFile(const std::string& path) {
  return path.rfind("figures/", 0) == 0 || path == "report.md" ||
         path == "report.html";
}

// Fails when a flag that only means something for runs (or only for a
// sweep) is given with the other.
void CheckFlagsFit(const ReportFlags& flags, bool sweep) {
  const SweepFigureFlags none;
  const bool sweep_flags = flags.sweep_figures.seed != none.seed ||
                           !flags.sweep_figures.metrics.empty() ||
                           flags.sweep_figures.none;
  if (!sweep && sweep_flags) {
    throw InputError(
        "report: --figure-seed, --figure-metric and --no-figures are for a "
        "sweep's folder, not for runs");
  }
  const TrajectoryInputFlags defaults;
  const bool run_flags =
      !flags.input.labels.empty() || flags.input.align != defaults.align ||
      !flags.input.world_path.empty() || !flags.input.format.empty() ||
      flags.input.dt_seconds != 0.0 || flags.input.degrees ||
      !flags.scenario.path.empty() || !flags.scenario.overrides.empty();
  if (sweep && run_flags) {
    throw InputError(
        "report: --label, --align, --world, --format, --dt, --degrees, "
        "--scenario and --set are for runs and trajectories, not for a "
        "sweep's folder");
  }
}

// `report SWEEP_DIR`: the sweep's page, from its plan.json and records.log,
// each case simulated again at the figures' seed.
int RunSweepReport(const ReportFlags& flags) {
  const std::string& folder = flags.run_folders.front();
  const std::string out_folder = flags.out.empty() ? folder : flags.out;
  const SweepFolder sweep = ReadSweepFolder(folder);
  SweepFigureFlags figure_flags = flags.sweep_figures;
  figure_flags.style = flags.figure_style;
  CheckFigureFlags(sweep.plan, figure_flags);
  const FolderLock lock(out_folder, "report");
  SweepReportRequest request;
  request.out_folder = out_folder;
  request.discarded_records = sweep.discarded_records;
  for (KeptRun run : FindKeptRuns(sweep.plan, folder)) {
    run.folder = std::filesystem::relative(
                     std::filesystem::absolute(folder) / run.folder,
                     std::filesystem::absolute(out_folder))
                     .generic_string();
    request.kept_runs.push_back(std::move(run));
  }
  CaseTrajectories runs;
  if (flags.sweep_figures.none) {
    request.figures.plan = &sweep.plan;
    request.figures.records = &sweep.records;
  } else {
    request.figures = SweepFiguresOf(sweep.plan, PlanScenarios(sweep.plan),
                                     sweep.records, figure_flags, &runs);
  }
  RemoveLeftoverTemporaries(out_folder);
  WriteSweepReport(request, !flags.sweep_figures.none);
  if (!flags.quiet) {
    std::cout << "safetrack report: sweep " << sweep.plan.name << " ("
              << sweep.records.size() << " of " << sweep.plan.run_count()
              << " runs) -> " << out_folder << "/report.html, " << out_folder
              << "/report.md\n";
  }
  return 0;
}

}  // namespace

int RunReportCommand(const ReportFlags& flags) {
  const std::vector<std::string>& inputs = flags.run_folders;
  const auto sweep = std::find_if(inputs.begin(), inputs.end(), IsSweepFolder);
  CheckFlagsFit(flags, sweep != inputs.end());
  if (sweep != inputs.end()) {
    if (inputs.size() > 1) {
      throw InputError(*sweep +
                       ": a sweep's folder is reported alone (its page "
                       "compares its cases); to compare runs, report runs "
                       "kept with --keep-runs (" +
                       *sweep + "/runs/...)");
    }
    return RunSweepReport(flags);
  }
  ReportRequest request;
  request.out_folder = flags.out;
  request.style = flags.figure_style.Style();
  // Stage lines only on a terminal, so an error is the only line a script
  // sees.
  request.progress = !flags.quiet && isatty(STDERR_FILENO);
  GpiSolutions gpi_solutions(nullptr);
  request.gpi_solution = [&gpi_solutions](const Scenario& s) {
    return gpi_solutions.For(s);
  };
  request.view3d = InstalledView3d();
  if (inputs.size() > kMaxReportedRuns) {
    throw InputError("report: at most " + std::to_string(kMaxReportedRuns) +
                     " runs in one report, given " +
                     std::to_string(inputs.size()));
  }
  // A report goes into the folder it reports on, never beside a file.
  if (flags.out.empty() && !std::filesystem::is_directory(inputs[0])) {
    if (!std::filesystem::exists(inputs[0])) {
      throw InputError(inputs[0] + ": no such file or folder");
    }
    throw InputError(inputs[0] +
                     ": a trajectory file; give --out DIR for its report");
  }
  const std::string out_folder = flags.out.empty() ? inputs[0] : flags.out;
  // The folder is checked and written by this report alone; one that does
  // not exist yet is locked once the runs have been read.
  std::optional<FolderLock> lock;
  if (std::filesystem::is_directory(out_folder)) {
    lock.emplace(out_folder, "report");
  }
  RunManifest manifest;
  const bool in_run_folder = ReadRunManifest(out_folder, &manifest);
  // The run's own files must still match; the report files are replaced.
  std::vector<std::string> previous;
  RunManifest run_files = manifest;
  run_files.files.clear();
  for (const ManifestFile& file : manifest.files) {
    previous.push_back(file.path);
    if (!IsReportFile(file.path)) run_files.files.push_back(file);
  }
  if (in_run_folder) {
    const std::vector<std::string> problems =
        VerifyRunFolder(out_folder, run_files);
    if (!problems.empty()) {
      throw InputError(out_folder + ": " + problems.front() + " (" +
                       kRunManifestName +
                       " no longer matches the run; see `safetrack verify`)");
    }
  }
  // Every run is read and checked before anything is written, so a bad
  // run folder leaves no figures or half a report behind.
  const bool scenario_given =
      !flags.scenario.path.empty() || !flags.scenario.overrides.empty();
  const TrajectoryInputOptions options = flags.input.Options(
      flags.scenario.Resolve(), scenario_given, flags.scenario);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    RunFolder run = LoadTrajectoryInput(inputs[i], options);
    if (!flags.input.labels.empty() || run.imported) {
      run.label = flags.input.LabelOf(inputs, i);
    }
    if (flags.input.align == "start") AlignTimesToStart(&run.record);
    request.runs.push_back(std::move(run));
  }
  if (!lock) lock.emplace(out_folder, "report");
  RemoveLeftoverTemporaries(out_folder);
  if (in_run_folder) BeginRunFolder(out_folder);
  std::vector<std::string> files = WriteReport(request);
  if (in_run_folder) {
    for (const ManifestFile& file : run_files.files) files.push_back(file.path);
    FinishRunFolder(out_folder, previous, files, manifest);
  }
  if (!flags.quiet) {
    std::cout << "safetrack report: " << out_folder << "/report.html, "
              << out_folder << "/report.md\n";
  }
  return 0;
}

}  // namespace safetrack
