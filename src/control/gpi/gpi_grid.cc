#include "src/control/gpi/gpi_grid.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "src/base/angles.h"

namespace safetrack {
namespace {

// The Gaussian is truncated at this many standard deviations.
constexpr double kTruncationSigmas = 6.0;

// Standard normal distribution and density.
double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * kPi); }

int PositiveMod(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}

// Adds the mass of N(mean, sigma^2) over [a, b] (a < b, inside the cell
// [left, right]) to the hat functions of the cell's two nodes:
//   P = Phi(beta) - Phi(alpha),
//   M = (mean - left) P + sigma (phi(alpha) - phi(beta)),
// M / (right - left) to the right node and P - M / (right - left) to the
// left one.
void AddCellMass(double mean, double sigma, double a, double b, double left,
                 double right, double* left_weight, double* right_weight) {
  const double alpha = (a - mean) / sigma;
  const double beta = (b - mean) / sigma;
  const double p = Phi(beta) - Phi(alpha);
  const double m = (mean - left) * p + sigma * (phi(alpha) - phi(beta));
  const double to_right = m / (right - left);
  *right_weight += to_right;
  *left_weight += p - to_right;
}

}  // namespace

GridAxis GridAxis::Bounded(std::vector<double> nodes) {
  if (nodes.empty()) throw std::invalid_argument("GridAxis: no nodes");
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if (!(nodes[i] > nodes[i - 1])) {
      throw std::invalid_argument("GridAxis: nodes must increase");
    }
  }
  GridAxis axis;
  axis.nodes_ = std::move(nodes);
  return axis;
}

GridAxis GridAxis::Periodic(std::vector<double> nodes, double period) {
  GridAxis axis = Bounded(std::move(nodes));
  if (!(period > axis.nodes_.back() - axis.nodes_.front())) {
    throw std::invalid_argument("GridAxis: nodes span more than the period");
  }
  axis.period_ = period;
  return axis;
}

double GridAxis::ExtendedNode(int i) const {
  const int n = size();
  const int wraps = (i >= 0 ? i : i - n + 1) / n;
  return nodes_[i - wraps * n] + wraps * period_;
}

GridBracket GridAxis::Locate(double x) const {
  const int n = size();
  if (periodic()) {
    const double first = nodes_.front();
    double y = x - period_ * std::floor((x - first) / period_);
    if (!(y >= first)) y = first;  // rounding, or x not finite
    if (y >= first + period_) y = first;
    const int cell = static_cast<int>(
        std::upper_bound(nodes_.begin(), nodes_.end(), y) - nodes_.begin() - 1);
    const double right = ExtendedNode(cell + 1);
    return {cell, PositiveMod(cell + 1, n),
            std::min(1.0, (y - nodes_[cell]) / (right - nodes_[cell]))};
  }
  if (n == 1 || !(x > nodes_.front())) return {0, 0, 0.0};
  if (x >= nodes_.back()) return {n - 1, n - 1, 0.0};
  const int cell = static_cast<int>(
      std::upper_bound(nodes_.begin(), nodes_.end(), x) - nodes_.begin() - 1);
  return {cell, cell + 1,
          (x - nodes_[cell]) / (nodes_[cell + 1] - nodes_[cell])};
}

int GridAxis::Nearest(double x) const {
  const GridBracket b = Locate(x);
  return b.fraction < 0.5 ? b.lower : b.upper;
}

GridAxis MakeErrorAxis(double extent, int points, double power) {
  if (points == 1) return GridAxis::Bounded({0.0});
  std::vector<double> nodes(points);
  for (int i = 0; i < points; ++i) {
    const double s = -1.0 + 2.0 * i / (points - 1);
    nodes[i] = std::copysign(extent * std::pow(std::abs(s), power), s);
  }
  return GridAxis::Bounded(std::move(nodes));
}

GridAxis MakeHeadingAxis(int points, double power) {
  std::vector<double> nodes(points);
  for (int j = 0; j < points; ++j) {
    const double s = 2.0 * (j - points / 2) / points;
    nodes[j] = std::copysign(kPi * std::pow(std::abs(s), power), s);
  }
  return GridAxis::Periodic(std::move(nodes), 2 * kPi);
}

SmoothingStencil::SmoothingStencil(const GridAxis& axis, double sigma) {
  const int n = axis.size();
  identity_ = !(sigma > 0);
  offsets_.push_back(0);
  std::vector<double> row(n);
  for (int i = 0; i < n; ++i) {
    std::fill(row.begin(), row.end(), 0.0);
    const double mean = axis.node(i);
    if (identity_) {
      row[i] = 1.0;
    } else {
      const double low = mean - kTruncationSigmas * sigma;
      const double high = mean + kTruncationSigmas * sigma;
      if (axis.periodic()) {
        // Cells of the periodic extension from the one holding `low`.
        int cell = i;
        auto node = [&](int c) { return axis.ExtendedNode(c); };
        while (node(cell) > low) --cell;
        for (; node(cell) < high; ++cell) {
          const double left = node(cell);
          const double right = node(cell + 1);
          const double a = std::max(low, left);
          const double b = std::min(high, right);
          if (b > a) {
            AddCellMass(mean, sigma, a, b, left, right,
                        &row[PositiveMod(cell, n)],
                        &row[PositiveMod(cell + 1, n)]);
          }
        }
      } else {
        // Beyond the ends the interpolant is constant: that mass goes to
        // the end nodes.
        const double first = axis.node(0);
        const double last = axis.node(n - 1);
        if (low < first) {
          row[0] += Phi((std::min(high, first) - mean) / sigma) -
                    Phi(-kTruncationSigmas);
        }
        if (high > last) {
          row[n - 1] += Phi(kTruncationSigmas) -
                        Phi((std::max(low, last) - mean) / sigma);
        }
        for (int cell = 0; cell + 1 < n; ++cell) {
          const double left = axis.node(cell);
          const double right = axis.node(cell + 1);
          const double a = std::max(low, left);
          const double b = std::min(high, right);
          if (b > a) {
            AddCellMass(mean, sigma, a, b, left, right, &row[cell],
                        &row[cell + 1]);
          }
        }
      }
    }
    double total = 0.0;
    for (double w : row) total += w;
    for (int j = 0; j < n; ++j) {
      if (row[j] > 0) {
        columns_.push_back(j);
        weights_.push_back(row[j] / total);
      }
    }
    offsets_.push_back(static_cast<int>(columns_.size()));
  }
}

std::vector<std::pair<int, double>> TransitionWeights(
    const GridAxis& axis, const SmoothingStencil& stencil, double mean) {
  const GridBracket b = axis.Locate(mean);
  std::map<int, double> weights;
  const int nodes[2] = {b.lower, b.upper};
  const double factors[2] = {1.0 - b.fraction, b.fraction};
  for (int side = 0; side < 2; ++side) {
    const int i = nodes[side];
    for (int k = stencil.row_begin(i); k < stencil.row_end(i); ++k) {
      weights[stencil.column(k)] += factors[side] * stencil.weight(k);
    }
  }
  return {weights.begin(), weights.end()};
}

}  // namespace safetrack
