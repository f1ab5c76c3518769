// The GPI policy file: a solved value and policy table, so a solve is done
// once and reused. A public, versioned binary format; all integers and
// doubles are little-endian (doubles IEEE 754 binary64).
//
// Header, format version 1 (288 bytes):
//
//   offset  type      field
//   0       char[8]   magic "STGPIPOL"
//   8       u32       format version (1)
//   12      u32       header size in bytes (288); the payload follows it
//   16      u64       problem hash (ProblemHash: FNV-1a over every number
//                     the solve reads, so also a hash of the scenario)
//   24      u64       payload checksum (FNV-1a 64 of the payload bytes)
//   32      u32       layer kind: 0 phase, 1 reference heading
//   36      u32       layers L
//   40      u32 x 5   x points, y points, heading points, v points, w points
//   60      u32       evaluation sweeps per iteration
//   64      u32       max iterations
//   68      u32       iterations done
//   72      u32       sweeps done
//   76      u32       converged (1) or not (0)
//   80      f64 x 26  dt; gamma; Q (4, row-major); q; R (4, row-major);
//                     collision cost; collision margin; sigma x, y, theta;
//                     threshold; final residual; error extent x, y; error
//                     power; heading power; v limits (2); w limits (2)
//
// Payload: V as f64 then the policy as u16 (the control index
// a * w_points + b of v index a and w index b), each over the states in
// GpiProblem::StateIndex order (layer, x, y, heading fastest). The grid
// nodes follow from the counts and parameters as MakeErrorAxis and
// MakeHeadingAxis define them.
//
// A reader refuses a file whose magic, version, sizes or checksum are wrong
// and one whose problem hash differs from the scenario's, naming what
// differs.
#ifndef SAFETRACK_SRC_CONTROL_GPI_GPI_POLICY_FILE_H_
#define SAFETRACK_SRC_CONTROL_GPI_GPI_POLICY_FILE_H_

#include <array>
#include <cstdint>
#include <string>

#include "src/control/gpi/gpi_grid.h"
#include "src/control/gpi/gpi_problem.h"
#include "src/control/gpi/gpi_solver.h"

namespace safetrack {

inline constexpr std::uint32_t kGpiPolicyFormatVersion = 1;
// The header's doubles (offset 80), in the order listed above.
inline constexpr int kGpiPolicyHeaderDoubles = 26;

// The file's bytes.
std::string FormatGpiPolicy(const GpiProblem& problem,
                            const GpiSolution& solution);
// Parses a file's bytes for `problem`; `source` names the file in errors.
// Throws InputError if the bytes are not a policy file of this version or
// were made for another problem.
GpiSolution ParseGpiPolicy(const std::string& bytes, const std::string& source,
                           const GpiProblem& problem);

void WriteGpiPolicy(const std::string& path, const GpiProblem& problem,
                    const GpiSolution& solution);
GpiSolution ReadGpiPolicy(const std::string& path, const GpiProblem& problem);

// Everything a policy file holds, read without a problem to check it
// against, for tools that show a file on its own (`safetrack surface`).
// The one reader of the format: ParseGpiPolicy is this plus the check that
// the file was solved for the problem.
struct GpiPolicyContents {
  std::uint64_t problem_hash = 0;
  std::uint32_t layer_kind = 0;  // 0 phase, 1 reference heading
  std::uint32_t layers = 0;
  std::array<std::uint32_t, 5> counts{};  // x, y, heading, v, w points
  std::array<double, kGpiPolicyHeaderDoubles> parameters{};
  GpiSolution solution;
  // The grid's axes, as the counts and parameters define them.
  GridAxis x_axis;
  GridAxis y_axis;
  GridAxis heading_axis;
};
// Throws InputError (naming `source`) if the bytes are not a whole,
// undamaged policy file of this version.
GpiPolicyContents ParseGpiPolicyContents(const std::string& bytes,
                                         const std::string& source);
GpiPolicyContents ReadGpiPolicyContents(const std::string& path);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_GPI_GPI_POLICY_FILE_H_
