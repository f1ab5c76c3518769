// The standard figures of a run, and of several runs compared: trajectory,
// tracking error, controls, clearance, controller time, and for GPI runs the
// value function and policy over slices of the error state. Builders turn
// trajectory records into plot figures (render/plot/plot.h) and never see a
// backend; WriteRunFigures lays them out and writes each as PNG, SVG and PDF
// under a stable name.
#ifndef SAFETRACK_RENDER_FIGURES_RUN_FIGURES_H_
#define SAFETRACK_RENDER_FIGURES_RUN_FIGURES_H_

#include <memory>
#include <string>
#include <vector>

#include "render/figures/figure_file.h"
#include "render/plot/plot.h"
#include "src/control/gpi/gpi_problem.h"
#include "src/control/gpi/gpi_solver.h"
#include "src/scenario/scenario.h"
#include "src/sim/trajectory.h"

namespace safetrack {

// One run to draw. With several runs, run i is drawn in kSeriesColors[i]
// and named by `label` in legends.
struct RunFigureInput {
  std::string label;  // e.g. the controller, or the run folder's name
  const Scenario* scenario = nullptr;
  const TrajectoryRecord* record = nullptr;
  // A GPI run's solution, obtained by the caller (GpiSolutions); figures
  // never solve or read policy files. A GPI run without one gets no value
  // or policy figures.
  std::shared_ptr<const GpiSolution> gpi_solution;
  // What the record holds: figures and captions that need what it lacks
  // are left out (a trajectory from elsewhere); its world is the
  // scenario's, its margin and GPI tables only when content.controller.
  RecordContent content;
};

// A figure written as figures_dir/<name>.png, .svg and .pdf.
struct WrittenFigure {
  std::string name;     // stable file stem, e.g. "trajectory"
  std::string title;    // e.g. "Trajectory"
  std::string caption;  // one or two sentences for the report
  bool vector = true;   // false: PNG only (the OpenGL figures)
  std::string png;      // the PNG's bytes, for a page that embeds it
};

// The builders. Each draws every run, run i in kSeriesColors[i] (cycling
// past eight) and labelled by its label.

// The arena with equal aspect: the reference path (dashed), each run's path,
// start and end markers, obstacles with the drawn safety margin as a dashed
// ring, the samples in collision as red crosses and those whose control the
// safety filter changed as amber triangles.
Figure TrajectoryFigure(const std::vector<RunFigureInput>& runs);
// Position error ||p - r|| over time above the wrapped heading error
// wrap(theta - alpha), as src/sim/metrics.h defines them.
Figure TrackingErrorFigure(const std::vector<RunFigureInput>& runs);
// The applied v above the applied w over time, each held over its step, with
// the control bounds, and amber triangles at the v the controller asked for
// where the safety filter lowered it.
Figure ControlsFigure(const std::vector<RunFigureInput>& runs);
// Clearance to the nearest obstacle boundary (solid) and arena wall (dashed)
// over time, with the zero line a collision crosses.
Figure ClearanceFigure(const std::vector<RunFigureInput>& runs);
// The speed and turn rate a record's poses imply between samples k and
// k + 1: |p_{k+1} - p_k| / dt and wrap(theta_{k+1} - theta_k) / dt (samples
// of the same time are skipped).
struct MotionRate {
  double t0_seconds = 0.0;
  double t1_seconds = 0.0;
  double speed_mps = 0.0;
  double turn_rate_radps = 0.0;
};
std::vector<MotionRate> MotionRates(const TrajectoryRecord& record);
// For runs without controls (trajectories from elsewhere): the speed above
// the turn rate their poses imply (MotionRates), each held between samples.
Figure MotionFigure(const std::vector<RunFigureInput>& runs);
// Whether any run measured the controller's time per step.
bool HasSolveTimes(const std::vector<RunFigureInput>& runs);
// The time per step of the runs that measured it, over time (left) and as a
// histogram (right) with each run's median and 99th percentile. The bins
// reach past the 99th percentile by its distance from the median; slower
// steps count in the last bin.
Figure SolveTimeFigure(const std::vector<RunFigureInput>& runs);

// What a GPI slice figure shows at each position-error node.
enum class GpiSliceQuantity { kValue, kPolicyV, kPolicyW };
// Heatmap cells per side, odd so one cell is centred on zero error.
inline constexpr int kGpiSliceCells = 161;
// The layers a GPI slice figure shows: four spread evenly from layer 0 (all
// of them when there are fewer).
std::vector<int> GpiSliceLayers(const GpiProblem& problem);
// A grid of heatmaps over the position error (ex, ey) at zero heading
// error, one per layer of GpiSliceLayers, on one colour scale with a colour
// bar per row: the value V, interpolated bilinearly between nodes as the
// solver reads it and drawn as log10(1 + V), or a control of the policy,
// taken at the nearest node as the policy is defined there. On phase layers the
// obstacles and walls are outlined where they sit relative to the reference
// position.
Figure GpiSliceFigure(const GpiProblem& problem, const GpiSolution& solution,
                      GpiSliceQuantity quantity);

// A figure and what it is written and reported as.
struct RunFigure {
  std::string name;
  std::string title;
  std::string caption;  // facts computed from the runs
  Figure figure;
};
// Every figure that applies to the runs, in report order, without drawing
// them: the four above, controller time when measured, and the GPI slices
// of each distinct GPI problem among the runs (from ObtainGpiSolution: the
// policy file, the cache or a solve). Throws InputError when a GPI policy
// cannot be obtained.
std::vector<RunFigure> BuildRunFigures(const std::vector<RunFigureInput>& runs);

// The GPI slice figures (value, policy v, policy w) of each distinct GPI
// problem among the runs, named gpi_value, gpi_policy_v and gpi_policy_w,
// each with "_" and the run's label appended when there are several.
std::vector<RunFigure> GpiRunFigures(const std::vector<RunFigureInput>& runs);

// Writes every figure that applies to the runs (controller time only when
// it was measured; GPI slices only for GPI runs) into figures_dir (created
// if missing) and returns them in report order. Throws InputError when a
// file cannot be written or a GPI policy cannot be obtained. Each figure is
// sized by `style` (ApplyFigureStyle; the default leaves them as built).
std::vector<WrittenFigure> WriteRunFigures(
    const std::vector<RunFigureInput>& runs, const std::string& figures_dir,
    const FigureFileOptions& options, const ResolvedFigureStyle& style = {});

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_RUN_FIGURES_H_
