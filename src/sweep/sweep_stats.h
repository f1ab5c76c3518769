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
  // Robust: the median and quartiles (numpy.percentile's linear rule).
  double median = NAN;
  double q1 = NAN;
  double q3 = NAN;
  // For counts (collisions): the share of values that are zero, and its 95%
  // Wilson score interval, which stays in [0, 1] where a t-interval on the
  // counts goes below zero.
  double zero_share = NAN;
  double zero_ci95_low = NAN;
  double zero_ci95_high = NAN;
};

SampleStats ComputeStats(const std::vector<double>& values);

// The 95% Wilson score interval of a share of `successes` in `trials` > 0:
// (p + z^2 / 2n -+ z sqrt(p (1 - p) / n + z^2 / 4n^2)) / (1 + z^2 / n),
// z = 1.959963984540054.
void WilsonInterval(std::size_t successes, std::size_t trials, double* low,
                    double* high);

// Two cases compared on the seeds both ran: the differences d_i = x_i - b_i
// of a case's and the baseline's values, their mean and its paired t 95%
// interval, and the two-sided p-value of Wilcoxon's signed-rank test (zero
// differences dropped, as scipy's default does; exact without ties for up
// to 50 nonzero differences, else the normal approximation with the tie
// correction and no continuity correction).
struct PairedStats {
  std::size_t count = 0;  // pairs
  double mean_diff = NAN;
  double ci95_low = NAN;
  double ci95_high = NAN;
  double wilcoxon_p = NAN;  // NaN without a nonzero difference
};
PairedStats ComparePaired(const std::vector<double>& differences);
double WilcoxonSignedRankP(const std::vector<double>& differences);

// The regularized incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1.
double RegularizedIncompleteBeta(double a, double b, double x);
// Student's t distribution with `dof` > 0 degrees of freedom: the CDF and
// the quantile (inverse CDF) for 0 < p < 1.
double StudentTCdf(double t, double dof);
double StudentTQuantile(double p, double dof);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_STATS_H_
