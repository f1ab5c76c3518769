#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "render/animation/animation_output.h"
#include "render/report/report_output.h"
#include "src/base/files.h"
#include "src/base/folder_lock.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/run/run_folder.h"
#include "src/run/run_job.h"
#include "src/run/run_manifest.h"
#include "src/run/staged_run_folder.h"
#include "src/sim/metrics.h"

namespace safetrack {

namespace {

// The scenario the flags describe, refused before anything is simulated or
// written when it asks for what cannot be drawn or would cost too much.
Scenario RunScenarioOf(const RunFlags& flags) {
  Scenario scenario = flags.scenario.Resolve();
  if (!flags.controller.empty()) {
    ApplyOverride("controller.kind=\"" + flags.controller + "\"", &scenario);
  }
  if (!flags.noise.empty()) {
    ApplyOverride("noise.stream=\"" + flags.noise + "\"", &scenario);
  }
  if (flags.seed >= 0) {
    ApplyOverride("noise.seed=" + std::to_string(flags.seed), &scenario);
  }
  if (flags.steps > 0) SetSteps(flags.steps, &scenario);
  if (!flags.policy.empty()) scenario.gpi.policy_path = flags.policy;
  flags.render.ApplyTo(&scenario.render);
  flags.view.ApplyTo(&scenario.render);
  // Before anything is simulated or written.
  if (scenario.render.view == RenderView::k3d &&
      (!flags.no_gif || flags.frames) && InstalledView3d() == nullptr) {
    throw InputError(kNoView3dMessage);
  }
  const int samples = scenario.steps() + 1;
  if (!flags.no_gif)
    CheckAnimationCost(scenario.render, samples, "animation.gif");
  if (flags.frames) CheckAnimationCost(scenario.render, samples, "frames");
  return scenario;
}

// The run's report, handed the run as written in memory rather than read
// back: its record and GIF bytes move into it.
std::vector<std::string> WriteRunReport(const std::string& folder,
                                        const Scenario& scenario, bool progress,
                                        RunOutcome* outcome,
                                        std::string* gif_bytes,
                                        GpiSolutions* gpi_solutions) {
  ReportRequest report;
  RunFolder& run = report.runs.emplace_back();
  run.folder = folder;
  run.scenario = scenario;
  run.record = std::move(outcome->record);
  run.metrics_json = FormatMetricsJson(outcome->metrics);
  run.animation_gif = std::move(*gif_bytes);
  report.progress = progress && isatty(STDERR_FILENO);
  report.gpi_solution = [gpi_solutions](const Scenario& s) {
    return gpi_solutions->For(s);
  };
  report.view3d = InstalledView3d();
  return WriteReport(report);
}

}  // namespace

int RunRunCommand(const RunFlags& flags) {
  const Scenario scenario = RunScenarioOf(flags);

  const std::string folder =
      flags.out_folder.empty() ? "out/" + scenario.name + "-" +
                                     std::string(ToString(scenario.controller))
                               : flags.out_folder;
  // A GPI run obtains its solution once, for the controller and the report.
  GpiSolutions gpi_solutions(&std::cerr);
  RunOutcome outcome = RunScenario(scenario, !flags.no_timing, &gpi_solutions);

  // From here the folder is written by this run alone. Its files are made
  // aside and moved into place once all of them are complete; until then
  // the folder keeps its previous run, and a run that fails leaves nothing
  // (src/run/staged_run_folder.h). The folder has no manifest from the
  // first move until the last file is in place (src/run/run_manifest.h).
  const bool created = !std::filesystem::exists(folder);
  const FolderLock lock(folder, "run");
  RemoveLeftoverTemporaries(folder);
  StagedRunFolder staged(folder, created);
  std::vector<std::string> files =
      WriteRunFiles(scenario, outcome, staged.path());
  const std::filesystem::path out(staged.path());
  auto add_written = [&files, &out](const std::vector<std::string>& paths) {
    for (const std::string& path : paths) {
      files.push_back(std::filesystem::relative(path, out).generic_string());
    }
  };
  AnimationRequest request;
  request.record = &outcome.record;
  request.world = &scenario.world;
  request.settings = scenario.render;
  request.margin_m = DrawnMargin(scenario);
  request.progress = !flags.quiet;
  request.view3d = InstalledView3d();
  // The report embeds the GIF from memory.
  std::string gif_bytes;
  if (!flags.no_gif) {
    request.gif_bytes = flags.no_report ? nullptr : &gif_bytes;
    add_written(WriteAnimation(request, (out / "animation.gif").string()));
    request.gif_bytes = nullptr;
  }
  if (flags.frames)
    add_written(WriteAnimation(request, (out / "frames").string()));
  if (!flags.no_report) {
    const std::vector<std::string> report_files =
        WriteRunReport(staged.path(), scenario, !flags.quiet, &outcome,
                       &gif_bytes, &gpi_solutions);
    files.insert(files.end(), report_files.begin(), report_files.end());
  }
  RunManifest manifest;
  manifest.safetrack_version = SAFETRACK_VERSION;
  manifest.command = flags.command_line;
  manifest.scenario = scenario.name;
  manifest.controller = ToString(scenario.controller);
  manifest.seed = scenario.seed;
  manifest.scenario_sha256 = Sha256Hex(RunScenarioFiles(scenario)[0].bytes);
  const std::vector<std::string> previous = BeginRunFolder(folder);
  staged.Commit(files);
  FinishRunFolder(folder, previous, files, manifest);
  if (!flags.quiet) {
    std::cout << "safetrack run: scenario " << scenario.name << " -> " << folder
              << "/\n"
              << FormatMetricsTable(outcome.metrics);
  }
  return 0;
}

}  // namespace safetrack
