// What the command line asks of the renderer for a finished sweep: the
// figures beside its tables, written under <folder>/figures/ as PNG, SVG and
// PDF with stable names, one metric figure per figure metric:
//
//   metric_by_case-METRIC  the metric's mean per case with its 95%
//                          confidence interval (clipped to the metric's
//                          range), and the reported values when they are
//                          values of that metric; a grid's cases grouped by
//                          its axes: x, series (colours) and facets (panels)
//   difference_from_baseline-METRIC
//                          with a baseline case, each other case's mean
//                          difference from it on their common seeds with its
//                          paired 95% interval, grouped as above
//   error_vs_time-METRIC   the metric's mean against the mean controller
//                          time per step, one labelled marker per case (only
//                          when the sweep measured time; the title says how
//                          many runs measured at once)
//   trajectories           one small trajectory panel per case, all at one
//                          seed
//
// The figures' metrics, grouping and style come from the plan's [figures]
// settings (src/sweep/sweep_figure_settings.h), the command line's flags
// over them. Drawn in sweep_figures.cc. The figures depend only on the plan,
// the records, the trajectories and the style given, so a merged sweep
// draws the same bytes as one run on one machine.
#ifndef SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_OUTPUT_H_
#define SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_OUTPUT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "src/scenario/figure_style.h"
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
  // Summarized metrics of the plan; empty: SweepFigureMetrics(plan, {}).
  std::vector<std::string> metrics;
  std::uint64_t seed = 0;  // the seed of `trajectories`, for the title
  std::vector<SweepTrajectory> trajectories;  // one per case, in plan order
  // Over the plan's [figures] style (flags over the sweep file).
  FigureStyle style;
};

struct SweepFiguresReport {
  std::vector<std::string> written;  // figure names, in the order above
  std::vector<std::string> titles;   // each written figure's title
  std::vector<std::string> png;      // and its PNG's bytes, for a page
  std::vector<std::string> notes;    // what was left out, and why
};

// The figures' metrics: `requested` (the flags; "all" is every summarized
// metric), else the plan's [figures] metrics, else its reported_metric,
// else its first summarized metric.
std::vector<std::string> SweepFigureMetrics(
    const SweepPlan& plan, const std::vector<std::string>& requested);
// Throws InputError naming `what` (the flag or argument that asked) unless
// every requested metric is one of the plan's summarized ones or "all".
void CheckSweepFigureMetrics(const SweepPlan& plan,
                             const std::vector<std::string>& requested,
                             const std::string& what);

// Writes the figures into folder/figures/ (created if missing), each file
// complete or absent, and removes the metric figures left there that it
// did not draw (another metric's, a timing figure without timing, older
// names). Throws InputError when a file cannot be written or the style is
// invalid.
SweepFiguresReport WriteSweepFigures(const SweepFigureRequest& request,
                                     const std::string& folder);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_OUTPUT_H_
