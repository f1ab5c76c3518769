#include "render/gl/gl_animation.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "render/animation/frame_pipeline.h"
#include "render/animation/frame_scene.h"
#include "render/cairo/cairo_renderer.h"
#include "render/gl/gl_scene.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

// Lays `top` (straight alpha) over the top-left corner of an opaque image.
void BlendOver(const ImageRgba& top, ImageRgba* image) {
  const int width = std::min(top.width, image->width);
  const int height = std::min(top.height, image->height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = &top.pixels[4u * y * top.width];
    std::uint8_t* dst = &image->pixels[4u * y * image->width];
    for (int x = 0; x < width; ++x, src += 4, dst += 4) {
      const unsigned a = src[3];
      if (a == 0) continue;
      for (int c = 0; c < 3; ++c) {
        dst[c] = static_cast<std::uint8_t>(
            (src[c] * a + dst[c] * (255 - a) + 127) / 255);
      }
    }
  }
}

// The drawing thread's renderer with the static layer uploaded once.
class FrameDrawer3d final : public StepDrawer {
 public:
  FrameDrawer3d(const World& world, const TrajectoryRecord& record,
                const FrameStyle& style, const View3dOptions& view)
      : world_(world),
        record_(record),
        style_(style),
        cameras_(world, record, view.camera),
        renderer_(Options(style, view)) {
    MeshLayers layers;
    BuildStaticMeshes(world, record, style, &layers);
    renderer_.SetStaticLayer(layers);
  }

  void Draw(int step, ImageRgba* image) override {
    BuildDynamicMeshes(world_, record_, step, style_, &dynamic_);
    renderer_.Render(cameras_.At(step), style_.background, dynamic_, image);
    if (!style_.show_hud) return;
    // The heads-up text is drawn by Cairo, as in the top view, into a strip
    // that is then laid over the top of the OpenGL image.
    RenderScene(BuildHudScene(world_, record_, step, style_), &text_);
    text_.TakeImage(&hud_);
    BlendOver(hud_, image);
  }

 private:
  static GlRendererOptions Options(const FrameStyle& style,
                                   const View3dOptions& view) {
    GlRendererOptions options = view.renderer;
    options.width_px = style.width_px;
    options.height_px = style.height_px;
    return options;
  }

  const World& world_;
  const TrajectoryRecord& record_;
  const FrameStyle& style_;
  CameraPath cameras_;
  GlRenderer renderer_;
  MeshLayers dynamic_;
  CairoRenderer text_;
  ImageRgba hud_;
};

std::vector<Color> View3dKeyColors(const FrameStyle& style) {
  return {style.background, style.trail, style.plan, style.reference_pose,
          style.collision};
}

}  // namespace

View3dOptions MakeView3dOptions(const RenderSettings& settings) {
  View3dOptions view;
  view.renderer.backend = settings.gl;
  view.camera.mode = settings.camera;
  view.renderer.samples = settings.msaa;
  view.camera.fov_y_degrees = settings.fov_degrees;
  const auto& e = settings.camera_eye;
  const auto& t = settings.camera_target;
  view.camera.eye = {e[0], e[1], e[2]};
  view.camera.target = {t[0], t[1], t[2]};
  return view;
}

ImageRgba RenderFrame3d(const World& world, const TrajectoryRecord& record,
                        int step, const FrameStyle& style,
                        const View3dOptions& view) {
  FrameDrawer3d drawer(world, record, style, view);
  ImageRgba image;
  drawer.Draw(step, &image);
  return image;
}

void RenderAnimation3d(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style, const View3dOptions& view,
                       const AnimationOptions& options, FrameSink* sink) {
  const std::vector<int> steps =
      AnimationSteps(static_cast<int>(record.samples.size()), options.stride);
  FrameSetup setup =
      MakeFrameSetup(style, options, static_cast<int>(steps.size()));
  setup.key_colors = View3dKeyColors(style);
  // One drawing thread: an OpenGL context belongs to the thread that made
  // it, and llvmpipe spreads each frame over the cores itself.
  PipelineOptions pipeline;
  pipeline.workers = 1;
  pipeline.progress = options.progress;
  DrawIntoSink(
      steps, setup,
      [&]() -> std::unique_ptr<StepDrawer> {
        return std::make_unique<FrameDrawer3d>(world, record, style, view);
      },
      pipeline, sink);
}

}  // namespace safetrack
