#include "src/run/run_folder.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/sim/metrics.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

// The path of a file every run folder has, or InputError saying it lacks it.
std::string RequiredFile(const std::string& folder, const char* name) {
  const fs::path path = fs::path(folder) / name;
  std::error_code error;
  if (!fs::exists(path, error)) {
    throw InputError(folder + ": no " + name +
                     " (is this a safetrack run folder?)");
  }
  if (!fs::is_regular_file(path, error)) {
    throw InputError(path.string() + ": expected a file");
  }
  return path.string();
}

std::string ReadMetricsJson(const std::string& path) {
  std::string text = ReadFile(path);
  nlohmann::json metrics;
  try {
    metrics = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError(path + ": not valid JSON (at byte " +
                     std::to_string(error.byte) +
                     "); expected the metrics object `safetrack run` writes");
  }
  if (!metrics.is_object() || metrics.empty()) {
    throw InputError(path +
                     ": expected a JSON object of metrics, as `safetrack run` "
                     "writes");
  }
  return text;
}

}  // namespace

TrajectoryRecord LoadTrajectoryWithPlans(const std::string& csv_path) {
  TrajectoryRecord record = ReadTrajectoryCsv(csv_path);
  if (record.samples.empty()) {
    throw InputError(csv_path + ": the trajectory has no rows");
  }
  AttachPlansBeside(csv_path, &record);
  return record;
}

void AttachPlansBeside(const std::string& csv_path, TrajectoryRecord* record) {
  const fs::path plans = fs::path(csv_path).parent_path() / "plan.csv";
  std::error_code error;
  if (fs::is_regular_file(plans, error)) {
    ParsePlanCsv(ReadFile(plans.string()), plans.string(), record);
  }
}

RunFolder LoadRunFolder(const std::string& folder) {
  std::error_code error;
  if (!fs::exists(folder, error)) {
    throw InputError(folder +
                     ": no such folder (expected a safetrack run "
                     "folder)");
  }
  if (!fs::is_directory(folder, error)) {
    throw InputError(folder +
                     ": not a folder (expected a safetrack run "
                     "folder)");
  }
  // Checked before any is parsed, so a folder that is not a run folder is
  // told so rather than about its first odd file.
  const std::string trajectory = RequiredFile(folder, "trajectory.csv");
  const std::string metrics = RequiredFile(folder, "metrics.json");
  const std::string scenario = RequiredFile(folder, "scenario.toml");

  RunFolder run;
  run.folder = folder;
  run.scenario = LoadScenario(scenario);
  run.record = LoadTrajectoryWithPlans(trajectory);
  run.metrics_json = ReadMetricsJson(metrics);
  const fs::path gif = fs::path(folder) / "animation.gif";
  if (fs::is_regular_file(gif, error)) {
    run.animation_gif = ReadFile(gif.string());
    if (run.animation_gif.compare(0, 4, "GIF8") != 0) {
      throw InputError(gif.string() + ": expected a GIF image");
    }
  }
  return run;
}

RunFolder LoadTrajectoryInput(const std::string& input,
                              const TrajectoryInputOptions& options) {
  std::error_code error;
  fs::path file(input);
  if (fs::is_directory(input, error)) {
    if (fs::exists(fs::path(input) / "scenario.toml", error) ||
        fs::exists(fs::path(input) / "metrics.json", error)) {
      return LoadRunFolder(input);
    }
    file = fs::path(input) / "trajectory.csv";
    if (!fs::exists(file, error)) {
      throw InputError(input +
                       ": no trajectory.csv (expected a run folder, a "
                       "folder holding a trajectory.csv, or a trajectory "
                       "file)");
    }
  } else if (!fs::exists(input, error)) {
    throw InputError(input + ": no such file or folder");
  }
  TrajectoryImportOptions import = options.import;
  if (!(import.dt_seconds > 0)) import.dt_seconds = options.scenario.dt_seconds;
  ImportedTrajectory trajectory = ImportTrajectory(file.string(), import);

  RunFolder run;
  run.folder = input;
  run.scenario = options.scenario;
  run.scenario.world = options.world;
  run.record = std::move(trajectory.record);
  run.content = trajectory.content;
  run.content.limits = options.scenario_given;
  ImportedRunInfo& info = run.imported.emplace();
  const TrajectoryFormat format = import.format == TrajectoryFormat::kAuto
                                      ? TrajectoryFormatOf(file.string())
                                      : import.format;
  info.source = file.filename().string() + " (" +
                std::string(NameOf(kTrajectoryFormatNames, format)) + ")";
  info.has_heading = trajectory.has_heading;
  info.has_time = trajectory.has_time;
  info.dt_seconds = import.dt_seconds;
  info.world_source = options.world_source;
  info.scenario_given = options.scenario_given;
  info.extra = std::move(trajectory.extra);
  const Metrics metrics =
      ComputeMetrics(run.record, run.scenario.world, run.scenario.limits,
                     run.scenario.cost, run.content);
  // Only what the data measured: no seed, controller or noise.
  nlohmann::ordered_json json =
      nlohmann::ordered_json::parse(FormatMetricsJson(metrics));
  for (const char* key : {"seed", "controller", "noise"}) json.erase(key);
  run.metrics_json = json.dump(2) + "\n";
  return run;
}

std::string DefaultTrajectoryLabel(const std::string& input) {
  std::error_code error;
  if (fs::is_directory(input, error)) return FolderName(input);
  const fs::path path(input);
  if (path.filename() == "trajectory.csv") {
    return FolderName(path.parent_path().empty() ? "."
                                                 : path.parent_path().string());
  }
  return path.stem().string();
}

}  // namespace safetrack
