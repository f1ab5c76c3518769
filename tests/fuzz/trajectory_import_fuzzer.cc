// libFuzzer target for the reader of trajectories from elsewhere
// (ParseTrajectory: CSV, TSV, TUM, JSON Lines), as `safetrack render`
// reads a user's file. The first byte picks the format, the second's low
// bit the degrees option; the rest is the file. Bad input may only throw
// InputError; any other exception, crash, leak, undefined behaviour or
// hang is a finding. What is accepted must be finite where it must, in
// time order, and write as a trajectory.csv that reads back to the same
// record.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "src/base/input_error.h"
#include "src/sim/trajectory_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  if (size < 2) return 0;
  constexpr safetrack::TrajectoryFormat kFormats[] = {
      safetrack::TrajectoryFormat::kCsv, safetrack::TrajectoryFormat::kTsv,
      safetrack::TrajectoryFormat::kTum,
      safetrack::TrajectoryFormat::kJsonLines};
  const safetrack::TrajectoryFormat format = kFormats[data[0] % 4];
  safetrack::TrajectoryImportOptions options;
  options.degrees = (data[1] & 1) != 0;
  const std::string text(reinterpret_cast<const char*>(data) + 2, size - 2);
  safetrack::ImportedTrajectory in;
  try {
    in = safetrack::ParseTrajectory(text, "fuzz", format, options);
  } catch (const safetrack::InputError&) {
    return 0;
  }
  // Not caught from here on.
  const auto& samples = in.record.samples;
  if (samples.empty()) std::abort();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const safetrack::TrajectorySample& s = samples[k];
    if (!std::isfinite(s.pose.x) || !std::isfinite(s.pose.y) ||
        !std::isfinite(s.pose.theta_radians) || !std::isfinite(s.t_seconds) ||
        s.step != static_cast<int>(k) ||
        (k > 0 && s.t_seconds < samples[k - 1].t_seconds)) {
      std::abort();
    }
  }
  const std::string csv = safetrack::FormatTrajectoryCsv(in.record);
  const safetrack::ImportedTrajectory back = safetrack::ParseTrajectory(
      csv, "formatted.csv", safetrack::TrajectoryFormat::kCsv, {});
  if (safetrack::FormatTrajectoryCsv(back.record) != csv) std::abort();
  return 0;
}
