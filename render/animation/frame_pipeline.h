// The part of a frame loop that does not depend on who draws: frames are
// drawn on worker threads, each with its own drawer, into a small ring of
// slots, and handed to a frame sink in order on the calling thread, first
// the previews the sink asks for (to plan its palette), then every frame.
// The top view (Cairo, several workers) and the 3D view (OpenGL, one
// worker, whose context must stay on the thread that made it) both use it.
#ifndef SAFETRACK_RENDER_ANIMATION_FRAME_PIPELINE_H_
#define SAFETRACK_RENDER_ANIMATION_FRAME_PIPELINE_H_

#include <functional>
#include <memory>
#include <vector>

#include "render/animation/frame_sink.h"
#include "render/canvas/image.h"

namespace safetrack {

// Draws the frame of one trajectory step; one per worker thread.
class StepDrawer {
 public:
  virtual ~StepDrawer() = default;
  virtual void Draw(int step, ImageRgba* image) = 0;
};

// Made on the worker thread that will use the drawer.
using StepDrawerFactory = std::function<std::unique_ptr<StepDrawer>()>;

struct PipelineOptions {
  int workers = 1;        // drawing threads, at least 1
  bool progress = false;  // a progress bar on stderr, if it is a terminal
};

// Draws `steps` with drawers from `make_drawer` and feeds `sink`: the
// previews it wants (evenly spaced over the steps), `setup`, every frame in
// order, then Finish. Stops at the first error (a drawer's, the sink's or
// an interrupt, see interrupt.h), joins the workers and rethrows it.
void DrawIntoSink(const std::vector<int>& steps, const FrameSetup& setup,
                  const StepDrawerFactory& make_drawer,
                  const PipelineOptions& options, FrameSink* sink);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_ANIMATION_FRAME_PIPELINE_H_
