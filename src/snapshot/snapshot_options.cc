#include "src/snapshot/snapshot_options.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>

#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/number_format.h"
#include "src/scenario/toml_section.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

// Reads a tolerance table's abs and rel; keys it leaves out keep `base`.
Tolerance ReadTolerance(const TomlSection& section, Tolerance base) {
  section.AllowOnly({"abs", "rel"});
  if (section.Has("abs")) base.abs = section.NumberAtLeast("abs", 0.0);
  if (section.Has("rel")) base.rel = section.NumberAtLeast("rel", 0.0);
  return base;
}

std::vector<std::string> ReadPatterns(const TomlSection& section,
                                      std::string_view key) {
  const toml::node* node = section.table().get(key);
  const toml::array* array = node->as_array();
  if (array == nullptr) {
    section.FailAt(*node, key,
                   "expected an array of names, found " + Describe(*node));
  }
  std::vector<std::string> patterns;
  for (const toml::node& element : *array) {
    const auto value = element.value<std::string>();
    if (!element.is_string() || value->empty()) {
      section.FailAt(element, key,
                     "expected non-empty names, found " + Describe(element));
    }
    patterns.push_back(*value);
  }
  return patterns;
}

// One of [trajectory] or [metrics]: default tolerance, ignore list and the
// per-name table `per_name_key`.
void ReadNumbersSection(const TomlSection& section,
                        std::string_view per_name_key, Tolerance* defaults,
                        std::vector<std::string>* ignored,
                        std::map<std::string, Tolerance>* per_name) {
  if (section.Has("abs")) defaults->abs = section.NumberAtLeast("abs", 0.0);
  if (section.Has("rel")) defaults->rel = section.NumberAtLeast("rel", 0.0);
  if (section.Has("ignore")) *ignored = ReadPatterns(section, "ignore");
  if (!section.Has(per_name_key)) return;
  const TomlSection names =
      section.Child(section.Table(per_name_key), section.FullKey(per_name_key));
  for (const auto& [key, node] : names.table()) {
    (void)node;
    const std::string name(key.str());
    const auto found = per_name->find(name);
    // Keys a table leaves out follow the section's defaults, as set so far.
    Tolerance base =
        found == per_name->end() ? Tolerance{-1.0, -1.0} : found->second;
    const Tolerance read = ReadTolerance(
        names.Child(names.Table(name), names.FullKey(name)), base);
    (*per_name)[name] = read;
  }
}

void ApplyTable(const toml::table& root, const std::string& source,
                bool report_lines, SnapshotOptions* options) {
  const TomlSection top(root, "", source, report_lines);
  top.AllowOnly({"trajectory", "metrics", "image", "files"});
  if (top.Has("files")) {
    const TomlSection files = top.Child(top.Table("files"), "files");
    files.AllowOnly({"ignore"});
    if (files.Has("ignore")) {
      options->ignored_files = ReadPatterns(files, "ignore");
    }
  }
  if (top.Has("trajectory")) {
    const TomlSection trajectory =
        top.Child(top.Table("trajectory"), "trajectory");
    trajectory.AllowOnly(
        {"abs", "rel", "ignore", "columns", "allow_extra_columns"});
    if (trajectory.Has("allow_extra_columns")) {
      options->allow_extra_columns = trajectory.Bool("allow_extra_columns");
    }
    ReadNumbersSection(trajectory, "columns", &options->trajectory,
                       &options->ignored_columns, &options->columns);
  }
  if (top.Has("metrics")) {
    const TomlSection metrics = top.Child(top.Table("metrics"), "metrics");
    metrics.AllowOnly({"abs", "rel", "ignore", "keys"});
    ReadNumbersSection(metrics, "keys", &options->metrics,
                       &options->ignored_metrics, &options->metric_keys);
  }
  if (top.Has("image")) {
    const TomlSection image = top.Child(top.Table("image"), "image");
    image.AllowOnly({"pixel_threshold", "max_differing_fraction"});
    if (image.Has("pixel_threshold")) {
      options->image.pixel_threshold =
          static_cast<int>(image.Integer("pixel_threshold", 0, 255));
    }
    if (image.Has("max_differing_fraction")) {
      const double fraction = image.NumberAtLeast("max_differing_fraction", 0);
      if (fraction > 1.0) {
        image.Fail(
            "max_differing_fraction",
            "expected a fraction from 0 to 1, found " + FormatDouble(fraction));
      }
      options->image.max_differing_fraction = fraction;
    }
  }
}

std::string QuoteTomlString(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

// A per-name tolerance with unset fields (-1) filled from the defaults.
Tolerance Resolve(const std::map<std::string, Tolerance>& per_name,
                  const std::string& name, const Tolerance& defaults) {
  const auto found = per_name.find(name);
  if (found == per_name.end()) return defaults;
  Tolerance tolerance = found->second;
  if (tolerance.abs < 0) tolerance.abs = defaults.abs;
  if (tolerance.rel < 0) tolerance.rel = defaults.rel;
  return tolerance;
}

}  // namespace

double Tolerance::Bound(double golden, double fresh) const {
  return abs + rel * std::max(std::fabs(golden), std::fabs(fresh));
}

bool Tolerance::Allows(double golden, double fresh) const {
  if (std::isnan(golden) || std::isnan(fresh)) {
    return std::isnan(golden) && std::isnan(fresh);
  }
  if (std::isinf(golden) || std::isinf(fresh)) return golden == fresh;
  return std::fabs(golden - fresh) <= Bound(golden, fresh);
}

Tolerance SnapshotOptions::ColumnTolerance(const std::string& column) const {
  return Resolve(columns, column, trajectory);
}

Tolerance SnapshotOptions::MetricTolerance(const std::string& key) const {
  return Resolve(metric_keys, key, metrics);
}

bool SnapshotOptions::IgnoresColumn(const std::string& column) const {
  return MatchesAny(ignored_columns, column);
}

bool SnapshotOptions::IgnoresMetric(const std::string& key) const {
  return MatchesAny(ignored_metrics, key);
}

bool SnapshotOptions::IgnoresFile(const std::string& relative_path) const {
  return MatchesAny(ignored_files, relative_path);
}

bool SnapshotOptions::StripsTiming() const {
  return MatchesAny(ignored_columns, kTimingColumns[0]);
}

void SnapshotOptions::IncludeTiming() {
  // Drops the patterns that are timing patterns themselves.
  auto drop = [](std::vector<std::string>* patterns,
                 const std::string_view* timing, std::size_t count) {
    patterns->erase(std::remove_if(patterns->begin(), patterns->end(),
                                   [&](const std::string& p) {
                                     return std::find(timing, timing + count,
                                                      p) != timing + count;
                                   }),
                    patterns->end());
  };
  drop(&ignored_columns, kTimingColumns, std::size(kTimingColumns));
  drop(&ignored_metrics, kTimingMetrics, std::size(kTimingMetrics));
  drop(&ignored_files, kTimingFiles, std::size(kTimingFiles));
}

bool MatchesPattern(std::string_view pattern, std::string_view name) {
  // Iterative glob with backtracking to the last star.
  std::size_t p = 0, n = 0, star = std::string_view::npos, resume = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = n;
    } else if (p < pattern.size() && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      n = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool MatchesAny(const std::vector<std::string>& patterns,
                std::string_view name) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [name](const std::string& pattern) {
                       return MatchesPattern(pattern, name);
                     });
}

bool IsTimingColumn(std::string_view column) {
  for (std::string_view pattern : kTimingColumns) {
    if (MatchesPattern(pattern, column)) return true;
  }
  return false;
}

bool IsTimingMetric(std::string_view key) {
  for (std::string_view pattern : kTimingMetrics) {
    if (MatchesPattern(pattern, key)) return true;
  }
  return false;
}

void ApplySnapshotToml(const std::string& text, const std::string& source,
                       SnapshotOptions* options) {
  ApplyTable(ParseTomlDocument(text, source), source, true, options);
}

SnapshotOptions LoadSnapshotOptions(const std::string& golden) {
  SnapshotOptions options;
  const std::filesystem::path folder =
      std::filesystem::is_directory(golden)
          ? std::filesystem::path(golden)
          : std::filesystem::path(golden).parent_path();
  const std::filesystem::path path = folder / "snapshot.toml";
  if (std::filesystem::is_regular_file(path)) {
    ApplySnapshotToml(ReadFile(path.string()), path.string(), &options);
  }
  return options;
}

void ApplySnapshotOverride(const std::string& assignment,
                           SnapshotOptions* options) {
  const std::size_t equals = assignment.find('=');
  const std::string key = assignment.substr(0, equals);
  if (equals == std::string::npos || key.empty() ||
      key.find_first_of(" \t\"'[]#") != std::string::npos) {
    throw InputError("--set " + assignment +
                     ": expected section.key=value, for example "
                     "--set image.pixel_threshold=40");
  }
  const std::string value = assignment.substr(equals + 1);
  if (value.find_first_of("\r\n") != std::string::npos) {
    throw InputError("--set " + key + ": the value must be on one line");
  }
  CheckTomlNesting(key + " = " + value, "--set " + key, false);
  toml::table root;
  try {
    root = toml::parse(key + " = " + value, std::string("--set"));
  } catch (const toml::parse_error&) {
    try {
      root = toml::parse(key + " = " + QuoteTomlString(value),
                         std::string("--set"));
    } catch (const toml::parse_error& error) {
      throw InputError("--set " + assignment + ": " +
                       std::string(error.description()));
    }
  }
  ApplyTable(root, "--set " + key, false, options);
}

}  // namespace safetrack
