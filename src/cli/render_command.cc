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

namespace safetrack {
namespace fs = std::filesystem;

int RunRenderCommand(const RenderCommandFlags& flags) {
  const fs::path csv(flags.trajectory_path);
  const fs::path folder = csv.parent_path();
  // The run's own scenario and plans, when the CSV sits in a run folder.
  Scenario scenario =
      flags.scenario.Resolve((folder / "scenario.toml").string());
  flags.render.ApplyTo(&scenario.render);
  flags.view.ApplyTo(&scenario.render);
  const TrajectoryRecord record = LoadTrajectoryWithPlans(csv.string());
  AnimationRequest request;
  request.record = &record;
  request.world = &scenario.world;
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
