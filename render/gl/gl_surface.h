// Value-function surfaces: any 2-D array (a GPI value-function slice, a cost
// map) drawn by the OpenGL renderer as a shaded height surface over a base
// grid, coloured by value with the viridis colour map, for report figures.
// The footprint is scaled to 4 units on its longer side and the value range
// to `height` units; the camera looks at it from an azimuth and elevation.
#ifndef SAFETRACK_RENDER_GL_GL_SURFACE_H_
#define SAFETRACK_RENDER_GL_GL_SURFACE_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "render/canvas/image.h"
#include "render/gl/gl_camera.h"
#include "render/gl/gl_renderer.h"
#include "render/gl/surface_output.h"

namespace safetrack {

struct SurfaceGrid {
  std::vector<double> x;       // column coordinates, increasing
  std::vector<double> y;       // row coordinates, increasing
  std::vector<double> values;  // row-major: values[r * x.size() + c]
  double At(int column, int row) const {
    return values[row * x.size() + column];
  }
};

struct SurfaceOptions {
  GlRendererOptions renderer;
  Color background{255, 255, 255, 255};
  Color grid{190, 190, 190, 255};
  double height = 2.0;             // the value range's height, footprint units
  bool log_scale = false;          // draws log(1 + v - min)
  double azimuth_degrees = -60.0;  // 0: looking along +y
  double elevation_degrees = 35.0;
  double fov_y_degrees = 35.0;
};

// The viridis colour at t in [0, 1].
Color Viridis(double t);
// Where node (column, row) of the surface is drawn.
Vec3 SurfacePoint(const SurfaceGrid& grid, const SurfaceOptions& options,
                  int column, int row);
void BuildSurfaceMeshes(const SurfaceGrid& grid, const SurfaceOptions& options,
                        MeshLayers* layers);
CameraView SurfaceCamera(const SurfaceGrid& grid,
                         const SurfaceOptions& options);
// Throws InputError on a grid of fewer than 2 x 2 nodes or without a finite
// value.
ImageRgba RenderSurface(const SurfaceGrid& grid, const SurfaceOptions& options);

// A CSV of numbers, one row of the array per line (commas or whitespace
// between values, lines starting with # skipped); nodes at their indices.
SurfaceGrid ParseSurfaceCsv(const std::string& text, const std::string& source);
// The value function V(layer, x, y, heading) of a GPI policy file (the
// format of src/control/gpi/gpi_policy_file.h) as a surface over the position
// errors at one layer and heading node; heading < 0 takes the node at zero
// heading error. Throws InputError naming the file on a bad file or index.
SurfaceGrid ReadGpiValueSurface(const std::string& path, int layer,
                                int heading);
// Writes `grid` as WriteSurfaceFigure (render/gl/surface_output.h) does, taking
// everything but request.input, layer and heading from `request`.
void WriteSurfaceFigure(const SurfaceGrid& grid, const SurfaceRequest& request,
                        const std::string& png_path);

// The slice at one layer and heading node of a per-state GPI table (value or
// policy) over the position-error nodes, states ordered as
// GpiProblem::StateIndex orders them (layer, x, y, heading fastest); `at`
// reads the table's entry of a state index. Shared by the policy-file reader
// above and the GPI figures, which slice a solution in memory.
SurfaceGrid SliceGpiTable(std::vector<double> x_nodes,
                          std::vector<double> y_nodes, int heading_points,
                          int layer, int heading,
                          const std::function<double(std::uint64_t)>& at);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_SURFACE_H_
