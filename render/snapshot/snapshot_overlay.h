// The trajectory overlay figure of a snapshot mismatch: the golden path
// (blue) and the new path (red, dashed) over the arena and its obstacles,
// with the reference faintly behind them, rings at the first step where the
// runs diverge and a legend, so a reviewer sees at a glance where and how
// far the robot now goes elsewhere.
#ifndef SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_OVERLAY_H_
#define SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_OVERLAY_H_

#include "render/canvas/image.h"
#include "render/canvas/scene.h"
#include "src/model/world.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct OverlayStyle {
  int width_px = 800;
  int height_px = 800;
  Color background{255, 255, 255, 255};
  Color wall{40, 40, 40, 255};
  Color obstacle{160, 160, 160, 255};
  Color reference{120, 120, 120, 90};
  Color golden{31, 119, 180, 255};
  Color fresh{214, 39, 40, 255};
  Color text{30, 30, 30, 255};
  double line_width_px = 2.0;
  double font_size_px = 15.0;
};

// first_diverging_step -1 draws no rings.
Scene BuildTrajectoryOverlayScene(const TrajectoryRecord& golden,
                                  const TrajectoryRecord& fresh,
                                  const World& world,
                                  long long first_diverging_step,
                                  const OverlayStyle& style);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_OVERLAY_H_
