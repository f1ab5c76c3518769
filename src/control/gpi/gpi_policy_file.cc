#include "src/control/gpi/gpi_policy_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "src/base/files.h"
#include "src/base/hash.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

constexpr char kMagic[8] = {'S', 'T', 'G', 'P', 'I', 'P', 'O', 'L'};
constexpr std::size_t kHeaderBytes = 288;

class Writer {
 public:
  void U16(std::uint16_t v) { Bytes(v, 2); }
  void U32(std::uint32_t v) { Bytes(v, 4); }
  void U64(std::uint64_t v) { Bytes(v, 8); }
  void F64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    U64(bits);
  }
  std::string& bytes() { return bytes_; }

 private:
  void Bytes(std::uint64_t v, int count) {
    for (int i = 0; i < count; ++i) {
      bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
    }
  }
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::size_t offset)
      : bytes_(bytes), offset_(offset) {}
  std::uint16_t U16() { return static_cast<std::uint16_t>(Bytes(2)); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Bytes(4)); }
  std::uint64_t U64() { return Bytes(8); }
  double F64() {
    const std::uint64_t bits = U64();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

 private:
  std::uint64_t Bytes(int count) {
    std::uint64_t v = 0;
    for (int i = 0; i < count; ++i) {
      v |= static_cast<std::uint64_t>(
               static_cast<unsigned char>(bytes_[offset_ + i]))
           << (8 * i);
    }
    offset_ += count;
    return v;
  }
  const std::string& bytes_;
  std::size_t offset_;
};

// The 26 header doubles of a problem, in file order.
std::vector<double> HeaderDoubles(const GpiProblem& p, double residual) {
  const GpiOptions& o = p.options;
  return {p.dt_seconds,
          p.gamma,
          p.Q(0, 0),
          p.Q(0, 1),
          p.Q(1, 0),
          p.Q(1, 1),
          p.q,
          p.R(0, 0),
          p.R(0, 1),
          p.R(1, 0),
          p.R(1, 1),
          p.collision_cost,
          p.collision_margin_m,
          p.sigma[0],
          p.sigma[1],
          p.sigma[2],
          p.threshold,
          residual,
          o.error_extent_m[0],
          o.error_extent_m[1],
          o.error_power,
          o.heading_power,
          p.v_values.front(),
          p.v_values.back(),
          p.w_values.front(),
          p.w_values.back()};
}

std::string Hex(std::uint64_t value) {
  char text[19];
  std::snprintf(text, sizeof text, "%016llx",
                static_cast<unsigned long long>(value));
  return text;
}

std::string Describe(std::uint32_t kind, std::uint32_t layers,
                     const std::uint32_t counts[5], double gamma,
                     const double sigma[3]) {
  char text[200];
  std::snprintf(text, sizeof text,
                "%u %s layers, %u x %u x %u grid, %u x %u controls, gamma "
                "%.6g, sigma (%.6g, %.6g, %.6g)",
                layers, kind == 0 ? "phase" : "heading", counts[0], counts[1],
                counts[2], counts[3], counts[4], gamma, sigma[0], sigma[1],
                sigma[2]);
  return text;
}

}  // namespace

std::string FormatGpiPolicy(const GpiProblem& problem,
                            const GpiSolution& solution) {
  Writer payload;
  payload.bytes().reserve(solution.value.size() * 10);
  for (double v : solution.value) payload.F64(v);
  for (std::uint16_t u : solution.policy) payload.U16(u);

  Writer out;
  out.bytes().append(kMagic, sizeof kMagic);
  out.U32(kGpiPolicyFormatVersion);
  out.U32(kHeaderBytes);
  out.U64(ProblemHash(problem));
  out.U64(Fnv1a64(payload.bytes().data(), payload.bytes().size()));
  out.U32(problem.kind == GpiLayerKind::kPhase ? 0 : 1);
  out.U32(problem.layer_count());
  out.U32(problem.x_axis.size());
  out.U32(problem.y_axis.size());
  out.U32(problem.heading_axis.size());
  out.U32(static_cast<std::uint32_t>(problem.v_values.size()));
  out.U32(static_cast<std::uint32_t>(problem.w_values.size()));
  out.U32(problem.evaluation_sweeps);
  out.U32(problem.max_iterations);
  out.U32(solution.iterations);
  out.U32(solution.sweeps);
  out.U32(solution.converged ? 1 : 0);
  for (double v : HeaderDoubles(problem, solution.residual)) out.F64(v);
  out.bytes() += payload.bytes();
  return std::move(out.bytes());
}

GpiPolicyContents ParseGpiPolicyContents(const std::string& bytes,
                                         const std::string& source) {
  auto fail = [&](const std::string& what) {
    throw InputError(source + ": " + what);
  };
  if (bytes.size() < 16 || std::memcmp(bytes.data(), kMagic, 8) != 0) {
    fail(
        "not a safetrack GPI policy file (it does not start with "
        "\"STGPIPOL\")");
  }
  Reader header(bytes, 8);
  const std::uint32_t version = header.U32();
  if (version != kGpiPolicyFormatVersion) {
    fail("policy file format version " + std::to_string(version) +
         ", but this safetrack reads version " +
         std::to_string(kGpiPolicyFormatVersion) +
         "; solve it again with "
         "'safetrack gpi'");
  }
  const std::uint32_t header_bytes = header.U32();
  if (header_bytes != kHeaderBytes || bytes.size() < kHeaderBytes) {
    fail("truncated or damaged policy file header");
  }
  GpiPolicyContents contents;
  contents.problem_hash = header.U64();
  const std::uint64_t checksum = header.U64();
  contents.layer_kind = header.U32();
  contents.layers = header.U32();
  for (std::uint32_t& count : contents.counts) count = header.U32();
  header.U32();  // evaluation sweeps
  header.U32();  // max iterations
  GpiSolution& solution = contents.solution;
  solution.iterations = static_cast<int>(header.U32());
  solution.sweeps = static_cast<int>(header.U32());
  solution.converged = header.U32() == 1;
  for (double& v : contents.parameters) v = header.F64();
  solution.residual = contents.parameters[17];

  // states = layers x nx x ny x nh, 10 bytes each; computed so that a
  // hostile header cannot overflow it.
  const std::size_t room = (bytes.size() - kHeaderBytes) / 10;
  std::size_t states = 1;
  for (std::uint32_t factor : {contents.layers, contents.counts[0],
                               contents.counts[1], contents.counts[2]}) {
    if (factor == 0 || states > room / factor) {
      states = 0;
      break;
    }
    states *= factor;
  }
  if (states == 0 || bytes.size() != kHeaderBytes + states * 10) {
    fail("the payload (" + std::to_string(bytes.size() - kHeaderBytes) +
         " bytes) does not hold the grid the header gives (truncated or "
         "damaged)");
  }
  if (Fnv1a64(bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes) !=
      checksum) {
    fail("the payload checksum does not match (damaged file)");
  }
  try {
    const double* p = contents.parameters.data();
    contents.x_axis =
        MakeErrorAxis(p[18], static_cast<int>(contents.counts[0]), p[20]);
    contents.y_axis =
        MakeErrorAxis(p[19], static_cast<int>(contents.counts[1]), p[20]);
    contents.heading_axis =
        MakeHeadingAxis(static_cast<int>(contents.counts[2]), p[21]);
  } catch (const std::invalid_argument& error) {
    fail(std::string("its grid's extents or powers make no axis (damaged "
                     "file): ") +
         error.what());
  }
  Reader payload(bytes, kHeaderBytes);
  solution.value.resize(states);
  solution.policy.resize(states);
  for (double& v : solution.value) v = payload.F64();
  const std::uint64_t controls =
      std::uint64_t{contents.counts[3]} * contents.counts[4];
  for (std::uint16_t& u : solution.policy) {
    u = payload.U16();
    if (u >= controls) fail("a control index is out of range (damaged file)");
  }
  return contents;
}

GpiSolution ParseGpiPolicy(const std::string& bytes, const std::string& source,
                           const GpiProblem& problem) {
  GpiPolicyContents contents = ParseGpiPolicyContents(bytes, source);
  const std::uint64_t expected_hash = ProblemHash(problem);
  const std::uint32_t expected_counts[5] = {
      static_cast<std::uint32_t>(problem.x_axis.size()),
      static_cast<std::uint32_t>(problem.y_axis.size()),
      static_cast<std::uint32_t>(problem.heading_axis.size()),
      static_cast<std::uint32_t>(problem.v_values.size()),
      static_cast<std::uint32_t>(problem.w_values.size())};
  if (contents.problem_hash != expected_hash) {
    const double* p = contents.parameters.data();
    const double file_sigma[3] = {p[13], p[14], p[15]};
    throw InputError(
        source +
        ": this policy file was solved for another scenario (problem hash " +
        Hex(contents.problem_hash) + ", this scenario's is " +
        Hex(expected_hash) + ").\n  file:     " +
        Describe(contents.layer_kind, contents.layers, contents.counts.data(),
                 p[1], file_sigma) +
        "\n  scenario: " +
        Describe(problem.kind == GpiLayerKind::kPhase ? 0 : 1,
                 problem.layer_count(), expected_counts, problem.gamma,
                 problem.sigma.data()) +
        "\nSolve it again with 'safetrack gpi' (with the same --scenario "
        "and --set), or run without --policy to solve and cache it.");
  }
  // The hash is the problem's, but the header's grid is not checksummed:
  // a file whose grid differs from the problem it claims is damaged.
  if (contents.layers != static_cast<std::uint32_t>(problem.layer_count()) ||
      !std::equal(contents.counts.begin(), contents.counts.end(),
                  expected_counts)) {
    throw InputError(source +
                     ": the header's grid does not match the problem its "
                     "hash names (damaged file)");
  }
  return std::move(contents.solution);
}

void WriteGpiPolicy(const std::string& path, const GpiProblem& problem,
                    const GpiSolution& solution) {
  WriteFileAtomically(path, FormatGpiPolicy(problem, solution));
}

namespace {

// The size of the file whose header is `header` (kHeaderBytes of it):
// the header and 10 bytes per state of the grid it declares; 0 when the
// grid's size overflows.
std::uint64_t DeclaredFileBytes(const std::string& header) {
  Reader reader(header, 36);  // magic, version, sizes, hash, checksum, kind
  std::uint64_t states = 1;
  for (int i = 0; i < 4; ++i) {  // layers, then the three axes' counts
    const std::uint64_t factor = reader.U32();
    if (factor == 0 || states > (std::uint64_t{1} << 56) / factor) return 0;
    states *= factor;
  }
  return kHeaderBytes + states * 10;
}

// The whole file in one copy (policy files run to tens of MB), read only
// once its header has said what it is and how large it must be: a file
// that is not a policy file, or not the size its grid gives, is refused
// without reading the rest (an 8 GiB file took two minutes to refuse).
std::string ReadPolicyBytes(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path + ": is a folder, expected a policy file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path +
                     ": cannot open for reading: " + std::strerror(errno));
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0) throw InputError(path + ": cannot tell its size");
  const auto file_bytes = static_cast<std::uint64_t>(size);
  std::string bytes(static_cast<std::size_t>(
                        std::min<std::uint64_t>(file_bytes, kHeaderBytes)),
                    '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) {
    throw InputError(path + ": read failed");
  }
  const bool magic =
      bytes.size() >= 8 && std::memcmp(bytes.data(), kMagic, 8) == 0;
  if (!magic || bytes.size() < kHeaderBytes ||
      Reader(bytes, 8).U32() != kGpiPolicyFormatVersion) {
    return bytes;  // the parser says what is wrong with it
  }
  const std::uint64_t declared = DeclaredFileBytes(bytes);
  if (declared != file_bytes) {
    throw InputError(path + ": the file (" + std::to_string(file_bytes) +
                     " bytes) is not the size the grid of its header gives (" +
                     std::to_string(declared) +
                     " bytes): truncated or damaged");
  }
  bytes.resize(static_cast<std::size_t>(file_bytes));
  if (!in.read(bytes.data() + kHeaderBytes,
               static_cast<std::streamsize>(file_bytes - kHeaderBytes))) {
    throw InputError(path + ": read failed");
  }
  return bytes;
}

}  // namespace

GpiSolution ReadGpiPolicy(const std::string& path, const GpiProblem& problem) {
  return ParseGpiPolicy(ReadPolicyBytes(path), path, problem);
}

GpiPolicyContents ReadGpiPolicyContents(const std::string& path) {
  return ParseGpiPolicyContents(ReadPolicyBytes(path), path);
}

}  // namespace safetrack
