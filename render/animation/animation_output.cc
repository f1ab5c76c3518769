// The renderer's side of render/animation/animation_output.h.
#include "render/animation/animation_output.h"

#include "render/animation/animation.h"
#include "render/animation/frame_scene.h"
#include "render/animation/frame_sink.h"
#include "render/codec/png_io.h"
#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

void CheckRequest(const AnimationRequest& request) {
  if (request.record == nullptr || request.record->samples.empty()) {
    throw InputError("the trajectory has no rows to draw");
  }
  if (request.settings.view == RenderView::k3d && request.view3d == nullptr) {
    throw InputError(kNoView3dMessage);
  }
}

}  // namespace

std::vector<std::string> WriteAnimation(const AnimationRequest& request,
                                        const std::string& path) {
  CheckRequest(request);
  AnimationOptions options;
  options.stride = request.settings.stride;
  options.fps = request.settings.fps;
  options.loop_count = request.settings.loop;
  options.dither = request.settings.dither;
  options.threads = request.threads;
  options.progress = request.progress;
  const std::unique_ptr<FrameSink> sink =
      MakeFrameSink(path, request.gif_bytes);
  if (request.settings.view == RenderView::k3d) {
    request.view3d->RenderAnimation(
        *request.world, *request.record,
        MakeFrameStyle(request.settings, request.margin_m), request.settings,
        options, sink.get());
  } else {
    RenderAnimation(*request.world, *request.record,
                    MakeFrameStyle(request.settings, request.margin_m), options,
                    sink.get());
  }
  return sink->WrittenFiles();
}

std::string RenderFramePng(const AnimationRequest& request, int step) {
  CheckRequest(request);
  const int last = static_cast<int>(request.record->samples.size()) - 1;
  if (step < 0 || step > last) {
    throw InputError("--step: expected a step from 0 to " +
                     std::to_string(last) + ", found " + std::to_string(step));
  }
  if (request.settings.view == RenderView::k3d) {
    return EncodePng(request.view3d->RenderFrame(
        *request.world, *request.record, step,
        MakeFrameStyle(request.settings, request.margin_m), request.settings));
  }
  return EncodePng(
      RenderFrame(*request.world, *request.record, step,
                  MakeFrameStyle(request.settings, request.margin_m)));
}

void WriteFrame(const AnimationRequest& request, int step,
                const std::string& png_path) {
  WriteFileAtomically(png_path, RenderFramePng(request, step));
}

}  // namespace safetrack
