// Snapshot checks of whole run folders: pairs every compared file of a
// golden folder with the same file of a run folder (or one file with one
// file), compares each by its kind (trajectory CSVs column by column,
// metrics JSON key by key, PNG and GIF images pixel by pixel), and on a
// mismatch writes the figures a reviewer needs into a diff folder. Also
// `snapshot update`, which makes a golden folder hold a run's compared files
// with their timing data removed, replacing the folder in one step.
#ifndef SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_CHECK_H_
#define SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_CHECK_H_

#include <optional>
#include <string>
#include <vector>

#include "src/snapshot/snapshot_images.h"
#include "src/snapshot/snapshot_options.h"

namespace safetrack {

enum class SnapshotKind { kTrajectory, kMetrics, kImage, kAnimation };
enum class SnapshotStatus { kMatch, kDiffer, kError };

std::string_view ToString(SnapshotKind kind);
// By extension: .csv, .json, .png, .gif; nullopt for anything else
// (snapshot.toml, scenario.toml, ...), which is not compared.
std::optional<SnapshotKind> SnapshotKindOf(const std::string& path);

// A figure of a mismatch, kept for the review page.
struct SnapshotFigure {
  std::string role;  // "golden", "new", "diff" (an image's worst frame) or
                     // "overlay" (a trajectory's paths)
  std::string png;   // the PNG file's bytes
};

struct SnapshotFileResult {
  std::string name;  // relative to the golden folder
  SnapshotKind kind = SnapshotKind::kTrajectory;
  SnapshotStatus status = SnapshotStatus::kMatch;
  std::string summary;               // one line
  std::vector<std::string> details;  // the report's lines about the file
  // The largest differences as a table (a header row, then one row per
  // column or key that moved) when the details hold one; empty otherwise.
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> written;  // diff files
  // The worst GIF frame (-1 for other kinds).
  int worst_frame = -1;
  std::vector<SnapshotFigure> figures;  // with keep_figures, on a mismatch
  double seconds = 0.0;
};

struct SnapshotCheckOptions {
  SnapshotOptions tolerances;
  // Where the figures of a mismatch go; "" for `RUN.snapshot-diff` beside
  // the run folder or file.
  std::string diff_folder;
  bool write_diffs = true;
  // Keep each mismatch's figures in its result (for the review page).
  bool keep_figures = false;
};

struct SnapshotCheckResult {
  std::string golden;
  std::string fresh;
  std::string diff_folder;  // set when something was written there
  // Set when a match removed what an earlier mismatch had left there.
  std::string removed_diff_folder;
  std::vector<SnapshotFileResult> files;
  std::vector<std::string> not_in_golden;  // compared kinds only in the run
  SnapshotStatus status() const;
  int count(SnapshotStatus status) const;
};

// Images are compared and figures drawn through `images` (the renderer's
// SnapshotImageFiles). After a match (with write_diffs on), the diff
// figures and report.txt an earlier mismatch left in the diff folder are
// removed, and the folder once empty: a stale folder would say the run
// still differs. Other files there stay. Throws InputError only when nothing
// can be compared at all (a missing or empty golden folder, a folder compared
// with a file); problems with single files are results with status kError.
SnapshotCheckResult CheckSnapshot(const std::string& golden,
                                  const std::string& fresh,
                                  const SnapshotCheckOptions& options,
                                  const SnapshotImages& images);

// The files (relative names) of `folder` that snapshots compare, sorted;
// the diff folder, hidden files and the files `options` ignores (the run
// manifest and timing figures by default) are skipped.
std::vector<std::string> SnapshotFiles(const std::string& folder,
                                       const SnapshotOptions& options);

// Makes `golden` hold exactly the compared files of `fresh` (timing data
// removed unless `options` includes it) and its scenario.toml (for
// `snapshot replay`; not compared), keeping its other files (snapshot.toml,
// notes). For folders the new golden folder is built beside
// the old one and swapped in with one rename; for a single file the file is
// written atomically. Returns the names written.
std::vector<std::string> UpdateSnapshot(const std::string& golden,
                                        const std::string& fresh,
                                        const SnapshotOptions& options);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_CHECK_H_
