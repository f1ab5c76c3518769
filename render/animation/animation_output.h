// What the command line asks of the renderer for a run's animation: the
// GIF and PNG frames of the top or the 3D view (animation_output.cc).
// The 3D view is drawn by the request's View3d (the optional OpenGL
// library's); a request for it without one throws InputError.
#ifndef SAFETRACK_RENDER_ANIMATION_ANIMATION_OUTPUT_H_
#define SAFETRACK_RENDER_ANIMATION_ANIMATION_OUTPUT_H_

#include <string>
#include <vector>

#include "render/animation/view3d.h"
#include "src/base/name_table.h"
#include "src/model/world.h"
#include "src/scenario/render_settings.h"
#include "src/sim/trajectory.h"

namespace safetrack {

// How several runs share the image: overlaid in one view, or a grid of
// panels, one per run, on the same axes.
enum class RunLayout { kOverlay, kGrid };
inline constexpr NameTable<RunLayout, 2> kRunLayoutNames{
    {{RunLayout::kOverlay, "overlay"}, {RunLayout::kGrid, "grid"}}};

struct LabeledRecord {
  const TrajectoryRecord* record = nullptr;  // not owned
  std::string label;
};

struct AnimationRequest {
  const TrajectoryRecord* record = nullptr;
  const World* world = nullptr;
  RenderSettings settings;
  double margin_m = 0.0;  // the controller's safety margin, drawn as a ring
  bool progress = false;  // a progress bar on stderr when it is a terminal
  int threads = 0;        // 0: one per hardware thread
  // When set and the output is a GIF, receives its bytes (for a report
  // that embeds it without reading the file back).
  std::string* gif_bytes = nullptr;
  // Draws settings.view == k3d; not owned, null in a build without OpenGL.
  const View3d* view3d = nullptr;
  // Runs drawn in the same frames, to compare (the top view only; at most
  // kMaxComparedRuns, their colours given in order), and the legend's name
  // of `record`. The frames follow `record`'s samples.
  std::vector<LabeledRecord> compared;
  std::string label;
  RunLayout layout = RunLayout::kOverlay;  // with runs compared
};

// Writes the animation: a GIF for a `.gif` path, else a folder of PNG frames.
// Returns the files written (the GIF, or the frames in order). Throws
// InputError on bad input or an unwritable output.
std::vector<std::string> WriteAnimation(const AnimationRequest& request,
                                        const std::string& path);
// The frame of one step as PNG bytes; WriteFrame writes them to a file.
std::string RenderFramePng(const AnimationRequest& request, int step);
void WriteFrame(const AnimationRequest& request, int step,
                const std::string& png_path);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_ANIMATION_ANIMATION_OUTPUT_H_
