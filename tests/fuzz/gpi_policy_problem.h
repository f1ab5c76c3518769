// The small fixed GPI problem the policy-file fuzzer reads files for, shared
// with the generator of its seed files so the seeds carry its problem hash.
#ifndef SAFETRACK_TESTS_FUZZ_GPI_POLICY_PROBLEM_H_
#define SAFETRACK_TESTS_FUZZ_GPI_POLICY_PROBLEM_H_

#include "tests/control/gpi/circle_gpi_problem.h"
#include "src/control/gpi/gpi_problem.h"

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
  return CircleGpiProblem(options, 2.0, 0.3);
}

}  // namespace safetrack

#endif  // SAFETRACK_TESTS_FUZZ_GPI_POLICY_PROBLEM_H_
