#include "render/animation/animation.h"

#include <algorithm>
#include <memory>
#include <thread>

#include "render/animation/frame_pipeline.h"
#include "render/cairo/cairo_renderer.h"

namespace safetrack {
namespace {

// A worker's renderer with the static layer drawn once.
class FrameDrawer final : public StepDrawer {
 public:
  FrameDrawer(const World& world, const TrajectoryRecord& record,
              const FrameStyle& style)
      : world_(world), record_(record), style_(style) {
    RenderScene(BuildStaticScene(world, record, style), &renderer_);
    static_layer_ = renderer_.SaveLayer();
  }

  void Draw(int step, ImageRgba* image) override {
    renderer_.RestoreLayer(static_layer_);
    RenderScene(BuildDynamicScene(world_, record_, step, style_), &renderer_,
                /*clear=*/false);
    renderer_.TakeImage(image);
  }

 private:
  const World& world_;
  const TrajectoryRecord& record_;
  const FrameStyle& style_;
  CairoRenderer renderer_;
  std::vector<unsigned char> static_layer_;
};

std::vector<Color> KeyColors(const FrameStyle& style) {
  std::vector<Color> colors = {
      style.background,     style.grid,     style.wall,     style.tick_text,
      style.obstacle,       style.robot,    style.trail,    style.plan,
      style.reference_pose, style.hud_text, style.collision};
  for (const ComparedRun& run : style.compared) colors.push_back(run.color);
  return colors;
}

}  // namespace

FrameSetup MakeFrameSetup(const FrameStyle& style,
                          const AnimationOptions& options, int frame_count) {
  FrameSetup setup;
  setup.width_px = style.width_px;
  setup.height_px = style.height_px;
  setup.frame_count = frame_count;
  setup.fps = options.fps;
  setup.loop_count = options.loop_count;
  setup.dither = options.dither;
  return setup;
}

std::vector<int> AnimationSteps(int sample_count, int stride) {
  std::vector<int> steps;
  if (sample_count <= 0) return steps;
  stride = std::max(stride, 1);
  for (int k = 0; k < sample_count; k += stride) steps.push_back(k);
  if (steps.back() != sample_count - 1) steps.push_back(sample_count - 1);
  return steps;
}

ImageRgba RenderFrame(const World& world, const TrajectoryRecord& record,
                      int step, const FrameStyle& style) {
  CairoRenderer renderer;
  RenderScene(BuildFrameScene(world, record, step, style), &renderer);
  return renderer.TakeImage();
}

void RenderAnimation(const World& world, const TrajectoryRecord& record,
                     const FrameStyle& style, const AnimationOptions& options,
                     FrameSink* sink) {
  const std::vector<int> steps =
      AnimationSteps(static_cast<int>(record.samples.size()), options.stride);
  FrameSetup setup =
      MakeFrameSetup(style, options, static_cast<int>(steps.size()));
  setup.key_colors = KeyColors(style);
  PipelineOptions pipeline;
  pipeline.workers =
      options.threads > 0
          ? options.threads
          : static_cast<int>(std::thread::hardware_concurrency());
  pipeline.progress = options.progress;
  DrawIntoSink(
      steps, setup,
      [&]() -> std::unique_ptr<StepDrawer> {
        return std::make_unique<FrameDrawer>(world, record, style);
      },
      pipeline, sink);
}

}  // namespace safetrack
