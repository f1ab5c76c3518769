// The frame loop of the 3D view: the 3D counterpart of animation.h, feeding
// the same frame sinks (GIF, PNG sequence). One OpenGL context per job,
// created on a drawing thread that renders the frames in order (llvmpipe
// spreads each frame over the cores itself) while the calling thread hands
// them to the sink, so drawing and GIF encoding overlap. Every frame is a
// pure function of the record and the options.
#ifndef SAFETRACK_RENDER_GL_GL_ANIMATION_H_
#define SAFETRACK_RENDER_GL_GL_ANIMATION_H_

#include "render/animation/animation.h"
#include "render/animation/frame_scene.h"
#include "render/animation/frame_sink.h"
#include "render/gl/gl_camera.h"
#include "render/gl/gl_renderer.h"
#include "src/model/world.h"
#include "src/scenario/render_settings.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct View3dOptions {
  GlRendererOptions renderer;  // its size is the style's
  CameraSettings camera;
};

// The options a scenario's [render] section asks for; throws InputError on
// a name that is not a camera or GL backend.
View3dOptions MakeView3dOptions(const RenderSettings& settings);

// Draws the 3D frame of one step.
ImageRgba RenderFrame3d(const World& world, const TrajectoryRecord& record,
                        int step, const FrameStyle& style,
                        const View3dOptions& view);

void RenderAnimation3d(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style, const View3dOptions& view,
                       const AnimationOptions& options, FrameSink* sink);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_ANIMATION_H_
