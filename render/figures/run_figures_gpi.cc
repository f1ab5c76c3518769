// The GPI run figures: the value function and the policy's controls as
// heatmaps over slices of the error state, and their captions.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>

#include "render/canvas/surface_grid.h"
#include "render/figures/run_figures.h"
#include "render/figures/run_figures_internal.h"
#include "src/scenario/scenario.h"

namespace safetrack {
namespace {

using run_figures_internal::FormatNumber;

constexpr Color kOutlineColor{255, 255, 255, 220};

// The slice's per-node quantity at heading node `heading` of a layer.
SurfaceGrid Slice(const GpiProblem& problem, const GpiSolution& solution,
                  GpiSliceQuantity quantity, int layer, int heading) {
  return SliceGpiTable(
      problem.x_axis.nodes(), problem.y_axis.nodes(),
      problem.heading_axis.size(), layer, heading, [&](std::uint64_t state) {
        switch (quantity) {
          case GpiSliceQuantity::kValue:
            return solution.value[state];
          case GpiSliceQuantity::kPolicyV:
            return problem.ControlAt(solution.policy[state]).v;
          case GpiSliceQuantity::kPolicyW:
            return problem.ControlAt(solution.policy[state]).w_radians;
        }
        return std::numeric_limits<double>::quiet_NaN();
      });
}

// The slice resampled on the heatmap's regular cells: the value is the
// bilinear interpolant the solver reads, a control the one at the nearest
// node.
HeatmapSeries Resample(const GpiProblem& problem, const SurfaceGrid& slice,
                       GpiSliceQuantity quantity) {
  HeatmapSeries heatmap;
  heatmap.columns = kGpiSliceCells;
  heatmap.rows = kGpiSliceCells;
  heatmap.x_min = problem.x_axis.nodes().front();
  heatmap.x_max = problem.x_axis.nodes().back();
  heatmap.y_min = problem.y_axis.nodes().front();
  heatmap.y_max = problem.y_axis.nodes().back();
  const double cell_x = (heatmap.x_max - heatmap.x_min) / kGpiSliceCells;
  const double cell_y = (heatmap.y_max - heatmap.y_min) / kGpiSliceCells;
  for (int row = 0; row < kGpiSliceCells; ++row) {
    const double ey = heatmap.y_min + (row + 0.5) * cell_y;
    for (int column = 0; column < kGpiSliceCells; ++column) {
      const double ex = heatmap.x_min + (column + 0.5) * cell_x;
      if (quantity != GpiSliceQuantity::kValue) {
        heatmap.values.push_back(
            slice.At(problem.x_axis.Nearest(ex), problem.y_axis.Nearest(ey)));
        continue;
      }
      const GridBracket bx = problem.x_axis.Locate(ex);
      const GridBracket by = problem.y_axis.Locate(ey);
      const double below = (1 - bx.fraction) * slice.At(bx.lower, by.lower) +
                           bx.fraction * slice.At(bx.upper, by.lower);
      const double above = (1 - bx.fraction) * slice.At(bx.lower, by.upper) +
                           bx.fraction * slice.At(bx.upper, by.upper);
      heatmap.values.push_back((1 - by.fraction) * below + by.fraction * above);
    }
  }
  return heatmap;
}

// The obstacles and walls where they sit relative to the layer's reference
// position, clipped to the slice's extent.
void OutlineFreeSpace(const GpiProblem& problem, const GpiLayer& layer,
                      const HeatmapSeries& heatmap, Axes* axes) {
  const Pose& r = layer.reference;
  for (const CircleObstacle& obstacle : problem.world.obstacles) {
    const double cx = obstacle.center_x - r.x;
    const double cy = obstacle.center_y - r.y;
    const double nearest_x = std::clamp(cx, heatmap.x_min, heatmap.x_max);
    const double nearest_y = std::clamp(cy, heatmap.y_min, heatmap.y_max);
    if (std::hypot(cx - nearest_x, cy - nearest_y) >= obstacle.radius) {
      continue;
    }
    axes->circles.push_back(
        {cx, cy, obstacle.radius, std::nullopt, kOutlineColor, 1.0, {}, ""});
  }
  const World& world = problem.world;
  for (double x : {world.x_limits.lower - r.x, world.x_limits.upper - r.x}) {
    if (x > heatmap.x_min && x < heatmap.x_max) {
      axes->reference_lines.push_back(
          {true, x, kOutlineColor, 1.0, {4.0, 2.0}, ""});
    }
  }
  for (double y : {world.y_limits.lower - r.y, world.y_limits.upper - r.y}) {
    if (y > heatmap.y_min && y < heatmap.y_max) {
      axes->reference_lines.push_back(
          {false, y, kOutlineColor, 1.0, {4.0, 2.0}, ""});
    }
  }
}

std::string LayerTitle(const GpiProblem& problem, int layer) {
  if (problem.kind == GpiLayerKind::kPhase) {
    return "phase " + std::to_string(layer) +
           " (t = " + FormatNumber(layer * problem.dt_seconds) + " s)";
  }
  return "reference heading " +
         FormatNumber(problem.layers[layer].reference.theta_radians) + " rad";
}

// A file-name-safe form of a run label.
std::string NameSuffix(const std::string& label) {
  std::string suffix = "_";
  for (char c : label) {
    suffix +=
        std::isalnum(static_cast<unsigned char>(c))
            ? static_cast<char>(std::tolower(static_cast<unsigned char>(c)))
            : '_';
  }
  return suffix;
}

std::string SliceCaption(const GpiProblem& problem, const GpiSolution& solution,
                         GpiSliceQuantity quantity) {
  const int layers = static_cast<int>(GpiSliceLayers(problem).size());
  std::string caption;
  switch (quantity) {
    case GpiSliceQuantity::kValue:
      caption =
          "GPI value function V (interpolated between nodes, coloured by "
          "log₁₀(1 + V) so that both the tracking cost near zero error and "
          "the far larger collision cost show)";
      break;
    case GpiSliceQuantity::kPolicyV:
      caption = "Linear velocity v of the GPI policy (at the nearest node, " +
                std::to_string(problem.v_values.size()) + " values from " +
                FormatNumber(problem.v_values.front()) + " to " +
                FormatNumber(problem.v_values.back()) + " m/s)";
      break;
    case GpiSliceQuantity::kPolicyW:
      caption = "Angular velocity ω of the GPI policy (at the nearest node, " +
                std::to_string(problem.w_values.size()) + " values from " +
                FormatNumber(problem.w_values.front()) + " to " +
                FormatNumber(problem.w_values.back()) + " rad/s)";
      break;
  }
  caption += " over the position error at zero heading error, at " +
             std::to_string(layers) + " of the " +
             std::to_string(problem.layer_count()) +
             (problem.kind == GpiLayerKind::kPhase ? " reference phases"
                                                   : " reference headings") +
             ".";
  if (problem.kind == GpiLayerKind::kPhase) {
    caption +=
        " White outlines are the obstacles and arena walls (dashed) relative "
        "to the reference position.";
  }
  caption += " Grid " + std::to_string(problem.x_axis.size()) + " × " +
             std::to_string(problem.y_axis.size()) + " × " +
             std::to_string(problem.heading_axis.size()) +
             " nodes per layer; the solve " +
             (solution.converged ? "converged" : "did not converge") +
             " after " + std::to_string(solution.iterations) +
             " iterations (residual " + FormatNumber(solution.residual) + ").";
  return caption;
}

}  // namespace

std::vector<int> GpiSliceLayers(const GpiProblem& problem) {
  const int count = std::min(4, problem.layer_count());
  std::vector<int> layers;
  for (int i = 0; i < count; ++i) {
    layers.push_back(i * problem.layer_count() / count);
  }
  return layers;
}

Figure GpiSliceFigure(const GpiProblem& problem, const GpiSolution& solution,
                      GpiSliceQuantity quantity) {
  const std::vector<int> layers = GpiSliceLayers(problem);
  Figure figure;
  figure.columns = layers.size() > 1 ? 2 : 1;
  figure.rows = (static_cast<int>(layers.size()) + 1) / 2;
  figure.height_pt = figure.rows > 1 ? 380.0 : 220.0;
  figure.share_x = true;
  std::string colorbar_label;
  switch (quantity) {
    case GpiSliceQuantity::kValue:
      figure.title = "GPI value function at zero heading error";
      colorbar_label = "log₁₀(1 + V)";
      break;
    case GpiSliceQuantity::kPolicyV:
      figure.title = "GPI policy: linear velocity at zero heading error";
      colorbar_label = "v (m/s)";
      break;
    case GpiSliceQuantity::kPolicyW:
      figure.title = "GPI policy: angular velocity at zero heading error";
      colorbar_label = "ω (rad/s)";
      break;
  }
  const int heading = problem.heading_axis.Nearest(0.0);
  // One colour scale over every panel, so the phases compare.
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  std::vector<HeatmapSeries> heatmaps;
  for (int layer : layers) {
    heatmaps.push_back(Resample(
        problem, Slice(problem, solution, quantity, layer, heading), quantity));
    if (quantity == GpiSliceQuantity::kValue) {
      // The collision cost makes V a hundred times larger in collision than
      // a metre off the reference: on a linear scale the tracking part
      // would be one flat colour.
      for (double& value : heatmaps.back().values) {
        value = std::log10(1.0 + std::max(0.0, value));
      }
    }
    for (double value : heatmaps.back().values) {
      if (std::isfinite(value))
        lo = std::min(lo, value), hi = std::max(hi, value);
    }
  }
  if (quantity == GpiSliceQuantity::kPolicyV) {
    lo = problem.v_values.front(), hi = problem.v_values.back();
  } else if (quantity == GpiSliceQuantity::kPolicyW) {
    hi = std::max(std::abs(problem.w_values.front()),
                  std::abs(problem.w_values.back()));
    lo = -hi;
  }
  for (std::size_t i = 0; i < layers.size(); ++i) {
    Axes& axes = figure.AddAxes();
    axes.title = LayerTitle(problem, layers[i]);
    const bool bottom = static_cast<int>(i) / figure.columns == figure.rows - 1;
    if (bottom) axes.x_label = "x error (m)";
    if (i % figure.columns == 0) axes.y_label = "y error (m)";
    axes.equal_aspect = true;
    axes.grid = false;
    axes.legend = LegendPlace::kNone;
    HeatmapSeries& heatmap = heatmaps[i];
    axes.x_min = heatmap.x_min, axes.x_max = heatmap.x_max;
    axes.y_min = heatmap.y_min, axes.y_max = heatmap.y_max;
    heatmap.colormap = quantity == GpiSliceQuantity::kPolicyW
                           ? Colormap::kCoolWarm
                           : Colormap::kViridis;
    heatmap.value_min = lo;
    heatmap.value_max = hi;
    // The panels share one scale, so one colour bar per row says it.
    const bool last_column =
        static_cast<int>(i) % figure.columns == figure.columns - 1 ||
        i + 1 == layers.size();
    if (last_column) heatmap.colorbar_label = colorbar_label;
    if (problem.layers[layers[i]].collisions) {
      OutlineFreeSpace(problem, problem.layers[layers[i]], heatmap, &axes);
    }
    axes.heatmaps.push_back(std::move(heatmap));
  }
  return figure;
}

std::vector<RunFigure> GpiRunFigures(const std::vector<RunFigureInput>& runs) {
  struct Distinct {
    const RunFigureInput* run;
    GpiProblem problem;
  };
  std::vector<Distinct> distinct;
  std::vector<std::uint64_t> hashes;
  for (const RunFigureInput& run : runs) {
    if (run.scenario->controller != ControllerKind::kGpi ||
        !run.content.controller || run.gpi_solution == nullptr) {
      continue;
    }
    GpiProblem problem = MakeScenarioGpiProblem(*run.scenario);
    const std::uint64_t hash = ProblemHash(problem);
    if (std::find(hashes.begin(), hashes.end(), hash) != hashes.end()) continue;
    hashes.push_back(hash);
    distinct.push_back({&run, std::move(problem)});
  }
  std::vector<RunFigure> figures;
  for (const Distinct& gpi : distinct) {
    const GpiSolution& solution = *gpi.run->gpi_solution;
    const std::string suffix =
        distinct.size() > 1 ? NameSuffix(gpi.run->label) : "";
    const std::string of =
        distinct.size() > 1 ? " (" + gpi.run->label + ")" : "";
    const struct {
      GpiSliceQuantity quantity;
      const char* name;
      const char* title;
    } kinds[] = {
        {GpiSliceQuantity::kValue, "gpi_value", "GPI value function"},
        {GpiSliceQuantity::kPolicyV, "gpi_policy_v", "GPI policy: v"},
        {GpiSliceQuantity::kPolicyW, "gpi_policy_w", "GPI policy: ω"},
    };
    for (const auto& kind : kinds) {
      Figure figure = GpiSliceFigure(gpi.problem, solution, kind.quantity);
      figure.title += of;
      figures.push_back({kind.name + suffix, kind.title + of,
                         SliceCaption(gpi.problem, solution, kind.quantity),
                         std::move(figure)});
    }
  }
  return figures;
}

}  // namespace safetrack
