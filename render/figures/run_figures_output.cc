// The captions of the run figures, stating what each draws with numbers
// from the runs' metrics, and writing every figure that applies.
#include <cmath>
#include <filesystem>
#include <system_error>

#include "render/figures/run_figures.h"
#include "render/figures/run_figures_internal.h"
#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/sim/metrics.h"

namespace safetrack {
namespace {

using run_figures_internal::DrawnMarginGroup;
using run_figures_internal::DrawnMargins;
using run_figures_internal::FormatMicroseconds;
using run_figures_internal::FormatNumber;
using run_figures_internal::JoinedLabels;
using run_figures_internal::MeasuredSolveUs;
using run_figures_internal::SolveTimeEdges;
using run_figures_internal::SolveTimeScaleTop;

Metrics RunMetrics(const RunFigureInput& run) {
  return ComputeMetrics(*run.record, run.scenario->world, run.scenario->limits,
                        run.scenario->cost);
}

std::string TrajectoryCaption(const std::vector<RunFigureInput>& runs,
                              const std::vector<Metrics>& metrics) {
  std::string caption =
      runs.size() == 1
          ? "Robot path (" + runs[0].label + ") against the reference (dashed)"
          : "Robot paths of " + JoinedLabels(runs) +
                " against the reference (dashed)";
  caption +=
      ", from the start (circle) to the end (square); grey discs are "
      "obstacles";
  const std::vector<DrawnMarginGroup> margins = DrawnMargins(runs);
  for (std::size_t i = 0; i < margins.size(); ++i) {
    caption += i == 0 ? ", dashed rings the " : " and the ";
    caption += FormatNumber(margins[i].margin_m) + " m safety margin";
    if (runs.size() > 1) caption += " of " + JoinedLabels(margins[i].runs);
  }
  caption += ".";
  int total = 0;
  std::string counts;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    total += metrics[i].collisions;
    counts += (i == 0 ? " (" : ", ") + runs[i].label + " " +
              std::to_string(metrics[i].collisions);
  }
  if (total == 0) {
    caption += " No collisions.";
  } else {
    caption += " Red crosses mark the " + std::to_string(total) +
               (total == 1 ? " step" : " steps") +
               " inside an obstacle or outside the arena";
    caption += runs.size() > 1 ? counts + ")." : ".";
  }
  return caption;
}

std::string TrackingErrorCaption(const std::vector<RunFigureInput>& runs,
                                 const std::vector<Metrics>& metrics) {
  std::string caption =
      "Position error ‖p − r‖ (top) and heading error wrap(θ − α) in [−π, π) "
      "(bottom) at every step.";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    caption += " " + runs[i].label + ": mean " +
               FormatNumber(metrics[i].position_error_mean) + " m, max " +
               FormatNumber(metrics[i].position_error_max) +
               " m, mean |heading " + "error| " +
               FormatNumber(metrics[i].heading_error_mean) + " rad.";
  }
  return caption;
}

std::string ControlsCaption(const std::vector<RunFigureInput>& runs,
                            const std::vector<Metrics>& metrics) {
  std::string caption =
      "Applied linear velocity v (top) and angular velocity ω (bottom), each "
      "held over its step, between the control bounds (dashed).";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    caption += " " + runs[i].label + ": " +
               std::to_string(metrics[i].clipped_steps) + " of " +
               std::to_string(metrics[i].steps) +
               " requested controls clipped to the bounds.";
  }
  return caption;
}

std::string ClearanceCaption(const std::vector<RunFigureInput>& runs,
                             const std::vector<Metrics>& metrics) {
  std::string caption =
      "Signed distance to the nearest obstacle boundary (solid) and arena "
      "wall (dashed); below the red zero line the robot is in collision.";
  if (!DrawnMargins(runs).empty()) {
    caption += " The dotted line is the drawn safety margin.";
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    caption +=
        " " + runs[i].label + ": minimum " +
        FormatNumber(metrics[i].min_clearance) + " m, " +
        (metrics[i].collisions == 0
             ? std::string("no collisions.")
             : std::to_string(metrics[i].collisions) + " steps in collision.");
  }
  return caption;
}

std::string SolveTimeCaption(const std::vector<RunFigureInput>& runs,
                             const std::vector<Metrics>& metrics) {
  std::string caption =
      "Controller time per step over the run (left) and its distribution "
      "(right) with the median (solid) and 99th percentile (dashed).";
  const std::vector<double> edges = SolveTimeEdges(runs);
  const double top_us = SolveTimeScaleTop(edges);
  int beyond = 0;
  int off_scale = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (std::isnan(metrics[i].solve_us_median)) {
      caption += " " + runs[i].label + ": not measured.";
      continue;
    }
    caption += " " + runs[i].label + ": median " +
               FormatMicroseconds(metrics[i].solve_us_median) + ", p99 " +
               FormatMicroseconds(metrics[i].solve_us_p99) + ", max " +
               FormatMicroseconds(metrics[i].solve_us_max) + ".";
    for (double us : MeasuredSolveUs(*runs[i].record)) {
      if (us > edges.back()) ++beyond;
      if (us > top_us) ++off_scale;
    }
  }
  caption += " The bins reach " + FormatMicroseconds(edges.back()) +
             " (past the 99th percentile by its distance from the median)";
  if (beyond == 0) {
    caption += ".";
  } else if (beyond == 1) {
    caption += "; the one slower step is counted in the last bin.";
  } else {
    caption += "; the " + std::to_string(beyond) +
               " slower steps are counted in the last bin.";
  }
  if (off_scale > 0) {
    caption +=
        " Triangles at the top of the left panel mark " +
        (off_scale == 1 ? std::string("the step")
                        : "the " + std::to_string(off_scale) + " steps") +
        " above " + FormatMicroseconds(top_us) + ".";
  }
  return caption;
}

}  // namespace

std::vector<RunFigure> BuildRunFigures(
    const std::vector<RunFigureInput>& runs) {
  std::vector<RunFigure> figures;
  if (runs.empty()) return figures;
  std::vector<Metrics> metrics;
  for (const RunFigureInput& run : runs) metrics.push_back(RunMetrics(run));
  figures.push_back({"trajectory", "Trajectory",
                     TrajectoryCaption(runs, metrics), TrajectoryFigure(runs)});
  figures.push_back({"tracking_error", "Tracking error",
                     TrackingErrorCaption(runs, metrics),
                     TrackingErrorFigure(runs)});
  figures.push_back({"controls", "Controls", ControlsCaption(runs, metrics),
                     ControlsFigure(runs)});
  figures.push_back({"clearance", "Clearance", ClearanceCaption(runs, metrics),
                     ClearanceFigure(runs)});
  if (HasSolveTimes(runs)) {
    figures.push_back({"solve_time", "Controller time per step",
                       SolveTimeCaption(runs, metrics), SolveTimeFigure(runs)});
  }
  for (RunFigure& gpi : GpiRunFigures(runs)) figures.push_back(std::move(gpi));
  return figures;
}

std::vector<WrittenFigure> WriteRunFigures(
    const std::vector<RunFigureInput>& runs, const std::string& figures_dir,
    const FigureFileOptions& options) {
  std::error_code error;
  std::filesystem::create_directories(figures_dir, error);
  if (error) {
    throw InputError(figures_dir + ": cannot create the figures folder (" +
                     error.message() + ")");
  }
  std::vector<WrittenFigure> written;
  for (const RunFigure& figure : BuildRunFigures(runs)) {
    ThrowIfInterrupted();
    FigureFileOptions file_options = options;
    file_options.title = figure.figure.title;
    WrittenFigure& entry = written.emplace_back(
        WrittenFigure{figure.name, figure.title, figure.caption, true, ""});
    WriteFigureFiles(BuildFigureScene(figure.figure),
                     figures_dir + "/" + figure.name, file_options, &entry.png);
  }
  return written;
}

}  // namespace safetrack
