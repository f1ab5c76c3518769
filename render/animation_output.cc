// The renderer's side of src/animation_output.h.
#include "animation_output.h"

#include "animation.h"
#include "frame_scene.h"
#include "frame_sink.h"
#include "input_error.h"
#include "png_io.h"

namespace safetrack {
namespace {

void CheckRecord(const AnimationRequest& request) {
  if (request.record == nullptr || request.record->samples.empty()) {
    throw InputError("the trajectory has no rows to draw");
  }
}

}  // namespace

void WriteAnimation(const AnimationRequest& request, const std::string& path) {
  CheckRecord(request);
  AnimationOptions options;
  options.stride = request.settings.stride;
  options.fps = request.settings.fps;
  options.loop_count = request.settings.loop;
  options.threads = request.threads;
  options.progress = request.progress;
  const std::unique_ptr<FrameSink> sink = MakeFrameSink(path);
  RenderAnimation(*request.world, *request.record, MakeFrameStyle(request.settings, request.margin_m), options,
                  sink.get());
}

void WriteFrame(const AnimationRequest& request, int step,
                const std::string& png_path) {
  CheckRecord(request);
  const int last = static_cast<int>(request.record->samples.size()) - 1;
  if (step < 0 || step > last) {
    throw InputError("--step: expected a step from 0 to " +
                     std::to_string(last) + ", found " + std::to_string(step));
  }
  WritePng(png_path, RenderFrame(*request.world, *request.record, step,
                                 MakeFrameStyle(request.settings, request.margin_m)));
}

}  // namespace safetrack
