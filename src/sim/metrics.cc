#include "src/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "src/base/angles.h"

namespace safetrack {
namespace {

double Norm3(double a, double b, double c) {
  return std::sqrt(a * a + b * b + c * c);
}

}  // namespace

double PositionError(const TrajectorySample& sample) {
  return std::hypot(sample.pose.x - sample.reference.x,
                    sample.pose.y - sample.reference.y);
}

double HeadingError(const TrajectorySample& sample) {
  return WrapToPi(sample.pose.theta_radians - sample.reference.theta_radians);
}

double Percentile(const std::vector<double>& sorted, double percent) {
  const double position = percent / 100.0 * (sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - below;
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

Metrics ComputeMetrics(const TrajectoryRecord& record, const World& world,
                       const ControlLimits& limits, const StageCost& cost,
                       const RecordContent& content) {
  Metrics m;
  const auto& samples = record.samples;
  if (samples.empty()) return m;
  m.steps = static_cast<int>(samples.size()) - 1;
  m.min_clearance = std::numeric_limits<double>::infinity();
  double squared_sum = 0.0;
  double discount = 1.0;
  long iterations_sum = 0;
  int referenced_rows = 0;
  std::vector<double> solve_us;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const TrajectorySample& s = samples[k];
    const bool referenced = content.reference && !std::isnan(s.reference.x);
    if (referenced) {
      ++referenced_rows;
      const double position_error = PositionError(s);
      const double heading_error = std::abs(HeadingError(s));
      m.position_error_mean += position_error;
      squared_sum += position_error * position_error;
      m.position_error_max = std::max(m.position_error_max, position_error);
      m.heading_error_mean += heading_error;
      m.heading_error_max = std::max(m.heading_error_max, heading_error);
    }
    const double clearance = world.Clearance(s.pose.x, s.pose.y);
    m.min_clearance = std::min(m.min_clearance, clearance);
    if (clearance < 0) ++m.collisions;

    if (referenced && k + 1 < samples.size()) {
      const Pose& next = samples[k + 1].pose;
      const double dx = next.x - s.reference.x;
      const double dy = next.y - s.reference.y;
      const double dtheta = next.theta_radians - s.reference.theta_radians;
      m.starter_error += Norm3(dx, dy, dtheta);
      m.starter_error_wrapped += Norm3(dx, dy, WrapToPi(dtheta));
    }
    if (!s.has_control) continue;
    const double effort = cost.Effort(s.control);
    m.control_effort += effort;
    if (referenced) {
      m.discounted_cost +=
          discount * (cost.Tracking(s.pose, s.reference) + effort);
    }
    discount *= cost.gamma;
    const Control clipped = limits.Clamp(s.requested);
    if (clipped.v != s.requested.v ||
        clipped.w_radians != s.requested.w_radians) {
      ++m.clipped_steps;
    }
    if (s.safety_intervened) ++m.safety_interventions;
    ++m.status_counts[static_cast<int>(s.status)];
    iterations_sum += s.iterations;
    m.iterations_max = std::max(m.iterations_max, s.iterations);
    if (!std::isnan(s.solve_us)) solve_us.push_back(s.solve_us);
  }
  if (referenced_rows > 0) {
    m.position_error_mean /= referenced_rows;
    m.position_error_rms = std::sqrt(squared_sum / referenced_rows);
    m.heading_error_mean /= referenced_rows;
  } else {
    for (double* error :
         {&m.starter_error, &m.starter_error_wrapped, &m.position_error_mean,
          &m.position_error_rms, &m.position_error_max, &m.heading_error_mean,
          &m.heading_error_max, &m.discounted_cost}) {
      *error = NAN;
    }
  }
  if (m.steps > 0)
    m.iterations_mean = static_cast<double>(iterations_sum) / m.steps;
  if (!solve_us.empty()) {
    std::sort(solve_us.begin(), solve_us.end());
    double sum = 0.0;
    for (double us : solve_us) sum += us;
    m.solve_us_mean = sum / solve_us.size();
    m.solve_us_median = Percentile(solve_us, 50);
    m.solve_us_p99 = Percentile(solve_us, 99);
    m.solve_us_max = solve_us.back();
  }
  m.wall_s = record.wall_seconds;
  // What the record cannot tell is not measured, rather than zero.
  if (!world.HasBounds()) {
    m.min_clearance = NAN;
    m.unmeasured_counts.insert("collisions");
  }
  if (!content.controls) m.control_effort = m.discounted_cost = NAN;
  if (!content.controls || !content.requested || !content.limits) {
    m.unmeasured_counts.insert("clipped_steps");
  }
  if (!content.controls || !content.safety) {
    m.unmeasured_counts.insert("safety_interventions");
  }
  if (!content.controls || !content.solver) {
    m.iterations_mean = NAN;
    m.unmeasured_counts.insert("iterations_max");
    for (int i = 0; i < kSolverStatusCount; ++i) {
      m.unmeasured_counts.insert(
          "status_" + std::string(ToString(static_cast<SolverStatus>(i))));
    }
  }
  return m;
}

bool IsMeasured(const MetricField& field, const Metrics& metrics) {
  return !std::isnan(field.get(metrics));
}

const std::vector<MetricField>& MetricFields() {
  static const std::vector<MetricField>* fields = [] {
    auto* out = new std::vector<MetricField>;
    auto number = [out](const char* name, const char* display, const char* unit,
                        double Metrics::*member) {
      out->push_back({name, display, unit, false,
                      [member](const Metrics& m) { return m.*member; },
                      [member](Metrics* m, double x) { m->*member = x; }});
    };
    // A count not measured reads as NaN, and is set so.
    auto count_field = [](const std::string& name, const std::string& display,
                          const char* unit,
                          std::function<int(const Metrics&)> read,
                          std::function<int&(Metrics*)> write) {
      return MetricField{name,
                         display,
                         unit,
                         true,
                         [name, read](const Metrics& m) {
                           if (m.unmeasured_counts.count(name) > 0)
                             return double{NAN};
                           return static_cast<double>(read(m));
                         },
                         [name, write](Metrics* m, double x) {
                           if (std::isnan(x)) {
                             write(m) = 0;
                             m->unmeasured_counts.insert(name);
                             return;
                           }
                           write(m) = static_cast<int>(x);
                           m->unmeasured_counts.erase(name);
                         }};
    };
    auto count = [out, count_field](const char* name, const char* display,
                                    const char* unit, int Metrics::*member) {
      out->push_back(count_field(
          name, display, unit, [member](const Metrics& m) { return m.*member; },
          [member](Metrics* m) -> int& { return m->*member; }));
    };
    number("starter_error", "accumulated error (starter's)", "",
           &Metrics::starter_error);
    number("starter_error_wrapped", "accumulated error, heading wrapped", "",
           &Metrics::starter_error_wrapped);
    number("position_error_mean", "mean position error", "m",
           &Metrics::position_error_mean);
    number("position_error_rms", "RMS position error", "m",
           &Metrics::position_error_rms);
    number("position_error_max", "largest position error", "m",
           &Metrics::position_error_max);
    number("heading_error_mean", "mean heading error", "rad",
           &Metrics::heading_error_mean);
    number("heading_error_max", "largest heading error", "rad",
           &Metrics::heading_error_max);
    count("collisions", "steps in collision", "steps", &Metrics::collisions);
    number("min_clearance", "smallest clearance", "m", &Metrics::min_clearance);
    number("control_effort", "control effort", "", &Metrics::control_effort);
    number("discounted_cost", "discounted cost", "", &Metrics::discounted_cost);
    count("clipped_steps", "clipped steps", "steps", &Metrics::clipped_steps);
    count("safety_interventions", "safety filter's changes (steps)", "steps",
          &Metrics::safety_interventions);
    for (int i = 0; i < kSolverStatusCount; ++i) {
      const std::string status(ToString(static_cast<SolverStatus>(i)));
      out->push_back(count_field(
          "status_" + status, "steps solved \"" + status + "\"", "steps",
          [i](const Metrics& m) { return m.status_counts[i]; },
          [i](Metrics* m) -> int& { return m->status_counts[i]; }));
    }
    number("iterations_mean", "mean solver iterations", "",
           &Metrics::iterations_mean);
    count("iterations_max", "most solver iterations", "",
          &Metrics::iterations_max);
    number("solve_us_mean", "mean controller time per step", "µs",
           &Metrics::solve_us_mean);
    number("solve_us_median", "median controller time per step", "µs",
           &Metrics::solve_us_median);
    number("solve_us_p99", "99th percentile controller time per step", "µs",
           &Metrics::solve_us_p99);
    number("solve_us_max", "longest controller time per step", "µs",
           &Metrics::solve_us_max);
    number("wall_s", "wall time", "s", &Metrics::wall_s);
    count("steps", "steps", "steps", &Metrics::steps);
    return out;
  }();
  return *fields;
}

const MetricField* FindMetricField(std::string_view name) {
  for (const MetricField& field : MetricFields()) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

std::string MetricUnit(std::string_view name) {
  const MetricField* field = FindMetricField(name);
  return field == nullptr ? std::string() : field->unit;
}

std::string MetricDisplayName(std::string_view name) {
  const MetricField* field = FindMetricField(name);
  return field == nullptr ? std::string(name) : field->display;
}

bool IsNonNegativeMetric(std::string_view name) {
  return FindMetricField(name) != nullptr && name != "min_clearance";
}

std::string FormatMetricsJson(const Metrics& m) {
  nlohmann::ordered_json json;
  for (const MetricField& field : MetricFields()) {
    const double value = field.get(m);
    if (field.integer && !std::isnan(value)) {
      json[field.name] = static_cast<std::int64_t>(value);
    } else if (std::isfinite(value)) {
      json[field.name] = value;
    } else {
      json[field.name] = nullptr;
    }
  }
  json["seed"] = m.seed;
  json["controller"] = m.controller;
  json["noise"] = m.noise;
  return json.dump(2) + "\n";
}

bool ParseMetricsJson(std::string_view text, Metrics* metrics) {
  nlohmann::ordered_json json;
  try {
    json = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  const std::vector<MetricField>& fields = MetricFields();
  if (!json.is_object() || json.size() != fields.size() + 3) return false;
  for (const MetricField& field : fields) {
    const auto found = json.find(field.name);
    if (found == json.end()) return false;
    if (found->is_null()) {
      field.set(metrics, NAN);
    } else if (field.integer) {
      if (!found->is_number_integer()) return false;
      field.set(metrics, static_cast<double>(found->get<std::int64_t>()));
    } else if (found->is_number()) {
      field.set(metrics, found->get<double>());
    } else {
      return false;
    }
  }
  const auto seed = json.find("seed");
  const auto controller = json.find("controller");
  const auto noise = json.find("noise");
  if (seed == json.end() || !seed->is_number_unsigned() ||
      controller == json.end() || !controller->is_string() ||
      noise == json.end() || !noise->is_string()) {
    return false;
  }
  metrics->seed = seed->get<std::uint64_t>();
  metrics->controller = controller->get<std::string>();
  metrics->noise = noise->get<std::string>();
  return true;
}

std::string FormatMetricsTable(const Metrics& m) {
  std::string out;
  auto row = [&out](const char* name, const std::string& value) {
    char line[128];
    std::snprintf(line, sizeof(line), "  %-24s %s\n", name, value.c_str());
    out += line;
  };
  auto fixed = [](double value, const char* unit, int digits = 4) {
    if (std::isnan(value)) return std::string("n/a");
    char text[64];
    std::snprintf(text, sizeof(text), "%.*f%s", digits, value, unit);
    return std::string(text);
  };
  row("controller", m.controller + " (noise " + m.noise + ", seed " +
                        std::to_string(m.seed) + ", " +
                        std::to_string(m.steps) + " steps)");
  row("starter_error", fixed(m.starter_error, ""));
  row("starter_error_wrapped", fixed(m.starter_error_wrapped, ""));
  row("position_error mean", fixed(m.position_error_mean, " m"));
  row("position_error rms", fixed(m.position_error_rms, " m"));
  row("position_error max", fixed(m.position_error_max, " m"));
  row("heading_error mean", fixed(m.heading_error_mean, " rad"));
  row("collisions", std::to_string(m.collisions));
  row("min_clearance", fixed(m.min_clearance, " m"));
  row("safety_interventions", std::to_string(m.safety_interventions));
  row("discounted_cost", fixed(m.discounted_cost, ""));
  row("solve time median/p99", fixed(m.solve_us_median, " us", 1) + " / " +
                                   fixed(m.solve_us_p99, " us", 1));
  row("wall time", fixed(m.wall_s, " s", 3));
  return out;
}

}  // namespace safetrack
