// What the command line asks of the renderer for a finished sweep: the
// figures beside its tables, written under <folder>/figures/ as PNG, SVG and
// PDF with stable names:
//
//   metric_by_case  the chosen metric's mean per case with its 95%
//                   confidence interval, and the reported values when they
//                   are values of that metric
//   error_vs_time   the chosen metric's mean against the mean controller
//                   time per step, one labelled marker per case (only when
//                   the sweep measured time)
//   trajectories    one small trajectory panel per case, all at one seed
//
// Drawn in sweep_figures.cc. The figures depend only on the plan, the
// records and the trajectories given, so a merged sweep draws the same bytes
// as one run on one machine.
#ifndef SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_OUTPUT_H_
#define SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_OUTPUT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "src/scenario/scenario.h"
#include "src/sim/trajectory.h"
#include "src/sweep/sweep_plan.h"
#include "src/sweep/sweep_records.h"

namespace safetrack {

// One case's run at the figures' seed, simulated again by the caller: the
// records keep metrics, not trajectories.
struct SweepTrajectory {
  const Scenario* scenario = nullptr;
  const TrajectoryRecord* record = nullptr;
};

struct SweepFigureRequest {
  const SweepPlan* plan = nullptr;
  // Every run of the plan, in run order (a complete sweep or a merge).
  const std::vector<RunRecord>* records = nullptr;
  std::string metric;      // one of plan->metrics; empty: the first
  std::uint64_t seed = 0;  // the seed of `trajectories`, for the title
  std::vector<SweepTrajectory> trajectories;  // one per case, in plan order
};

struct SweepFiguresReport {
  std::vector<std::string> written;  // figure names, in the order above
  std::vector<std::string> titles;   // each written figure's title
  std::vector<std::string> png;      // and its PNG's bytes, for a page
  std::vector<std::string> notes;    // what was left out, and why
};

// The figures' metric: `requested`, or the plan's first metric if empty.
inline std::string SweepFigureMetric(const SweepPlan& plan,
                                     const std::string& requested) {
  if (!requested.empty() || plan.metrics.empty()) return requested;
  return plan.metrics.front();
}

// Writes the figures into folder/figures/ (created if missing), each file
// complete or absent, and removes an error_vs_time left there when there is
// no timing to draw. Throws InputError when a file cannot be written.
SweepFiguresReport WriteSweepFigures(const SweepFigureRequest& request,
                                     const std::string& folder);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_OUTPUT_H_
