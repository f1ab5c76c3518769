// The discretized problem the GPI controller solves: the infinite-horizon
// discounted tracking problem
//
//   V*(l, e) = min_pi E[ sum_{t>=0} gamma^t c(l_t, e_t, u_t) | l_0 = l, e_0 = e
//   ]
//
// over the error state e = (p - r, wrap(theta - alpha)) = (ex, ey, eh) on a
// grid, one grid per layer l. With the layer's reference pose (r_l, alpha_l)
// and the next layer l', the error moves as
//
//   ex' = ex + dt v cos(alpha_l + eh) + (r_l - r_l').x + w_x
//   ey' = ey + dt v sin(alpha_l + eh) + (r_l - r_l').y + w_y
//   eh' = wrap(eh + dt w + wrap(alpha_l - alpha_l') + w_theta)
//
// and a stage costs
//
//   c(l, e, u) = p~' Q p~ + q (1 - cos eh)^2 + u' R u
//                + collision_cost [clearance(r_l + p~) < collision_margin].
//
// Two layer kinds: "phase", the reference's phase tau in {0, ..., T - 1} for
// a reference periodic with T steps (l' = tau + 1 mod T, exact), and
// "heading", the project report's variant: the reference heading alpha
// discretized into `heading_layers` values with the reference assumed not to
// move in one step (l' = l, no shift). The heading variant does not know
// where the reference is, so it has no collision cost.
#ifndef SAFETRACK_SRC_CONTROL_GPI_GPI_PROBLEM_H_
#define SAFETRACK_SRC_CONTROL_GPI_GPI_PROBLEM_H_

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "src/control/gpi/gpi_grid.h"
#include "src/model/reference.h"
#include "src/model/unicycle.h"
#include "src/model/world.h"

namespace safetrack {

enum class GpiLayerKind { kPhase, kHeading };
// How the closed loop maps the continuous error to a control: the policy at
// the nearest node, or a one-step look-ahead over a control grid with the
// interpolated expected value.
enum class GpiLookup { kNearest, kLookahead };

// The [gpi] scenario keys; the defaults equal assets/scenarios/pr3.toml.
struct GpiOptions {
  GpiLayerKind layers = GpiLayerKind::kPhase;
  int heading_layers = 11;  // reference headings of the heading variant
  std::array<double, 2> error_extent_m{1.5, 1.5};
  std::array<int, 2> error_points{41, 41};
  double error_power = 2.0;  // 1 uniform, > 1 denser near zero
  int heading_points = 32;
  double heading_power = 1.5;
  int v_points = 6;  // controls: uniform over the limits, ends included
  int w_points = 11;
  double gamma = 0.95;
  Eigen::Matrix2d Q = 300.0 * Eigen::Matrix2d::Identity();
  double q = 5.0;
  Eigen::Matrix2d R = 0.1 * Eigen::Matrix2d::Identity();
  double collision_cost = 1e4;
  double collision_margin_m = 0.08;
  // Solver: stop when max |V_k - V_{k-1}| of a greedy backup is below
  // `threshold`; each iteration is the greedy backup followed by
  // evaluation_sweeps - 1 sweeps of its policy (1 is value iteration).
  double threshold = 1e-3;
  int evaluation_sweeps = 3;
  int max_iterations = 2000;
  // Closed loop (not part of the solve).
  GpiLookup lookup = GpiLookup::kLookahead;
  int lookahead_v_points = 21;
  int lookahead_w_points = 41;
  // A policy file to use; empty to solve (or reuse the cache under out/).
  std::string policy_path;

  // Checks ranges the TOML reader does not (for options built in code).
  bool IsValid(std::string* error) const;
};

struct GpiLayer {
  Pose reference;          // (r_l, alpha_l)
  int next = 0;            // l'
  double shift_x_m = 0.0;  // (r_l - r_l').x
  double shift_y_m = 0.0;
  double heading_shift_radians = 0.0;  // wrap(alpha_l - alpha_l')
  bool collisions = false;             // whether the collision cost applies
};

struct GpiProblem {
  GpiLayerKind kind = GpiLayerKind::kPhase;
  std::vector<GpiLayer> layers;
  GridAxis x_axis;        // ex, m
  GridAxis y_axis;        // ey, m
  GridAxis heading_axis;  // eh, rad, periodic
  // Control u = (v_values[a], w_values[b]) has the index a * w_count + b.
  std::vector<double> v_values;
  std::vector<double> w_values;
  double dt_seconds = 0.5;
  std::array<double, 3> sigma{};  // standard deviations of w_x, w_y, w_theta
  double gamma = 0.95;
  Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
  double q = 0.0;
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();
  double collision_cost = 0.0;
  double collision_margin_m = 0.0;
  World world;
  double threshold = 1e-3;
  int evaluation_sweeps = 1;
  int max_iterations = 1000;
  // The options it was made from (grid parameters, for the policy file).
  GpiOptions options;

  int layer_count() const { return static_cast<int>(layers.size()); }
  // States per layer: x * y * heading nodes.
  std::size_t layer_size() const {
    return static_cast<std::size_t>(x_axis.size()) * y_axis.size() *
           heading_axis.size();
  }
  std::size_t state_count() const { return layer_size() * layers.size(); }
  int control_count() const {
    return static_cast<int>(v_values.size() * w_values.size());
  }
  // States are stored layer by layer, then x, then y, heading fastest.
  std::size_t StateIndex(int layer, int ix, int iy, int ih) const {
    return ((static_cast<std::size_t>(layer) * x_axis.size() + ix) *
                y_axis.size() +
            iy) *
               heading_axis.size() +
           ih;
  }
  Control ControlAt(int index) const {
    const int w_count = static_cast<int>(w_values.size());
    return {v_values[index / w_count], w_values[index % w_count]};
  }
  // u' R u.
  double ControlCost(double v, double w) const {
    return R(0, 0) * v * v + (R(0, 1) + R(1, 0)) * v * w + R(1, 1) * w * w;
  }
  // p~' Q p~ + collision cost: the part of c that depends on position.
  double PositionCost(int layer, double ex, double ey) const;
  // q (1 - cos eh)^2.
  double HeadingCost(double eh) const {
    const double h = 1.0 - std::cos(eh);
    return q * h * h;
  }
};

// The most states MakeGpiProblem accepts (about 4 GiB of tables).
inline constexpr std::size_t kMaxGpiStates = std::size_t{150'000'000};

// Builds the problem; `options` must be valid. sigma is zero for a
// noise-free scenario. Throws InputError if the phase variant is asked of a
// reference that does not repeat, or the grid is too large.
GpiProblem MakeGpiProblem(const GpiOptions& options, const Reference& reference,
                          const World& world, const ControlLimits& limits,
                          double dt_seconds,
                          const std::array<double, 3>& sigma);

// `points` values uniform over the range, both ends included; one point is
// the middle. The control grids.
std::vector<double> UniformPoints(const Interval& range, int points);

// FNV-1a (64 bit) over every number the solve reads: layer kind and layers,
// grid nodes, controls, dt, noise, costs, free space and solver settings.
// Two problems with the same hash have the same solution.
std::uint64_t ProblemHash(const GpiProblem& problem);

std::string_view ToString(GpiLayerKind kind);
std::string_view ToString(GpiLookup lookup);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_GPI_GPI_PROBLEM_H_
