#include "src/control/gpi/gpi_policy_file.h"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>

#include "src/base/files.h"
#include "src/base/input_error.h"
#include "tests/control/gpi/circle_gpi_problem.h"

namespace safetrack {
namespace {

GpiProblem Problem(double gamma, double obstacle_radius) {
  GpiOptions options;
  options.error_extent_m = {1.0, 1.0};
  options.error_points = {9, 7};
  options.heading_points = 8;
  options.v_points = 3;
  options.w_points = 3;
  options.gamma = gamma;
  options.evaluation_sweeps = 2;
  return CircleGpiProblem(options, 5.0, obstacle_radius);
}

GpiSolution Solve(const GpiProblem& problem) {
  GpiSolveOptions options;
  options.max_iterations = 4;
  return SolveGpi(problem, options);
}

std::string ExpectRefused(const std::string& bytes, const GpiProblem& problem) {
  try {
    ParseGpiPolicy(bytes, "p.policy", problem);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "the file was accepted";
  return "";
}

TEST(GpiPolicyFileTest, RoundTripsBitForBit) {
  const GpiProblem problem = Problem(0.9, 0.3);
  const GpiSolution solution = Solve(problem);
  const std::string path =
      (std::filesystem::path(testing::TempDir()) / "gpi_round_trip.policy")
          .string();
  WriteGpiPolicy(path, problem, solution);
  const GpiSolution read = ReadGpiPolicy(path, problem);
  ASSERT_EQ(read.value.size(), solution.value.size());
  EXPECT_EQ(std::memcmp(read.value.data(), solution.value.data(),
                        solution.value.size() * sizeof(double)),
            0);
  EXPECT_EQ(read.policy, solution.policy);
  EXPECT_EQ(read.iterations, solution.iterations);
  EXPECT_EQ(read.sweeps, solution.sweeps);
  EXPECT_EQ(read.residual, solution.residual);
  EXPECT_EQ(read.converged, solution.converged);
  std::filesystem::remove(path);
}

TEST(GpiPolicyFileTest, HeaderIsAsDocumented) {
  const GpiProblem problem = Problem(0.9, 0.3);
  const std::string bytes = FormatGpiPolicy(problem, Solve(problem));
  ASSERT_EQ(bytes.size(), 288 + problem.state_count() * 10);
  EXPECT_EQ(bytes.substr(0, 8), "STGPIPOL");
  auto u32 = [&](std::size_t offset) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) {
      v |= static_cast<std::uint32_t>(
               static_cast<unsigned char>(bytes[offset + i]))
           << (8 * i);
    }
    return v;
  };
  EXPECT_EQ(u32(8), 1u);     // version
  EXPECT_EQ(u32(12), 288u);  // header size
  EXPECT_EQ(u32(32), 0u);    // phase layers
  EXPECT_EQ(u32(36), 10u);   // 10 phases
  EXPECT_EQ(u32(40), 9u);
  EXPECT_EQ(u32(44), 7u);
  EXPECT_EQ(u32(48), 8u);
  EXPECT_EQ(u32(52), 3u);
  EXPECT_EQ(u32(56), 3u);
  double gamma;
  std::memcpy(&gamma, bytes.data() + 88, 8);  // little-endian host
  EXPECT_EQ(gamma, 0.9);
}

TEST(GpiPolicyFileTest, RefusesAFileMadeForAnotherScenario) {
  const GpiProblem problem = Problem(0.9, 0.3);
  const std::string bytes = FormatGpiPolicy(problem, Solve(problem));
  const std::string gamma = ExpectRefused(bytes, Problem(0.95, 0.3));
  EXPECT_NE(gamma.find("p.policy: this policy file was solved for another "
                       "scenario"),
            std::string::npos)
      << gamma;
  EXPECT_NE(gamma.find("gamma 0.9,"), std::string::npos) << gamma;
  EXPECT_NE(gamma.find("gamma 0.95,"), std::string::npos) << gamma;
  EXPECT_NE(gamma.find("safetrack gpi"), std::string::npos) << gamma;
  // Same grid and parameters, another obstacle: only the hash tells.
  const std::string obstacle = ExpectRefused(bytes, Problem(0.9, 0.4));
  EXPECT_NE(obstacle.find("another scenario"), std::string::npos) << obstacle;
}

TEST(GpiPolicyFileTest, RefusesDamagedFiles) {
  const GpiProblem problem = Problem(0.9, 0.3);
  const std::string bytes = FormatGpiPolicy(problem, Solve(problem));
  std::string flipped = bytes;
  flipped[300] ^= 1;
  EXPECT_NE(ExpectRefused(flipped, problem).find("checksum"),
            std::string::npos);
  EXPECT_NE(ExpectRefused(bytes.substr(0, bytes.size() - 2), problem)
                .find("truncated"),
            std::string::npos);
  EXPECT_NE(ExpectRefused("name = \"pr3\"\n", problem)
                .find("not a safetrack GPI policy file"),
            std::string::npos);
  // The problem's hash with another grid in the header (the header is not
  // checksummed): refused, not trusted (found by the policy fuzzer).
  std::string grid = bytes;
  grid[52] = 4;  // v points, 3 in the problem
  EXPECT_NE(ExpectRefused(grid, problem).find("does not match the problem"),
            std::string::npos);
  std::string version = bytes;
  version[8] = 2;
  EXPECT_NE(ExpectRefused(version, problem).find("format version 2"),
            std::string::npos);
}

// Read on its own (as `safetrack surface` does), a file gives back its
// grid, axes and table; a hostile header is refused, not trusted.
TEST(GpiPolicyFileTest, ContentsReadWithoutAProblem) {
  const GpiProblem problem = Problem(0.9, 0.3);
  const GpiSolution solution = Solve(problem);
  const std::string bytes = FormatGpiPolicy(problem, solution);
  const GpiPolicyContents contents = ParseGpiPolicyContents(bytes, "p.policy");
  EXPECT_EQ(contents.problem_hash, ProblemHash(problem));
  EXPECT_EQ(contents.layers, 10u);
  EXPECT_EQ(contents.counts, (std::array<std::uint32_t, 5>{9, 7, 8, 3, 3}));
  EXPECT_EQ(contents.parameters[1], 0.9);
  EXPECT_EQ(contents.x_axis.nodes(), problem.x_axis.nodes());
  EXPECT_EQ(contents.y_axis.nodes(), problem.y_axis.nodes());
  EXPECT_EQ(contents.heading_axis.nodes(), problem.heading_axis.nodes());
  EXPECT_EQ(contents.solution.value, solution.value);
  EXPECT_EQ(contents.solution.policy, solution.policy);

  auto refused = [](const std::string& damaged) -> std::string {
    try {
      ParseGpiPolicyContents(damaged, "p.policy");
    } catch (const InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "the file was accepted";
    return "";
  };
  std::string extent = bytes;
  const double zero = 0.0;  // every node at 0
  std::memcpy(extent.data() + 80 + 8 * 18, &zero, 8);
  EXPECT_NE(refused(extent).find("make no axis"), std::string::npos);
  // Counts whose product overflows 64 bits cannot pass for the payload.
  std::string layers = bytes;
  for (int offset : {36, 40, 44, 48}) {
    std::memset(layers.data() + offset, 0xff, 4);
  }
  EXPECT_NE(refused(layers).find("does not hold the grid"), std::string::npos);
}

TEST(GpiPolicyFileTest, HashCoversTheSolveInputs) {
  EXPECT_EQ(ProblemHash(Problem(0.9, 0.3)), ProblemHash(Problem(0.9, 0.3)));
  EXPECT_NE(ProblemHash(Problem(0.9, 0.3)), ProblemHash(Problem(0.9, 0.31)));
  GpiProblem other = Problem(0.9, 0.3);
  other.sigma[2] = 0.04;  // the variance instead of the deviation
  EXPECT_NE(ProblemHash(other), ProblemHash(Problem(0.9, 0.3)));
}

}  // namespace
}  // namespace safetrack
