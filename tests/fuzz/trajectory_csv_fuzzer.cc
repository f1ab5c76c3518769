// libFuzzer target for the trajectory record readers: ParseTrajectoryCsv and
// ParsePlanCsv, as `safetrack render` reads a run folder. The input is a
// trajectory.csv, optionally followed by a NUL byte and a plan.csv for it.
// Bad input may only throw InputError; any other exception, crash, leak,
// undefined behaviour or hang is a finding. What is accepted must format
// to CSV that reads back to the same record.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "src/base/input_error.h"
#include "src/sim/trajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string trajectory_text = input.substr(0, nul);
  safetrack::TrajectoryRecord record;
  try {
    record = safetrack::ParseTrajectoryCsv(trajectory_text, "fuzz.csv");
  } catch (const safetrack::InputError&) {
    return 0;
  }
  // Not caught from here on: what this code writes it must read back.
  const std::string formatted = safetrack::FormatTrajectoryCsv(record);
  safetrack::TrajectoryRecord back =
      safetrack::ParseTrajectoryCsv(formatted, "formatted.csv");
  if (safetrack::FormatTrajectoryCsv(back) != formatted) std::abort();
  if (nul == std::string::npos) return 0;

  try {
    safetrack::ParsePlanCsv(input.substr(nul + 1), "fuzz_plan.csv", &record);
  } catch (const safetrack::InputError&) {
    return 0;
  }
  const std::string plans = safetrack::FormatPlanCsv(record);
  safetrack::ParsePlanCsv(plans, "formatted_plan.csv", &back);
  if (safetrack::FormatPlanCsv(back) != plans) std::abort();
  return 0;
}
