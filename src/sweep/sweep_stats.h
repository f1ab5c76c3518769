// Summary statistics of one metric over a case's runs: the numbers a sweep
// summary shows per case. The confidence interval is Student's t interval of
// the mean, mean +- t(0.975, n - 1) s / sqrt(n) with s the sample standard
// deviation, exact for normal data and a good approximation for the sums of
// many steps a run's metrics are.
#ifndef SAFETRACK_SRC_SWEEP_SWEEP_STATS_H_
#define SAFETRACK_SRC_SWEEP_SWEEP_STATS_H_

#include <cmath>
#include <cstddef>
#include <vector>

namespace safetrack {

struct SampleStats {
  std::size_t count = 0;
  // NaN when not defined: all of them if a value is NaN (a metric that was
  // not measured) or there are no values; std and the interval for n < 2.
  double mean = NAN;
  double std = NAN;  // sample standard deviation (n - 1 in the denominator)
  double min = NAN;
  double max = NAN;
  double ci95_low = NAN;
  double ci95_high = NAN;
};

SampleStats ComputeStats(const std::vector<double>& values);

// The regularized incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1.
double RegularizedIncompleteBeta(double a, double b, double x);
// Student's t distribution with `dof` > 0 degrees of freedom: the CDF and
// the quantile (inverse CDF) for 0 < p < 1.
double StudentTCdf(double t, double dof);
double StudentTQuantile(double p, double dof);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_STATS_H_
