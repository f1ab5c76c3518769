// The trajectory record: one sample per step k = 0 ... N of a closed-loop
// run, what the simulator produces and every later stage (metrics, renderers,
// snapshot checks) reads. It is written as trajectory.csv, a public format:
//
//   step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w,solve_us,status,iterations,
//   v_cmd,w_cmd,safety
//
// SI units and radians; theta as simulated (not wrapped); v, w the applied
// (clipped and safety-filtered) control, v_cmd, w_cmd what the controller
// asked for and safety 1 where the safety filter changed it, else 0; the last
// row is the final state with empty control cells. Numbers are written in
// the shortest form that reads back to the same double. Readers need only the
// first ten columns, so CSVs from other tools can be rendered too.
#ifndef SAFETRACK_SRC_SIM_TRAJECTORY_H_
#define SAFETRACK_SRC_SIM_TRAJECTORY_H_

#include <cmath>
#include <string>
#include <vector>

#include "src/model/unicycle.h"
#include "src/sim/controller.h"

namespace safetrack {

struct TrajectorySample {
  int step = 0;
  double t_seconds = 0.0;
  Pose pose;
  Pose reference;
  bool has_control = false;  // false on the final row
  Control control;           // applied, inside the limits
  Control requested;         // as the controller returned it
  // The safety filter changed the (clipped) control before it was applied.
  bool safety_intervened = false;
  double solve_us = NAN;  // NaN when not measured
  SolverStatus status = SolverStatus::kOk;
  int iterations = 0;
  std::vector<Pose> plan_poses;  // the controller's predicted plan, if any
  std::vector<Control> plan_controls;
};

// What is known about a record beyond its times and poses. A run safetrack
// simulated has all of it; a trajectory from elsewhere what its file held
// (ImportedTrajectory) and what was given with it, and the metrics and
// figures that need the rest are left out rather than invented.
struct RecordContent {
  bool reference = true;  // x_ref, y_ref, theta_ref
  bool controls = true;   // the applied v, w
  bool requested = true;  // v_cmd, w_cmd: what was asked, before clipping
  bool safety = true;     // which steps a safety filter changed
  bool solver = true;     // the solver's status and iterations per step
  bool limits = true;     // the control bounds it ran under
  // Made by the scenario's controller, so its margin and tables apply.
  bool controller = true;
};

struct TrajectoryRecord {
  std::vector<TrajectorySample> samples;
  double wall_seconds = NAN;  // the whole run; NaN when not measured
};

// Shifts the times so they count from the first sample's (logs of different
// clocks compared on one).
void AlignTimesToStart(TrajectoryRecord* record);

// Writes the record as CSV text (header and one line per sample).
std::string FormatTrajectoryCsv(const TrajectoryRecord& record);

// Parses CSV text written by FormatTrajectoryCsv or by another tool that
// writes at least the first ten columns; `source` names the text in errors.
// Throws InputError naming the line and column of the first problem.
TrajectoryRecord ParseTrajectoryCsv(const std::string& text,
                                    const std::string& source);
TrajectoryRecord ReadTrajectoryCsv(const std::string& path);

// Predicted plans, written beside trajectory.csv as plan.csv when the
// controller has them: one row per planned pose,
//   step,i,x,y,theta,v,w
// where i = 1 ... T counts the poses x_{k+i} planned at step k and v, w is
// the planned control u_{k+i-1}. Empty (header only) when no step has a plan.
bool HasPlans(const TrajectoryRecord& record);
std::string FormatPlanCsv(const TrajectoryRecord& record);
// Attaches the plans of a plan.csv to the record's samples; throws
// InputError naming the line on bad input or a step outside the record.
void ParsePlanCsv(const std::string& text, const std::string& source,
                  TrajectoryRecord* record);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SIM_TRAJECTORY_H_
