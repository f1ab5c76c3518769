// The figures of a sweep (render/figures/sweep_figures_output.h says what each
// shows): builders that turn the plan, the records and one trajectory per case
// into plot figures (render/plot/plot.h), and never see a backend.
// WriteSweepFigures lays them out and writes the files.
#ifndef SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_H_
#define SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_H_

#include <optional>
#include <string>
#include <vector>

#include "render/figures/sweep_figures_output.h"
#include "render/plot/plot.h"

namespace safetrack {

// Bars of the metric's mean per case (x = case index, labelled by the case
// names) with the half-width of the 95% confidence interval of the mean as
// error bars, and the reported values as square markers beside the bars
// when plan.reported_metric is the metric. Cases without records have no
// bar.
Figure MetricByCaseFigure(const SweepFigureRequest& request);

// Whether any case has a measured mean controller time per step.
bool HasSweepSolveTimes(const SweepFigureRequest& request);
// The metric's mean (y) against the mean controller time per step (x), one
// marker per case labelled by its name, with the 95% confidence interval
// of the metric's mean as error bars; nullopt when no case has a measured
// time.
std::optional<Figure> ErrorVsTimeFigure(const SweepFigureRequest& request);

// A grid of equal-aspect trajectory panels, one per case in plan order, each
// the run figures' trajectory axes (render/figures/run_figures.h) titled by the
// case name, without a legend or axis names; the figure title says what the
// lines are and the unit.
// Throws std::invalid_argument unless there is one trajectory per case.
Figure TrajectoryGridFigure(const SweepFigureRequest& request);

struct SweepFigure {
  std::string name;  // the file stem under figures/
  Figure figure;
};
struct SweepFigureSet {
  std::vector<SweepFigure> figures;  // in the order of the header's list
  std::vector<std::string> notes;    // what was left out, and why
};
// Every figure that applies; the trajectories only when they are given.
SweepFigureSet BuildSweepFigures(const SweepFigureRequest& request);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_H_
