// The shape the GPI tests' small problems share: a unit-circle reference of
// a given period, sampled every 0.5 s, around one obstacle at (0, 1), the
// default control limits and the course's noise.
#ifndef SAFETRACK_TESTS_CONTROL_GPI_CIRCLE_GPI_PROBLEM_H_
#define SAFETRACK_TESTS_CONTROL_GPI_CIRCLE_GPI_PROBLEM_H_

#include "src/control/gpi/gpi_problem.h"
#include "src/model/reference.h"
#include "src/model/unicycle.h"
#include "src/model/world.h"

namespace safetrack {

inline GpiProblem CircleGpiProblem(const GpiOptions& options, double period_s,
                                   double obstacle_radius_m) {
  ReferenceConfig config;
  config.kind = ReferenceKind::kCircle;
  config.radius = 1.0;
  config.period_s = period_s;
  config.phase_radians = 0.0;
  const CircleReference reference(config, 0.5);
  World world;
  world.obstacles.push_back({0.0, 1.0, obstacle_radius_m});
  return MakeGpiProblem(options, reference, world, ControlLimits{}, 0.5,
                        {0.04, 0.04, 0.004});
}

}  // namespace safetrack

#endif  // SAFETRACK_TESTS_CONTROL_GPI_CIRCLE_GPI_PROBLEM_H_
