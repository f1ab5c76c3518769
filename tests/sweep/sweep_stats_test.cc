#include "src/sweep/sweep_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace safetrack {
namespace {

TEST(SweepStatsTest, HandComputedSample) {
  // Quantiles here are from mpmath at 40 digits. 1 ... 5: mean 3, sample
  // variance 10 / 4, t(0.975, 4) = 2.7764451051977944.
  const SampleStats s = ComputeStats({3, 1, 5, 2, 4});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  const double half = 2.7764451051977944 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(s.ci95_low, 3.0 - half, 1e-12);
  EXPECT_NEAR(s.ci95_high, 3.0 + half, 1e-12);
  EXPECT_NEAR(half, 1.9632432, 1e-7);
}

TEST(SweepStatsTest, SecondHandComputedSample) {
  // Mean 5, squared deviations 32, variance 32 / 7, t(0.975, 7) =
  // 2.3646242515927853.
  const SampleStats s = ComputeStats({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.std, std::sqrt(32.0 / 7.0), 1e-15);
  EXPECT_NEAR(s.ci95_high - s.mean,
              2.3646242515927853 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0),
              1e-12);
}

TEST(SweepStatsTest, EdgeCases) {
  const SampleStats empty = ComputeStats({});
  EXPECT_EQ(empty.count, 0u);
  EXPECT_TRUE(std::isnan(empty.mean));
  const SampleStats one = ComputeStats({4.5});
  EXPECT_DOUBLE_EQ(one.mean, 4.5);
  EXPECT_DOUBLE_EQ(one.min, 4.5);
  EXPECT_DOUBLE_EQ(one.max, 4.5);
  EXPECT_TRUE(std::isnan(one.std));
  EXPECT_TRUE(std::isnan(one.ci95_low));
  const SampleStats constant = ComputeStats({2, 2, 2});
  EXPECT_DOUBLE_EQ(constant.std, 0.0);
  EXPECT_DOUBLE_EQ(constant.ci95_low, 2.0);
  EXPECT_DOUBLE_EQ(constant.ci95_high, 2.0);
  // A metric that was not measured (null) has no statistics.
  const SampleStats unmeasured = ComputeStats({1.0, NAN, 3.0});
  EXPECT_EQ(unmeasured.count, 3u);
  EXPECT_TRUE(std::isnan(unmeasured.mean));
  EXPECT_TRUE(std::isnan(unmeasured.max));
}

TEST(SweepStatsTest, StudentTQuantilesMatchTables) {
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.706204736174705, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.975, 4), 2.7764451051977944, 1e-12);
  EXPECT_NEAR(StudentTQuantile(0.975, 9), 2.2621571627982055, 1e-12);
  EXPECT_NEAR(StudentTQuantile(0.975, 99), 1.9842169515864175, 1e-12);
  EXPECT_NEAR(StudentTQuantile(0.975, 1e7), 1.959964, 1e-5);
  EXPECT_NEAR(StudentTQuantile(0.025, 9), -2.2621571627982055, 1e-12);
  EXPECT_DOUBLE_EQ(StudentTCdf(0.0, 3.0), 0.5);
  // t with one degree of freedom is Cauchy: F(t) = 1/2 + atan(t) / pi.
  EXPECT_NEAR(StudentTCdf(2.0, 1.0), 0.5 + std::atan(2.0) / M_PI, 1e-14);
  EXPECT_NEAR(RegularizedIncompleteBeta(1.0, 1.0, 0.3), 0.3, 1e-15);
  EXPECT_NEAR(RegularizedIncompleteBeta(2.5, 2.5, 0.5), 0.5, 1e-15);
  EXPECT_TRUE(std::isnan(StudentTQuantile(1.0, 3.0)));
}

// The median and quartiles as numpy.percentile gives them; the share at
// zero of counts with its Wilson interval (closed forms).
TEST(SampleStatsTest, MedianQuartilesAndTheShareAtZero) {
  const SampleStats s = ComputeStats({4.0, 0.0, 2.0, 0.0, 3.0});
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_DOUBLE_EQ(s.q1, 0.0);
  EXPECT_DOUBLE_EQ(s.q3, 3.0);
  const SampleStats four = ComputeStats({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(four.median, 2.5);
  EXPECT_DOUBLE_EQ(four.q1, 1.75);
  EXPECT_DOUBLE_EQ(four.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.zero_share, 0.4);
  // Wilson for 2 of 5: (0.4 + z^2/10 -+ z sqrt(0.048 + z^2/100)) / (1 +
  // z^2/5), z = 1.959963984540054.
  const double z = 1.959963984540054, z2 = z * z;
  const double center = (0.4 + z2 / 10) / (1 + z2 / 5);
  const double half = z * std::sqrt(0.048 + z2 / 100) / (1 + z2 / 5);
  EXPECT_NEAR(s.zero_ci95_low, center - half, 1e-15);
  EXPECT_NEAR(s.zero_ci95_high, center + half, 1e-15);
  // All at zero: [n / (n + z^2), 1], never past 1 as a t-interval on the
  // counts would go below zero.
  double low = 0.0, high = 0.0;
  WilsonInterval(20, 20, &low, &high);
  EXPECT_NEAR(low, 20.0 / (20.0 + z2), 1e-15);
  EXPECT_DOUBLE_EQ(high, 1.0);
  WilsonInterval(0, 20, &low, &high);
  EXPECT_DOUBLE_EQ(low, 0.0);
  EXPECT_NEAR(high, z2 / (20.0 + z2), 1e-15);
}

// Wilcoxon's signed-rank p-value: exact for small samples without ties
// (counted by hand), the normal approximation with the tie correction
// otherwise; the paired mean difference with its t interval.
TEST(PairedStatsTest, WilcoxonAndThePairedInterval) {
  // All 5 positive: W- = 0, P(W- <= 0) = 1 / 32, two-sided 2 / 32.
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankP({1, 2, 3, 4, 5}), 2.0 / 32);
  // The smallest of 6 negative: W- = 1; subsets of {1..6} summing to <= 1:
  // {} and {1}, so 2 of 64, two-sided 4 / 64.
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankP({-0.5, 2, 3, 4, 5, 6}), 4.0 / 64);
  // Zeros are dropped: the same as without them.
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankP({0, 1, 2, 0, 3, 4, 5}), 2.0 / 32);
  // Symmetric: p = 1 (capped).
  EXPECT_DOUBLE_EQ(WilcoxonSignedRankP({-1, 1}), 1.0);
  EXPECT_TRUE(std::isnan(WilcoxonSignedRankP({0, 0})));
  // 60 ties at +1: W- = 0, mean 915, variance 60 61 121 / 24 - (60^3 -
  // 60) / 48 = 13953.75, z = -915 / sqrt(13953.75).
  const double z = -915.0 / std::sqrt(13953.75);
  EXPECT_NEAR(WilcoxonSignedRankP(std::vector<double>(60, 1.0)),
              std::erfc(-z / std::sqrt(2.0)), 1e-25);
  const PairedStats paired = ComparePaired({1, 2, 3, 4, 5});
  EXPECT_EQ(paired.count, 5u);
  EXPECT_DOUBLE_EQ(paired.mean_diff, 3.0);
  const double t_half = 2.7764451051977944 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(paired.ci95_low, 3.0 - t_half, 1e-12);
  EXPECT_NEAR(paired.ci95_high, 3.0 + t_half, 1e-12);
  EXPECT_DOUBLE_EQ(paired.wilcoxon_p, 2.0 / 32);
}

}  // namespace
}  // namespace safetrack
