// Summary numbers of one run, written as metrics.json (a flat JSON object,
// a public format) and printed as a short table.
#ifndef SAFETRACK_SRC_SIM_METRICS_H_
#define SAFETRACK_SRC_SIM_METRICS_H_

#include <array>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "src/model/cost.h"
#include "src/model/world.h"
#include "src/sim/controller.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct Metrics {
  // sum_k ||x_{k+1} - (r_k, alpha_k)|| over the 3-vector, theta unwrapped:
  // the starter's accumulated error, so numbers compare with its users'.
  double starter_error = 0.0;
  // The same with the heading difference wrapped to [-pi, pi).
  double starter_error_wrapped = 0.0;
  // ||p_k - r_k|| at the same step, over every row k = 0 ... N.
  double position_error_mean = 0.0;
  double position_error_rms = 0.0;
  double position_error_max = 0.0;
  // |wrap(theta_k - alpha_k)| over every row.
  double heading_error_mean = 0.0;
  double heading_error_max = 0.0;
  int collisions = 0;            // rows inside an obstacle or outside the arena
  double min_clearance = 0.0;    // m, negative inside
  double control_effort = 0.0;   // sum_k u_k' R u_k
  double discounted_cost = 0.0;  // sum_k gamma^k l(e_k, u_k)
  int clipped_steps = 0;         // controls the simulator had to clip
  int safety_interventions = 0;  // steps whose control the filter changed
  std::array<int, kSolverStatusCount> status_counts{};
  double iterations_mean = 0.0;
  int iterations_max = 0;
  // Controller time per step and the whole run; NaN when not measured.
  double solve_us_mean = NAN;
  double solve_us_median = NAN;
  double solve_us_p99 = NAN;
  double solve_us_max = NAN;
  double wall_s = NAN;
  int steps = 0;
  // The counts the record could not give (of a trajectory from elsewhere
  // without controls, solver columns or a world); numbers not measured are
  // NaN instead. Empty for every run safetrack simulated.
  std::set<std::string> unmeasured_counts;
  std::uint64_t seed = 0;
  std::string controller;
  std::string noise;
};

// One number of metrics.json: its key, its unit ("" where it has none: the
// starter errors and costs mix units) and how to read and set it in a
// Metrics (NaN where it was not measured, a count's too). MetricFields() is the
// one list of metrics: metrics.json, the sweeps' columns and statistics, and
// the units of reports and figures all come from it.
struct MetricField {
  std::string name;
  std::string display;  // for readers: "mean position error"
  std::string unit;
  bool integer = false;  // a count, written as an integer
  std::function<double(const Metrics&)> get;
  std::function<void(Metrics*, double)> set;
};

// In metrics.json's order. The run's seed, controller and noise, which
// name the run rather than measure it, are not among them.
const std::vector<MetricField>& MetricFields();
// The field of that name, or nullptr.
const MetricField* FindMetricField(std::string_view name);
// The unit of a metric; "" for none and for a name not in the list.
std::string MetricUnit(std::string_view name);

// How reports and figures name a metric for readers (its field's display:
// "mean position error" for position_error_mean), and whether its values
// are never negative (every metric but min_clearance: errors, counts, costs,
// times), so figures keep zero in view and clip intervals at it. A name not in
// the list is its own display name and may be negative.
std::string MetricDisplayName(std::string_view name);
bool IsNonNegativeMetric(std::string_view name);

// `limits` tell clipped requests apart from the safety filter's changes.
// `content` says what the record holds: what it lacks is not measured (NaN,
// or among unmeasured_counts): the errors and the starter's error without a
// reference, collisions and clearance in a world without bounds, effort
// and cost without controls, clipping without requests or limits, the
// safety filter's and solver's counts without their columns. Rows without a
// reference (NaN) are left out of the errors.
Metrics ComputeMetrics(const TrajectoryRecord& record, const World& world,
                       const ControlLimits& limits, const StageCost& cost,
                       const RecordContent& content = {});
// Whether the metric was measured (its value is not NaN).
bool IsMeasured(const MetricField& field, const Metrics& metrics);

// The per-row errors the metrics summarize (figures plot them over time):
// ||p_k - r_k|| in m, and wrap(theta_k - alpha_k) in rad, signed (the
// metrics take its absolute value).
double PositionError(const TrajectorySample& sample);
double HeadingError(const TrajectorySample& sample);

// numpy.percentile's default (linear interpolation between order
// statistics), as the solve-time percentiles use; `sorted` must be sorted
// and not empty.
double Percentile(const std::vector<double>& sorted, double percent);

// The JSON object, keys in a fixed order; NaN values are written as null.
std::string FormatMetricsJson(const Metrics& metrics);
// Reads what FormatMetricsJson writes (every key, of its type, and no
// other); false, leaving `metrics` unspecified, on anything else.
bool ParseMetricsJson(std::string_view text, Metrics* metrics);
// A short aligned table for the terminal.
std::string FormatMetricsTable(const Metrics& metrics);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SIM_METRICS_H_
