#include "src/model/random_starts.h"

#include <random>

namespace safetrack {

std::vector<Pose> RandomFreeStarts(const World& world, int count,
                                   std::uint64_t seed, double min_clearance_m) {
  std::mt19937_64 engine(seed);
  // std::uniform_real_distribution is not specified exactly; this is.
  auto uniform = [&engine](const Interval& range) {
    const double unit = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    return range.lower + unit * (range.upper - range.lower);
  };
  const Interval headings{-M_PI, M_PI};
  std::vector<Pose> starts;
  starts.reserve(count);
  while (static_cast<int>(starts.size()) < count) {
    const double x = uniform(world.x_limits);
    const double y = uniform(world.y_limits);
    const double theta = uniform(headings);
    if (world.Clearance(x, y) >= min_clearance_m)
      starts.push_back({x, y, theta});
  }
  return starts;
}

}  // namespace safetrack
