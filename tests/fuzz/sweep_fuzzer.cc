// libFuzzer target for the sweep reader: ParseSweep, as `safetrack sweep`
// reads a sweep file (it also applies every case's overrides to the
// scenario). Bad input may only throw InputError; any other exception,
// crash, leak, undefined behaviour or hang is a finding, and so is a small
// file that expands into a plan too large to hold. An accepted plan must
// also survive its plan.json round trip with the same hash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "src/base/input_error.h"
#include "src/sweep/sweep_plan.h"

namespace {

// A relative `scenario` key resolves here (tests/fuzz/data/scenario.toml).
constexpr const char* kBaseFolder = SAFETRACK_FUZZ_DATA_DIR;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  safetrack::ExpandedSweep sweep;
  try {
    sweep = safetrack::ParseSweep(text, "fuzz.toml", kBaseFolder);
  } catch (const safetrack::InputError&) {
    return 0;
  }
  const safetrack::SweepPlan& plan = sweep.plan;
  if (plan.cases.empty() || plan.seeds.empty() ||
      sweep.scenarios.size() != plan.cases.size()) {
    std::abort();
  }
  // Not caught: a plan this code wrote must read back.
  const safetrack::PlanFile file = safetrack::ParsePlanJson(
      safetrack::FormatPlanJson(plan, 0, 1), "plan.json");
  if (file.hash != safetrack::PlanHash(plan) ||
      file.plan.cases.size() != plan.cases.size()) {
    std::abort();
  }
  return 0;
}
