// The tolerance policy of snapshot checks (`safetrack snapshot`): how far a
// fresh run may drift from its golden copy and still match. Numbers in
// trajectory CSVs are compared per column and in metrics JSON per key, each
// with an absolute and a relative tolerance,
//
//   |golden - new| <= abs + rel * max(|golden|, |new|),
//
// and columns or keys matching an ignore pattern (`*` matches any run of
// characters) are not compared at all; timing data is ignored by default.
// Images match when at most `max_differing_fraction` of their pixels differ
// by more than `pixel_threshold` in some channel.
//
// A project keeps its policy next to its goldens in `snapshot.toml`:
//
//   [trajectory]                 # the defaults:
//   abs = 5e-4                   # SI units (m, rad, s, m/s, rad/s)
//   rel = 1e-6
//   ignore = ["solve_us"]
//   allow_extra_columns = false  # true: columns only in one file are
//                                # reported, the common ones compared
//   [trajectory.columns.w]       # any column; unset keys come from above
//   abs = 2e-3
//   [metrics]
//   abs = 1e-4
//   rel = 1e-4
//   ignore = ["solve_us_*", "wall_s"]
//   [metrics.keys.collisions]
//   abs = 2
//   [image]
//   pixel_threshold = 48         # per channel, 0 ... 255
//   max_differing_fraction = 3e-4
//   [files]
//   ignore = ["run.json", "figures/solve_time.*"]   # paths in the folder
//
// Why these defaults (measured, docs/snapshots.md): the CEC
// controller stops its solve at a tolerance, so a last-bit difference in
// one state (another compiler, another CPU's libm) moves a 40-step CEC run
// by up to 2.2e-4 in w and 1.1e-4 in theta, and its metrics by up to 2e-5
// relative; a 1 mm move is twice the trajectory tolerance. A quarter-pixel
// shift of a whole frame changes no pixel by more than 48, while moving the
// robot by 2 cm changes at least 0.04 % of a 240 or 800 px frame.
//
// The same keys can be set on the command line (`--set image.pixel_threshold=
// 40`), after the file.
#ifndef SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_OPTIONS_H_
#define SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_OPTIONS_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace safetrack {

struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
  // Whether `fresh` is within tolerance of `golden`; NaNs match NaNs and
  // infinities match infinities of the same sign.
  bool Allows(double golden, double fresh) const;
  // abs + rel * max(|golden|, |fresh|).
  double Bound(double golden, double fresh) const;
};

// Timing data: never written into goldens, ignored by default (files by
// their path in the run folder, '/'-separated).
inline constexpr std::string_view kTimingColumns[] = {"solve_us"};
inline constexpr std::string_view kTimingMetrics[] = {"solve_us_*", "wall_s"};
inline constexpr std::string_view kTimingFiles[] = {"figures/solve_time.*"};
// The run manifest (run.json) holds the command line and the hashes of the
// run's files, timing-dependent ones among them: it says how a run was made
// and whether its files are intact (`safetrack verify`), not what the run
// did, so it is not compared by default.
inline constexpr std::string_view kManifestFile = "run.json";

struct ImageTolerance {
  int pixel_threshold = 48;  // a pixel differs when a channel moves more
  double max_differing_fraction = 3e-4;
};

struct SnapshotOptions {
  Tolerance trajectory{5e-4, 1e-6};
  // Per-column and per-key overrides; a negative field follows the
  // section's default (`trajectory`, `metrics`).
  std::map<std::string, Tolerance> columns;
  std::vector<std::string> ignored_columns{std::string(kTimingColumns[0])};
  // Columns are matched by name, in any order. A column only in the golden
  // or only in the new file makes them incomparable unless this is set;
  // then it is reported and the common columns are compared.
  bool allow_extra_columns = false;
  Tolerance metrics{1e-4, 1e-4};
  std::map<std::string, Tolerance> metric_keys;
  std::vector<std::string> ignored_metrics{std::string(kTimingMetrics[0]),
                                           std::string(kTimingMetrics[1])};
  // Files of the folder neither compared nor stored in goldens.
  std::vector<std::string> ignored_files{std::string(kManifestFile),
                                         std::string(kTimingFiles[0])};
  ImageTolerance image;

  Tolerance ColumnTolerance(const std::string& column) const;
  Tolerance MetricTolerance(const std::string& key) const;
  bool IgnoresColumn(const std::string& column) const;
  bool IgnoresMetric(const std::string& key) const;
  bool IgnoresFile(const std::string& relative_path) const;
  // Whether timing data is left out (the default): timing columns emptied
  // and timing metrics nulled in goldens, timing files not stored.
  bool StripsTiming() const;
  // Compares and stores timing data too (`--include-timing`): takes the
  // timing patterns out of the three ignore lists.
  void IncludeTiming();
};

// Whether `name` matches `pattern`, where `*` matches any run of characters.
bool MatchesPattern(std::string_view pattern, std::string_view name);
bool MatchesAny(const std::vector<std::string>& patterns,
                std::string_view name);
bool IsTimingColumn(std::string_view column);
bool IsTimingMetric(std::string_view key);

// Applies the keys of a snapshot.toml document; `source` names it in
// errors. Throws InputError on unknown keys (suggesting the closest) and
// bad values.
void ApplySnapshotToml(const std::string& text, const std::string& source,
                       SnapshotOptions* options);
// The defaults with the golden folder's snapshot.toml applied, if it has
// one; `golden` is that folder, or a golden file in it.
SnapshotOptions LoadSnapshotOptions(const std::string& golden);
// Applies one `--set key=value` (a snapshot.toml key, dotted; the value is
// TOML, or a bare word taken as a string).
void ApplySnapshotOverride(const std::string& assignment,
                           SnapshotOptions* options);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_OPTIONS_H_
