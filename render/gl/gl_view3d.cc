#include "render/gl/gl_view3d.h"

#include "render/gl/gl_animation.h"
#include "render/gl/gl_surface.h"

namespace safetrack {

ImageRgba GlView3d::RenderFrame(const World& world,
                                const TrajectoryRecord& record, int step,
                                const FrameStyle& style,
                                const RenderSettings& settings) const {
  return RenderFrame3d(world, record, step, style, MakeView3dOptions(settings));
}

void GlView3d::RenderAnimation(const World& world,
                               const TrajectoryRecord& record,
                               const FrameStyle& style,
                               const RenderSettings& settings,
                               const AnimationOptions& options,
                               FrameSink* sink) const {
  RenderAnimation3d(world, record, style, MakeView3dOptions(settings), options,
                    sink);
}

ImageRgba GlView3d::RenderSurface(const SurfaceGrid& grid,
                                  const SurfaceRequest& request) const {
  SurfaceOptions options;
  options.renderer.backend = request.gl;
  options.renderer.width_px = request.width_px;
  options.renderer.height_px = request.height_px;
  options.renderer.samples = request.msaa;
  options.log_scale = request.log_scale;
  options.azimuth_degrees = request.azimuth_degrees;
  options.elevation_degrees = request.elevation_degrees;
  return safetrack::RenderSurface(grid, options);
}

}  // namespace safetrack
