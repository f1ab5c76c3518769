// libFuzzer target for the GPI policy-file reader: ParseGpiPolicy for a
// small fixed problem (gpi_policy_problem.h), as `safetrack run --policy`
// reads a file. Bad input may only throw InputError; any other exception,
// crash, leak, undefined behaviour or hang is a finding. Each input is read
// twice: as it is, and with its problem hash and payload checksum set to
// match, so that mutated payloads get past the checksum to the checks
// behind it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "src/base/input_error.h"
#include "src/control/gpi/gpi_policy_file.h"
#include "tests/fuzz/gpi_policy_problem.h"

namespace {

// Header offsets of the problem hash and the payload checksum, and the
// header size (gpi_policy_file.h).
constexpr std::size_t kHashOffset = 16;
constexpr std::size_t kChecksumOffset = 24;
constexpr std::size_t kHeaderBytes = 288;

const safetrack::GpiProblem& Problem() {
  static const auto* problem =
      new safetrack::GpiProblem(safetrack::FuzzGpiProblem());
  return *problem;
}

void PutU64(std::uint64_t value, std::size_t offset, std::string* bytes) {
  for (int i = 0; i < 8; ++i) {
    (*bytes)[offset + i] = static_cast<char>((value >> (8 * i)) & 0xff);
  }
}

void Parse(const std::string& bytes) {
  const safetrack::GpiProblem& problem = Problem();
  safetrack::GpiSolution solution;
  try {
    solution = safetrack::ParseGpiPolicy(bytes, "fuzz.policy", problem);
  } catch (const safetrack::InputError&) {
    return;
  }
  // An accepted policy is usable as the controller uses it.
  if (solution.value.size() != problem.state_count() ||
      solution.policy.size() != problem.state_count()) {
    std::abort();
  }
  for (const std::uint16_t u : solution.policy) {
    if (u >= problem.control_count()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  Parse(bytes);
  if (bytes.size() >= kHeaderBytes) {
    PutU64(safetrack::ProblemHash(Problem()), kHashOffset, &bytes);
    PutU64(safetrack::Fnv1a64(bytes.data() + kHeaderBytes,
                              bytes.size() - kHeaderBytes),
           kChecksumOffset, &bytes);
    Parse(bytes);
  }
  return 0;
}
