// libFuzzer target for plan.json, as `safetrack sweep` (resuming) and
// `safetrack merge` read it back: ParsePlanJson. Its hash is easy to
// recompute, so a crafted file must be refused for what it holds, not for
// its hash alone. Bad input may only throw InputError; any other exception,
// crash, leak, undefined behaviour, hang or huge allocation is a finding.
// What is accepted must format back to a plan.json that reads the same.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "src/base/input_error.h"
#include "src/sweep/sweep_plan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  safetrack::PlanFile file;
  try {
    file = safetrack::ParsePlanJson(text, "plan.json");
  } catch (const safetrack::InputError&) {
    return 0;
  }
  if (file.plan.run_count() > safetrack::kMaxSweepRunsCeiling) std::abort();
  // Not caught from here on: what this code writes it must read back.
  const std::string formatted =
      safetrack::FormatPlanJson(file.plan, file.shard_index, file.shard_count);
  const safetrack::PlanFile back =
      safetrack::ParsePlanJson(formatted, "formatted.json");
  if (back.hash != file.hash ||
      safetrack::FormatPlanJson(back.plan, back.shard_index,
                                back.shard_count) != formatted) {
    std::abort();
  }
  return 0;
}
