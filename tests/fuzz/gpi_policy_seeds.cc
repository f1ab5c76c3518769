// Writes the seed corpus of gpi_policy_fuzzer: real policy files, written by
// FormatGpiPolicy, for the fuzzer's problem. They are generated rather than
// only committed because they carry the problem hash, which changes whenever
// the problem or ProblemHash does; tests/fuzz/run.sh runs this into the
// working corpus, and tests/fuzz/corpus/gpi_policy/ holds its output too.
//   gpi_policy_seeds FOLDER
#include <cstdio>
#include <filesystem>
#include <string>

#include "src/control/gpi/gpi_policy_file.h"
#include "src/control/gpi/gpi_solver.h"
#include "tests/fuzz/gpi_policy_problem.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gpi_policy_seeds FOLDER\n");
    return 2;
  }
  const std::filesystem::path folder(argv[1]);
  const safetrack::GpiProblem problem = safetrack::FuzzGpiProblem();
  auto write = [&](const std::string& name,
                   const safetrack::GpiSolution& solution) {
    safetrack::WriteGpiPolicy((folder / name).string(), problem, solution);
  };
  // A partly solved and a longer solved policy: different values and
  // controls in the payload and different counters in the header.
  for (const int iterations : {1, 20}) {
    safetrack::GpiSolveOptions options;
    options.threads = 1;
    options.max_iterations = iterations;
    write("solved_" + std::to_string(iterations) + ".policy",
          safetrack::SolveGpi(problem, options));
  }
  // All zeros: the smallest values and the first control everywhere.
  safetrack::GpiSolution zeros;
  zeros.value.assign(problem.state_count(), 0.0);
  zeros.policy.assign(problem.state_count(), 0);
  write("zeros.policy", zeros);
  return 0;
}
