#include "src/snapshot/snapshot_compare.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "src/base/csv.h"
#include "src/base/input_error.h"
#include "src/scenario/toml_section.h"

namespace safetrack {
namespace {

using Json = nlohmann::ordered_json;

// A value as one short line of the report: a manifest's file list or any
// other long value is cut, saying how long it was, never printed whole.
std::string ShortJson(const Json& value) {
  constexpr std::size_t kLongest = 60;
  std::string text = value.dump();
  if (text.size() <= kLongest) return text;
  const std::string what =
      value.is_array()    ? std::to_string(value.size()) + " items, "
      : value.is_object() ? std::to_string(value.size()) + " keys, "
                          : "";
  std::size_t cut = kLongest;  // not inside a UTF-8 sequence
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
    --cut;
  }
  return text.substr(0, cut) + "... (" + what + std::to_string(text.size()) +
         " characters)";
}

// The cell as a number, or false if it is not one (empty cells are not).
bool ParseNumber(const std::string& cell, double* value) {
  if (cell.empty()) return false;
  errno = 0;
  char* end = nullptr;
  *value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && errno != ERANGE;
}

// The index of `column` in `header`, or -1.
int ColumnIndex(const std::vector<std::string>& header,
                const std::string& column) {
  const auto found = std::find(header.begin(), header.end(), column);
  return found == header.end() ? -1 : static_cast<int>(found - header.begin());
}

void CheckNoDuplicateColumn(const CsvTable& table, const std::string& source) {
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (ColumnIndex(table.header, table.header[c]) != static_cast<int>(c)) {
      throw InputError(source + ":1: the column '" + table.header[c] +
                       "' is named twice (columns are matched by name)");
    }
  }
}

// For each golden column the fresh one of its name (-1 when it has none);
// a column only in one file is refused unless `allow_extra` is set, when it
// is listed in `only_in_golden` or `only_in_fresh`.
std::vector<int> MatchColumns(const CsvTable& golden,
                              const std::string& golden_source,
                              const CsvTable& fresh,
                              const std::string& fresh_source, bool allow_extra,
                              TrajectoryComparison* result) {
  CheckNoDuplicateColumn(golden, golden_source);
  CheckNoDuplicateColumn(fresh, fresh_source);
  const std::string hint =
      " (--allow-extra-columns, or trajectory.allow_extra_columns = true in "
      "snapshot.toml, compares the columns both files have)";
  std::vector<int> fresh_index;
  for (const std::string& column : golden.header) {
    fresh_index.push_back(ColumnIndex(fresh.header, column));
    if (fresh_index.back() >= 0) continue;
    if (!allow_extra) {
      throw InputError("cannot compare " + fresh_source + " with " +
                       golden_source + ": it has no column '" + column + "'" +
                       hint);
    }
    result->only_in_golden.push_back(column);
  }
  for (const std::string& column : fresh.header) {
    if (ColumnIndex(golden.header, column) >= 0) continue;
    if (!allow_extra) {
      throw InputError("cannot compare " + fresh_source + " with " +
                       golden_source + ": its column '" + column +
                       "' is not in the golden file" + hint);
    }
    result->only_in_fresh.push_back(column);
  }
  if (result->only_in_golden.size() == golden.header.size()) {
    throw InputError("cannot compare " + fresh_source + " with " +
                     golden_source + ": they have no column in common");
  }
  return fresh_index;
}

Json ParseJsonObject(const std::string& text, const std::string& source) {
  Json json;
  try {
    json = Json::parse(text);
  } catch (const Json::parse_error& error) {
    throw InputError(source + ": not valid JSON: " + error.what());
  }
  if (!json.is_object()) throw InputError(source + ": expected a JSON object");
  return json;
}

void Flatten(const Json& object, const std::string& prefix,
             std::vector<std::pair<std::string, const Json*>>* out) {
  for (const auto& [key, value] : object.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      Flatten(value, name, out);
    } else {
      out->emplace_back(name, &value);
    }
  }
}

}  // namespace

CsvTable ParseCsvTable(const std::string& text, const std::string& source) {
  CsvTable table;
  // ForEachCsvLine leaves out a byte order mark (spreadsheet programs write
  // one), so it is not part of the first column's name.
  ForEachCsvLine(text, [&](int line, std::string_view content) {
    if (content.empty()) return;
    std::vector<std::string> cells;
    for (std::string_view field : SplitCsvFields(content)) {
      cells.emplace_back(field);
    }
    if (table.header.empty()) {
      table.header = std::move(cells);
      return;
    }
    if (cells.size() != table.header.size()) {
      throw InputError(source + ":" + std::to_string(line) + ": expected " +
                       std::to_string(table.header.size()) +
                       " cells as in the header, found " +
                       std::to_string(cells.size()));
    }
    table.rows.push_back(std::move(cells));
  });
  if (table.header.empty()) throw InputError(source + ": no header line");
  return table;
}

std::string FormatCsvTable(const CsvTable& table) {
  std::string out;
  auto line = [&out](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i > 0) out += ',';
      out += cells[i];
    }
    out += '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
  return out;
}

bool TrajectoryComparison::matches() const {
  return first_diverging_step < 0 && golden_rows == fresh_rows;
}

TrajectoryComparison CompareTrajectoryCsv(const std::string& golden_text,
                                          const std::string& golden_source,
                                          const std::string& fresh_text,
                                          const std::string& fresh_source,
                                          const SnapshotOptions& options) {
  const CsvTable golden = ParseCsvTable(golden_text, golden_source);
  const CsvTable fresh = ParseCsvTable(fresh_text, fresh_source);
  TrajectoryComparison result;
  const std::vector<int> fresh_index =
      MatchColumns(golden, golden_source, fresh, fresh_source,
                   options.allow_extra_columns, &result);
  for (const auto& [column, tolerance] : options.columns) {
    (void)tolerance;
    if (ColumnIndex(golden.header, column) < 0 &&
        ColumnIndex(fresh.header, column) < 0) {
      std::string message = "snapshot options: trajectory.columns." + column +
                            ": " + golden_source + " has no such column";
      const std::string closest = ClosestMatch(column, golden.header);
      if (!closest.empty()) message += " (did you mean '" + closest + "'?)";
      throw InputError(message);
    }
  }

  result.golden_rows = static_cast<int>(golden.rows.size());
  result.fresh_rows = static_cast<int>(fresh.rows.size());
  const int golden_step = ColumnIndex(golden.header, "step");
  const int fresh_step = ColumnIndex(fresh.header, "step");
  const std::size_t rows = std::max(golden.rows.size(), fresh.rows.size());
  auto step_of = [&](std::size_t row) -> long long {
    const bool in_golden = row < golden.rows.size();
    const int column = in_golden ? golden_step : fresh_step;
    double step = 0.0;
    if (golden_step >= 0 && fresh_step >= 0 &&
        ParseNumber((in_golden ? golden : fresh).rows[row][column], &step)) {
      return static_cast<long long>(step);
    }
    return static_cast<long long>(row);
  };

  std::size_t first_row = rows;
  const std::size_t common = std::min(golden.rows.size(), fresh.rows.size());
  for (std::size_t c = 0; c < golden.header.size(); ++c) {
    const int f = fresh_index[c];
    if (f < 0) continue;
    ColumnDeviation deviation;
    deviation.column = golden.header[c];
    deviation.ignored = options.IgnoresColumn(deviation.column);
    deviation.tolerance = options.ColumnTolerance(deviation.column);
    if (!deviation.ignored) {
      for (std::size_t row = 0; row < common; ++row) {
        const std::string& a = golden.rows[row][c];
        const std::string& b = fresh.rows[row][f];
        if (a == b) continue;
        double x = 0.0, y = 0.0;
        bool exceeds = true;
        if (ParseNumber(a, &x) && ParseNumber(b, &y)) {
          const double difference = std::fabs(x - y);
          exceeds = !deviation.tolerance.Allows(x, y);
          if (difference > deviation.largest || std::isnan(difference) ||
              deviation.largest_step < 0) {
            deviation.largest = difference;
            deviation.largest_step = step_of(row);
            deviation.golden_cell = a;
            deviation.fresh_cell = b;
          }
        } else if (deviation.largest_step < 0) {
          deviation.largest = NAN;
          deviation.largest_step = step_of(row);
          deviation.golden_cell = a;
          deviation.fresh_cell = b;
        }
        if (exceeds) {
          if (deviation.exceeding_rows++ == 0) {
            deviation.first_exceeding_step = step_of(row);
          }
          if (row < first_row) {
            first_row = row;
            result.first_diverging_column = deviation.column;
          }
        }
      }
    }
    result.columns.push_back(std::move(deviation));
  }
  if (first_row == rows && golden.rows.size() != fresh.rows.size()) {
    first_row = common;
    result.first_diverging_column = "(rows)";
  }
  if (first_row < rows) result.first_diverging_step = step_of(first_row);
  return result;
}

bool MetricsComparison::matches() const {
  return std::none_of(changes.begin(), changes.end(),
                      [](const MetricChange& c) { return c.exceeds; });
}

MetricsComparison CompareMetricsJson(const std::string& golden_text,
                                     const std::string& golden_source,
                                     const std::string& fresh_text,
                                     const std::string& fresh_source,
                                     const SnapshotOptions& options) {
  const Json golden = ParseJsonObject(golden_text, golden_source);
  const Json fresh = ParseJsonObject(fresh_text, fresh_source);
  std::vector<std::pair<std::string, const Json*>> golden_keys, fresh_keys;
  Flatten(golden, "", &golden_keys);
  Flatten(fresh, "", &fresh_keys);
  auto find = [](const std::vector<std::pair<std::string, const Json*>>& keys,
                 const std::string& key) -> const Json* {
    for (const auto& [name, value] : keys) {
      if (name == key) return value;
    }
    return nullptr;
  };
  for (const auto& [key, value] : fresh_keys) {
    (void)value;
    if (!options.IgnoresMetric(key) && find(golden_keys, key) == nullptr) {
      throw InputError("cannot compare " + fresh_source + " with " +
                       golden_source + ": its key '" + key +
                       "' is not in the golden file");
    }
  }
  for (const auto& [key, tolerance] : options.metric_keys) {
    (void)tolerance;
    if (find(golden_keys, key) == nullptr) {
      std::vector<std::string> names;
      for (const auto& entry : golden_keys) names.push_back(entry.first);
      std::string message = "snapshot options: metrics.keys." + key + ": " +
                            golden_source + " has no such key";
      const std::string closest = ClosestMatch(key, names);
      if (!closest.empty()) message += " (did you mean '" + closest + "'?)";
      throw InputError(message);
    }
  }

  MetricsComparison result;
  for (const auto& [key, golden_value] : golden_keys) {
    if (options.IgnoresMetric(key)) {
      ++result.ignored_keys;
      continue;
    }
    const Json* fresh_value = find(fresh_keys, key);
    if (fresh_value == nullptr) {
      throw InputError("cannot compare " + fresh_source + " with " +
                       golden_source + ": it has no key '" + key + "'");
    }
    ++result.compared_keys;
    MetricChange change;
    change.key = key;
    change.golden = ShortJson(*golden_value);
    change.fresh = ShortJson(*fresh_value);
    change.tolerance = options.MetricTolerance(key);
    change.difference = NAN;
    if (golden_value->is_number() && fresh_value->is_number()) {
      const double a = golden_value->get<double>();
      const double b = fresh_value->get<double>();
      if (a == b) continue;
      change.difference = std::fabs(a - b);
      change.exceeds = !change.tolerance.Allows(a, b);
    } else {
      if (*golden_value == *fresh_value) continue;
      change.exceeds = true;
    }
    result.changes.push_back(std::move(change));
  }
  return result;
}

std::string StripTimingFromCsv(const std::string& text,
                               const std::string& source) {
  CsvTable table = ParseCsvTable(text, source);
  bool changed = false;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (!IsTimingColumn(table.header[c])) continue;
    for (auto& row : table.rows) {
      changed = changed || !row[c].empty();
      row[c].clear();
    }
  }
  return changed ? FormatCsvTable(table) : text;
}

std::string StripTimingFromMetricsJson(const std::string& text,
                                       const std::string& source) {
  Json json = ParseJsonObject(text, source);
  bool changed = false;
  for (auto& [key, value] : json.items()) {
    if (IsTimingMetric(key) && !value.is_null()) {
      value = nullptr;
      changed = true;
    }
  }
  return changed ? json.dump(2) + "\n" : text;
}

}  // namespace safetrack
