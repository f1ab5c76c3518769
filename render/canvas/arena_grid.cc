#include "render/canvas/arena_grid.h"

#include <cmath>

namespace safetrack {
namespace {

double LineCount(const Interval& range, double step_m) {
  return std::floor(range.upper / step_m) - std::ceil(range.lower / step_m) + 1;
}

}  // namespace

double ArenaGridStep(const World& world) {
  for (double scale = 1.0; std::isfinite(scale); scale *= 10.0) {
    for (const double mantissa : {1.0, 2.0, 5.0}) {
      const double step = mantissa * scale;
      if (LineCount(world.x_limits, step) <= kMaxGridLines &&
          LineCount(world.y_limits, step) <= kMaxGridLines) {
        return step;
      }
    }
  }
  return INFINITY;  // no finite step: the limits are not finite either
}

std::vector<double> GridLines(const Interval& range, double step_m) {
  std::vector<double> lines;
  if (!std::isfinite(step_m)) return lines;
  for (double i = std::ceil(range.lower / step_m); i * step_m <= range.upper;
       i += 1.0) {
    lines.push_back(i * step_m);
  }
  return lines;
}

}  // namespace safetrack
