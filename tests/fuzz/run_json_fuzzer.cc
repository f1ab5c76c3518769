// libFuzzer target for run.json, as `safetrack verify`, `run` (replacing a
// previous run) and `report` read it: ParseRunManifest. Bad input may only
// throw InputError; any other exception, crash, leak, undefined behaviour
// or hang is a finding. What is accepted must format back to a manifest
// that reads the same.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "src/base/input_error.h"
#include "src/run/run_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  safetrack::RunManifest manifest;
  try {
    manifest = safetrack::ParseRunManifest(text, "run.json");
  } catch (const safetrack::InputError&) {
    return 0;
  }
  // Not caught from here on: what this code writes it must read back.
  const std::string formatted = safetrack::FormatRunManifest(manifest);
  const safetrack::RunManifest back =
      safetrack::ParseRunManifest(formatted, "formatted.json");
  if (safetrack::FormatRunManifest(back) != formatted) std::abort();
  return 0;
}
