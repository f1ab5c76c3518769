// The 3D view (OpenGL through OSMesa or EGL, llvmpipe): time per frame
// drawn, with and without 4x multisampling, and the whole animation of the
// default 240-step run at 800 x 800 including GIF encoding. Not run by
// ctest:
//   build/bench/gl_benchmark --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <filesystem>

#include "render/animation/animation_output.h"
#include "render/animation/frame_scene.h"
#include "render/gl/gl_animation.h"
#include "render/gl/gl_scene.h"
#include "render/gl/gl_view3d.h"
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

// args: samples, backend (1 OSMesa, 2 EGL).
GlBackend BackendArg(const benchmark::State& state) {
  return state.range(1) == 2 ? GlBackend::kEgl : GlBackend::kOsMesa;
}

// One frame drawn and read back, camera orbiting; the context lives for
// the whole benchmark.
void BM_GlFrame(benchmark::State& state) {
  const Fixture& f = Shared();
  RenderSettings settings = f.scenario.render;
  const FrameStyle style = MakeFrameStyle(settings, 0.0);
  View3dOptions view = MakeView3dOptions(settings);
  view.renderer.samples = static_cast<int>(state.range(0));
  view.renderer.backend = BackendArg(state);
  view.renderer.width_px = style.width_px;
  view.renderer.height_px = style.height_px;
  GlRenderer renderer(view.renderer);
  MeshLayers layers;
  BuildStaticMeshes(f.scenario.world, f.run.record, style, &layers);
  renderer.SetStaticLayer(layers);
  const CameraPath cameras(f.scenario.world, f.run.record, view.camera);
  ImageRgba image;
  int step = 0;
  const int steps = static_cast<int>(f.run.record.samples.size());
  for (auto _ : state) {
    BuildDynamicMeshes(f.scenario.world, f.run.record, step, style, &layers);
    renderer.Render(cameras.At(step), style.background, layers, &image);
    step = (step + 1) % steps;
  }
  state.SetLabel(renderer.info().Describe());
}
BENCHMARK(BM_GlFrame)
    ->Args({1, 1})
    ->Args({4, 1})
    ->Args({1, 2})
    ->Args({4, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The whole job as `safetrack run --view 3d` does it: context creation,
// 241 frames and the GIF.
void BM_Gl3dGif(benchmark::State& state) {
  const Fixture& f = Shared();
  AnimationRequest request;
  request.record = &f.run.record;
  request.world = &f.scenario.world;
  request.settings = f.scenario.render;
  request.settings.view = RenderView::k3d;
  request.settings.msaa = static_cast<int>(state.range(0));
  request.settings.gl = BackendArg(state);
  const GlView3d view3d;
  request.view3d = &view3d;
  const std::string path =
      (std::filesystem::temp_directory_path() / "safetrack_bench_3d.gif")
          .string();
  for (auto _ : state) WriteAnimation(request, path);
  state.counters["frames"] = static_cast<double>(f.run.record.samples.size());
  state.counters["bytes"] =
      static_cast<double>(std::filesystem::file_size(path));
}
BENCHMARK(BM_Gl3dGif)
    ->Args({4, 1})
    ->Args({1, 1})
    ->Args({4, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
}  // namespace safetrack

BENCHMARK_MAIN();
