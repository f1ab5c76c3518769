// The 3D view as the rest of render/ sees it: frames and animations of a
// run and surface figures, drawn by OpenGL in the optional safetrack::gl
// library (render/gl/gl_view3d.h). Requests carry a View3d when the program
// has one; without it (a build without OpenGL) they report that the 3D view
// is not available instead of drawing it, and the report says so.
#ifndef SAFETRACK_RENDER_ANIMATION_VIEW3D_H_
#define SAFETRACK_RENDER_ANIMATION_VIEW3D_H_

#include "render/animation/animation.h"
#include "render/animation/frame_scene.h"
#include "render/animation/frame_sink.h"
#include "render/canvas/image.h"
#include "render/canvas/surface_grid.h"
#include "src/model/world.h"
#include "src/scenario/render_settings.h"
#include "src/sim/trajectory.h"

namespace safetrack {

// The message of a request for the 3D view in a build without one.
inline constexpr const char* kNoView3dMessage =
    "this safetrack was built without OpenGL: the 3d view and surface "
    "figures are not available";

struct SurfaceRequest {
  bool log_scale = false;
  int width_px = 800;
  int height_px = 600;
  GlBackend gl = GlBackend::kAuto;
  int msaa = 4;
  double azimuth_degrees = -60.0;
  double elevation_degrees = 35.0;
};

class View3d {
 public:
  virtual ~View3d() = default;

  // The 3D frame of one step, with the camera, field of view, context and
  // samples of `settings` (its size is the style's). Throws InputError
  // when no OpenGL context can be made.
  virtual ImageRgba RenderFrame(const World& world,
                                const TrajectoryRecord& record, int step,
                                const FrameStyle& style,
                                const RenderSettings& settings) const = 0;

  // Every options.stride-th frame to `sink`, in order.
  virtual void RenderAnimation(const World& world,
                               const TrajectoryRecord& record,
                               const FrameStyle& style,
                               const RenderSettings& settings,
                               const AnimationOptions& options,
                               FrameSink* sink) const = 0;

  // The surface as a shaded height map; throws InputError on a grid it
  // cannot draw (fewer than 2 x 2 nodes, no finite value) or no context.
  virtual ImageRgba RenderSurface(const SurfaceGrid& grid,
                                  const SurfaceRequest& request) const = 0;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_ANIMATION_VIEW3D_H_
