#include "src/sweep/sweep_stats.h"

#include <algorithm>
#include <limits>

namespace safetrack {
namespace {

// The continued fraction of I_x(a, b) by the modified Lentz method; it
// converges fast for x < (a + 1) / (a + b + 2).
double BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEpsilon = 1e-16;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double result = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    // Even step.
    double term = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + term * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + term / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    result *= d * c;
    // Odd step.
    term = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + term * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + term / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    result *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) break;
  }
  return result;
}

}  // namespace

double RegularizedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) -
                           std::lgamma(b) + a * std::log(x) +
                           b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return front * BetaContinuedFraction(a, b, x) / a;
  }
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

double StudentTCdf(double t, double dof) {
  const double tail =
      0.5 * RegularizedIncompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0.0 ? 1.0 - tail : tail;
}

double StudentTQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (p < 0.5) return -StudentTQuantile(1.0 - p, dof);
  // Bisection on the monotone CDF: slow but exact to the last bits.
  double low = 0.0;
  double high = 1.0;
  while (StudentTCdf(high, dof) < p) high *= 2.0;
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double middle = 0.5 * (low + high);
    (StudentTCdf(middle, dof) < p ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

namespace {

// numpy.percentile's default on sorted values.
double SortedPercentile(const std::vector<double>& sorted, double percent) {
  const double position = percent / 100.0 * (sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - below) * (sorted[above] - sorted[below]);
}

constexpr double kZ975 = 1.959963984540054;

}  // namespace

void WilsonInterval(std::size_t successes, std::size_t trials, double* low,
                    double* high) {
  const double n = static_cast<double>(trials);
  const double p = successes / n;
  const double z2 = kZ975 * kZ975;
  const double center = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half =
      kZ975 * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  *low = std::max(0.0, center - half);
  *high = std::min(1.0, center + half);
}

double WilcoxonSignedRankP(const std::vector<double>& differences) {
  std::vector<double> nonzero;
  for (double d : differences) {
    if (d != 0.0 && std::isfinite(d)) nonzero.push_back(d);
  }
  const std::size_t n = nonzero.size();
  if (n == 0) return NAN;
  // Ranks of |d|, ties given their mean rank.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(nonzero[a]) < std::abs(nonzero[b]);
  });
  std::vector<double> rank(n);
  bool ties = false;
  double tie_term = 0.0;  // sum of t^3 - t over groups of ties
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n &&
           std::abs(nonzero[order[j + 1]]) == std::abs(nonzero[order[i]])) {
      ++j;
    }
    const double mean_rank = 0.5 * (i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mean_rank;
    const double t = static_cast<double>(j - i + 1);
    if (t > 1) ties = true;
    tie_term += t * t * t - t;
    i = j + 1;
  }
  double w_plus = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (nonzero[i] > 0) w_plus += rank[i];
  }
  const double total = n * (n + 1) / 2.0;
  const double w = std::min(w_plus, total - w_plus);
  if (!ties && n <= 50) {
    // The exact null distribution of W+: the number of subsets of the
    // ranks 1 ... n with each sum, over 2^n.
    const std::size_t top = n * (n + 1) / 2;
    std::vector<double> ways(top + 1, 0.0);
    ways[0] = 1.0;
    for (std::size_t r = 1; r <= n; ++r) {
      for (std::size_t s = top; s >= r; --s) ways[s] += ways[s - r];
    }
    double below = 0.0;
    for (std::size_t s = 0; s <= static_cast<std::size_t>(w); ++s) {
      below += ways[s];
    }
    return std::min(1.0, 2.0 * below / std::ldexp(1.0, static_cast<int>(n)));
  }
  const double mean = total / 2.0;
  const double variance = n * (n + 1) * (2 * n + 1) / 24.0 - tie_term / 48.0;
  if (!(variance > 0)) return 1.0;
  const double z = (w - mean) / std::sqrt(variance);
  return std::min(1.0, std::erfc(-z / std::sqrt(2.0)));  // 2 Phi(z), z <= 0
}

PairedStats ComparePaired(const std::vector<double>& differences) {
  PairedStats paired;
  paired.count = differences.size();
  const SampleStats stats = ComputeStats(differences);
  paired.mean_diff = stats.mean;
  paired.ci95_low = stats.ci95_low;
  paired.ci95_high = stats.ci95_high;
  if (!std::isnan(stats.mean)) {
    paired.wilcoxon_p = WilcoxonSignedRankP(differences);
  }
  return paired;
}

SampleStats ComputeStats(const std::vector<double>& values) {
  SampleStats stats;
  stats.count = values.size();
  if (values.empty()) return stats;
  for (double value : values) {
    if (std::isnan(value)) return stats;
  }
  const double n = static_cast<double>(values.size());
  double sum = 0.0;
  for (double value : values) sum += value;
  stats.mean = sum / n;
  stats.min = *std::min_element(values.begin(), values.end());
  stats.max = *std::max_element(values.begin(), values.end());
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  stats.median = SortedPercentile(sorted, 50);
  stats.q1 = SortedPercentile(sorted, 25);
  stats.q3 = SortedPercentile(sorted, 75);
  const std::size_t zeros = std::count(values.begin(), values.end(), 0.0);
  stats.zero_share = zeros / n;
  WilsonInterval(zeros, values.size(), &stats.zero_ci95_low,
                 &stats.zero_ci95_high);
  if (values.size() < 2) return stats;
  double squares = 0.0;
  for (double value : values) {
    squares += (value - stats.mean) * (value - stats.mean);
  }
  stats.std = std::sqrt(squares / (n - 1.0));
  const double half =
      StudentTQuantile(0.975, n - 1.0) * stats.std / std::sqrt(n);
  stats.ci95_low = stats.mean - half;
  stats.ci95_high = stats.mean + half;
  return stats;
}

}  // namespace safetrack
