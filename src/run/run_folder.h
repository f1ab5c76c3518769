// A run folder read back: what `safetrack run` wrote there, for the
// commands that work from a finished run (`report`, `render`). The one
// loader of run folders.
#ifndef SAFETRACK_SRC_RUN_RUN_FOLDER_H_
#define SAFETRACK_SRC_RUN_RUN_FOLDER_H_

#include <string>

#include "src/scenario/scenario.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct RunFolder {
  std::string folder;  // as given
  Scenario scenario;
  TrajectoryRecord record;    // with its plans when plan.csv is there
  std::string metrics_json;   // metrics.json, checked to be a JSON object
  std::string animation_gif;  // animation.gif's bytes; empty without one
};

// Reads trajectory.csv, metrics.json and scenario.toml (all required) and
// plan.csv and animation.gif when present. Throws InputError naming the
// folder and file when the folder is not a run folder or holds a bad file.
RunFolder LoadRunFolder(const std::string& folder);

// The trajectory CSV at `csv_path` (at least one row) with the plans of the
// plan.csv beside it, if there is one.
TrajectoryRecord LoadTrajectoryWithPlans(const std::string& csv_path);
// Attaches the plans of the plan.csv beside `csv_path` to `record`, if
// there is one.
void AttachPlansBeside(const std::string& csv_path, TrajectoryRecord* record);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_RUN_RUN_FOLDER_H_
