// Random collision-free starts: poses drawn uniformly over the free space of
// a world (rejection sampling over the arena) with a uniform heading in
// [-pi, pi), from a fully specified stream (mt19937_64, 53-bit doubles), so
// the same seed gives the same starts on every platform. The safety
// benchmark and tests drive every controller from such starts.
#ifndef SAFETRACK_SRC_MODEL_RANDOM_STARTS_H_
#define SAFETRACK_SRC_MODEL_RANDOM_STARTS_H_

#include <cstdint>
#include <vector>

#include "src/model/unicycle.h"
#include "src/model/world.h"

namespace safetrack {

// `count` poses with world.Clearance >= min_clearance_m; the world must
// have free space with that clearance (else this does not return).
std::vector<Pose> RandomFreeStarts(const World& world, int count,
                                   std::uint64_t seed,
                                   double min_clearance_m = 0.0);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_MODEL_RANDOM_STARTS_H_
