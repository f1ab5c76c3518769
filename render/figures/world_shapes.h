// The world in a plot: the arena's wall and the obstacles, circles and
// polygons, as the run figures and the snapshot overlay draw them.
#ifndef SAFETRACK_RENDER_FIGURES_WORLD_SHAPES_H_
#define SAFETRACK_RENDER_FIGURES_WORLD_SHAPES_H_

#include <string>

#include "render/plot/plot.h"
#include "src/model/world.h"

namespace safetrack {

inline constexpr Color kWallColor{40, 40, 40, 255};

// The arena's wall as a closed line (the world must have an arena).
LineSeries WallOutline(const World& world);
// Every obstacle filled in kObstacleColor, the first named `label` in the
// legend.
void AddObstacleShapes(const World& world, const std::string& label,
                       Axes* axes);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_WORLD_SHAPES_H_
