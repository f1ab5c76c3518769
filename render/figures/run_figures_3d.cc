#include "render/figures/run_figures_3d.h"

#include <cstdio>
#include <filesystem>

#include "render/animation/animation_output.h"
#include "render/canvas/surface_grid.h"
#include "render/codec/png_io.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/scenario/scenario.h"

namespace safetrack {
namespace {

// The size of the other figures' PNGs at 150 dpi (460 pt wide).
constexpr int kWidthPx = 960;
constexpr int kHeightPx = 720;

}  // namespace

std::vector<WrittenFigure> WriteRun3dFigures(const RunFigureInput& run,
                                             const std::string& figures_dir,
                                             const View3d* view3d,
                                             std::string* note) {
  std::vector<WrittenFigure> written;
  const Scenario& scenario = *run.scenario;
  if (!scenario.world.HasArena()) {
    // The 3D camera frames an arena; a trajectory in no world has none.
    *note =
        "No 3D view: the trajectory has no arena to frame it in (give "
        "--world or --scenario).";
    return written;
  }
  const std::filesystem::path folder(figures_dir);
  AnimationRequest request;
  request.record = run.record;
  request.world = &scenario.world;
  request.settings = scenario.render;
  request.settings.view = RenderView::k3d;
  request.settings.camera = CameraMode::kFixed;
  request.settings.width_px = kWidthPx;
  request.settings.height_px = kHeightPx;
  request.margin_m = run.content.controller ? DrawnMargin(scenario) : 0.0;
  request.view3d = view3d;
  const int last = static_cast<int>(run.record->samples.size()) - 1;
  std::string view_png;
  try {
    view_png = RenderFramePng(request, last);
    WriteFileAtomically((folder / "view3d.png").string(), view_png);
  } catch (const InputError& error) {
    *note = std::string("No 3D view: ") + error.what();
    return written;
  }
  char caption[320];
  std::snprintf(
      caption, sizeof caption,
      "The run in 3D at its last step (t = %.1f s): the robot's "
      "trail%s%s%s. OpenGL (Mesa llvmpipe), PNG only.",
      run.record->samples[last].t_seconds,
      run.content.reference ? ", the reference ribbon" : "",
      !scenario.world.polygons.empty()
          ? ", obstacles as solids"
          : (scenario.world.obstacles.empty() ? ""
                                              : ", obstacles as cylinders"),
      request.margin_m > 0 ? " with the safety margin as a translucent ring"
                           : "");
  written.push_back({"view3d", "3D view", caption, false, std::move(view_png)});

  if (scenario.controller != ControllerKind::kGpi || !run.content.controller ||
      run.gpi_solution == nullptr) {
    return written;
  }
  const GpiProblem problem = MakeScenarioGpiProblem(scenario);
  SurfaceRequest surface;
  surface.log_scale = true;
  surface.width_px = kWidthPx;
  surface.height_px = kHeightPx;
  surface.gl = scenario.render.gl;
  surface.msaa = scenario.render.msaa;
  std::string surface_png;
  try {
    // The value at phase 0 and zero heading error, as the policy file
    // reader slices it.
    const GpiSolution& solution = *run.gpi_solution;
    surface_png = EncodePng(view3d->RenderSurface(
        SliceGpiTable(
            problem.x_axis.nodes(), problem.y_axis.nodes(),
            problem.heading_axis.size(), 0, problem.heading_axis.size() / 2,
            [&](std::uint64_t state) { return solution.value[state]; }),
        surface));
    WriteFileAtomically((folder / "gpi_surface.png").string(), surface_png);
  } catch (const InputError& error) {
    *note = std::string("No GPI value surface: ") + error.what();
    return written;
  }
  written.push_back(
      {"gpi_surface", "GPI value surface",
       "The GPI value function over the position error at zero heading "
       "error and phase 0, as a height surface on a log scale "
       "(log10(1 + V)). OpenGL, PNG only.",
       false, std::move(surface_png)});
  return written;
}

}  // namespace safetrack
