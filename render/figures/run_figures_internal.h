// Internal to the run figures (render/run_figures*.cc): what the figure
// builders and their captions share, so that a caption states what its
// figure draws.
#ifndef SAFETRACK_RENDER_FIGURES_RUN_FIGURES_INTERNAL_H_
#define SAFETRACK_RENDER_FIGURES_RUN_FIGURES_INTERNAL_H_

#include <cstddef>
#include <string>
#include <vector>

#include "render/canvas/image.h"
#include "render/figures/run_figures.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace run_figures_internal {

// The colour of run i: kSeriesColors, cycling past eight.
Color RunColor(std::size_t run);
// A number to three significant digits, for titles and captions.
std::string FormatNumber(double value);
// Microseconds to two or three significant digits, with the unit.
std::string FormatMicroseconds(double us);
// The runs' labels, comma-separated.
std::string JoinedLabels(const std::vector<RunFigureInput>& runs);

// The runs whose controller keeps a drawn margin (DrawnMargin), grouped by
// its size; trajectories from elsewhere keep none.
struct DrawnMarginGroup {
  double margin_m = 0.0;
  std::vector<RunFigureInput> runs;
};
std::vector<DrawnMarginGroup> DrawnMargins(
    const std::vector<RunFigureInput>& runs);

// A run's measured controller times per step, sorted.
std::vector<double> MeasuredSolveUs(const TrajectoryRecord& record);
// The solve-time histogram's bin edges: nice steps (as ticks are) from the
// fastest step to past the 99th percentile by its distance from the median
// (the slowest step if sooner), the largest over the runs.
std::vector<double> SolveTimeEdges(const std::vector<RunFigureInput>& runs);
// The top of the time-per-step panel's scale: a little above the histogram's
// range, so the two panels show the same times.
double SolveTimeScaleTop(const std::vector<double>& edges);

}  // namespace run_figures_internal
}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_RUN_FIGURES_INTERNAL_H_
