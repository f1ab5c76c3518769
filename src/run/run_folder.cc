#include "src/run/run_folder.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "src/base/files.h"
#include "src/base/input_error.h"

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

}  // namespace safetrack
