// The GPI solver against an independent solution: a tiny phase problem (4
// layers of 5 x 5 x 4 error nodes, 9 controls; an obstacle so that the
// collision cost applies, a heading axis that wraps) written out here as an
// explicit Markov decision process, its transition probabilities computed
// from the definitions in gpi_grid.h by numerical integration rather than
// the solver's closed form, and solved by plain value iteration written
// here. Values must agree node by node, and each state's control must be a
// minimizer of the Q-values computed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "src/control/gpi/gpi_grid.h"
#include "src/control/gpi/gpi_problem.h"
#include "src/control/gpi/gpi_solver.h"
#include "src/model/reference.h"
#include "src/model/world.h"

namespace safetrack {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// The hat function of node j of `nodes`, as gpi_grid.h defines the
// interpolant: piecewise linear between nodes; on a bounded axis constant
// beyond the ends, on a periodic one (period 2 pi) wrapped.
double Hat(const std::vector<double>& nodes, bool periodic, int j, double x) {
  const int n = static_cast<int>(nodes.size());
  if (n == 1) return 1.0;
  if (periodic) {
    // Distance along the circle, then linear within the neighbouring cells.
    const double first = nodes.front();
    x = first + std::fmod(std::fmod(x - first, kTwoPi) + kTwoPi, kTwoPi);
    const auto node = [&](int i) {  // node i of the periodic extension
      const int k = ((i % n) + n) % n;
      return nodes[k] + kTwoPi * std::floor(static_cast<double>(i) / n);
    };
    double best = 0.0;
    for (int wrap = -1; wrap <= 1; ++wrap) {
      const double c = nodes[j] + wrap * kTwoPi;
      const double left = c - (node(j) - node(j - 1));
      const double right = c + (node(j + 1) - node(j));
      if (x > left && x <= c) best = std::max(best, (x - left) / (c - left));
      if (x > c && x < right) best = std::max(best, (right - x) / (right - c));
    }
    return best;
  }
  x = std::clamp(x, nodes.front(), nodes.back());
  if (j > 0 && x >= nodes[j - 1] && x <= nodes[j]) {
    return (x - nodes[j - 1]) / (nodes[j] - nodes[j - 1]);
  }
  if (j + 1 < n && x >= nodes[j] && x <= nodes[j + 1]) {
    return (nodes[j + 1] - x) / (nodes[j + 1] - nodes[j]);
  }
  return x == nodes[j] ? 1.0 : 0.0;
}

// K[k][j] = E[hat_j(node_k + w)], w ~ N(0, sigma^2), by the trapezoid rule
// on 20,001 points over +-6 sigma.
std::vector<std::vector<double>> Smoothing(const std::vector<double>& nodes,
                                           bool periodic, double sigma) {
  const int n = static_cast<int>(nodes.size());
  std::vector<std::vector<double>> k(n, std::vector<double>(n, 0.0));
  const int points = 20001;
  for (int a = 0; a < n; ++a) {
    double mass = 0.0;
    for (int p = 0; p < points; ++p) {
      const double z = -6.0 + 12.0 * p / (points - 1);
      const double weight =
          std::exp(-0.5 * z * z) * ((p == 0 || p == points - 1) ? 0.5 : 1.0);
      mass += weight;
      for (int j = 0; j < n; ++j) {
        k[a][j] += weight * Hat(nodes, periodic, j, nodes[a] + sigma * z);
      }
    }
    for (int j = 0; j < n; ++j) k[a][j] /= mass;
  }
  return k;
}

// P(next node j) on one axis for the noise-free mean m: the interpolant's
// weights at m applied to the smoothed nodes, sum_k hat_k(m) K[k][j].
std::vector<double> AxisWeights(const std::vector<double>& nodes, bool periodic,
                                const std::vector<std::vector<double>>& k,
                                double m) {
  const int n = static_cast<int>(nodes.size());
  std::vector<double> w(n, 0.0);
  for (int a = 0; a < n; ++a) {
    const double h = Hat(nodes, periodic, a, m);
    if (h == 0.0) continue;
    for (int j = 0; j < n; ++j) w[j] += h * k[a][j];
  }
  return w;
}

TEST(GpiExplicitMdpTest, ValueIterationHereMatchesTheSolver) {
  // A circle of 2 s (4 steps of 0.5 s) through an obstacle at (0, 1).
  ReferenceConfig config;
  config.kind = ReferenceKind::kCircle;
  config.radius = 1.0;
  config.period_s = 2.0;
  const CircleReference reference(config, 0.5);
  World world;
  world.obstacles.push_back({0.0, 1.0, 0.3});
  GpiOptions options;
  options.error_extent_m = {0.8, 0.8};
  options.error_points = {5, 5};
  options.error_power = 1.0;
  options.heading_points = 4;
  options.heading_power = 1.0;
  options.v_points = 3;
  options.w_points = 3;
  options.gamma = 0.8;
  options.Q = Eigen::Matrix2d{{30.0, 4.0}, {4.0, 20.0}};
  options.q = 7.0;
  options.R = Eigen::Matrix2d{{2.0, 0.5}, {0.5, 1.0}};
  options.collision_cost = 500.0;
  options.collision_margin_m = 0.1;
  options.threshold = 1e-11;
  options.evaluation_sweeps = 1;
  options.max_iterations = 5000;
  const std::array<double, 3> sigma{0.15, 0.2, 0.3};
  const GpiProblem problem =
      MakeGpiProblem(options, reference, world, ControlLimits{}, 0.5, sigma);
  ASSERT_EQ(problem.layer_count(), 4);
  const GpiSolution solution = SolveGpi(problem);
  ASSERT_TRUE(solution.converged);

  const std::vector<double>& xs = problem.x_axis.nodes();
  const std::vector<double>& ys = problem.y_axis.nodes();
  const std::vector<double>& hs = problem.heading_axis.nodes();
  const auto kx = Smoothing(xs, false, sigma[0]);
  const auto ky = Smoothing(ys, false, sigma[1]);
  const auto kh = Smoothing(hs, true, sigma[2]);
  const int layers = 4, nx = 5, ny = 5, nh = 4;
  const std::vector<double> vs = {0.0, 0.5, 1.0};
  const std::vector<double> ws = {-1.0, 0.0, 1.0};
  const int states = layers * nx * ny * nh;
  auto index = [&](int l, int ix, int iy, int ih) {
    return ((l * nx + ix) * ny + iy) * nh + ih;
  };

  // The explicit MDP: stage costs c[s][u] and sparse transitions.
  struct Transition {
    int to;
    double p;
  };
  std::vector<std::vector<double>> cost(states, std::vector<double>(9));
  std::vector<std::vector<std::vector<Transition>>> next(
      states, std::vector<std::vector<Transition>>(9));
  for (int l = 0; l < layers; ++l) {
    const Pose r = reference.At(l);
    const Pose r_next = reference.At(l + 1);
    const int l_next = (l + 1) % layers;  // the phase wraps
    for (int ix = 0; ix < nx; ++ix) {
      for (int iy = 0; iy < ny; ++iy) {
        for (int ih = 0; ih < nh; ++ih) {
          const int s = index(l, ix, iy, ih);
          const double ex = xs[ix], ey = ys[iy], eh = hs[ih];
          double state_cost = options.Q(0, 0) * ex * ex +
                              2 * options.Q(0, 1) * ex * ey +
                              options.Q(1, 1) * ey * ey;
          if (world.Clearance(r.x + ex, r.y + ey) <
              options.collision_margin_m) {
            state_cost += options.collision_cost;
          }
          state_cost += options.q * std::pow(1.0 - std::cos(eh), 2);
          for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b) {
              const int u = a * 3 + b;
              const double v = vs[a], w = ws[b];
              cost[s][u] = state_cost + options.R(0, 0) * v * v +
                           2 * options.R(0, 1) * v * w +
                           options.R(1, 1) * w * w;
              // The next error's noise-free mean: p' - r', wrapped heading.
              const double theta = r.theta_radians + eh;
              const double mx = r.x + ex + 0.5 * v * std::cos(theta) - r_next.x;
              const double my = r.y + ey + 0.5 * v * std::sin(theta) - r_next.y;
              const double mh = theta + 0.5 * w - r_next.theta_radians;
              const auto px = AxisWeights(xs, false, kx, mx);
              const auto py = AxisWeights(ys, false, ky, my);
              const auto ph = AxisWeights(hs, true, kh, mh);
              for (int jx = 0; jx < nx; ++jx) {
                for (int jy = 0; jy < ny; ++jy) {
                  for (int jh = 0; jh < nh; ++jh) {
                    const double p = px[jx] * py[jy] * ph[jh];
                    if (p > 0)
                      next[s][u].push_back({index(l_next, jx, jy, jh), p});
                  }
                }
              }
            }
          }
        }
      }
    }
  }

  // Plain value iteration to a fixed point.
  std::vector<double> value(states, 0.0), updated(states);
  auto q_value = [&](int s, int u, const std::vector<double>& v) {
    double expected = 0.0;
    for (const Transition& t : next[s][u]) expected += t.p * v[t.to];
    return cost[s][u] + options.gamma * expected;
  };
  for (int iteration = 0; iteration < 5000; ++iteration) {
    double change = 0.0;
    for (int s = 0; s < states; ++s) {
      double best = 1e300;
      for (int u = 0; u < 9; ++u) best = std::min(best, q_value(s, u, value));
      updated[s] = best;
      change = std::max(change, std::abs(best - value[s]));
    }
    value.swap(updated);
    if (change < 1e-12) break;
  }

  ASSERT_EQ(solution.value.size(), static_cast<std::size_t>(states));
  int collision_states = 0;
  for (int s = 0; s < states; ++s) {
    EXPECT_NEAR(solution.value[s], value[s], 1e-6 * (1.0 + value[s])) << s;
    collision_states += cost[s][0] >= options.collision_cost;
    // The solver's control is a minimizer here too.
    double best = 1e300;
    for (int u = 0; u < 9; ++u) best = std::min(best, q_value(s, u, value));
    const Control chosen = problem.ControlAt(solution.policy[s]);
    const int a = static_cast<int>(std::lround(chosen.v * 2));
    const int b = static_cast<int>(std::lround(chosen.w_radians)) + 1;
    EXPECT_NEAR(q_value(s, a * 3 + b, value), best, 1e-6 * (1.0 + best)) << s;
  }
  // The test is about something: the obstacle's cost is in the problem.
  EXPECT_GT(collision_states, 10);
}

}  // namespace
}  // namespace safetrack
