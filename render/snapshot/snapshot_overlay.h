// The trajectory overlay figure of a snapshot mismatch: the golden path
// (solid) and the new path (dashed) on axes in metres, over the arena and
// obstacles of the run's own scenario when it has one (nothing invented
// when it has none), with the golden's reference faintly behind them and
// rings at the first step where the runs diverge, so a reviewer sees at a
// glance where and how far the robot now goes elsewhere.
#ifndef SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_OVERLAY_H_
#define SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_OVERLAY_H_

#include "render/plot/plot.h"
#include "src/model/world.h"
#include "src/sim/trajectory.h"

namespace safetrack {

// `world` null draws no arena and no obstacles, the axes fitting the
// paths; first_diverging_step -1 draws no rings.
Figure TrajectoryOverlayFigure(const TrajectoryRecord& golden,
                               const TrajectoryRecord& fresh,
                               const World* world,
                               long long first_diverging_step);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_OVERLAY_H_
