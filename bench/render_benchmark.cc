// Rendering and GIF encoding of the default 240-step run: time for all
// frames (drawing in parallel and encoding), file size, and fidelity (mean
// per-frame RMS difference of the decoded GIF against the RGBA frames, on
// the 0-255 scale, and the PSNR it corresponds to). Also long logs (the
// default scenario run for 500 ... 20,000 steps, at 400 x 400: the cost
// must grow with the frames, not their square) and three runs in one
// animation (the default run with two P runs of other seeds compared, 800
// x 800). Not run by ctest:
//   build/bench/render_benchmark --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "render/animation/animation.h"
#include "render/animation/animation_output.h"
#include "render/animation/frame_sink.h"
#include "render/codec/gif_reader.h"
#include "src/run/run_job.h"
#include "src/scenario/scenario.h"

namespace safetrack {
namespace {

struct Fixture {
  Scenario scenario = DefaultScenario();
  RunOutcome run = RunScenario(scenario, false);
};

const Fixture& Shared() {
  static const Fixture* fixture = new Fixture();
  return *fixture;
}

AnimationRequest Request(int size, int threads) {
  AnimationRequest request;
  request.record = &Shared().run.record;
  request.world = &Shared().scenario.world;
  request.settings = Shared().scenario.render;
  request.settings.width_px = size;
  request.settings.height_px = size;
  request.margin_m = Shared().scenario.controller == ControllerKind::kCec
                         ? Shared().scenario.cec.margin_m
                         : 0.0;
  request.threads = threads;
  return request;
}

// Mean over frames of the RMS difference per channel (RGB).
double MeanRms(const std::string& gif_path, const AnimationRequest& request,
               int threads) {
  const DecodedGif gif = ReadGif(gif_path);
  const std::string frames_dir =
      (std::filesystem::temp_directory_path() / "safetrack_bench_frames")
          .string();
  std::filesystem::remove_all(frames_dir);
  AnimationRequest frames = request;
  frames.threads = threads;
  WriteAnimation(frames, frames_dir);  // PNG frames, lossless
  // Identical consecutive frames merge into one GIF frame; compare the
  // frames a viewer sees over time by expanding merged delays.
  const std::vector<int> steps =
      AnimationSteps(static_cast<int>(request.record->samples.size()),
                     request.settings.stride);
  double sum = 0.0;
  std::size_t gif_index = 0;
  int shown_until = gif.delays_cs.empty() ? 0 : gif.delays_cs[0];
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const int frame_start =
        static_cast<int>(std::lround(100.0 * i / request.settings.fps));
    while (gif_index + 1 < gif.frames.size() && frame_start >= shown_until) {
      ++gif_index;
      shown_until += gif.delays_cs[gif_index];
    }
    const ImageRgba rendered =
        RenderFrame(*request.world, *request.record, steps[i],
                    MakeFrameStyle(request.settings, request.margin_m));
    const ImageRgba& shown = gif.frames[gif_index];
    double squared = 0.0;
    for (std::size_t p = 0; p < rendered.pixels.size(); p += 4) {
      for (int c = 0; c < 3; ++c) {
        const double d = double(rendered.pixels[p + c]) - shown.pixels[p + c];
        squared += d * d;
      }
    }
    sum += std::sqrt(squared / (3.0 * rendered.width * rendered.height));
  }
  std::filesystem::remove_all(frames_dir);
  return sum / steps.size();
}

void BM_RenderGif(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const AnimationRequest request = Request(size, threads);
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("safetrack_bench_" + std::to_string(size) + ".gif"))
          .string();
  for (auto _ : state) WriteAnimation(request, path);
  state.counters["bytes"] =
      static_cast<double>(std::filesystem::file_size(path));
  state.counters["frames"] =
      static_cast<double>(request.record->samples.size());
  const double rms = MeanRms(path, request, threads);
  state.counters["rms"] = rms;
  state.counters["psnr_db"] = 20 * std::log10(255.0 / std::max(rms, 1e-9));
}
// Drawing alone: frames go to a sink that keeps nothing.
class DiscardingSink final : public FrameSink {
 public:
  void Setup(const FrameSetup&) override {}
  void AddFrame(const ImageRgba& frame) override {
    benchmark::DoNotOptimize(frame.pixels.data());
  }
  void Finish() override {}
  std::vector<std::string> WrittenFiles() const override { return {}; }
};

void BM_DrawFramesOnly(benchmark::State& state) {
  const AnimationRequest request = Request(static_cast<int>(state.range(0)),
                                           static_cast<int>(state.range(1)));
  AnimationOptions options;
  options.threads = request.threads;
  const FrameStyle style = MakeFrameStyle(request.settings, request.margin_m);
  for (auto _ : state) {
    DiscardingSink sink;
    RenderAnimation(*request.world, *request.record, style, options, &sink);
  }
}
BENCHMARK(BM_DrawFramesOnly)
    ->Args({800, 1})
    ->Args({800, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_RenderGif)
    ->Args({800, 1})
    ->Args({800, 2})
    ->Args({600, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The default scenario's run of `steps` steps (made once per length).
const TrajectoryRecord& LongRecord(int steps) {
  static std::map<int, TrajectoryRecord>* records =
      new std::map<int, TrajectoryRecord>();
  auto found = records->find(steps);
  if (found == records->end()) {
    Scenario scenario = DefaultScenario();
    SetSteps(steps, &scenario);
    found = records->emplace(steps, RunScenario(scenario, false).record).first;
  }
  return found->second;
}

void BM_RenderLongGif(benchmark::State& state) {
  const int steps = static_cast<int>(state.range(0));
  AnimationRequest request = Request(400, 2);
  request.record = &LongRecord(steps);
  const std::string path =
      (std::filesystem::temp_directory_path() / "safetrack_bench_long.gif")
          .string();
  for (auto _ : state) WriteAnimation(request, path);
  state.counters["frames"] = steps + 1;
  state.counters["ms_per_frame"] = benchmark::Counter(
      steps + 1, benchmark::Counter::kIsIterationInvariantRate |
                     benchmark::Counter::kInvert);
  state.counters["bytes"] =
      static_cast<double>(std::filesystem::file_size(path));
}
BENCHMARK(BM_RenderLongGif)
    ->Arg(500)
    ->Arg(4000)
    ->Arg(20000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3);

void BM_RenderOverlayGif(benchmark::State& state) {
  static const std::vector<TrajectoryRecord>* compared = [] {
    auto* runs = new std::vector<TrajectoryRecord>();
    for (int seed : {2, 3}) {
      Scenario scenario = DefaultScenario();
      scenario.controller = ControllerKind::kP;
      scenario.seed = seed;
      runs->push_back(RunScenario(scenario, false).record);
    }
    return runs;
  }();
  AnimationRequest request = Request(800, 2);
  request.label = "cec";
  request.compared = {{&(*compared)[0], "p, seed 2"},
                      {&(*compared)[1], "p, seed 3"}};
  const std::string path =
      (std::filesystem::temp_directory_path() / "safetrack_bench_overlay.gif")
          .string();
  for (auto _ : state) WriteAnimation(request, path);
  state.counters["bytes"] =
      static_cast<double>(std::filesystem::file_size(path));
}
BENCHMARK(BM_RenderOverlayGif)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace safetrack

BENCHMARK_MAIN();
