#include "render/codec/png_io.h"
#include "render/gl/gl_surface.h"
#include "render/gl/surface_output.h"
#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {

std::string RenderSurfaceFigurePng(const SurfaceGrid& grid,
                                   const SurfaceRequest& request) {
  SurfaceOptions options;
  options.renderer.backend = request.gl;
  options.renderer.width_px = request.width_px;
  options.renderer.height_px = request.height_px;
  options.renderer.samples = request.msaa;
  options.log_scale = request.log_scale;
  options.azimuth_degrees = request.azimuth_degrees;
  options.elevation_degrees = request.elevation_degrees;
  return EncodePng(RenderSurface(grid, options));
}

void WriteSurfaceFigure(const SurfaceGrid& grid, const SurfaceRequest& request,
                        const std::string& png_path) {
  WriteFileAtomically(png_path, RenderSurfaceFigurePng(grid, request));
}

}  // namespace safetrack
