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

// One grid axis as the figures show it: its column's name and its distinct
// values in plan order (the labels of a labelled axis), and each case's.
struct SweepFigureAxis {
  std::string name;
  std::vector<std::string> values;
  std::vector<std::size_t> value_of_case;
};

// How the figures group a sweep's cases: along x, by series (colours) and
// into facets (one panel per combination of the facet axes). Without x the
// cases are not grouped: a bar per case.
struct SweepGrouping {
  std::optional<SweepFigureAxis> x, series;
  std::vector<SweepFigureAxis> facets;
  std::string note;  // why a plan with axes is not grouped; "" otherwise
  bool grouped() const { return x.has_value(); }
};

// The plan's grouping: the [figures] table's x, series and facet where it
// names them, the rest chosen from the grid axes whose values vary (a
// column whose NAME_label column exists, or whose NAME=value every case
// name holds): x the axis of most values, series of the others the one of
// fewest (at most 8, one colour each), facets the rest. Not grouped
// without such axes or when the chosen axes do not tell every case apart.
SweepGrouping ChooseSweepGrouping(const SweepPlan& plan);

// The metric's axis title: its display name and unit ("mean position
// error (m)"), from src/sim/metrics.h.
std::string MetricAxisTitle(const std::string& metric);

// The metric's mean per case with the half-widths of the 95% confidence
// interval of the mean as error bars, clipped to the metric's range (a
// non-negative metric's axis starts at zero), and the reported values as
// square markers when plan.reported_metric is the metric. Grouped
// (ChooseSweepGrouping): x categories are the x axis's values, one bar
// series per series value, one panel per facet, on one y range. Not
// grouped: a bar per case (x = case index, labelled by the case names).
// Cases without records have no bar.
Figure MetricByCaseFigure(const SweepFigureRequest& request,
                          const std::string& metric);

// With a baseline case (the plan's `baseline`), each other case's mean
// difference from it in the metric on the seeds both ran, with its paired-t
// 95% interval, as bars grouped as MetricByCaseFigure's, and a dashed line at
// zero for the baseline (whose own slot is empty); nullopt without a
// baseline.
std::optional<Figure> DifferenceFromBaselineFigure(
    const SweepFigureRequest& request, const std::string& metric);

// Whether any case has a measured mean controller time per step.
bool HasSweepSolveTimes(const SweepFigureRequest& request);
// The metric's mean (y) against the mean controller time per step (x), one
// marker per case with the 95% confidence interval of the metric's mean as
// error bars, each labelled (by its x axis's value when grouped, coloured
// by series and shaped by facet, else by its name) beside its marker,
// inside the frame and clear of the markers, whiskers and other labels;
// nullopt when no case has a measured time. The title says how many runs
// measured their times at once.
std::optional<Figure> ErrorVsTimeFigure(const SweepFigureRequest& request,
                                        const std::string& metric);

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
// Every figure that applies, per metric of the request, styled; the
// trajectories only when they are given. Throws InputError for an invalid
// style.
SweepFigureSet BuildSweepFigures(const SweepFigureRequest& request);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_SWEEP_FIGURES_H_
