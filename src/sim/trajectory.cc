#include "src/sim/trajectory.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

#include "src/base/csv.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/number_format.h"

namespace safetrack {
namespace {

constexpr std::array<std::string_view, 16> kColumns = {
    "step",       "t",         "x",     "y",     "theta",    "x_ref",
    "y_ref",      "theta_ref", "v",     "w",     "solve_us", "status",
    "iterations", "v_cmd",     "w_cmd", "safety"};
constexpr int kRequiredColumns = 10;
constexpr std::size_t kMaxLineBytes = 1 << 16;

enum Column {
  kStep,
  kT,
  kX,
  kY,
  kTheta,
  kXRef,
  kYRef,
  kThetaRef,
  kV,
  kW,
  kSolveUs,
  kStatus,
  kIterations,
  kVCmd,
  kWCmd,
  kSafety
};

void AppendDouble(double value, std::string* out) {
  out->append(FormatDouble(value));
}

// Locates one row's fields for error messages.
class RowReader {
 public:
  RowReader(const std::string& source, int line_number,
            const std::vector<std::string_view>& fields,
            const std::array<int, kColumns.size()>& index)
      : source_(source), line_(line_number), fields_(fields), index_(index) {}

  bool Present(Column column) const { return index_[column] >= 0; }
  bool Empty(Column column) const {
    return !Present(column) || fields_[index_[column]].empty();
  }
  std::string_view Text(Column column) const { return fields_[index_[column]]; }

  double Number(Column column) const {
    const std::string_view text = Text(column);
    double value = 0.0;
    if (!ParseCsvNumber(text, &value)) {
      Fail(column, "expected a number, found '" + std::string(text) + "'");
    }
    return value;
  }

  double FiniteNumber(Column column) const {
    const double value = Number(column);
    if (!std::isfinite(value)) Fail(column, "expected a finite number");
    return value;
  }

  int Integer(Column column) const {
    const std::string_view text = Text(column);
    int value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, error] = std::from_chars(text.data(), end, value);
    if (text.empty() || error != std::errc() || ptr != end) {
      Fail(column, "expected an integer, found '" + std::string(text) + "'");
    }
    return value;
  }

  [[noreturn]] void Fail(Column column, const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line_) + ": column " +
                     std::to_string(index_[column] + 1) + " ('" +
                     std::string(kColumns[column]) + "'): " + what);
  }

 private:
  const std::string& source_;
  int line_;
  const std::vector<std::string_view>& fields_;
  const std::array<int, kColumns.size()>& index_;
};

}  // namespace

void AlignTimesToStart(TrajectoryRecord* record) {
  if (record->samples.empty()) return;
  const double t0 = record->samples.front().t_seconds;
  for (TrajectorySample& s : record->samples) s.t_seconds -= t0;
}

std::string FormatTrajectoryCsv(const TrajectoryRecord& record) {
  std::string out;
  out.reserve(160 * (record.samples.size() + 1));
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (i > 0) out += ',';
    out += kColumns[i];
  }
  out += '\n';
  for (const TrajectorySample& s : record.samples) {
    out += std::to_string(s.step);
    for (double value :
         {s.t_seconds, s.pose.x, s.pose.y, s.pose.theta_radians, s.reference.x,
          s.reference.y, s.reference.theta_radians}) {
      out += ',';
      AppendDouble(value, &out);
    }
    if (s.has_control) {
      out += ',';
      AppendDouble(s.control.v, &out);
      out += ',';
      AppendDouble(s.control.w_radians, &out);
      out += ',';
      if (!std::isnan(s.solve_us)) AppendDouble(s.solve_us, &out);
      out += ',';
      out += ToString(s.status);
      out += ',';
      out += std::to_string(s.iterations);
      out += ',';
      AppendDouble(s.requested.v, &out);
      out += ',';
      AppendDouble(s.requested.w_radians, &out);
      out += s.safety_intervened ? ",1" : ",0";
    } else {
      out += ",,,,,,,,";
    }
    out += '\n';
  }
  return out;
}

TrajectoryRecord ParseTrajectoryCsv(const std::string& text,
                                    const std::string& source) {
  TrajectoryRecord record;
  std::array<int, kColumns.size()> index;
  index.fill(-1);
  std::size_t header_fields = 0;
  ForEachCsvLine(text, [&](int line_number, std::string_view line) {
    if (line.size() > kMaxLineBytes) {
      throw InputError(source + ":" + std::to_string(line_number) +
                       ": line is longer than " +
                       std::to_string(kMaxLineBytes) + " bytes");
    }
    if (line.empty()) return;
    const std::vector<std::string_view> fields = SplitCsvFields(line);
    if (header_fields == 0) {
      header_fields = fields.size();
      for (std::size_t f = 0; f < fields.size(); ++f) {
        for (std::size_t c = 0; c < kColumns.size(); ++c) {
          if (fields[f] != kColumns[c]) continue;
          if (index[c] >= 0) {
            throw InputError(source + ":1: column '" +
                             std::string(kColumns[c]) + "' appears twice");
          }
          index[c] = static_cast<int>(f);
        }
      }
      for (int c = 0; c < kRequiredColumns; ++c) {
        if (index[c] < 0) {
          throw InputError(source + ":1: missing column '" +
                           std::string(kColumns[c]) +
                           "' (a trajectory CSV needs step,t,x,y,theta,"
                           "x_ref,y_ref,theta_ref,v,w)");
        }
      }
      return;
    }
    if (fields.size() != header_fields) {
      throw InputError(source + ":" + std::to_string(line_number) +
                       ": expected " + std::to_string(header_fields) +
                       " fields as in the header, found " +
                       std::to_string(fields.size()));
    }
    const RowReader row(source, line_number, fields, index);
    TrajectorySample s;
    s.step = row.Integer(kStep);
    if (s.step != static_cast<int>(record.samples.size())) {
      row.Fail(kStep, "expected step " + std::to_string(record.samples.size()) +
                          ", found " + std::to_string(s.step));
    }
    s.t_seconds = row.FiniteNumber(kT);
    // States and applied controls are data every later stage computes with:
    // NaN or infinity there is never meaningful. (What a controller asked
    // for, v_cmd and w_cmd, may be non-finite: the status column says so.)
    s.pose = {row.FiniteNumber(kX), row.FiniteNumber(kY),
              row.FiniteNumber(kTheta)};
    s.reference = {row.FiniteNumber(kXRef), row.FiniteNumber(kYRef),
                   row.FiniteNumber(kThetaRef)};
    s.has_control = !row.Empty(kV) || !row.Empty(kW);
    if (s.has_control) {
      s.control = {row.FiniteNumber(kV), row.FiniteNumber(kW)};
      s.requested = s.control;
      if (!row.Empty(kVCmd)) s.requested.v = row.Number(kVCmd);
      if (!row.Empty(kWCmd)) s.requested.w_radians = row.Number(kWCmd);
      if (!row.Empty(kSolveUs)) s.solve_us = row.Number(kSolveUs);
      if (!row.Empty(kIterations)) s.iterations = row.Integer(kIterations);
      if (!row.Empty(kSafety)) {
        const int safety = row.Integer(kSafety);
        if (safety != 0 && safety != 1) {
          row.Fail(kSafety, "expected 0 or 1, found " + std::to_string(safety));
        }
        s.safety_intervened = safety == 1;
      }
      if (!row.Empty(kStatus) &&
          !ParseSolverStatus(row.Text(kStatus), &s.status)) {
        row.Fail(kStatus, "unknown solver status '" +
                              std::string(row.Text(kStatus)) + "'");
      }
    }
    record.samples.push_back(std::move(s));
  });
  if (header_fields == 0) throw InputError(source + ": empty file, no header");
  return record;
}

bool HasPlans(const TrajectoryRecord& record) {
  for (const TrajectorySample& s : record.samples) {
    if (!s.plan_poses.empty()) return true;
  }
  return false;
}

std::string FormatPlanCsv(const TrajectoryRecord& record) {
  std::string out = "step,i,x,y,theta,v,w\n";
  for (const TrajectorySample& s : record.samples) {
    for (std::size_t i = 0; i < s.plan_poses.size(); ++i) {
      const Pose& p = s.plan_poses[i];
      const Control u =
          i < s.plan_controls.size() ? s.plan_controls[i] : Control{NAN, NAN};
      out += std::to_string(s.step) + ',' + std::to_string(i + 1);
      for (double value : {p.x, p.y, p.theta_radians, u.v, u.w_radians}) {
        out += ',';
        AppendDouble(value, &out);
      }
      out += '\n';
    }
  }
  return out;
}

void ParsePlanCsv(const std::string& text, const std::string& source,
                  TrajectoryRecord* record) {
  int lines = 0;
  ForEachCsvLine(text, [&](int line_number, std::string_view line) {
    lines = line_number;
    const std::string where = source + ":" + std::to_string(line_number);
    if (line_number == 1) {
      if (line != "step,i,x,y,theta,v,w") {
        throw InputError(where + ": expected the header step,i,x,y,theta,v,w");
      }
      return;
    }
    if (line.empty()) return;
    if (line.size() > kMaxLineBytes) {
      throw InputError(where + ": line is longer than " +
                       std::to_string(kMaxLineBytes) + " bytes");
    }
    const std::vector<std::string_view> fields = SplitCsvFields(line);
    if (fields.size() != 7) {
      throw InputError(where + ": expected 7 fields, found " +
                       std::to_string(fields.size()));
    }
    double values[7];
    for (int f = 0; f < 7; ++f) {
      if (!ParseCsvNumber(fields[f], &values[f]) ||
          (f < 5 && !std::isfinite(values[f]))) {
        throw InputError(where + ": column " + std::to_string(f + 1) +
                         ": expected a finite number, found '" +
                         std::string(fields[f]) + "'");
      }
    }
    const double step = values[0];
    if (step < 0 || step >= static_cast<double>(record->samples.size()) ||
        step != std::floor(step)) {
      throw InputError(where + ": step " + std::string(fields[0]) +
                       " is not a step of the trajectory");
    }
    TrajectorySample& sample = record->samples[static_cast<std::size_t>(step)];
    sample.plan_poses.push_back({values[2], values[3], values[4]});
    sample.plan_controls.push_back({values[5], values[6]});
  });
  if (lines == 0) throw InputError(source + ": empty file, no header");
}

TrajectoryRecord ReadTrajectoryCsv(const std::string& path) {
  return ParseTrajectoryCsv(ReadFile(path), path);
}

}  // namespace safetrack
