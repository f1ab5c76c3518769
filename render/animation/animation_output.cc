// The renderer's side of render/animation/animation_output.h.
#include "render/animation/animation_output.h"

#include "render/animation/animation.h"
#include "render/animation/frame_scene.h"
#include "render/animation/frame_sink.h"
#include "render/animation/grid_animation.h"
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
  // The 3D camera and ground frame an arena; without one the frame would
  // be empty.
  if (request.settings.view == RenderView::k3d && !request.world->HasArena()) {
    throw InputError(
        "render.view: the 3D view frames an arena, and this trajectory is in "
        "no world; give --world with an [arena] table (or --scenario), or "
        "draw the top view");
  }
  if (request.compared.size() > static_cast<std::size_t>(kMaxComparedRuns)) {
    throw InputError("at most " + std::to_string(kMaxComparedRuns + 1) +
                     " runs are drawn in one animation, found " +
                     std::to_string(request.compared.size() + 1));
  }
  for (const LabeledRecord& run : request.compared) {
    if (run.record == nullptr || run.record->samples.empty()) {
      throw InputError(run.label + ": the trajectory has no rows to draw");
    }
  }
  if (request.settings.view == RenderView::k3d && !request.compared.empty()) {
    throw InputError(
        "several runs are drawn in the top view only (render.view = "
        "\"top\")");
  }
}

// The frame style of the request, its compared runs coloured in order,
// fitted to what the data holds.
FrameStyle RequestStyle(const AnimationRequest& request) {
  FrameStyle style = MakeFrameStyle(request.settings, request.margin_m);
  style.label = request.label;
  if (!request.compared.empty()) UseRunColors(request.settings, &style);
  for (std::size_t i = 0; i < request.compared.size(); ++i) {
    style.compared.push_back({request.compared[i].record,
                              request.compared[i].label,
                              kComparedRunColors[i]});
  }
  FitFrameStyleToData(*request.world, *request.record, &style);
  return style;
}

bool IsGrid(const AnimationRequest& request) {
  return request.layout == RunLayout::kGrid && !request.compared.empty();
}

// The panels of a grid request: the main run in the frame's trail colour,
// the others in theirs.
GridLayout RequestGrid(const AnimationRequest& request) {
  FrameStyle style = MakeFrameStyle(request.settings, request.margin_m);
  UseRunColors(request.settings, &style);
  std::vector<GridRun> runs = {{request.record, request.label, style.trail}};
  for (std::size_t i = 0; i < request.compared.size(); ++i) {
    runs.push_back({request.compared[i].record, request.compared[i].label,
                    kComparedRunColors[i]});
  }
  return GridLayout(*request.world, std::move(runs), request.settings,
                    request.margin_m);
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
    request.view3d->RenderAnimation(*request.world, *request.record,
                                    RequestStyle(request), request.settings,
                                    options, sink.get());
  } else if (IsGrid(request)) {
    RenderGridAnimation(*request.world, RequestGrid(request), options,
                        sink.get());
  } else {
    RenderAnimation(*request.world, *request.record, RequestStyle(request),
                    options, sink.get());
  }
  return sink->WrittenFiles();
}

std::string RenderFramePng(const AnimationRequest& request, int step) {
  CheckRequest(request);
  const FrameStyle style = RequestStyle(request);
  // Past the main run's samples when a compared run lasts longer.
  const int last = FrameCount(*request.record, style) - 1;
  if (step < 0 || step > last) {
    throw InputError("--step: expected a frame from 0 to " +
                     std::to_string(last) + ", found " + std::to_string(step));
  }
  if (IsGrid(request)) {
    return EncodePng(
        RenderGridFrame(*request.world, RequestGrid(request), step));
  }
  if (request.settings.view == RenderView::k3d) {
    return EncodePng(request.view3d->RenderFrame(
        *request.world, *request.record, step, style, request.settings));
  }
  return EncodePng(RenderFrame(*request.world, *request.record, step, style));
}

void WriteFrame(const AnimationRequest& request, int step,
                const std::string& png_path) {
  WriteFileAtomically(png_path, RenderFramePng(request, step));
}

}  // namespace safetrack
