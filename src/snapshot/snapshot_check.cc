#include "src/snapshot/snapshot_check.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "src/base/files.h"
#include "src/base/folder_lock.h"
#include "src/base/input_error.h"
#include "src/base/number_format.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/trajectory.h"
#include "src/snapshot/snapshot_compare.h"
#include "src/snapshot/snapshot_images.h"

namespace safetrack {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kDiffSuffix = ".snapshot-diff";

std::string Short(double value) { return FormatSignificant(value, 3); }

std::string Percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f%%", 100.0 * fraction);
  return text;
}

// The text and at least one space, to `width` characters (counting UTF-8
// code points).
std::string Pad(std::string text, std::size_t width) {
  std::size_t length = 0;
  for (const char c : text)
    length += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  text.append(length < width ? width - length : 1, ' ');
  return text;
}

std::string WithoutTrailingSlash(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

// The world a run was simulated in, from the scenario.toml beside its
// trajectory (the new run's first); none when neither folder has one.
std::optional<World> WorldNear(const fs::path& fresh_csv,
                               const fs::path& golden_csv) {
  for (const fs::path& csv : {fresh_csv, golden_csv}) {
    const fs::path scenario = csv.parent_path() / "scenario.toml";
    if (!fs::is_regular_file(scenario)) continue;
    try {
      return LoadScenario(scenario.string()).world;
    } catch (const InputError&) {
      continue;
    }
  }
  return std::nullopt;
}

// Where a mismatch's figures go: files under a prefix (none when it is
// empty) and, for the review page, the result itself.
struct FigureTargets {
  std::string diff_prefix;
  bool keep = false;
  bool wanted() const { return keep || !diff_prefix.empty(); }
};

// Writes `png` as diff_prefix + suffix when there are both, and keeps it
// in the result under `role` when asked (an empty role: only written, an
// empty suffix: only kept).
void AddFigure(const FigureTargets& targets, const std::string& suffix,
               const std::string& role, const std::string& png,
               SnapshotFileResult* out) {
  if (!targets.diff_prefix.empty() && !suffix.empty()) {
    const std::string path = targets.diff_prefix + suffix;
    WriteFileAtomically(path, png);
    out->written.push_back(path);
  }
  if (targets.keep && !role.empty()) out->figures.push_back({role, png});
}

void CompareTrajectory(const fs::path& golden, const fs::path& fresh,
                       const SnapshotOptions& options,
                       const FigureTargets& targets,
                       const SnapshotImages& images, SnapshotFileResult* out) {
  const std::string golden_text = ReadFile(golden.string());
  const std::string fresh_text = ReadFile(fresh.string());
  const TrajectoryComparison c = CompareTrajectoryCsv(
      golden_text, golden.string(), fresh_text, fresh.string(), options);
  std::string largest_column;
  double largest = 0.0;
  for (const ColumnDeviation& d : c.columns) {
    if (!d.ignored && d.largest > largest) {
      largest = d.largest;
      largest_column = d.column;
    }
  }
  const bool extra = !c.only_in_golden.empty() || !c.only_in_fresh.empty();
  const std::string shape = std::to_string(c.golden_rows) + " rows, " +
                            std::to_string(c.columns.size()) +
                            (extra ? " common columns" : " columns");
  // Columns only one file has (allowed by the options): said in both
  // verdicts, never compared; the summary names the first few.
  std::string extra_note;
  const auto list_extra = [&c, out, &extra_note] {
    for (const auto& [names, side] :
         {std::pair{&c.only_in_golden, "only in golden:"},
          std::pair{&c.only_in_fresh, "only in new:"}}) {
      if (names->empty()) continue;
      std::string line = side, brief = side;
      for (std::size_t i = 0; i < names->size(); ++i) {
        line += " " + (*names)[i];
        if (i < 3) brief += " " + (*names)[i];
      }
      if (names->size() > 3) {
        brief += " and " + std::to_string(names->size() - 3) + " more";
      }
      out->details.push_back(line + " (not compared)");
      extra_note += "; " + brief;
    }
  };
  if (c.matches()) {
    out->status = SnapshotStatus::kMatch;
    out->summary = shape + " within tolerance" +
                   (largest_column.empty() ? std::string(" (identical)")
                                           : " (largest |Δ| " + Short(largest) +
                                                 " in " + largest_column + ")");
    list_extra();
    out->summary += extra_note;
    return;
  }
  out->status = SnapshotStatus::kDiffer;
  if (c.golden_rows != c.fresh_rows) {
    out->details.push_back("golden has " + std::to_string(c.golden_rows) +
                           " rows, new has " + std::to_string(c.fresh_rows));
  }
  out->summary = "first divergence at step " +
                 std::to_string(c.first_diverging_step) + " in " +
                 c.first_diverging_column;
  out->details.push_back(Pad("column", 14) + Pad("largest |Δ|", 13) +
                         Pad("at step", 9) + Pad("golden → new", 44) +
                         "allowed there   rows out");
  out->table.push_back({"column", "largest |Δ|", "at step", "golden", "new",
                        "allowed there", "rows out", "first out at step"});
  std::vector<std::string> ignored;
  for (const ColumnDeviation& d : c.columns) {
    if (d.ignored) {
      ignored.push_back(d.column);
      continue;
    }
    if (d.largest_step < 0) continue;
    double golden_value = NAN, fresh_value = NAN;
    std::sscanf(d.golden_cell.c_str(), "%lf", &golden_value);
    std::sscanf(d.fresh_cell.c_str(), "%lf", &fresh_value);
    const bool numeric = !std::isnan(d.largest);
    const std::string cells =
        (d.golden_cell.empty() ? "(empty)" : d.golden_cell) + " → " +
        (d.fresh_cell.empty() ? "(empty)" : d.fresh_cell);
    out->details.push_back(
        Pad(d.column, 14) + Pad(numeric ? Short(d.largest) : "text", 13) +
        Pad(std::to_string(d.largest_step), 9) + Pad(cells, 44) +
        Pad(numeric ? Short(d.tolerance.Bound(golden_value, fresh_value))
                    : "equal",
            16) +
        std::to_string(d.exceeding_rows) +
        (d.exceeding_rows > 0
             ? " (first at step " + std::to_string(d.first_exceeding_step) + ")"
             : ""));
    out->table.push_back(
        {d.column, numeric ? Short(d.largest) : "text",
         std::to_string(d.largest_step), d.golden_cell, d.fresh_cell,
         numeric ? Short(d.tolerance.Bound(golden_value, fresh_value))
                 : "equal",
         std::to_string(d.exceeding_rows),
         d.exceeding_rows > 0 ? std::to_string(d.first_exceeding_step) : ""});
  }
  if (!ignored.empty()) {
    std::string line = "not compared:";
    for (const std::string& column : ignored) line += " " + column;
    out->details.push_back(line);
  }
  list_extra();
  if (!targets.wanted()) return;
  try {
    const TrajectoryRecord a = ParseTrajectoryCsv(golden_text, golden.string());
    const TrajectoryRecord b = ParseTrajectoryCsv(fresh_text, fresh.string());
    const std::optional<World> world = WorldNear(fresh, golden);
    AddFigure(targets, ".overlay.png", "overlay",
              images.TrajectoryOverlayPng(a, b, world ? &*world : nullptr,
                                          c.first_diverging_step),
              out);
  } catch (const InputError&) {
    // Not a trajectory record (another CSV): no overlay figure.
  }
}

void CompareMetrics(const fs::path& golden, const fs::path& fresh,
                    const SnapshotOptions& options, SnapshotFileResult* out) {
  const MetricsComparison c =
      CompareMetricsJson(ReadFile(golden.string()), golden.string(),
                         ReadFile(fresh.string()), fresh.string(), options);
  int exceeding = 0;
  for (const MetricChange& change : c.changes) exceeding += change.exceeds;
  const std::string counts = std::to_string(c.compared_keys) + " keys (" +
                             std::to_string(c.ignored_keys) + " not compared)";
  out->status =
      exceeding > 0 ? SnapshotStatus::kDiffer : SnapshotStatus::kMatch;
  out->summary =
      exceeding > 0
          ? std::to_string(exceeding) + " of " + counts + " moved"
          : counts + " within tolerance" +
                (c.changes.empty() ? std::string(" (identical)")
                                   : " (" + std::to_string(c.changes.size()) +
                                         " moved slightly)");
  if (exceeding == 0) return;
  out->table.push_back({"key", "golden", "new", "|Δ|", "allowed", "unit"});
  for (const MetricChange& change : c.changes) {
    const std::string unit = MetricUnit(change.key);
    std::string line =
        Pad(change.key, 24) + Pad(change.golden + " → " + change.fresh +
                                      (unit.empty() ? "" : " " + unit),
                                  48);
    const bool numeric = !std::isnan(change.difference);
    std::string allowed = "equal";
    if (numeric) {
      double a = 0.0, b = 0.0;
      std::sscanf(change.golden.c_str(), "%lf", &a);
      std::sscanf(change.fresh.c_str(), "%lf", &b);
      allowed = Short(change.tolerance.Bound(a, b));
      line += "|Δ| " + Short(change.difference) +
              (change.exceeds ? " > " : " <= ") + allowed;
    }
    if (!change.exceeds) line += "  (within tolerance)";
    out->details.push_back(line);
    out->table.push_back({change.key, change.golden, change.fresh,
                          numeric ? Short(change.difference) : "", allowed,
                          unit});
  }
}

void CompareImage(const fs::path& golden, const fs::path& fresh,
                  const ImageTolerance& tolerance, const FigureTargets& targets,
                  const SnapshotImages& images, SnapshotFileResult* out) {
  const ImageFileComparison c = images.CompareImageFiles(
      golden.string(), fresh.string(), tolerance, targets.wanted());
  out->status = c.matches ? SnapshotStatus::kMatch : SnapshotStatus::kDiffer;
  const bool animated = out->kind == SnapshotKind::kAnimation;
  if (!c.diff_png.empty()) {
    if (animated) out->worst_frame = c.worst_frame;
    AddFigure(targets, "", "golden", c.golden_png, out);
    AddFigure(targets, "", "new", c.fresh_png, out);
    AddFigure(targets, ".diff.png", "diff", c.diff_png, out);
    AddFigure(targets, ".side_by_side.png", "", c.side_by_side_png, out);
  }
  if (c.width != c.fresh_width || c.height != c.fresh_height) {
    out->summary = "size " + std::to_string(c.width) + "x" +
                   std::to_string(c.height) + " → " +
                   std::to_string(c.fresh_width) + "x" +
                   std::to_string(c.fresh_height);
    return;
  }
  if (c.golden_frames != c.fresh_frames) {
    out->summary = std::to_string(c.golden_frames) + " frames → " +
                   std::to_string(c.fresh_frames);
    return;
  }
  std::string where = animated
                          ? "frame " + std::to_string(c.worst_frame) + " of " +
                                std::to_string(c.golden_frames) + ": "
                          : "";
  if (c.largest_difference == 0) {
    out->summary =
        animated ? "identical (" + std::to_string(c.golden_frames) + " frames)"
                 : "identical";
    return;
  }
  out->summary = where + Percent(c.worst_fraction) +
                 " of pixels differ by more than " +
                 std::to_string(tolerance.pixel_threshold) + " (allowed " +
                 Percent(tolerance.max_differing_fraction) + ")";
  out->details.push_back(
      "largest channel difference " + std::to_string(c.largest_difference) +
      (c.largest_difference > 0
           ? " at (" + std::to_string(c.largest_x) + ", " +
                 std::to_string(c.largest_y) + ")" +
                 (animated ? " in frame " + std::to_string(c.largest_frame)
                           : "")
           : ""));
}

SnapshotFileResult CompareOne(const fs::path& golden, const fs::path& fresh,
                              const std::string& name,
                              const SnapshotCheckOptions& options,
                              const SnapshotImages& images,
                              const fs::path& diff_folder) {
  SnapshotFileResult result;
  result.name = name;
  result.kind = *SnapshotKindOf(name);
  const auto start = std::chrono::steady_clock::now();
  FigureTargets targets;
  targets.diff_prefix =
      options.write_diffs ? (diff_folder / name).string() : "";
  targets.keep = options.keep_figures;
  try {
    if (!fs::is_regular_file(fresh)) {
      throw InputError("missing file: " + fresh.string() + " (the golden has " +
                       golden.string() + ")");
    }
    switch (result.kind) {
      case SnapshotKind::kTrajectory:
        CompareTrajectory(golden, fresh, options.tolerances, targets, images,
                          &result);
        break;
      case SnapshotKind::kMetrics:
        CompareMetrics(golden, fresh, options.tolerances, &result);
        break;
      case SnapshotKind::kImage:
      case SnapshotKind::kAnimation:
        CompareImage(golden, fresh, options.tolerances.image, targets, images,
                     &result);
        break;
    }
  } catch (const InputError& error) {
    result.status = SnapshotStatus::kError;
    result.summary = error.what();
    result.details.clear();
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return result;
}

// Whether `name` is a file a mismatch writes into the diff folder.
bool IsDiffOutput(const std::string& name) {
  auto ends_with = [&](std::string_view suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) ==
               0;
  };
  return name == "report.txt" || ends_with(".diff.png") ||
         ends_with(".side_by_side.png") || ends_with(".overlay.png");
}

// Removes the diff outputs under `folder`, then the folders left empty;
// true when something was removed.
bool RemoveStaleDiffs(const fs::path& folder) {
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(folder, error))) return false;
  bool removed = false;
  std::vector<fs::path> folders;
  for (auto it = fs::recursive_directory_iterator(folder, error);
       !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    if (it->is_symlink()) continue;
    if (it->is_directory()) {
      folders.push_back(it->path());
    } else if (it->is_regular_file() &&
               IsDiffOutput(it->path().filename().string())) {
      removed |= fs::remove(it->path(), error);
    }
  }
  if (!removed) return false;
  // Deepest first; fs::remove leaves a folder that is not empty.
  for (auto p = folders.rbegin(); p != folders.rend(); ++p) {
    if (fs::is_empty(*p, error)) fs::remove(*p, error);
  }
  if (fs::is_empty(folder, error)) fs::remove(folder, error);
  return true;
}

std::string StrippedCopy(const fs::path& path, bool strip_timing) {
  const std::string bytes = ReadFile(path.string());
  if (!strip_timing) return bytes;
  switch (*SnapshotKindOf(path.string())) {
    case SnapshotKind::kTrajectory:
      return StripTimingFromCsv(bytes, path.string());
    case SnapshotKind::kMetrics:
      return StripTimingFromMetricsJson(bytes, path.string());
    default:
      return bytes;
  }
}

}  // namespace

std::string_view ToString(SnapshotKind kind) {
  switch (kind) {
    case SnapshotKind::kTrajectory:
      return "trajectory";
    case SnapshotKind::kMetrics:
      return "metrics";
    case SnapshotKind::kImage:
      return "image";
    case SnapshotKind::kAnimation:
      return "animation";
  }
  return "?";
}

std::optional<SnapshotKind> SnapshotKindOf(const std::string& path) {
  const std::string extension = fs::path(path).extension().string();
  if (extension == ".csv") return SnapshotKind::kTrajectory;
  if (extension == ".json") return SnapshotKind::kMetrics;
  if (extension == ".png") return SnapshotKind::kImage;
  if (extension == ".gif") return SnapshotKind::kAnimation;
  return std::nullopt;
}

SnapshotStatus SnapshotCheckResult::status() const {
  if (count(SnapshotStatus::kError) > 0) return SnapshotStatus::kError;
  if (count(SnapshotStatus::kDiffer) > 0) return SnapshotStatus::kDiffer;
  return SnapshotStatus::kMatch;
}

int SnapshotCheckResult::count(SnapshotStatus wanted) const {
  return static_cast<int>(std::count_if(
      files.begin(), files.end(),
      [wanted](const SnapshotFileResult& f) { return f.status == wanted; }));
}

std::vector<std::string> SnapshotFiles(const std::string& folder,
                                       const SnapshotOptions& options) {
  std::vector<std::string> names;
  std::error_code error;
  fs::recursive_directory_iterator it(folder, error), end;
  if (error) {
    throw InputError(folder + ": cannot list the folder: " + error.message());
  }
  for (; it != end; it.increment(error)) {
    if (error) {
      throw InputError(folder + ": cannot list the folder: " + error.message());
    }
    const fs::path& path = it->path();
    const std::string leaf = path.filename().string();
    const bool diff_folder = leaf.size() > kDiffSuffix.size() &&
                             leaf.compare(leaf.size() - kDiffSuffix.size(),
                                          kDiffSuffix.size(), kDiffSuffix) == 0;
    if (leaf.front() == '.' || (it->is_directory() && diff_folder)) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && SnapshotKindOf(leaf)) {
      std::string name = fs::relative(path, folder).generic_string();
      if (!options.IgnoresFile(name)) names.push_back(std::move(name));
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

SnapshotCheckResult CheckSnapshot(const std::string& golden_arg,
                                  const std::string& fresh_arg,
                                  const SnapshotCheckOptions& options,
                                  const SnapshotImages& images) {
  const std::string golden = WithoutTrailingSlash(golden_arg);
  std::string fresh = WithoutTrailingSlash(fresh_arg);
  SnapshotCheckResult result;
  result.golden = golden;
  struct Pair {
    std::string name;
    fs::path golden;
    fs::path fresh;
  };
  std::vector<Pair> pairs;
  if (fs::is_directory(golden)) {
    if (!fs::is_directory(fresh)) {
      throw InputError(fresh +
                       ": expected a run folder to compare with the "
                       "golden folder " +
                       golden);
    }
    const std::vector<std::string> names =
        SnapshotFiles(golden, options.tolerances);
    if (names.empty()) {
      throw InputError(golden +
                       ": no files to compare (.csv, .json, .png, .gif)");
    }
    for (const std::string& name : names) {
      pairs.push_back({name, fs::path(golden) / name, fs::path(fresh) / name});
    }
    for (const std::string& name : SnapshotFiles(fresh, options.tolerances)) {
      if (!std::binary_search(names.begin(), names.end(), name)) {
        result.not_in_golden.push_back(name);
      }
    }
  } else if (fs::is_regular_file(golden)) {
    if (!SnapshotKindOf(golden)) {
      throw InputError(golden +
                       ": not a compared kind of file (.csv, .json, "
                       ".png, .gif)");
    }
    const fs::path file(golden);
    if (fs::is_directory(fresh)) {
      fresh = (fs::path(fresh) / file.filename()).string();
    }
    pairs.push_back({file.filename().string(), file, fs::path(fresh)});
  } else {
    throw InputError(golden + ": no such golden file or folder");
  }
  result.fresh = fresh;
  const fs::path diff_folder = options.diff_folder.empty()
                                   ? fs::path(fresh + std::string(kDiffSuffix))
                                   : fs::path(options.diff_folder);
  for (const Pair& pair : pairs) {
    SnapshotFileResult file = CompareOne(pair.golden, pair.fresh, pair.name,
                                         options, images, diff_folder);
    if (!file.written.empty()) result.diff_folder = diff_folder.string();
    result.files.push_back(std::move(file));
  }
  if (options.write_diffs && result.status() == SnapshotStatus::kMatch &&
      RemoveStaleDiffs(diff_folder)) {
    result.removed_diff_folder = diff_folder.string();
  }
  return result;
}

std::vector<std::string> UpdateSnapshot(const std::string& golden_arg,
                                        const std::string& fresh_arg,
                                        const SnapshotOptions& options) {
  const std::string golden = WithoutTrailingSlash(golden_arg);
  const std::string fresh = WithoutTrailingSlash(fresh_arg);
  if (fs::is_regular_file(fresh)) {
    if (!SnapshotKindOf(fresh)) {
      throw InputError(fresh +
                       ": not a compared kind of file (.csv, .json, "
                       ".png, .gif)");
    }
    const std::string target =
        fs::is_directory(golden)
            ? (fs::path(golden) / fs::path(fresh).filename()).string()
            : golden;
    WriteFileAtomically(target, StrippedCopy(fresh, options.StripsTiming()));
    return {target};
  }
  if (!fs::is_directory(fresh)) {
    throw InputError(fresh + ": no such run folder or file");
  }
  if (fs::exists(golden) && !fs::is_directory(golden)) {
    throw InputError(golden + ": expected a golden folder, found a file");
  }
  const std::vector<std::string> names = SnapshotFiles(fresh, options);
  if (names.empty()) {
    throw InputError(fresh + ": no files to store (.csv, .json, .png, .gif)");
  }
  // Through a link, the folder it names is updated (not the link replaced).
  const fs::path target =
      fs::is_symlink(golden) ? fs::canonical(golden) : fs::path(golden);
  // One updater at a time; the lock goes with the old copy.
  std::optional<FolderLock> lock;
  if (fs::is_directory(target)) lock.emplace(target.string(), "snapshot");
  const fs::path parent =
      target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path staging = parent / ("." + target.filename().string() +
                                     ".update." + std::to_string(::getpid()));
  std::error_code error;
  fs::remove_all(staging, error);
  fs::create_directories(staging, error);
  if (error) {
    throw InputError(staging.string() +
                     ": cannot create folder: " + error.message());
  }
  try {
    // Everything of the old golden that is not compared stays.
    if (fs::is_directory(target)) {
      for (auto it = fs::recursive_directory_iterator(target);
           it != fs::recursive_directory_iterator(); ++it) {
        const fs::path relative = fs::relative(it->path(), target);
        const std::string leaf = it->path().filename().string();
        if (it->is_directory()) {
          fs::create_directories(staging / relative);
        } else if (!SnapshotKindOf(it->path().string()) &&
                   leaf != kFolderLockName && !IsTemporaryName(leaf)) {
          fs::copy_file(it->path(), staging / relative);
        }
      }
    }
    for (const std::string& name : names) {
      WriteFileAtomically(
          (staging / name).string(),
          StrippedCopy(fs::path(fresh) / name, options.StripsTiming()));
    }
    // The run's scenario goes with it (not compared): what `snapshot
    // replay` replays the golden with. (A CSV reference's reference.csv,
    // which it names, is a compared file and is stored as one.)
    const fs::path scenario = fs::path(fresh) / "scenario.toml";
    if (fs::is_regular_file(scenario)) {
      WriteFileAtomically((staging / "scenario.toml").string(),
                          ReadFile(scenario.string()));
    }
  } catch (const fs::filesystem_error& failure) {
    fs::remove_all(staging, error);
    throw InputError(golden + ": cannot prepare the update: " + failure.what());
  } catch (...) {
    fs::remove_all(staging, error);
    throw;
  }
  if (fs::is_directory(target)) {
    // One atomic swap, then the old copy goes.
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(),
                    RENAME_EXCHANGE) != 0) {
      const std::string reason = std::strerror(errno);
      fs::remove_all(staging, error);
      throw InputError(golden + ": cannot replace the folder: " + reason);
    }
    fs::remove_all(staging, error);
  } else {
    fs::create_directories(parent, error);
    fs::rename(staging, target, error);
    if (error) {
      fs::remove_all(staging, error);
      throw InputError(golden + ": cannot move into place: " + error.message());
    }
  }
  return names;
}

}  // namespace safetrack
