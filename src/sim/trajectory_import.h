// Trajectories safetrack did not simulate: a robot's log, another
// simulator's output, a user's own controller. Read into the same record
// every later stage draws, measures and compares, with what the file did
// not hold left out rather than invented:
//
// - CSV (comma) or TSV (tab) with a header; columns are found by name, in
//   any order, other columns kept as extra numeric series. Required: x, y.
//   Heading: theta, yaw or heading (radians, or degrees with
//   `degrees`); when absent, the direction of motion (the chord of the
//   neighbouring samples, so a circle gives its tangent), held where the
//   robot stands still. Time: t, time or timestamp; else step x dt; else
//   the row's index x dt. Reference: x_ref, y_ref (theta_ref optional,
//   else from the reference's motion; a row's empty or NaN cells: none
//   there). Controls: v, w. safetrack's own
//   columns (v_cmd, w_cmd, status, iterations, solve_us, safety) too, so a
//   trajectory.csv reads back unchanged.
// - TUM (`timestamp tx ty tz qx qy qz qw`, space separated, # comments), as
//   evo reads it: heading the quaternion's yaw, z ignored.
// - JSON Lines: one object per line with the CSV's keys.
//
// Bad input throws InputError naming the file, line and column.
#ifndef SAFETRACK_SRC_SIM_TRAJECTORY_IMPORT_H_
#define SAFETRACK_SRC_SIM_TRAJECTORY_IMPORT_H_

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "src/base/name_table.h"
#include "src/sim/trajectory.h"

namespace safetrack {

enum class TrajectoryFormat { kAuto, kCsv, kTsv, kTum, kJsonLines };
inline constexpr NameTable<TrajectoryFormat, 5> kTrajectoryFormatNames{
    {{TrajectoryFormat::kAuto, "auto"},
     {TrajectoryFormat::kCsv, "csv"},
     {TrajectoryFormat::kTsv, "tsv"},
     {TrajectoryFormat::kTum, "tum"},
     {TrajectoryFormat::kJsonLines, "jsonl"}}};

// By extension: .tsv, .tum (and .txt), .jsonl; anything else is CSV.
TrajectoryFormat TrajectoryFormatOf(const std::string& path);

struct TrajectoryImportOptions {
  TrajectoryFormat format = TrajectoryFormat::kAuto;  // by the extension
  // The time between rows without a time column (with a step column: per
  // step), in seconds.
  double dt_seconds = 0.5;
  bool degrees = false;  // headings in the file are in degrees
};

// One extra numeric column, for plots.
struct ImportedSeries {
  std::string name;
  std::vector<double> values;  // one per sample
};

struct ImportedTrajectory {
  TrajectoryRecord record;  // steps 0 ... N-1, times as the file gives them
  // What the file held; the record's other fields are left out (references
  // NaN, no controls) or derived (heading from motion, time from dt). The
  // control limits and controller are never the file's to tell.
  bool has_heading = false;
  bool has_time = false;
  RecordContent content{false, false, false, false, false, false, false};
  std::vector<ImportedSeries> extra;
};

// Headings from the direction of motion, as a file without them is given:
// the chord through the samples on either side (so evenly spaced samples
// of a circle give its tangent), one side at the ends and beside an absent
// pose (NaN x or y, which keeps a NaN heading), held where the robot
// stands still, unwrapped so a turn reads as a turn.
void HeadingsFromMotion(std::vector<Pose*> poses);

// `source` names the text in errors; the format is never kAuto here
// (resolve it with TrajectoryFormatOf first).
ImportedTrajectory ParseTrajectory(const std::string& text,
                                   const std::string& source,
                                   TrajectoryFormat format,
                                   const TrajectoryImportOptions& options);
ImportedTrajectory ImportTrajectory(const std::string& path,
                                    const TrajectoryImportOptions& options);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SIM_TRAJECTORY_IMPORT_H_
