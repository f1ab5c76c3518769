#include "src/control/gpi/gpi_problem.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "src/base/angles.h"
#include "src/base/hash.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

bool IsSymmetricPositiveDefinite(const Eigen::Matrix2d& m) {
  return m.allFinite() && m(0, 1) == m(1, 0) && m(0, 0) > 0 &&
         m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0) > 0;
}

// Feeds numbers to FNV-1a as little-endian bytes.
class Fnv1a {
 public:
  void Bytes(const void* data, std::size_t size) {
    hash_ = Fnv1a64(data, size, hash_);
  }
  void Double(double value) {
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    Integer(bits);
  }
  void Integer(std::uint64_t value) {
    unsigned char bytes[8];
    for (int i = 0; i < 8; ++i) bytes[i] = (value >> (8 * i)) & 0xff;
    Bytes(bytes, 8);
  }
  void Doubles(const std::vector<double>& values) {
    Integer(values.size());
    for (double value : values) Double(value);
  }
  void Matrix(const Eigen::Matrix2d& m) {
    for (int i = 0; i < 4; ++i) Double(m(i / 2, i % 2));
  }
  std::uint64_t hash() const { return hash_; }

 private:
  std::uint64_t hash_ = kFnv1aOffsetBasis;
};

}  // namespace

std::vector<double> UniformPoints(const Interval& range, int points) {
  if (points == 1) return {0.5 * (range.lower + range.upper)};
  std::vector<double> values(points);
  for (int i = 0; i < points; ++i) {
    values[i] = range.lower + (range.upper - range.lower) * i / (points - 1);
  }
  return values;
}

bool GpiOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    *error = what;
    return false;
  };
  struct Count {
    const char* key;
    int value, minimum, maximum;
  };
  const Count counts[] = {{"heading_layers", heading_layers, 1, 3600},
                          {"heading_points", heading_points, 1, 2001},
                          {"v_points", v_points, 1, 255},
                          {"w_points", w_points, 1, 255},
                          {"evaluation_sweeps", evaluation_sweeps, 1, 100000},
                          {"max_iterations", max_iterations, 1, 1000000},
                          {"lookahead_v_points", lookahead_v_points, 1, 1001},
                          {"lookahead_w_points", lookahead_w_points, 1, 1001}};
  for (const Count& c : counts) {
    if (c.value < c.minimum || c.value > c.maximum) {
      return fail(std::string(c.key) + ": expected an integer from " +
                  std::to_string(c.minimum) + " to " +
                  std::to_string(c.maximum));
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (!(error_extent_m[i] > 0) || !std::isfinite(error_extent_m[i])) {
      return fail("error_extent: expected two positive half-widths (m)");
    }
    if (error_points[i] < 1 || error_points[i] > 2001) {
      return fail("error_points: expected two whole numbers from 1 to 2001");
    }
  }
  if (!(error_power >= 1 && error_power <= 10)) {
    return fail("error_power: expected 1 to 10");
  }
  if (!(heading_power >= 1 && heading_power <= 10)) {
    return fail("heading_power: expected 1 to 10");
  }
  if (!(gamma > 0 && gamma < 1)) {
    return fail(
        "gamma: expected a discount in (0, 1) (the horizon is infinite)");
  }
  if (!IsSymmetricPositiveDefinite(Q)) {
    return fail("Q: expected a symmetric positive definite weight");
  }
  if (!IsSymmetricPositiveDefinite(R)) {
    return fail("R: expected a symmetric positive definite weight");
  }
  const std::pair<const char*, double> non_negative[] = {
      {"q", q},
      {"collision_cost", collision_cost},
      {"collision_margin", collision_margin_m}};
  for (const auto& [key, value] : non_negative) {
    if (!(value >= 0 && std::isfinite(value))) {
      return fail(std::string(key) + ": expected a number >= 0");
    }
  }
  if (!(threshold > 0) || !std::isfinite(threshold)) {
    return fail("threshold: expected a number > 0");
  }
  return true;
}

double GpiProblem::PositionCost(int layer, double ex, double ey) const {
  double cost =
      Q(0, 0) * ex * ex + (Q(0, 1) + Q(1, 0)) * ex * ey + Q(1, 1) * ey * ey;
  const GpiLayer& l = layers[layer];
  if (l.collisions && world.Clearance(l.reference.x + ex, l.reference.y + ey) <
                          collision_margin_m) {
    cost += collision_cost;
  }
  return cost;
}

GpiProblem MakeGpiProblem(const GpiOptions& options, const Reference& reference,
                          const World& world, const ControlLimits& limits,
                          double dt_seconds,
                          const std::array<double, 3>& sigma) {
  GpiProblem problem;
  problem.kind = options.layers;
  if (options.layers == GpiLayerKind::kPhase) {
    const int period = reference.period_steps();
    if (period <= 0) {
      throw InputError(
          "gpi.layers: \"phase\" needs a reference that repeats after a "
          "whole number of steps; this one does not (use layers = "
          "\"heading\")");
    }
    problem.layers.resize(period);
    for (int tau = 0; tau < period; ++tau) {
      GpiLayer& layer = problem.layers[tau];
      const Pose r = reference.At(tau);
      const Pose next = reference.At(tau + 1);
      layer.reference = r;
      layer.next = (tau + 1) % period;
      layer.shift_x_m = r.x - next.x;
      layer.shift_y_m = r.y - next.y;
      layer.heading_shift_radians =
          WrapToPi(r.theta_radians - next.theta_radians);
      layer.collisions = true;
    }
  } else {
    const GridAxis alphas = MakeHeadingAxis(options.heading_layers, 1.0);
    problem.layers.resize(options.heading_layers);
    for (int l = 0; l < options.heading_layers; ++l) {
      GpiLayer& layer = problem.layers[l];
      layer.reference = {0.0, 0.0, alphas.node(l)};
      layer.next = l;
      layer.collisions = false;
    }
  }
  problem.x_axis = MakeErrorAxis(options.error_extent_m[0],
                                 options.error_points[0], options.error_power);
  problem.y_axis = MakeErrorAxis(options.error_extent_m[1],
                                 options.error_points[1], options.error_power);
  problem.heading_axis =
      MakeHeadingAxis(options.heading_points, options.heading_power);
  problem.v_values = UniformPoints(limits.v, options.v_points);
  problem.w_values = UniformPoints(limits.w, options.w_points);
  problem.dt_seconds = dt_seconds;
  problem.sigma = sigma;
  problem.gamma = options.gamma;
  problem.Q = options.Q;
  problem.q = options.q;
  problem.R = options.R;
  problem.collision_cost = options.collision_cost;
  problem.collision_margin_m = options.collision_margin_m;
  problem.world = world;
  problem.threshold = options.threshold;
  problem.evaluation_sweeps = options.evaluation_sweeps;
  problem.max_iterations = options.max_iterations;
  problem.options = options;
  const double states = static_cast<double>(problem.layer_size()) *
                        static_cast<double>(problem.layers.size());
  if (states > static_cast<double>(kMaxGpiStates)) {
    // About 32 bytes per state: measured as the peak memory of solving the
    // default 5.4-million-state grid (164 MiB).
    char message[256];
    std::snprintf(message, sizeof message,
                  "gpi: the grid has %.0f states, which would need about "
                  "%.1f GiB of tables; the limit is %zu states (about %.1f "
                  "GiB): use fewer gpi.error_points, gpi.heading_points or "
                  "phase layers",
                  states, states * 32 / (1u << 30), kMaxGpiStates,
                  kMaxGpiStates * 32.0 / (1u << 30));
    throw InputError(message);
  }
  return problem;
}

std::uint64_t ProblemHash(const GpiProblem& p) {
  Fnv1a h;
  h.Integer(p.kind == GpiLayerKind::kPhase ? 0 : 1);
  h.Integer(p.layers.size());
  for (const GpiLayer& l : p.layers) {
    h.Double(l.reference.x);
    h.Double(l.reference.y);
    h.Double(l.reference.theta_radians);
    h.Integer(static_cast<std::uint64_t>(l.next));
    h.Double(l.shift_x_m);
    h.Double(l.shift_y_m);
    h.Double(l.heading_shift_radians);
    h.Integer(l.collisions ? 1 : 0);
  }
  h.Doubles(p.x_axis.nodes());
  h.Doubles(p.y_axis.nodes());
  h.Doubles(p.heading_axis.nodes());
  h.Double(p.heading_axis.period());
  h.Doubles(p.v_values);
  h.Doubles(p.w_values);
  h.Double(p.dt_seconds);
  for (double s : p.sigma) h.Double(s);
  h.Double(p.gamma);
  h.Matrix(p.Q);
  h.Double(p.q);
  h.Matrix(p.R);
  h.Double(p.collision_cost);
  h.Double(p.collision_margin_m);
  h.Double(p.world.x_limits.lower);
  h.Double(p.world.x_limits.upper);
  h.Double(p.world.y_limits.lower);
  h.Double(p.world.y_limits.upper);
  h.Integer(p.world.obstacles.size());
  for (const CircleObstacle& o : p.world.obstacles) {
    h.Double(o.center_x);
    h.Double(o.center_y);
    h.Double(o.radius);
  }
  // Polygons only when there are any, so the worlds of circles keep the
  // hashes their policy files were saved under.
  if (!p.world.polygons.empty()) {
    h.Integer(p.world.polygons.size());
    for (const PolygonObstacle& polygon : p.world.polygons) {
      h.Integer(polygon.vertices.size());
      for (const PlanarPoint& v : polygon.vertices) {
        h.Double(v.x);
        h.Double(v.y);
      }
    }
  }
  h.Double(p.threshold);
  h.Integer(static_cast<std::uint64_t>(p.evaluation_sweeps));
  h.Integer(static_cast<std::uint64_t>(p.max_iterations));
  return h.hash();
}

std::string_view ToString(GpiLayerKind kind) {
  return kind == GpiLayerKind::kPhase ? "phase" : "heading";
}

std::string_view ToString(GpiLookup lookup) {
  return lookup == GpiLookup::kNearest ? "nearest" : "lookahead";
}

}  // namespace safetrack
