// The frame loop: draws steps 0, stride, 2 stride, ... (and always the
// last) of a trajectory record and feeds them, in order, to a frame sink.
// Frames are drawn in parallel, each worker with its own renderer over a
// cached static layer; every frame is a pure function of its inputs, so
// the output does not depend on the thread count.
#ifndef SAFETRACK_RENDER_ANIMATION_ANIMATION_H_
#define SAFETRACK_RENDER_ANIMATION_ANIMATION_H_

#include <memory>
#include <vector>

#include "render/animation/frame_pipeline.h"
#include "render/animation/frame_scene.h"
#include "render/animation/frame_sink.h"
#include "render/canvas/image.h"
#include "src/model/world.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct AnimationOptions {
  int stride = 1;
  double fps = 15.0;
  int loop_count = 0;  // plays this many times; 0 plays forever
  bool dither = false;
  int threads = 0;        // 0: one per hardware thread
  bool progress = false;  // a progress bar on stderr
};

// The drawing threads and progress bar `options` ask for (threads 0: one
// per hardware thread).
PipelineOptions PipelineOptionsOf(const AnimationOptions& options);

// The steps that become frames.
std::vector<int> AnimationSteps(int sample_count, int stride);

// The frames' end times for a sink when the clock (`times`, one per frame
// of FrameCount, before the stride) is not evenly spaced: frame i of
// `frames` lasts (times[frames[i + 1]] - times[frames[i]]) / (d fps) s,
// d the median spacing of the clock times the stride, so that the
// animation shows the data's own timing at the pace of evenly spaced data;
// the last frame lasts d / (d fps). Each frame lasts at least 1 cs. Empty
// when the times are evenly spaced (to a billionth of their spacing): each
// frame then lasts 1 / fps.
std::vector<int> FrameEndsCs(const std::vector<double>& times,
                             const std::vector<int>& frames, int stride,
                             double fps);

// What a sink is told before the first frame (without previews and key
// colours, which each frame loop adds).
FrameSetup MakeFrameSetup(const FrameStyle& style,
                          const AnimationOptions& options, int frame_count);

// The colours a frame of `style` is drawn with, for sinks that keep them.
std::vector<Color> KeyColors(const FrameStyle& style);

// A drawer of `record`'s frames that keeps its static layer and extends
// its trails frame by frame (the references must outlive it).
std::unique_ptr<StepDrawer> MakeFrameDrawer(const World& world,
                                            const TrajectoryRecord& record,
                                            const FrameStyle& style);

// Draws one complete frame (both layers).
ImageRgba RenderFrame(const World& world, const TrajectoryRecord& record,
                      int step, const FrameStyle& style);

void RenderAnimation(const World& world, const TrajectoryRecord& record,
                     const FrameStyle& style, const AnimationOptions& options,
                     FrameSink* sink);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_ANIMATION_ANIMATION_H_
