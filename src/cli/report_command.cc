// `safetrack report`: the figures and report page of a run folder, or of
// several run folders compared side by side. The work is WriteReport
// (render/report/report_output.h); this file only maps flags onto its request.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>

#include "render/report/report_output.h"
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

}  // namespace

int RunReportCommand(const ReportFlags& flags) {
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
  const std::vector<std::string>& inputs = flags.run_folders;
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
