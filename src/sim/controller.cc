#include "src/sim/controller.h"

#include <array>

namespace safetrack {
namespace {

constexpr std::array<std::string_view, kSolverStatusCount> kStatusNames = {
    "ok",          "converged", "max_iterations",
    "time_budget", "failed",    "non_finite_input"};

}  // namespace

std::string_view ToString(SolverStatus status) {
  return kStatusNames[static_cast<int>(status)];
}

bool ParseSolverStatus(std::string_view name, SolverStatus* status) {
  for (int i = 0; i < kSolverStatusCount; ++i) {
    if (kStatusNames[i] == name) {
      *status = static_cast<SolverStatus>(i);
      return true;
    }
  }
  return false;
}

}  // namespace safetrack
