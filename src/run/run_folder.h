// A run folder read back: what `safetrack run` wrote there, for the
// commands that work from a finished run (`report`, `render`). The one
// loader of run folders.
#ifndef SAFETRACK_SRC_RUN_RUN_FOLDER_H_
#define SAFETRACK_SRC_RUN_RUN_FOLDER_H_

#include <optional>
#include <string>
#include <vector>

#include "src/scenario/scenario.h"
#include "src/sim/trajectory.h"
#include "src/sim/trajectory_import.h"

namespace safetrack {

// How a trajectory from elsewhere was read, and what came with it.
struct ImportedRunInfo {
  // What it was read from, e.g. "ellipse.csv (csv)" or "NumPy arrays".
  std::string source;
  bool has_heading = false;  // else from the direction of motion
  bool has_time = false;     // else row (or step) x dt
  double dt_seconds = 0.0;   // the dt used when the file had no time
  // Where its world came from: "--world FILE", "--scenario FILE", or empty
  // for none.
  std::string world_source;
  // A scenario was given with it (--scenario or --set): its limits and
  // cost weights apply; else the cost weights are safetrack's defaults.
  bool scenario_given = false;
  std::vector<ImportedSeries> extra;
};

struct RunFolder {
  std::string folder;  // as given: a run folder, or the file of a trajectory
  // The name it is shown under; empty to let the report choose.
  std::string label;
  // A run's own scenario; for a trajectory from elsewhere its context: the
  // world it is drawn in, and the time step, limits and cost given with it.
  Scenario scenario;
  TrajectoryRecord record;    // with its plans when plan.csv is there
  RecordContent content;      // what the record holds (all of it for a run)
  std::string metrics_json;   // metrics.json, checked to be a JSON object
  std::string animation_gif;  // animation.gif's bytes; empty without one
  std::optional<ImportedRunInfo> imported;  // set for one from elsewhere
};

// Reads trajectory.csv, metrics.json and scenario.toml (all required) and
// plan.csv and animation.gif when present. Throws InputError naming the
// folder and file when the folder is not a run folder or holds a bad file.
RunFolder LoadRunFolder(const std::string& folder);

// What a trajectory from elsewhere is read with: how the file is read and
// the context it is given.
struct TrajectoryInputOptions {
  TrajectoryImportOptions import;  // dt_seconds 0: the scenario's time.dt
  // The scenario whose time step, limits and cost apply (DefaultScenario()
  // when none was given), and whether one was.
  Scenario scenario = DefaultScenario();
  bool scenario_given = false;
  // The world to draw and measure it in, and where it came from (see
  // ImportedRunInfo::world_source).
  World world = World::None();
  std::string world_source;
};

// A trajectory named on the command line: a run folder (one holding
// scenario.toml or metrics.json: LoadRunFolder), or a trajectory file from
// any tool or a folder holding only a trajectory.csv, imported with
// `options` and its metrics computed from what it holds (ComputeMetrics,
// with nothing it lacks invented). Throws InputError as those readers do.
RunFolder LoadTrajectoryInput(const std::string& input,
                              const TrajectoryInputOptions& options);

// The name of an input in legends: its run folder's, else its file's stem
// (a trajectory.csv is named by its folder).
std::string DefaultTrajectoryLabel(const std::string& input);

// The trajectory CSV at `csv_path` (at least one row) with the plans of the
// plan.csv beside it, if there is one.
TrajectoryRecord LoadTrajectoryWithPlans(const std::string& csv_path);
// Attaches the plans of the plan.csv beside `csv_path` to `record`, if
// there is one.
void AttachPlansBeside(const std::string& csv_path, TrajectoryRecord* record);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_RUN_RUN_FOLDER_H_
