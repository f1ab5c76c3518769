// libFuzzer target for the GPI policy-file reader: ParseGpiPolicyContents,
// as `safetrack surface` reads a file, and ParseGpiPolicy for a small fixed
// problem (gpi_policy_problem.h), as `safetrack run --policy` reads one. Bad
// input may only throw InputError; any other exception, crash, leak, undefined
// behaviour or hang is a finding. Each input is read twice: as it is, and with
// its problem hash and payload checksum set to match, so that mutated payloads
// get past the checksum to the checks behind it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "src/base/hash.h"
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

// As `safetrack surface` reads a file on its own: whatever is accepted
// holds a table the size of its grid, with control indices in range.
void ParseContents(const std::string& bytes) {
  safetrack::GpiPolicyContents contents;
  try {
    contents = safetrack::ParseGpiPolicyContents(bytes, "fuzz.policy");
  } catch (const safetrack::InputError&) {
    return;
  }
  const std::uint64_t states = std::uint64_t{contents.layers} *
                               contents.counts[0] * contents.counts[1] *
                               contents.counts[2];
  if (contents.solution.value.size() != states ||
      contents.solution.policy.size() != states ||
      contents.x_axis.size() != static_cast<int>(contents.counts[0]) ||
      contents.heading_axis.size() != static_cast<int>(contents.counts[2])) {
    std::abort();
  }
  for (const std::uint16_t u : contents.solution.policy) {
    if (u >= std::uint64_t{contents.counts[3]} * contents.counts[4]) {
      std::abort();
    }
  }
}

void Parse(const std::string& bytes) {
  ParseContents(bytes);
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
