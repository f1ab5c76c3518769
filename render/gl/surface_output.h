// What `safetrack surface` asks of the renderer: a value-function surface
// figure as PNG, drawn by the OpenGL renderer (gl_surface_output.cc).
#ifndef SAFETRACK_RENDER_GL_SURFACE_OUTPUT_H_
#define SAFETRACK_RENDER_GL_SURFACE_OUTPUT_H_

#include <string>

#include "src/scenario/render_settings.h"

namespace safetrack {

struct SurfaceRequest {
  // A GPI policy file (*.policy) or a CSV of numbers, one array row a line.
  std::string input;
  int layer = 0;     // policy files: the layer (reference phase or heading)
  int heading = -1;  // policy files: heading node; -1 the zero-error node
  bool log_scale = false;
  int width_px = 800;
  int height_px = 600;
  GlBackend gl = GlBackend::kAuto;
  int msaa = 4;
  double azimuth_degrees = -60.0;
  double elevation_degrees = 35.0;
};

// Writes the figure; throws InputError on bad input or no OpenGL context.
void WriteSurfaceFigure(const SurfaceRequest& request,
                        const std::string& png_path);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_SURFACE_OUTPUT_H_
