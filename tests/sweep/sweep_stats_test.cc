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

}  // namespace
}  // namespace safetrack
