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
                       const ControlLimits& limits, const StageCost& cost) {
  Metrics m;
  const auto& samples = record.samples;
  if (samples.empty()) return m;
  m.steps = static_cast<int>(samples.size()) - 1;
  m.min_clearance = std::numeric_limits<double>::infinity();
  double squared_sum = 0.0;
  double discount = 1.0;
  long iterations_sum = 0;
  std::vector<double> solve_us;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const TrajectorySample& s = samples[k];
    const double position_error = PositionError(s);
    const double heading_error = std::abs(HeadingError(s));
    m.position_error_mean += position_error;
    squared_sum += position_error * position_error;
    m.position_error_max = std::max(m.position_error_max, position_error);
    m.heading_error_mean += heading_error;
    m.heading_error_max = std::max(m.heading_error_max, heading_error);
    const double clearance = world.Clearance(s.pose.x, s.pose.y);
    m.min_clearance = std::min(m.min_clearance, clearance);
    if (clearance < 0) ++m.collisions;

    if (k + 1 < samples.size()) {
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
    m.discounted_cost +=
        discount * (cost.Tracking(s.pose, s.reference) + effort);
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
  const double rows = static_cast<double>(samples.size());
  m.position_error_mean /= rows;
  m.position_error_rms = std::sqrt(squared_sum / rows);
  m.heading_error_mean /= rows;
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
  return m;
}

std::string FormatMetricsJson(const Metrics& m) {
  nlohmann::ordered_json json;
  auto number = [](double value) {
    return std::isfinite(value) ? nlohmann::ordered_json(value)
                                : nlohmann::ordered_json(nullptr);
  };
  json["starter_error"] = number(m.starter_error);
  json["starter_error_wrapped"] = number(m.starter_error_wrapped);
  json["position_error_mean"] = number(m.position_error_mean);
  json["position_error_rms"] = number(m.position_error_rms);
  json["position_error_max"] = number(m.position_error_max);
  json["heading_error_mean"] = number(m.heading_error_mean);
  json["heading_error_max"] = number(m.heading_error_max);
  json["collisions"] = m.collisions;
  json["min_clearance"] = number(m.min_clearance);
  json["control_effort"] = number(m.control_effort);
  json["discounted_cost"] = number(m.discounted_cost);
  json["clipped_steps"] = m.clipped_steps;
  json["safety_interventions"] = m.safety_interventions;
  for (int i = 0; i < kSolverStatusCount; ++i) {
    json["status_" + std::string(ToString(static_cast<SolverStatus>(i)))] =
        m.status_counts[i];
  }
  json["iterations_mean"] = number(m.iterations_mean);
  json["iterations_max"] = m.iterations_max;
  json["solve_us_mean"] = number(m.solve_us_mean);
  json["solve_us_median"] = number(m.solve_us_median);
  json["solve_us_p99"] = number(m.solve_us_p99);
  json["solve_us_max"] = number(m.solve_us_max);
  json["wall_s"] = number(m.wall_s);
  json["steps"] = m.steps;
  json["seed"] = m.seed;
  json["controller"] = m.controller;
  json["noise"] = m.noise;
  return json.dump(2) + "\n";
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
