// The OpenGL 3D view: View3d (render/animation/view3d.h) drawn through
// OSMesa or EGL (gl_context.h), the one object of the safetrack::gl library
// that programs hand to render/'s requests.
#ifndef SAFETRACK_RENDER_GL_GL_VIEW3D_H_
#define SAFETRACK_RENDER_GL_GL_VIEW3D_H_

#include "render/animation/view3d.h"

namespace safetrack {

class GlView3d final : public View3d {
 public:
  ImageRgba RenderFrame(const World& world, const TrajectoryRecord& record,
                        int step, const FrameStyle& style,
                        const RenderSettings& settings) const override;
  void RenderAnimation(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style, const RenderSettings& settings,
                       const AnimationOptions& options,
                       FrameSink* sink) const override;
  ImageRgba RenderSurface(const SurfaceGrid& grid,
                          const SurfaceRequest& request) const override;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_VIEW3D_H_
