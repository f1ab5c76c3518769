#include "src/sim/trajectory_import.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "src/base/angles.h"
#include "src/base/csv.h"
#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

constexpr std::size_t kMaxImportFileBytes = std::size_t{1} << 30;
constexpr std::size_t kMaxImportLineBytes = 1 << 16;
constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

// The file as a table: column names, then rows of text cells (absent
// cells empty), each with its line for messages.
struct ImportTable {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
  // JSON Lines name a cell by its key, the others by its column number.
  bool keyed = false;
};

std::string Trimmed(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const std::size_t last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

void CheckLineLength(const std::string& source, int line_number,
                     std::string_view line) {
  if (line.size() > kMaxImportLineBytes) {
    throw InputError(source + ":" + std::to_string(line_number) +
                     ": line is longer than " +
                     std::to_string(kMaxImportLineBytes) + " bytes");
  }
}

ImportTable ReadDelimited(const std::string& text, const std::string& source,
                          char separator) {
  ImportTable table;
  ForEachCsvLine(text, [&](int line_number, std::string_view line) {
    CheckLineLength(source, line_number, line);
    if (Trimmed(line).empty()) return;
    std::vector<std::string> cells;
    for (std::string_view field : SplitCsvFields(line, separator)) {
      cells.push_back(Trimmed(field));
    }
    if (table.names.empty()) {
      table.names = std::move(cells);
      return;
    }
    if (cells.size() != table.names.size()) {
      throw InputError(source + ":" + std::to_string(line_number) +
                       ": expected " + std::to_string(table.names.size()) +
                       " fields as in the header, found " +
                       std::to_string(cells.size()));
    }
    table.rows.push_back(std::move(cells));
    table.lines.push_back(line_number);
  });
  if (table.names.empty()) {
    throw InputError(source + ": empty file, expected a header naming x,y");
  }
  return table;
}

// TUM: timestamp tx ty tz qx qy qz qw, whitespace separated; the heading
// is the quaternion's yaw and becomes a column of its own.
ImportTable ReadTum(const std::string& text, const std::string& source) {
  ImportTable table;
  table.names = {"timestamp", "x", "y", "yaw"};
  ForEachCsvLine(text, [&](int line_number, std::string_view line) {
    CheckLineLength(source, line_number, line);
    const std::string content = Trimmed(line);
    if (content.empty() || content[0] == '#') return;
    std::vector<double> values;
    std::size_t at = 0;
    int field = 0;
    while (at < content.size()) {
      const std::size_t end = content.find_first_of(" \t", at);
      const std::string cell = content.substr(at, end - at);
      ++field;
      double value = 0.0;
      if (!ParseCsvNumber(cell, &value) || !std::isfinite(value)) {
        throw InputError(source + ":" + std::to_string(line_number) +
                         ": field " + std::to_string(field) +
                         ": expected a finite number, found '" + cell + "'");
      }
      values.push_back(value);
      if (end == std::string::npos) break;
      at = content.find_first_not_of(" \t", end);
    }
    if (values.size() != 8) {
      throw InputError(source + ":" + std::to_string(line_number) +
                       ": expected 8 fields (timestamp tx ty tz qx qy qz "
                       "qw), found " +
                       std::to_string(values.size()));
    }
    const double qx = values[4], qy = values[5], qz = values[6], qw = values[7];
    const double yaw =
        std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    std::vector<std::string> cells;
    for (double value : {values[0], values[1], values[2], yaw}) {
      char buffer[32];
      const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
      cells.emplace_back(buffer, result.ptr);
    }
    table.rows.push_back(std::move(cells));
    table.lines.push_back(line_number);
  });
  return table;
}

ImportTable ReadJsonLines(const std::string& text, const std::string& source) {
  ImportTable table;
  table.keyed = true;
  std::vector<nlohmann::json> objects;
  ForEachCsvLine(text, [&](int line_number, std::string_view line) {
    CheckLineLength(source, line_number, line);
    if (Trimmed(line).empty()) return;
    nlohmann::json object;
    try {
      object = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& error) {  // also overflow
      throw InputError(source + ":" + std::to_string(line_number) +
                       ": not a JSON object: " + error.what());
    }
    if (!object.is_object()) {
      throw InputError(source + ":" + std::to_string(line_number) +
                       ": expected one JSON object per line");
    }
    for (const auto& [key, value] : object.items()) {
      (void)value;
      if (std::find(table.names.begin(), table.names.end(), key) ==
          table.names.end()) {
        table.names.push_back(key);
      }
    }
    objects.push_back(std::move(object));
    table.lines.push_back(line_number);
  });
  for (std::size_t r = 0; r < objects.size(); ++r) {
    std::vector<std::string> cells;
    for (const std::string& name : table.names) {
      const auto found = objects[r].find(name);
      if (found == objects[r].end() || found->is_null()) {
        cells.emplace_back();
      } else if (found->is_string()) {
        cells.push_back(found->get<std::string>());
      } else {
        // (The parser has refused invalid UTF-8, the one thing dump
        // throws for.)
        cells.push_back(found->dump());
      }
    }
    table.rows.push_back(std::move(cells));
  }
  return table;
}

// The columns a record is made of, each found by one of its names.
struct ImportColumns {
  int step = -1, t = -1, x = -1, y = -1, heading = -1;
  int x_ref = -1, y_ref = -1, theta_ref = -1, v = -1, w = -1;
  int v_cmd = -1, w_cmd = -1, status = -1, iterations = -1, solve_us = -1;
  int safety = -1;
};

class ImportReader {
 public:
  ImportReader(const ImportTable& table, const std::string& source)
      : table_(table), source_(source) {}

  // The column with one of `names`; -1 if none; refused if two are there.
  int Find(std::initializer_list<std::string_view> names) const {
    int found = -1;
    for (std::string_view name : names) {
      for (std::size_t c = 0; c < table_.names.size(); ++c) {
        if (table_.names[c] != name) continue;
        if (found >= 0) {
          throw InputError(source_ + ":1: the columns '" + table_.names[found] +
                           "' and '" + std::string(name) +
                           "' both say the same thing; keep one");
        }
        found = static_cast<int>(c);
      }
    }
    return found;
  }

  void CheckNoDuplicates() const {
    for (std::size_t c = 0; c < table_.names.size(); ++c) {
      for (std::size_t d = c + 1; d < table_.names.size(); ++d) {
        if (!table_.names[c].empty() && table_.names[c] == table_.names[d]) {
          throw InputError(source_ + ":1: the column '" + table_.names[c] +
                           "' appears twice");
        }
      }
    }
  }

  bool Empty(std::size_t row, int column) const {
    return column < 0 || table_.rows[row][column].empty();
  }
  const std::string& Text(std::size_t row, int column) const {
    return table_.rows[row][column];
  }

  double Number(std::size_t row, int column) const {
    double value = 0.0;
    const std::string& text = Text(row, column);
    if (!ParseCsvNumber(text, &value)) {
      Fail(row, column, "expected a number, found '" + text + "'");
    }
    return value;
  }
  double Finite(std::size_t row, int column) const {
    const double value = Number(row, column);
    if (!std::isfinite(value)) Fail(row, column, "expected a finite number");
    return value;
  }
  int Integer(std::size_t row, int column) const {
    const double value = Number(row, column);
    if (value != std::floor(value) || std::fabs(value) > 2e9) {
      Fail(row, column,
           "expected an integer, found '" + Text(row, column) + "'");
    }
    return static_cast<int>(value);
  }

  [[noreturn]] void Fail(std::size_t row, int column,
                         const std::string& what) const {
    const std::string where = table_.keyed
                                  ? "key '" + table_.names[column] + "'"
                                  : "column " + std::to_string(column + 1) +
                                        " ('" + table_.names[column] + "')";
    throw InputError(source_ + ":" + std::to_string(table_.lines[row]) + ": " +
                     where + ": " + what);
  }

 private:
  const ImportTable& table_;
  const std::string& source_;
};



ImportedTrajectory BuildRecord(const ImportTable& table,
                               const std::string& source,
                               const TrajectoryImportOptions& options) {
  const ImportReader reader(table, source);
  reader.CheckNoDuplicates();
  ImportColumns c;
  c.x = reader.Find({"x"});
  c.y = reader.Find({"y"});
  for (const auto& [column, name] : {std::pair{c.x, "x"}, {c.y, "y"}}) {
    if (column < 0) {
      throw InputError(source + ":1: no column '" + name +
                       "' (a trajectory needs at least x and y; found " +
                       std::to_string(table.names.size()) + " columns)");
    }
  }
  c.heading = reader.Find({"theta", "yaw", "heading"});
  c.t = reader.Find({"t", "time", "timestamp"});
  c.step = reader.Find({"step"});
  c.x_ref = reader.Find({"x_ref"});
  c.y_ref = reader.Find({"y_ref"});
  c.theta_ref = reader.Find({"theta_ref"});
  c.v = reader.Find({"v"});
  c.w = reader.Find({"w"});
  c.v_cmd = reader.Find({"v_cmd"});
  c.w_cmd = reader.Find({"w_cmd"});
  c.status = reader.Find({"status"});
  c.iterations = reader.Find({"iterations"});
  c.solve_us = reader.Find({"solve_us"});
  c.safety = reader.Find({"safety"});
  if ((c.x_ref < 0) != (c.y_ref < 0)) {
    throw InputError(source + ":1: a reference needs both x_ref and y_ref");
  }
  if (table.rows.empty())
    throw InputError(source + ": no rows after the header");
  if (!(options.dt_seconds > 0.0)) {
    throw InputError(source + ": the time step must be positive");
  }

  ImportedTrajectory out;
  out.has_heading = c.heading >= 0;
  out.has_time = c.t >= 0 || c.step >= 0;
  out.content.reference = c.x_ref >= 0;
  out.content.controls = c.v >= 0 && c.w >= 0;
  out.content.requested = c.v_cmd >= 0 && c.w_cmd >= 0;
  out.content.safety = c.safety >= 0;
  out.content.solver = c.status >= 0 && c.iterations >= 0;
  const double angle = options.degrees ? kRadiansPerDegree : 1.0;
  std::vector<TrajectorySample>& samples = out.record.samples;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    TrajectorySample s;
    s.step = static_cast<int>(r);
    if (c.t >= 0) {
      s.t_seconds = reader.Finite(r, c.t);
    } else if (c.step >= 0) {
      s.t_seconds = reader.Integer(r, c.step) * options.dt_seconds;
    } else {
      s.t_seconds = static_cast<double>(r) * options.dt_seconds;
    }
    if (r > 0 && s.t_seconds < samples.back().t_seconds) {
      reader.Fail(r, c.t >= 0 ? c.t : c.step,
                  "time runs backwards (rows must be in time order)");
    }
    s.pose.x = reader.Finite(r, c.x);
    s.pose.y = reader.Finite(r, c.y);
    if (c.heading >= 0)
      s.pose.theta_radians = reader.Finite(r, c.heading) * angle;
    // A row's reference may be absent (empty or NaN cells, as a record
    // without one is written), or it must be finite.
    s.reference = {NAN, NAN, NAN};
    if (c.x_ref >= 0 && !reader.Empty(r, c.x_ref) &&
        !std::isnan(reader.Number(r, c.x_ref))) {
      s.reference.x = reader.Finite(r, c.x_ref);
      s.reference.y = reader.Finite(r, c.y_ref);
      s.reference.theta_radians =
          c.theta_ref >= 0 ? reader.Finite(r, c.theta_ref) * angle : 0.0;
    }
    s.has_control = out.content.controls &&
                    (!reader.Empty(r, c.v) || !reader.Empty(r, c.w));
    if (s.has_control) {
      s.control = {reader.Finite(r, c.v), reader.Finite(r, c.w)};
      s.requested = s.control;
      if (!reader.Empty(r, c.v_cmd)) s.requested.v = reader.Number(r, c.v_cmd);
      if (!reader.Empty(r, c.w_cmd)) {
        s.requested.w_radians = reader.Number(r, c.w_cmd);
      }
      if (!reader.Empty(r, c.solve_us))
        s.solve_us = reader.Number(r, c.solve_us);
      if (!reader.Empty(r, c.iterations)) {
        s.iterations = reader.Integer(r, c.iterations);
      }
      if (!reader.Empty(r, c.safety)) {
        const int safety = reader.Integer(r, c.safety);
        if (safety != 0 && safety != 1) {
          reader.Fail(r, c.safety,
                      "expected 0 or 1, found " + std::to_string(safety));
        }
        s.safety_intervened = safety == 1;
      }
      if (!reader.Empty(r, c.status) &&
          !ParseSolverStatus(reader.Text(r, c.status), &s.status)) {
        reader.Fail(r, c.status,
                    "unknown solver status '" + reader.Text(r, c.status) + "'");
      }
    }
    samples.push_back(std::move(s));
  }
  if (c.heading < 0) {
    std::vector<Pose*> poses;
    for (TrajectorySample& s : samples) poses.push_back(&s.pose);
    HeadingsFromMotion(poses);
  }
  if (c.x_ref >= 0 && c.theta_ref < 0) {
    std::vector<Pose*> poses;
    for (TrajectorySample& s : samples) poses.push_back(&s.reference);
    HeadingsFromMotion(poses);
  }
  // Every other column whose cells are all numbers (or empty): a series.
  std::vector<int> used = {c.step,    c.t,          c.x,        c.y,
                           c.heading, c.x_ref,      c.y_ref,    c.theta_ref,
                           c.v,       c.w,          c.v_cmd,    c.w_cmd,
                           c.status,  c.iterations, c.solve_us, c.safety};
  for (std::size_t column = 0; column < table.names.size(); ++column) {
    if (std::find(used.begin(), used.end(), static_cast<int>(column)) !=
            used.end() ||
        table.names[column].empty()) {
      continue;
    }
    ImportedSeries series{table.names[column], {}};
    bool numeric = true;
    for (std::size_t r = 0; r < table.rows.size() && numeric; ++r) {
      double value = NAN;
      const std::string& text = table.rows[r][column];
      numeric = text.empty() || ParseCsvNumber(text, &value);
      series.values.push_back(value);
    }
    if (numeric) out.extra.push_back(std::move(series));
  }
  return out;
}

}  // namespace

void HeadingsFromMotion(std::vector<Pose*> poses) {
  const std::size_t n = poses.size();
  const auto present = [&](std::size_t k) {
    return std::isfinite(poses[k]->x) && std::isfinite(poses[k]->y);
  };
  std::vector<double> heading(n, NAN);
  for (std::size_t k = 0; k < n; ++k) {
    if (!present(k)) continue;
    const Pose& before = *poses[k > 0 && present(k - 1) ? k - 1 : k];
    const Pose& after = *poses[k + 1 < n && present(k + 1) ? k + 1 : k];
    const double dx = after.x - before.x, dy = after.y - before.y;
    if (dx != 0.0 || dy != 0.0) heading[k] = std::atan2(dy, dx);
  }
  // Before the first motion, the first heading; then each held.
  double held = 0.0;
  for (double h : heading) {
    if (!std::isnan(h)) {
      held = h;
      break;
    }
  }
  bool first = true;
  for (std::size_t k = 0; k < n; ++k) {
    if (!present(k)) {
      poses[k]->theta_radians = NAN;
      continue;
    }
    if (std::isnan(heading[k])) {
      heading[k] = held;
    } else if (!first) {
      heading[k] = held + WrapToPi(heading[k] - held);
    }
    first = false;
    held = heading[k];
    poses[k]->theta_radians = heading[k];
  }
}

TrajectoryFormat TrajectoryFormatOf(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  if (extension == ".tsv") return TrajectoryFormat::kTsv;
  if (extension == ".tum" || extension == ".txt") return TrajectoryFormat::kTum;
  if (extension == ".jsonl") return TrajectoryFormat::kJsonLines;
  return TrajectoryFormat::kCsv;
}

ImportedTrajectory ParseTrajectory(const std::string& text,
                                   const std::string& source,
                                   TrajectoryFormat format,
                                   const TrajectoryImportOptions& options) {
  switch (format) {
    case TrajectoryFormat::kTsv:
      return BuildRecord(ReadDelimited(text, source, '\t'), source, options);
    case TrajectoryFormat::kTum: {
      const ImportTable table = ReadTum(text, source);
      if (table.rows.empty()) {
        throw InputError(source +
                         ": no poses (a TUM file has lines of timestamp tx ty "
                         "tz qx qy qz qw)");
      }
      return BuildRecord(table, source, options);
    }
    case TrajectoryFormat::kJsonLines: {
      const ImportTable table = ReadJsonLines(text, source);
      if (table.rows.empty()) throw InputError(source + ": no JSON lines");
      return BuildRecord(table, source, options);
    }
    case TrajectoryFormat::kAuto:
    case TrajectoryFormat::kCsv:
      break;
  }
  return BuildRecord(ReadDelimited(text, source, ','), source, options);
}

ImportedTrajectory ImportTrajectory(const std::string& path,
                                    const TrajectoryImportOptions& options) {
  const TrajectoryFormat format = options.format == TrajectoryFormat::kAuto
                                      ? TrajectoryFormatOf(path)
                                      : options.format;
  return ParseTrajectory(ReadFile(path, kMaxImportFileBytes), path, format,
                         options);
}

}  // namespace safetrack
