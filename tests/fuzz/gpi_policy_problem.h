// The small fixed GPI problem the policy-file fuzzer reads files for, shared
// with the generator of its seed files so the seeds carry its problem hash.
#ifndef SAFETRACK_TESTS_FUZZ_GPI_POLICY_PROBLEM_H_
#define SAFETRACK_TESTS_FUZZ_GPI_POLICY_PROBLEM_H_

#include "gpi_problem.h"
#include "reference.h"
#include "unicycle.h"
#include "world.h"

namespace safetrack {

// 4 phase layers of 3 x 3 x 4 nodes and 2 x 2 controls: 144 states, so a
// whole file is 1728 bytes and mutations reach every part of it.
inline GpiProblem FuzzGpiProblem() {
  GpiOptions options;
  options.error_extent_m = {1.0, 1.0};
  options.error_points = {3, 3};
  options.heading_points = 4;
  options.v_points = 2;
  options.w_points = 2;
  options.evaluation_sweeps = 2;
  ReferenceConfig config;
  config.kind = ReferenceKind::kCircle;
  config.radius = 1.0;
  config.period_s = 2.0;
  config.phase_radians = 0.0;
  const CircleReference reference(config, 0.5);
  World world;
  world.obstacles.push_back({0.0, 1.0, 0.3});
  return MakeGpiProblem(options, reference, world, ControlLimits{}, 0.5,
                        {0.04, 0.04, 0.004});
}

}  // namespace safetrack

#endif  // SAFETRACK_TESTS_FUZZ_GPI_POLICY_PROBLEM_H_
