#include "animation.h"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "cairo_renderer.h"
#include "interrupt.h"

namespace safetrack {
namespace {

// A worker's renderer with the static layer drawn once.
class FrameDrawer {
 public:
  FrameDrawer(const World& world, const TrajectoryRecord& record,
              const FrameStyle& style)
      : world_(world), record_(record), style_(style) {
    RenderScene(BuildStaticScene(world, record, style), &renderer_);
    static_layer_ = renderer_.SaveLayer();
  }

  void Draw(int step, ImageRgba* image) {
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
  return {style.background,     style.grid,     style.wall,     style.tick_text,
          style.obstacle,       style.robot,    style.trail,    style.plan,
          style.reference_pose, style.hud_text, style.collision};
}

}  // namespace

void PrintProgress(int done, int total) {
  const int width = 30;
  const int filled = total > 0 ? done * width / total : width;
  std::fprintf(stderr, "\rrendering [%.*s%*s] %d/%d frames", filled,
               "##############################", width - filled, "", done,
               total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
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
  const int frame_count = static_cast<int>(steps.size());
  FrameSetup setup = MakeFrameSetup(style, options, frame_count);
  setup.key_colors = KeyColors(style);
  const int previews = std::min(sink->PreviewFramesWanted(), frame_count);
  if (previews > 0) {
    FrameDrawer drawer(world, record, style);
    for (int i = 0; i < previews; ++i) {
      const int frame =
          previews == 1 ? 0 : i * (frame_count - 1) / (previews - 1);
      drawer.Draw(steps[frame], &setup.previews.emplace_back());
    }
  }
  sink->Setup(setup);
  setup.previews.clear();

  int workers = options.threads > 0
                    ? options.threads
                    : static_cast<int>(std::thread::hardware_concurrency());
  workers = std::clamp(workers, 1, std::max(1, frame_count));
  // Workers draw frames i = w, w + workers, ... into a ring of slots; the
  // calling thread hands the slots to the sink in order.
  const int window = 2 * workers;
  std::vector<ImageRgba> slots(window);
  std::vector<int> ready(window, -1);
  int consumed = 0;
  bool stop = false;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable changed;

  auto work = [&](int worker) {
    pthread_setname_np(pthread_self(), "safetrack-draw");
    try {
      FrameDrawer drawer(world, record, style);
      for (int i = worker; i < frame_count; i += workers) {
        {
          std::unique_lock<std::mutex> lock(mutex);
          changed.wait(lock, [&] { return stop || i < consumed + window; });
          if (stop) return;
        }
        drawer.Draw(steps[i], &slots[i % window]);
        {
          std::lock_guard<std::mutex> lock(mutex);
          ready[i % window] = i;
        }
        changed.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
      changed.notify_all();
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) threads.emplace_back(work, w);

  const bool progress = options.progress && ::isatty(STDERR_FILENO);
  try {
    for (int i = 0; i < frame_count; ++i) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return stop || ready[i % window] == i; });
        if (stop) break;
      }
      ThrowIfInterrupted();
      sink->AddFrame(slots[i % window]);
      {
        std::lock_guard<std::mutex> lock(mutex);
        consumed = i + 1;
      }
      changed.notify_all();
      if (progress) PrintProgress(i + 1, frame_count);
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!failure) failure = std::current_exception();
    stop = true;
    changed.notify_all();
  }
  for (std::thread& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  sink->Finish();
}

}  // namespace safetrack
