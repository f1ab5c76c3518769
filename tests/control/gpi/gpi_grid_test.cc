#include "src/control/gpi/gpi_grid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/base/angles.h"

namespace safetrack {
namespace {

struct Moments {
  double sum = 0.0;
  double mean = 0.0;
  double variance = 0.0;
};

Moments WeightMoments(const GridAxis& axis,
                      const std::vector<std::pair<int, double>>& weights) {
  Moments m;
  for (const auto& [node, w] : weights) {
    m.sum += w;
    m.mean += w * axis.node(node);
  }
  for (const auto& [node, w] : weights) {
    const double d = axis.node(node) - m.mean;
    m.variance += w * d * d;
  }
  return m;
}

// E[hat_j(x + w)] for w ~ N(0, sigma^2) by the composite Simpson rule over
// +-8 sigma: an independent check of the closed form (to about 1e-7, the
// rule's error at the hats' kinks).
double HatExpectation(const GridAxis& axis, int j, double x, double sigma) {
  auto hat = [&](double t) {
    const int n = axis.size();
    if (j == 0 && t <= axis.node(0)) return 1.0;
    if (j == n - 1 && t >= axis.node(n - 1)) return 1.0;
    if (j > 0 && t > axis.node(j - 1) && t <= axis.node(j)) {
      return (t - axis.node(j - 1)) / (axis.node(j) - axis.node(j - 1));
    }
    if (j < n - 1 && t > axis.node(j) && t < axis.node(j + 1)) {
      return (axis.node(j + 1) - t) / (axis.node(j + 1) - axis.node(j));
    }
    return 0.0;
  };
  const int intervals = 20000;
  const double a = x - 8 * sigma;
  const double h = 16 * sigma / intervals;
  double total = 0.0;
  for (int i = 0; i <= intervals; ++i) {
    const double t = a + i * h;
    const double z = (t - x) / sigma;
    const double f =
        hat(t) * std::exp(-0.5 * z * z) / (sigma * std::sqrt(2 * kPi));
    total += f * (i == 0 || i == intervals ? 1 : (i % 2 == 1 ? 4 : 2));
  }
  return total * h / 3;
}

TEST(GpiGridTest, ErrorAxisIsSymmetricAndDenserNearZero) {
  const GridAxis uniform = MakeErrorAxis(3.0, 21, 1.0);
  ASSERT_EQ(uniform.size(), 21);
  EXPECT_DOUBLE_EQ(uniform.node(0), -3.0);
  EXPECT_DOUBLE_EQ(uniform.node(10), 0.0);
  EXPECT_NEAR(uniform.node(11), 0.3, 1e-15);
  const GridAxis dense = MakeErrorAxis(1.5, 41, 2.0);
  EXPECT_DOUBLE_EQ(dense.node(20), 0.0);
  EXPECT_DOUBLE_EQ(dense.node(21), -dense.node(19));
  EXPECT_LT(dense.node(21) - dense.node(20), dense.node(40) - dense.node(39));
}

TEST(GpiGridTest, HeadingAxisHoldsZeroAndWraps) {
  const GridAxis axis = MakeHeadingAxis(11, 1.0);
  EXPECT_DOUBLE_EQ(axis.node(5), 0.0);
  EXPECT_NEAR(axis.node(0), -10 * kPi / 11, 1e-15);
  // Just above pi: between the last node and the first one + 2 pi.
  const GridBracket b = axis.Locate(kPi + 0.1);
  EXPECT_EQ(b.lower, 10);
  EXPECT_EQ(b.upper, 0);
  EXPECT_NEAR(b.fraction, (kPi + 0.1 - 10 * kPi / 11) / (2 * kPi / 11), 1e-12);
  EXPECT_EQ(axis.Nearest(-kPi + 0.01), 0);
  EXPECT_EQ(axis.Nearest(3 * 2 * kPi + 0.01), 5);
}

TEST(GpiGridTest, BoundedAxisClampsAtItsEnds) {
  const GridAxis axis = MakeErrorAxis(1.0, 5, 1.0);
  const GridBracket low = axis.Locate(-7.0);
  EXPECT_EQ(low.lower, 0);
  EXPECT_EQ(low.fraction, 0.0);
  const GridBracket high = axis.Locate(1.2);
  EXPECT_EQ(high.lower, 4);
  EXPECT_EQ(high.upper, 4);
}

TEST(GpiGridTest, StencilMatchesNumericalIntegration) {
  const GridAxis axis = MakeErrorAxis(1.5, 31, 2.0);
  const SmoothingStencil stencil(axis, 0.04);
  for (int i : {0, 3, 14, 15, 16, 29}) {
    std::vector<double> row(axis.size(), 0.0);
    for (int k = stencil.row_begin(i); k < stencil.row_end(i); ++k) {
      row[stencil.column(k)] = stencil.weight(k);
    }
    for (int j = 0; j < axis.size(); ++j) {
      EXPECT_NEAR(row[j], HatExpectation(axis, j, axis.node(i), 0.04), 1e-6)
          << "node " << i << " weight " << j;
    }
  }
}

TEST(GpiGridTest, WeightsSumToOneWithTheExactMean) {
  // sigma well below the spacing (the report's grid) and well above it.
  for (const double spacing_points : {21.0, 601.0}) {
    const GridAxis axis =
        MakeErrorAxis(3.0, static_cast<int>(spacing_points), 1.0);
    const SmoothingStencil stencil(axis, 0.04);
    for (double mean : {0.0, 0.01, 0.123, -0.29, 0.15, 1.7}) {
      const Moments m =
          WeightMoments(axis, TransitionWeights(axis, stencil, mean));
      EXPECT_NEAR(m.sum, 1.0, 1e-14);
      EXPECT_NEAR(m.mean, mean, 1e-12) << "mean " << mean;
    }
  }
}

TEST(GpiGridTest, SpreadIsSigmaNotItsSquareOnAFineGrid) {
  // Spacing 0.005 m against sigma = 0.04 m: the variance is sigma^2 plus the
  // interpolation's own (at most h^2 / 4 + h^2 / 6), far from 0.04.
  const GridAxis axis = MakeErrorAxis(1.0, 401, 1.0);
  const double h = 0.005;
  const SmoothingStencil stencil(axis, 0.04);
  for (double mean : {0.0, 0.0025, 0.2013}) {
    const Moments m =
        WeightMoments(axis, TransitionWeights(axis, stencil, mean));
    EXPECT_GE(m.variance, 0.04 * 0.04 * (1 - 1e-6));
    EXPECT_LE(m.variance, 0.04 * 0.04 + h * h * (0.25 + 1.0 / 6));
  }
}

TEST(GpiGridTest, SpreadOnACoarseGridIsTheInterpolationsPlusSigmas) {
  // Spacing 0.3 m: the second moment about the mean is that of the
  // interpolated x^2, checked against quadrature of the hats.
  const GridAxis axis = MakeErrorAxis(3.0, 21, 1.0);
  const SmoothingStencil stencil(axis, 0.04);
  const double mean = 0.4;  // 1/3 of the way from 0.3 to 0.6
  const Moments m = WeightMoments(axis, TransitionWeights(axis, stencil, mean));
  double second = 0.0;
  const GridBracket b = axis.Locate(mean);
  for (int j = 0; j < axis.size(); ++j) {
    const double w =
        (1 - b.fraction) * HatExpectation(axis, j, axis.node(b.lower), 0.04) +
        b.fraction * HatExpectation(axis, j, axis.node(b.upper), 0.04);
    second += w * axis.node(j) * axis.node(j);
  }
  EXPECT_NEAR(m.variance, second - mean * mean, 1e-9);
  EXPECT_GT(m.variance, 0.04 * 0.04);
}

TEST(GpiGridTest, NoNoiseIsLinearInterpolation) {
  const GridAxis axis = MakeErrorAxis(3.0, 21, 1.0);
  const SmoothingStencil stencil(axis, 0.0);
  EXPECT_TRUE(stencil.identity());
  const auto weights = TransitionWeights(axis, stencil, 0.39);
  ASSERT_EQ(weights.size(), 2u);
  EXPECT_EQ(weights[0].first, 11);
  EXPECT_NEAR(weights[0].second, 0.7, 1e-12);
  EXPECT_NEAR(weights[1].second, 0.3, 1e-12);
}

TEST(GpiGridTest, EndsKeepTheMassBeyondThem) {
  const GridAxis axis = MakeErrorAxis(1.0, 11, 1.0);
  const SmoothingStencil stencil(axis, 0.04);
  const auto weights = TransitionWeights(axis, stencil, 1.0);
  const Moments m = WeightMoments(axis, weights);
  EXPECT_NEAR(m.sum, 1.0, 1e-14);
  EXPECT_EQ(weights.back().first, 10);
  EXPECT_GT(weights.back().second, 0.5);
}

TEST(GpiGridTest, HeadingNoiseWrapsAroundPi) {
  // A fine periodic axis (spacing 2 pi / 1000 = 0.0063 rad) and a wide
  // sigma: the weights straddle +-pi, sum to one and have the circular mean
  // and the spread of the noise.
  const GridAxis axis = MakeHeadingAxis(1000, 1.0);
  const double sigma = 0.05;
  const SmoothingStencil stencil(axis, sigma);
  const double mean = kPi - 0.01;
  const auto weights = TransitionWeights(axis, stencil, mean);
  double sum = 0.0;
  double offset = 0.0;
  double second = 0.0;
  bool low_side = false;
  bool high_side = false;
  for (const auto& [node, w] : weights) {
    const double d = WrapToPi(axis.node(node) - mean);
    sum += w;
    offset += w * d;
    second += w * d * d;
    low_side = low_side || axis.node(node) < 0;
    high_side = high_side || axis.node(node) > 0;
  }
  EXPECT_TRUE(low_side && high_side);
  EXPECT_NEAR(sum, 1.0, 1e-14);
  EXPECT_NEAR(offset, 0.0, 1e-12);
  const double h = 2 * kPi / 1000;
  EXPECT_GE(second, sigma * sigma * (1 - 1e-6));
  EXPECT_LE(second, sigma * sigma + h * h * (0.25 + 1.0 / 6));
}

}  // namespace
}  // namespace safetrack
