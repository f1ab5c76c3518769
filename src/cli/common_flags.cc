// What the flags shared by several commands change: the scenario they
// start from, how a run is drawn and the 3D view (their definitions are in
// src/cli/flags.cc).
#include <cmath>
#include <filesystem>
#include <string>

#include "src/base/input_error.h"
#include "src/cli/commands.h"

namespace safetrack {

void RenderFlags::ApplyTo(RenderSettings* settings) const {
  if (fps > 0) settings->fps = fps;
  if (stride > 0) settings->stride = stride;
  if (loop >= 0) settings->loop = loop;
  if (!size.empty()) {
    ParseImageSizeOrThrow(size, "--size", &settings->width_px,
                          &settings->height_px);
  }
}

Scenario ScenarioFlags::Resolve(const std::string& fallback_path) const {
  std::string file = path;
  if (file.empty() && !fallback_path.empty() &&
      std::filesystem::is_regular_file(fallback_path)) {
    file = fallback_path;
  }
  Scenario scenario = file.empty() ? DefaultScenario() : LoadScenario(file);
  ApplyOverrides(overrides, &scenario);
  return scenario;
}

std::string TrajectoryInputFlags::LabelOf(
    const std::vector<std::string>& inputs, std::size_t i) const {
  if (labels.empty()) return DefaultTrajectoryLabel(inputs[i]);
  if (labels.size() != inputs.size()) {
    throw InputError("--label: " + std::to_string(labels.size()) +
                     " labels for " + std::to_string(inputs.size()) +
                     " trajectories; give one for each, or none");
  }
  return labels[i];
}

TrajectoryInputOptions TrajectoryInputFlags::Options(
    const Scenario& scenario, bool given,
    const ScenarioFlags& scenario_flags) const {
  if (!world_path.empty() && !scenario_flags.path.empty()) {
    throw InputError(
        "--world and --scenario both give the world; give one of them");
  }
  TrajectoryInputOptions options;
  options.import.format = format.empty()
                              ? TrajectoryFormat::kAuto
                              : *ValueOf(kTrajectoryFormatNames, format);
  options.import.dt_seconds = dt_seconds > 0 ? dt_seconds : 0.0;
  options.import.degrees = degrees;
  options.scenario = scenario;
  options.scenario_given = given;
  if (!world_path.empty()) {
    options.world = LoadWorld(world_path);
    options.world_source = "--world " + world_path;
  } else if (given) {
    options.world = scenario.world;
    options.world_source = scenario_flags.path.empty()
                               ? std::string("--set")
                               : "--scenario " + scenario_flags.path;
  }
  return options;
}

void ViewFlags::ApplyTo(RenderSettings* settings) const {
  // The values were checked against the tables when parsed.
  if (!view.empty()) settings->view = *ValueOf(kRenderViewNames, view);
  if (!camera.empty()) settings->camera = *ValueOf(kCameraModeNames, camera);
  if (fov > 0) settings->fov_degrees = fov;
  if (!eye.empty()) settings->camera_eye = {eye[0], eye[1], eye[2]};
  if (!target.empty())
    settings->camera_target = {target[0], target[1], target[2]};
  if (!gl.empty()) settings->gl = *ValueOf(kGlBackendNames, gl);
  if (msaa > 0) settings->msaa = msaa;
  if (!background.empty()) {
    std::uint32_t rgba = 0;
    if (!ParseHexColor(background, &rgba)) {
      throw InputError("--background: expected #rrggbb or #rrggbbaa, found '" +
                       background + "'");
    }
    settings->colors["background"] = rgba;
  }
}

}  // namespace safetrack
