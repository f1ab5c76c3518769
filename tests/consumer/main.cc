// Simulates the default scenario for 40 steps through the installed
// library and writes what `safetrack run --steps 40 --no-timing` writes as
// trajectory.csv, and the frame of the last step as PNG, from above and in
// 3D (through safetrack::gl).
//   consumer OUT_FOLDER
#include <cstdio>
#include <string>

#include "render/animation/animation_output.h"
#include "render/gl/gl_view3d.h"
#include "src/base/files.h"
#include "src/run/run_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/trajectory.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer OUT_FOLDER\n");
    return 2;
  }
  const std::string out = argv[1];
  safetrack::Scenario scenario = safetrack::DefaultScenario();
  safetrack::SetSteps(40, &scenario);
  const safetrack::RunOutcome outcome =
      safetrack::RunScenario(scenario, /*measure_time=*/false);
  safetrack::WriteFileAtomically(
      out + "/trajectory.csv", safetrack::FormatTrajectoryCsv(outcome.record));
  safetrack::AnimationRequest request;
  request.record = &outcome.record;
  request.world = &scenario.world;
  request.settings = scenario.render;
  safetrack::WriteFrame(request, 40, out + "/frame_0040.png");
  const safetrack::GlView3d view3d;
  request.view3d = &view3d;
  request.settings.view = safetrack::RenderView::k3d;
  safetrack::WriteFrame(request, 40, out + "/frame_0040_3d.png");
  std::printf("%zu samples\n", outcome.record.samples.size());
  return 0;
}
