// What `safetrack surface` and the report ask of the renderer: a surface
// figure (a value function, or any 2-D array) as PNG, drawn by the OpenGL
// renderer (gl_surface_output.cc). The caller reads the data: the renderer
// never reads policy files.
#ifndef SAFETRACK_RENDER_GL_SURFACE_OUTPUT_H_
#define SAFETRACK_RENDER_GL_SURFACE_OUTPUT_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "src/scenario/render_settings.h"

namespace safetrack {

// A surface over a grid of nodes.
struct SurfaceGrid {
  std::vector<double> x;       // column coordinates, increasing
  std::vector<double> y;       // row coordinates, increasing
  std::vector<double> values;  // row-major: values[r * x.size() + c]
  double At(int column, int row) const {
    return values[row * x.size() + column];
  }
};

// A CSV of numbers, one row of the array per line (commas or whitespace
// between values, lines starting with # skipped); nodes at their indices.
SurfaceGrid ParseSurfaceCsv(const std::string& text, const std::string& source);

// The slice at one layer and heading node of a per-state GPI table (value or
// policy) over the position-error nodes, states ordered as
// GpiProblem::StateIndex orders them (layer, x, y, heading fastest); `at`
// reads the table's entry of a state index.
SurfaceGrid SliceGpiTable(std::vector<double> x_nodes,
                          std::vector<double> y_nodes, int heading_points,
                          int layer, int heading,
                          const std::function<double(std::uint64_t)>& at);

struct SurfaceRequest {
  bool log_scale = false;
  int width_px = 800;
  int height_px = 600;
  GlBackend gl = GlBackend::kAuto;
  int msaa = 4;
  double azimuth_degrees = -60.0;
  double elevation_degrees = 35.0;
};

// The figure as PNG bytes; throws InputError on a grid it cannot draw or
// no OpenGL context. WriteSurfaceFigure writes them to a file.
std::string RenderSurfaceFigurePng(const SurfaceGrid& grid,
                                   const SurfaceRequest& request);
void WriteSurfaceFigure(const SurfaceGrid& grid, const SurfaceRequest& request,
                        const std::string& png_path);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_SURFACE_OUTPUT_H_
