// libFuzzer target for the scenario reader: ApplyScenarioToml on the
// embedded default, as `safetrack run --scenario` reads a file. Bad input
// may only throw InputError; any other exception, crash, leak, undefined
// behaviour or hang is a finding. An accepted scenario must also resolve to
// TOML that reads back to the same scenario, as FormatScenarioToml promises.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "src/base/input_error.h"
#include "src/scenario/scenario.h"

namespace {

// Relative reference.path and gpi.policy resolve here, so the seeds can name
// the waypoint file beside them.
constexpr const char* kBaseFolder = SAFETRACK_FUZZ_DATA_DIR;

const safetrack::Scenario& Default() {
  static const auto* scenario =
      new safetrack::Scenario(safetrack::DefaultScenario());
  return *scenario;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  safetrack::Scenario scenario = Default();
  try {
    safetrack::ApplyScenarioToml(text, "fuzz.toml", kBaseFolder, &scenario);
  } catch (const safetrack::InputError&) {
    return 0;
  }
  // An accepted scenario is runnable: its step count is in range.
  if (scenario.steps() < 1) std::abort();
  // Not caught: the resolved file of an accepted scenario must be accepted.
  const std::string resolved = safetrack::FormatScenarioToml(scenario);
  safetrack::Scenario back = Default();
  safetrack::ApplyScenarioToml(resolved, "resolved.toml", "", &back);
  if (safetrack::FormatScenarioToml(back) != resolved) std::abort();
  return 0;
}
