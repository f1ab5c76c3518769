#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "render/animation/animation_output.h"
#include "src/base/files.h"
#include "src/base/folder_lock.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/run/run_folder.h"
#include "src/run/run_manifest.h"
#include "src/sim/trajectory.h"
#include "src/sim/trajectory_import.h"

namespace safetrack {
namespace fs = std::filesystem;

namespace {

// Whether --set gives a world: an arena or obstacles.
bool SetsWorld(const std::vector<std::string>& overrides) {
  for (const std::string& assignment : overrides) {
    if (assignment.rfind("arena.", 0) == 0 ||
        assignment.rfind("obstacle", 0) == 0) {
      return true;
    }
  }
  return false;
}

}  // namespace

int RunRenderCommand(const RenderCommandFlags& flags) {
  const fs::path input(flags.trajectory_path);
  const fs::path csv =
      fs::is_directory(input) ? input / "trajectory.csv" : input;
  const fs::path folder = csv.parent_path();
  // The run's own scenario and plans, when the file sits in a run folder.
  const fs::path folder_scenario = folder / "scenario.toml";
  Scenario scenario = flags.scenario.Resolve(folder_scenario.string());
  flags.render.ApplyTo(&scenario.render);
  flags.view.ApplyTo(&scenario.render);
  // The world belongs to the data: a scenario's (the run's, --scenario's,
  // or one --set gives), --world's, or none at all, never the default
  // course's.
  if (!flags.world_path.empty() && !flags.scenario.path.empty()) {
    throw InputError(
        "--world and --scenario both give the world; give one of them");
  }
  const bool scenario_world = !flags.scenario.path.empty() ||
                              fs::is_regular_file(folder_scenario) ||
                              SetsWorld(flags.scenario.overrides);
  const World world = !flags.world_path.empty() ? LoadWorld(flags.world_path)
                      : scenario_world          ? scenario.world
                                                : World::None();
  TrajectoryImportOptions import;
  import.format = flags.format.empty()
                      ? TrajectoryFormat::kAuto
                      : *ValueOf(kTrajectoryFormatNames, flags.format);
  import.dt_seconds =
      flags.dt_seconds > 0 ? flags.dt_seconds : scenario.dt_seconds;
  import.degrees = flags.degrees;
  TrajectoryRecord record = ImportTrajectory(csv.string(), import).record;
  const fs::path plans = folder / "plan.csv";
  if (fs::is_regular_file(plans) && fs::is_regular_file(folder_scenario)) {
    ParsePlanCsv(ReadFile(plans.string()), plans.string(), &record);
  }
  AnimationRequest request;
  request.record = &record;
  request.world = &world;
  request.settings = scenario.render;
  request.margin_m = DrawnMargin(scenario);
  request.progress = !flags.quiet;
  request.view3d = InstalledView3d();
  std::string out = flags.out;
  if (out.empty() && flags.step >= 0) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", flags.step);
    out = (folder / name).string();
  } else if (out.empty()) {
    out = (folder / "animation.gif").string();
  }
  std::error_code error;
  if (fs::equivalent(out, csv, error)) {
    throw InputError("--out: " + out +
                     " is the trajectory being drawn; choose another output");
  }
  if (flags.step < 0) {
    CheckAnimationCost(scenario.render, static_cast<int>(record.samples.size()),
                       out);
  }
  // One writer at a time in a run folder or a folder of frames.
  const bool frames = flags.step < 0 && fs::path(out).extension() != ".gif";
  fs::path into = frames ? fs::path(out) : fs::path(out).parent_path();
  if (into.empty()) into = ".";
  std::optional<FolderLock> lock;
  if (frames || fs::exists(into / kRunManifestName)) {
    lock.emplace(into.string(), "render");
  }
  if (flags.step >= 0) {
    WriteFrame(request, flags.step, out);
  } else {
    WriteAnimation(request, out);
  }
  if (!flags.quiet) std::cout << "safetrack render: " << out << "\n";
  return 0;
}

}  // namespace safetrack
