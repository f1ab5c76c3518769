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
#include "src/sim/metrics.h"

namespace safetrack {

CLI::App* AddRunCommand(CLI::App* app, RunFlags* flags) {
  CLI::App* run = app->add_subcommand(
      "run",
      "Run one closed-loop simulation; writes trajectory.csv, metrics.json, "
      "the resolved scenario.toml, animation.gif, and the report (figures/, "
      "report.md, report.html)");
  flags->scenario.AddTo(run);
  run->add_option("--controller", flags->controller,
                  "Controller (shorthand for --set controller.kind=...)");
  run->add_option("--seed", flags->seed, "Noise seed (noise.seed)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--noise", flags->noise,
                  "Noise stream: default, numpy-legacy or off (noise.stream)");
  run->add_option("--steps", flags->steps,
                  "Number of steps (sets time.duration = steps * dt)")
      ->check(CLI::Range(1, kMaxSteps));
  run->add_option("--out", flags->out_folder,
                  "Output folder (default: out/<scenario>-<controller>)");
  run->add_flag("--no-timing", flags->no_timing,
                "Do not measure solve times (output is byte-reproducible)");
  run->add_flag("--no-gif", flags->no_gif, "Do not write animation.gif");
  run->add_flag("--no-report", flags->no_report,
                "Do not write figures/, report.md and report.html");
  run->add_flag("--frames", flags->frames,
                "Also write every frame as frames/frame_NNNN.png");
  flags->render.AddTo(run);
  flags->view.AddTo(run);
  run->add_option("--policy", flags->policy,
                  "GPI policy file from `safetrack gpi` (gpi.policy; by "
                  "default the GPI controller solves and caches in out/gpi/)");
  run->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return run;
}

int RunRunCommand(const RunFlags& flags) {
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

  const std::string folder =
      flags.out_folder.empty() ? "out/" + scenario.name + "-" +
                                     std::string(ToString(scenario.controller))
                               : flags.out_folder;
  // A GPI run obtains its solution once, for the controller and the report.
  GpiSolutions gpi_solutions(&std::cerr);
  RunOutcome outcome = RunScenario(scenario, !flags.no_timing, &gpi_solutions);

  // From here the folder is being written, by this run alone: it has no
  // manifest until every file is complete (src/run/run_manifest.h).
  const FolderLock lock(folder, "run");
  RemoveLeftoverTemporaries(folder);
  const std::vector<std::string> previous = BeginRunFolder(folder);
  std::vector<std::string> files = WriteRunFiles(scenario, outcome, folder);
  const std::filesystem::path out(folder);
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
    ReportRequest report;
    // The run as written, handed over in memory rather than read back.
    RunFolder& run = report.runs.emplace_back();
    run.folder = folder;
    run.scenario = scenario;
    run.record = std::move(outcome.record);
    run.metrics_json = FormatMetricsJson(outcome.metrics);
    run.animation_gif = std::move(gif_bytes);
    report.progress = !flags.quiet && isatty(STDERR_FILENO);
    report.gpi_solution = [&gpi_solutions](const Scenario& s) {
      return gpi_solutions.For(s);
    };
    report.view3d = InstalledView3d();
    const std::vector<std::string> report_files = WriteReport(report);
    files.insert(files.end(), report_files.begin(), report_files.end());
  }
  RunManifest manifest;
  manifest.safetrack_version = SAFETRACK_VERSION;
  manifest.command = flags.command_line;
  manifest.scenario = scenario.name;
  manifest.controller = ToString(scenario.controller);
  manifest.seed = scenario.seed;
  manifest.scenario_sha256 = Sha256Hex(FormatScenarioToml(scenario));
  FinishRunFolder(folder, previous, files, manifest);
  if (!flags.quiet) {
    std::cout << "safetrack run: scenario " << scenario.name << " -> " << folder
              << "/\n"
              << FormatMetricsTable(outcome.metrics);
  }
  return 0;
}

}  // namespace safetrack
