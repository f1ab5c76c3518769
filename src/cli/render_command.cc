#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "render/animation/animation_output.h"
#include "render/animation/frame_scene.h"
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

// The trajectory file of an input: a run folder's trajectory.csv, or the
// file itself.
fs::path TrajectoryFileOf(const std::string& input) {
  return fs::is_directory(input) ? fs::path(input) / "trajectory.csv"
                                 : fs::path(input);
}

}  // namespace

int RunRenderCommand(const RenderCommandFlags& flags) {
  const std::vector<std::string>& inputs = flags.trajectory_paths;
  if (inputs.size() > 1 + static_cast<std::size_t>(kMaxComparedRuns)) {
    throw InputError("render: at most " + std::to_string(1 + kMaxComparedRuns) +
                     " trajectories in one animation, given " +
                     std::to_string(inputs.size()));
  }
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    labels.push_back(flags.input.LabelOf(inputs, i));
  }
  const fs::path csv = TrajectoryFileOf(inputs.front());
  const fs::path folder = csv.parent_path();
  // The run's own scenario and plans, when the file sits in a run folder.
  const fs::path folder_scenario = folder / "scenario.toml";
  Scenario scenario = flags.scenario.Resolve(folder_scenario.string());
  flags.render.ApplyTo(&scenario.render);
  flags.view.ApplyTo(&scenario.render);
  // The world belongs to the data: a scenario's (the run's, --scenario's,
  // or one --set gives), --world's, or none at all, never the default
  // course's.
  const bool scenario_world = !flags.scenario.path.empty() ||
                              fs::is_regular_file(folder_scenario) ||
                              SetsWorld(flags.scenario.overrides);
  const TrajectoryInputOptions options =
      flags.input.Options(scenario, scenario_world, flags.scenario);
  const World& world = options.world;
  TrajectoryImportOptions import = options.import;
  if (!(import.dt_seconds > 0)) import.dt_seconds = scenario.dt_seconds;
  // Each trajectory read alike; a run folder's plans with its record.
  std::vector<TrajectoryRecord> records;
  for (const std::string& input : inputs) {
    const fs::path file = TrajectoryFileOf(input);
    TrajectoryRecord record = ImportTrajectory(file.string(), import).record;
    if (fs::is_regular_file(file.parent_path() / "scenario.toml")) {
      AttachPlansBeside(file.string(), &record);
    }
    if (flags.input.align == "start") AlignTimesToStart(&record);
    records.push_back(std::move(record));
  }
  const TrajectoryRecord& record = records.front();
  AnimationRequest request;
  request.record = &record;
  request.world = &world;
  if (inputs.size() > 1) {
    request.label = labels[0];
    for (std::size_t i = 1; i < records.size(); ++i) {
      request.compared.push_back({&records[i], labels[i]});
    }
  }
  request.layout = *ValueOf(kRunLayoutNames, flags.layout);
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
    // The frames: the first run's samples, then a longer run's later ones.
    std::size_t frames = record.samples.size();
    const double end = record.samples.back().t_seconds;
    for (std::size_t i = 1; i < records.size(); ++i) {
      std::size_t later = 0;
      for (const TrajectorySample& s : records[i].samples) {
        later += s.t_seconds > end;
      }
      frames = std::max(frames, record.samples.size() + later);
    }
    CheckAnimationCost(scenario.render, static_cast<int>(frames), out);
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
