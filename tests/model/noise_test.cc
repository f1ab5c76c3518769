#include "src/model/noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace safetrack {
namespace {

// np.random.seed(seed), then four times normal(0, 0.04, 2) and
// normal(0, 0.004, 1); printed by tests/python/starter.py noise with
// Debian 12's python3-numpy 1.24.2 (float.hex()).
struct NumpyDraws {
  std::uint32_t seed;
  double values[12];
};
const NumpyDraws kNumpy[] = {
    {0,
     {0x1.2105b7d5fe10ep-4, 0x1.063f3d3b61a73p-6, 0x1.0091fe8847fd5p-8,
      0x1.6f25df82d0be9p-4, 0x1.31fb0f3a4a277p-4, -0x1.00300221f8355p-8,
      0x1.375331686c658p-5, -0x1.8cc61a62d7608p-8, -0x1.b0ee65f02c4f7p-12,
      0x1.0d16ff6049560p-6, 0x1.799a0117e91d3p-8, 0x1.7d3aa49b7d4f5p-8}},
    {10,
     {0x1.b455926f66665p-5, 0x1.d4c3e6068c218p-6, -0x1.951e0edafaa41p-8,
      -0x1.5fa4e73470eb7p-12, 0x1.9732e0e07b285p-6, -0x1.79883f78083fdp-9,
      0x1.5c02e78b8df95p-7, 0x1.1c8daeb80fe1fp-8, 0x1.1ffe38d8d97dcp-16,
      -0x1.c9b437c65cf38p-8, 0x1.1bc9bd3ddaee5p-6, 0x1.3b5e78b49f5d5p-8}},
    {4294967295,
     {0x1.a8f0ec80ac9a7p-6, 0x1.b6a5dabec2797p-6, -0x1.1b420fcdecbc4p-8,
      0x1.74e6b5a96909fp-7, 0x1.2a8cc426aaaaep-8, 0x1.c6e23d45e82e2p-9,
      -0x1.cda56f7190278p-10, 0x1.4611e73809db0p-7, -0x1.030f00b72cd51p-8,
      -0x1.65c6a207aad0fp-6, -0x1.1249b64519d1fp-10, 0x1.074a8f8138869p-8}},
};

TEST(NumpyLegacyNoiseTest, ReproducesNumpyBitForBit) {
  for (const NumpyDraws& expected : kNumpy) {
    NumpyLegacyNoise noise(expected.seed);
    for (int step = 0; step < 4; ++step) {
      const std::array<double, 3> w = noise.Draw({0.04, 0.04, 0.004});
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(w[i], expected.values[3 * step + i])
            << "seed " << expected.seed << " step " << step << " i " << i;
      }
    }
  }
}

// numpy.random.seed(10); numpy.random.random_sample(3).
TEST(NumpyLegacyGaussianTest, UniformDoublesMatchRandomSample) {
  NumpyLegacyGaussian generator(10);
  EXPECT_EQ(generator.NextDouble(), 0x1.8aea8a131ee71p-1);
  EXPECT_EQ(generator.NextDouble(), 0x1.53fffbf4eb900p-6);
  EXPECT_EQ(generator.NextDouble(), 0x1.446d8a9c5a5b5p-1);
}

void ExpectMomentsOfStandardDeviation(NoiseStream* noise) {
  const std::array<double, 3> sigma{0.04, 0.02, 0.004};
  const int samples = 200000;
  double sum[3] = {0, 0, 0}, squares[3] = {0, 0, 0};
  for (int n = 0; n < samples; ++n) {
    const std::array<double, 3> w = noise->Draw(sigma);
    for (int i = 0; i < 3; ++i) {
      sum[i] += w[i];
      squares[i] += w[i] * w[i];
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double mean = sum[i] / samples;
    const double deviation = std::sqrt(squares[i] / samples - mean * mean);
    // Standard errors are sigma / sqrt(n) and sigma / sqrt(2 n).
    EXPECT_NEAR(mean, 0.0, 5 * sigma[i] / std::sqrt(samples)) << i;
    EXPECT_NEAR(deviation, sigma[i], 5 * sigma[i] / std::sqrt(2.0 * samples))
        << i;
  }
}

TEST(DefaultNoiseTest, HasZeroMeanAndTheGivenStandardDeviation) {
  DefaultNoise noise(7);
  ExpectMomentsOfStandardDeviation(&noise);
}

TEST(NumpyLegacyNoiseTest, HasZeroMeanAndTheGivenStandardDeviation) {
  NumpyLegacyNoise noise(7);
  ExpectMomentsOfStandardDeviation(&noise);
}

TEST(DefaultNoiseTest, SameSeedSameStreamOtherSeedOtherStream) {
  DefaultNoise a(42), b(42), c(43);
  const std::array<double, 3> sigma{1, 1, 1};
  const std::array<double, 3> first = a.Draw(sigma);
  EXPECT_EQ(first, b.Draw(sigma));
  EXPECT_NE(first, c.Draw(sigma));
}

TEST(MakeNoiseStreamTest, OffDrawsZeros) {
  const std::unique_ptr<NoiseStream> noise =
      MakeNoiseStream(NoiseKind::kOff, 3);
  const std::array<double, 3> w = noise->Draw({1, 1, 1});
  EXPECT_EQ(w, (std::array<double, 3>{0, 0, 0}));
}

}  // namespace
}  // namespace safetrack
