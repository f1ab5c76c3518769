// The grids of the GPI controller and the expectation over the motion noise
// on them. An axis is a strictly increasing list of nodes, bounded (a
// position error) or periodic (a heading error, period 2 pi). A value on the
// grid means its piecewise-linear interpolant V_I, extended as a constant
// beyond the ends of a bounded axis.
//
// The expectation E[V(m + w)] over Gaussian noise w ~ N(0, sigma^2), sigma a
// standard deviation, is computed in two exact-where-it-matters steps,
// separable because the noise is axis-aligned and independent per axis:
//
//  1. Smoothing. At every node x_i the smoothed value is the exact
//     expectation of the interpolant, W_i = E[V_I(x_i + w)]
//     = sum_j K_ij V_j, with K_ij = E[hat_j(x_i + w)] the integral of the
//     j-th hat function against the Gaussian density. On a cell [a, b] of
//     width h, with P = Phi(beta) - Phi(alpha) and
//     M = (x_i - a) P + sigma (phi(alpha) - phi(beta)) the first moment of the
//     Gaussian over the cell relative to a (alpha, beta the cell ends in
//     units of sigma from x_i), the cell adds M / h to node b and P - M / h
//     to node a. The Gaussian is truncated at +-6 sigma (a mass of 2e-9) and
//     the weights renormalized.
//  2. Interpolation. E[V(m + w)] ~= W_I(m): the linear interpolation of the
//     smoothed values at the noise-free mean m.
//
// Why this and not the Gaussian density at the neighbouring nodes,
// normalized: when sigma is much smaller than the node spacing (0.04 m
// against 0.3 m on the report's grid) the density weights collapse onto the
// nearest node, the mean jumps to it and a small control has no effect at
// all. Here the combined weights w_j = (1 - f) K_lower,j + f K_upper,j sum to
// one, have exactly the mean m (inside a bounded axis, where the interpolant
// reproduces linear functions), and a spread of sigma^2 plus the grid's own
// interpolation variance, which vanishes as the grid is refined. Smoothing
// once per node (a fixed stencil per axis) makes a backup cost a trilinear
// interpolation per (state, control) instead of a Gaussian integral.
#ifndef SAFETRACK_SRC_CONTROL_GPI_GPI_GRID_H_
#define SAFETRACK_SRC_CONTROL_GPI_GPI_GRID_H_

#include <utility>
#include <vector>

namespace safetrack {

// Two neighbouring nodes and the linear interpolation weight between them:
// value(x) = (1 - fraction) V[lower] + fraction V[upper].
struct GridBracket {
  int lower = 0;
  int upper = 0;
  double fraction = 0.0;
};

// (1 - fraction) low + fraction high, the interpolation within a bracket.
inline double Lerp(double low, double high, double fraction) {
  return (1.0 - fraction) * low + fraction * high;
}

class GridAxis {
 public:
  GridAxis() = default;
  // `nodes` must be strictly increasing; a periodic axis's nodes must lie in
  // an interval shorter than `period`.
  static GridAxis Bounded(std::vector<double> nodes);
  static GridAxis Periodic(std::vector<double> nodes, double period);

  int size() const { return static_cast<int>(nodes_.size()); }
  double node(int i) const { return nodes_[i]; }
  const std::vector<double>& nodes() const { return nodes_; }
  bool periodic() const { return period_ > 0; }
  double period() const { return period_; }

  // The cell holding x; a bounded axis clamps x to its ends, a periodic one
  // wraps it.
  GridBracket Locate(double x) const;
  // The node closest to x (with the same clamping or wrapping).
  int Nearest(double x) const;
  // The node with index i (any integer) of the periodic extension, as
  // node(i mod size) + period * floor(i / size).
  double ExtendedNode(int i) const;

 private:
  std::vector<double> nodes_;
  double period_ = 0.0;  // 0 for a bounded axis
};

// A position-error axis of `points` nodes on [-extent, extent]:
//   x_i = extent sign(s_i) |s_i|^power,  s_i = -1 + 2 i / (points - 1),
// uniform for power 1 and denser near zero for power > 1; one point is {0}.
GridAxis MakeErrorAxis(double extent, int points, double power);
// A periodic heading axis of `points` nodes in [-pi, pi) that holds 0:
//   theta_j = pi sign(s_j) |s_j|^power,  s_j = 2 (j - floor(points / 2)) /
//   points.
GridAxis MakeHeadingAxis(int points, double power);

// Step 1 above for one axis: row i holds K_ij for the nodes j it touches.
class SmoothingStencil {
 public:
  SmoothingStencil() = default;
  // sigma is a standard deviation; sigma = 0 gives the identity.
  SmoothingStencil(const GridAxis& axis, double sigma);

  bool identity() const { return identity_; }
  int row_begin(int i) const { return offsets_[i]; }
  int row_end(int i) const { return offsets_[i + 1]; }
  int column(int k) const { return columns_[k]; }
  double weight(int k) const { return weights_[k]; }

 private:
  bool identity_ = true;
  std::vector<int> offsets_;
  std::vector<int> columns_;
  std::vector<double> weights_;
};

// The combined weights of steps 1 and 2: the distribution over the nodes of
// the next state whose noise-free mean is `mean`, as (node, weight) pairs
// with distinct nodes in increasing order.
std::vector<std::pair<int, double>> TransitionWeights(
    const GridAxis& axis, const SmoothingStencil& stencil, double mean);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_GPI_GPI_GRID_H_
