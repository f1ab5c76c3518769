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
#include "render/canvas/surface_grid.h"
#include "render/gl/gl_camera.h"
#include "render/gl/gl_renderer.h"

namespace safetrack {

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

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_SURFACE_H_
