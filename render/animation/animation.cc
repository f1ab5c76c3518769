#include "render/animation/animation.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>

#include "render/animation/frame_pipeline.h"
#include "render/cairo/cairo_renderer.h"

namespace safetrack {
namespace {

// A worker's renderer with the static layer drawn once and the trails
// extended frame by frame: each frame draws only the segments since the
// worker's previous frame onto the layer it kept, so a frame's cost does
// not grow with its step (BuildTrailScene). Frames come in increasing
// steps but for the previews a sink asks for first; a step before the
// kept one starts the trails again from the static layer.
class FrameDrawer final : public StepDrawer {
 public:
  FrameDrawer(const World& world, const TrajectoryRecord& record,
              const FrameStyle& style)
      : world_(world),
        record_(record),
        style_(style),
        view_(FrameViewport(world, record, style)) {
    RenderScene(BuildStaticScene(world, record, style), &renderer_);
    static_layer_ = renderer_.SaveLayer();
    trail_layer_ = static_layer_;
  }

  void Draw(int step, ImageRgba* image) override {
    const TrailReach reach = TrailReachAt(record_, step, style_);
    if (!reach.Covers(trail_reach_)) {
      trail_layer_ = static_layer_;
      trail_reach_ = TrailReach();
    }
    renderer_.RestoreLayer(trail_layer_);
    RenderScene(BuildTrailScene(view_, record_, trail_reach_, reach, style_),
                &renderer_, /*clear=*/false);
    renderer_.SaveLayer(&trail_layer_);
    trail_reach_ = reach;
    RenderScene(BuildMovingScene(view_, world_, record_, step, style_),
                &renderer_, /*clear=*/false);
    renderer_.TakeImage(image);
  }

 private:
  const World& world_;
  const TrajectoryRecord& record_;
  const FrameStyle& style_;
  const Viewport view_;
  CairoRenderer renderer_;
  std::vector<unsigned char> static_layer_;
  std::vector<unsigned char> trail_layer_;  // static_layer_ and the trails
  TrailReach trail_reach_;                  // of trail_layer_
};

}  // namespace

std::vector<Color> KeyColors(const FrameStyle& style) {
  std::vector<Color> colors = {
      style.background,     style.grid,     style.wall,     style.tick_text,
      style.obstacle,       style.robot,    style.trail,    style.plan,
      style.reference_pose, style.hud_text, style.collision};
  for (const ComparedRun& run : style.compared) colors.push_back(run.color);
  return colors;
}

std::unique_ptr<StepDrawer> MakeFrameDrawer(const World& world,
                                            const TrajectoryRecord& record,
                                            const FrameStyle& style) {
  return std::make_unique<FrameDrawer>(world, record, style);
}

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

PipelineOptions PipelineOptionsOf(const AnimationOptions& options) {
  PipelineOptions pipeline;
  pipeline.workers =
      options.threads > 0
          ? options.threads
          : static_cast<int>(std::thread::hardware_concurrency());
  pipeline.progress = options.progress;
  return pipeline;
}

std::vector<int> FrameEndsCs(const std::vector<double>& times,
                             const std::vector<int>& frames, int stride,
                             double fps) {
  if (times.size() < 3 || frames.empty()) return {};
  std::vector<double> gaps;
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    gaps.push_back(times[k + 1] - times[k]);
  }
  const double first = gaps.front();
  const bool even = std::all_of(gaps.begin(), gaps.end(), [&](double gap) {
    return std::abs(gap - first) <= 1e-9 * std::abs(first);
  });
  if (even) return {};
  std::sort(gaps.begin(), gaps.end());
  const double median = gaps[gaps.size() / 2];
  if (!(median > 0)) return {};  // most samples share their times
  const double frame_seconds = median * std::max(stride, 1);
  std::vector<int> ends;
  const double start = times[frames.front()];
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double end = i + 1 < frames.size()
                           ? times[frames[i + 1]] - start
                           : times[frames.back()] - start + frame_seconds;
    int cs = static_cast<int>(std::lround(100.0 * end / (frame_seconds * fps)));
    if (!ends.empty()) cs = std::max(cs, ends.back() + 1);
    ends.push_back(std::max(cs, 1));
  }
  return ends;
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
      AnimationSteps(FrameCount(record, style), options.stride);
  FrameSetup setup =
      MakeFrameSetup(style, options, static_cast<int>(steps.size()));
  setup.key_colors = KeyColors(style);
  std::vector<double> times;
  for (int frame = 0; frame < FrameCount(record, style); ++frame) {
    times.push_back(FrameTime(record, style, frame));
  }
  setup.frame_ends_cs = FrameEndsCs(times, steps, options.stride, options.fps);
  DrawIntoSink(
      steps, setup, [&]() { return MakeFrameDrawer(world, record, style); },
      PipelineOptionsOf(options), sink);
}

}  // namespace safetrack
