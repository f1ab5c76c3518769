#include "src/model/noise.h"

#include <cmath>

namespace safetrack {
namespace {

// Marsaglia's polar method as numpy's legacy_gauss writes it: a pair of
// normals from one accepted point in the unit disc; the second is cached.
template <typename UniformFn>
double PolarGaussian(UniformFn&& next_uniform, bool* has_cached,
                     double* cached) {
  if (*has_cached) {
    *has_cached = false;
    return *cached;
  }
  double x1, x2, r2;
  do {
    x1 = 2.0 * next_uniform() - 1.0;
    x2 = 2.0 * next_uniform() - 1.0;
    r2 = x1 * x1 + x2 * x2;
  } while (r2 >= 1.0 || r2 == 0.0);
  const double f = std::sqrt(-2.0 * std::log(r2) / r2);
  *cached = f * x1;
  *has_cached = true;
  return f * x2;
}

}  // namespace

double NumpyLegacyGaussian::NextDouble() {
  const std::uint32_t a = static_cast<std::uint32_t>(engine_()) >> 5;
  const std::uint32_t b = static_cast<std::uint32_t>(engine_()) >> 6;
  return (a * 67108864.0 + b) / 9007199254740992.0;
}

double NumpyLegacyGaussian::NextGaussian() {
  return PolarGaussian([this] { return NextDouble(); }, &has_cached_, &cached_);
}

// numpy's legacy normal is loc + scale * gauss with loc = 0.
std::array<double, 3> NumpyLegacyNoise::Draw(
    const std::array<double, 3>& sigma) {
  std::array<double, 3> w;
  for (int i = 0; i < 3; ++i) w[i] = 0.0 + sigma[i] * gaussian_.NextGaussian();
  return w;
}

double DefaultNoise::NextGaussian() {
  return PolarGaussian(
      [this] { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; },
      &has_cached_, &cached_);
}

std::array<double, 3> DefaultNoise::Draw(const std::array<double, 3>& sigma) {
  std::array<double, 3> w;
  for (int i = 0; i < 3; ++i) w[i] = sigma[i] * NextGaussian();
  return w;
}

std::unique_ptr<NoiseStream> MakeNoiseStream(NoiseKind kind,
                                             std::uint64_t seed) {
  switch (kind) {
    case NoiseKind::kNumpyLegacy:
      return std::make_unique<NumpyLegacyNoise>(
          static_cast<std::uint32_t>(seed));
    case NoiseKind::kDefault:
      return std::make_unique<DefaultNoise>(seed);
    case NoiseKind::kOff:
      return std::make_unique<NoNoise>();
  }
  return std::make_unique<NoNoise>();
}

}  // namespace safetrack
