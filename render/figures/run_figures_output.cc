// The captions of the run figures, stating what each draws with numbers
// from the runs' metrics, and writing every figure that applies.
#include <algorithm>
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
                        run.scenario->cost, run.content);
}

bool HasWorldBounds(const RunFigureInput& run) {
  return run.scenario->world.HasBounds();
}

std::string TrajectoryCaption(const std::vector<RunFigureInput>& runs,
                              const std::vector<Metrics>& metrics) {
  const bool reference = std::any_of(runs.begin(), runs.end(), [](auto& run) {
    return run.content.reference;
  });
  const std::string against =
      reference ? " against the reference (dashed)" : "";
  std::string caption = runs.size() == 1
                            ? "Robot path (" + runs[0].label + ")" + against
                            : "Robot paths of " + JoinedLabels(runs) + against;
  caption += ", from the start (circle) to the end (square)";
  const World& world = runs.front().scenario->world;
  if (!world.obstacles.empty() || !world.polygons.empty()) {
    caption += world.polygons.empty() ? "; grey discs are obstacles"
                                      : "; grey shapes are obstacles";
  }
  const std::vector<DrawnMarginGroup> margins = DrawnMargins(runs);
  for (std::size_t i = 0; i < margins.size(); ++i) {
    caption += i == 0 ? ", dashed rings the " : " and the ";
    caption += FormatNumber(margins[i].margin_m) + " m safety margin";
    if (runs.size() > 1) caption += " of " + JoinedLabels(margins[i].runs);
  }
  caption += ".";
  if (!runs.front().scenario->world.HasBounds()) {
    return caption + " No world was given: no arena, obstacles or collisions.";
  }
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
    if (!runs[i].content.reference) {
      caption += " " + runs[i].label + ": no reference in the data.";
      continue;
    }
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
  const bool bounds = std::any_of(runs.begin(), runs.end(),
                                  [](auto& run) { return run.content.limits; });
  std::string caption =
      "Applied linear velocity v (top) and angular velocity ω (bottom), each "
      "held over its step";
  caption += bounds ? ", between the control bounds (dashed)." : ".";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const MetricField& clipped = *FindMetricField("clipped_steps");
    if (IsMeasured(clipped, metrics[i])) {
      caption += " " + runs[i].label + ": " +
                 std::to_string(metrics[i].clipped_steps) + " of " +
                 std::to_string(metrics[i].steps) +
                 " requested controls clipped to the bounds.";
      continue;
    }
    // No requests to tell clipping by: what the record shows is how often
    // the applied control sat on a bound.
    if (!runs[i].content.limits) continue;
    const ControlLimits& limits = runs[i].scenario->limits;
    int controlled = 0, at_bound = 0;
    for (const TrajectorySample& s : runs[i].record->samples) {
      if (!s.has_control) continue;
      ++controlled;
      if (s.control.v == limits.v.lower || s.control.v == limits.v.upper ||
          s.control.w_radians == limits.w.lower ||
          s.control.w_radians == limits.w.upper) {
        ++at_bound;
      }
    }
    caption += " " + runs[i].label + ": " + std::to_string(at_bound) + " of " +
               std::to_string(controlled) +
               " controls on a bound (the requests are not in the data).";
  }
  return caption;
}

std::string MotionCaption(const std::vector<RunFigureInput>& runs) {
  std::string caption =
      "Speed |Δp|/Δt (top) and turn rate wrap(Δθ)/Δt (bottom) between "
      "consecutive samples, from the poses alone";
  const bool derived = std::any_of(runs.begin(), runs.end(), [](auto& run) {
    return !run.content.controls;
  });
  caption += derived ? " (the data has no controls)." : ".";
  for (const RunFigureInput& run : runs) {
    if (run.content.controls) continue;
    double top_speed = 0.0, top_turn = 0.0;
    for (const MotionRate& rate : MotionRates(*run.record)) {
      top_speed = std::max(top_speed, rate.speed_mps);
      top_turn = std::max(top_turn, std::abs(rate.turn_rate_radps));
    }
    caption += " " + run.label + ": up to " + FormatNumber(top_speed) +
               " m/s and " + FormatNumber(top_turn) + " rad/s.";
  }
  return caption;
}

std::string ClearanceCaption(const std::vector<RunFigureInput>& runs,
                             const std::vector<Metrics>& metrics) {
  const bool walls = std::any_of(runs.begin(), runs.end(), [](auto& run) {
    return run.scenario->world.HasArena();
  });
  std::string caption =
      walls ? "Signed distance to the nearest obstacle boundary (solid) and "
              "arena wall (dashed)"
            : "Signed distance to the nearest obstacle boundary";
  caption += "; below the red zero line the robot is in collision.";
  if (!DrawnMargins(runs).empty()) {
    caption += " The dotted line is the drawn safety margin.";
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!HasWorldBounds(runs[i])) continue;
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
  // The figures of what some run holds: its reference, controls, world.
  const auto any = [&runs](auto has) {
    return std::any_of(runs.begin(), runs.end(), has);
  };
  if (any([](auto& run) { return run.content.reference; })) {
    figures.push_back({"tracking_error", "Tracking error",
                       TrackingErrorCaption(runs, metrics),
                       TrackingErrorFigure(runs)});
  }
  if (any([](auto& run) { return run.content.controls; })) {
    figures.push_back({"controls", "Controls", ControlsCaption(runs, metrics),
                       ControlsFigure(runs)});
  }
  if (any([](auto& run) { return !run.content.controls; })) {
    figures.push_back({"motion", "Speed and turn rate", MotionCaption(runs),
                       MotionFigure(runs)});
  }
  if (any(HasWorldBounds)) {
    figures.push_back({"clearance", "Clearance",
                       ClearanceCaption(runs, metrics), ClearanceFigure(runs)});
  }
  if (HasSolveTimes(runs)) {
    figures.push_back({"solve_time", "Controller time per step",
                       SolveTimeCaption(runs, metrics), SolveTimeFigure(runs)});
  }
  for (RunFigure& gpi : GpiRunFigures(runs)) figures.push_back(std::move(gpi));
  return figures;
}

std::vector<WrittenFigure> WriteRunFigures(
    const std::vector<RunFigureInput>& runs, const std::string& figures_dir,
    const FigureFileOptions& options, const ResolvedFigureStyle& style) {
  std::error_code error;
  std::filesystem::create_directories(figures_dir, error);
  if (error) {
    throw InputError(figures_dir + ": cannot create the figures folder (" +
                     error.message() + ")");
  }
  std::vector<WrittenFigure> written;
  for (RunFigure& figure : BuildRunFigures(runs)) {
    ThrowIfInterrupted();
    ApplyFigureStyle(style, &figure.figure);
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
