#include "render/animation/frame_pipeline.h"

#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "src/base/interrupt.h"

namespace safetrack {
namespace {

void PrintProgress(int done, int total) {
  const int width = 30;
  const int filled = total > 0 ? done * width / total : width;
  std::fprintf(stderr, "\rrendering [%.*s%*s] %d/%d frames", filled,
               "##############################", width - filled, "", done,
               total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

// Draws frames 0 ... n-1 of `steps`, frame i on worker i % workers, into a
// ring of slots, and calls deliver(i, image) for them in order on this
// thread. A worker draws frame i only once frame i - window has been
// delivered, so at most `window` images exist at a time.
void DrawInOrder(const std::vector<int>& steps, int workers,
                 const StepDrawerFactory& make_drawer,
                 const std::function<void(int, const ImageRgba&)>& deliver) {
  const int frame_count = static_cast<int>(steps.size());
  workers = std::clamp(workers, 1, std::max(1, frame_count));
  const int window = std::max(3, 2 * workers);
  std::vector<ImageRgba> slots(window);
  std::vector<int> ready(window, -1);
  int delivered = 0;
  bool stop = false;
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable changed;
  auto fail = [&](std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!failure) failure = error;
    stop = true;
    changed.notify_all();
  };

  auto work = [&](int worker) {
    pthread_setname_np(pthread_self(), "safetrack-draw");
    try {
      const std::unique_ptr<StepDrawer> drawer = make_drawer();
      for (int i = worker; i < frame_count; i += workers) {
        {
          std::unique_lock<std::mutex> lock(mutex);
          changed.wait(lock, [&] { return stop || i < delivered + window; });
          if (stop) return;
        }
        drawer->Draw(steps[i], &slots[i % window]);
        {
          std::lock_guard<std::mutex> lock(mutex);
          ready[i % window] = i;
        }
        changed.notify_all();
      }
    } catch (...) {
      fail(std::current_exception());
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w) threads.emplace_back(work, w);

  try {
    for (int i = 0; i < frame_count; ++i) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return stop || ready[i % window] == i; });
        if (stop) break;
      }
      ThrowIfInterrupted();
      deliver(i, slots[i % window]);
      {
        std::lock_guard<std::mutex> lock(mutex);
        delivered = i + 1;
      }
      changed.notify_all();
    }
  } catch (...) {
    fail(std::current_exception());
  }
  for (std::thread& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

void DrawIntoSink(const std::vector<int>& steps, const FrameSetup& setup,
                  const StepDrawerFactory& make_drawer,
                  const PipelineOptions& options, FrameSink* sink) {
  const int frame_count = static_cast<int>(steps.size());
  const int previews = std::min(sink->PreviewFramesWanted(), frame_count);
  // The previews go through the same workers, ahead of the frames.
  std::vector<int> order;
  for (int i = 0; i < previews; ++i) {
    const int frame =
        previews == 1 ? 0 : i * (frame_count - 1) / (previews - 1);
    order.push_back(steps[frame]);
  }
  order.insert(order.end(), steps.begin(), steps.end());
  if (previews == 0) sink->Setup(setup);

  const bool progress = options.progress && ::isatty(STDERR_FILENO);
  DrawInOrder(order, options.workers, make_drawer,
              [&](int i, const ImageRgba& image) {
                if (i < previews) {
                  sink->AddPreview(image);
                  if (i + 1 == previews) sink->Setup(setup);
                  return;
                }
                sink->AddFrame(image);
                if (progress) PrintProgress(i + 1 - previews, frame_count);
              });
  sink->Finish();
}

}  // namespace safetrack
