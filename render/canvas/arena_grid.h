// The arena's grid, in the top view and the 3D view: lines at whole
// multiples of a step of 1, 2 or 5 times a power of ten metres (1 m at the
// least), the smallest step that draws at most kMaxGridLines lines across
// either side. So the cost of a frame does not grow with the arena's extent
// (a 2e7 m arena drew a line and a label per metre and ran out of memory).
#ifndef SAFETRACK_RENDER_CANVAS_ARENA_GRID_H_
#define SAFETRACK_RENDER_CANVAS_ARENA_GRID_H_

#include <vector>

#include "src/base/interval.h"
#include "src/model/world.h"

namespace safetrack {

inline constexpr int kMaxGridLines = 12;

double ArenaGridStep(const World& world);

// The multiples of step_m in [range.lower, range.upper], increasing.
std::vector<double> GridLines(const Interval& range, double step_m);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CANVAS_ARENA_GRID_H_
