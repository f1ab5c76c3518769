// Motion-noise streams. The simulator draws, every step, the three components
// w_t = (w_x, w_y, w_theta) of the Gaussian motion noise, each N(0, sigma_i^2)
// with sigma the standard deviation. Two seeded streams exist:
//
//  - kDefault: mt19937_64 with Marsaglia's polar method; both are fully
//    specified, so the stream is the same on every platform and compiler.
//  - kNumpyLegacy: bit for bit what numpy.random.seed(s) followed, per step,
//    by np.random.normal(0, sx, 2) and np.random.normal(0, st, 1) returns
//    (MT19937 seeded with init_genrand, 53-bit doubles from two 32-bit draws,
//    the polar method with its cached second value), so runs compare with the
//    course's Python starter.
#ifndef SAFETRACK_SRC_MODEL_NOISE_H_
#define SAFETRACK_SRC_MODEL_NOISE_H_

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string_view>

#include "src/base/name_table.h"

namespace safetrack {

enum class NoiseKind { kDefault, kNumpyLegacy, kOff };
// numpy.random.seed takes seeds of 32 bits.
inline constexpr std::uint64_t kMaxNumpyLegacySeed = 0xFFFFFFFFull;
inline constexpr NameTable<NoiseKind, 3> kNoiseKindNames{{
    {NoiseKind::kDefault, "default"},
    {NoiseKind::kNumpyLegacy, "numpy-legacy"},
    {NoiseKind::kOff, "off"},
}};
inline std::string_view ToString(NoiseKind kind) {
  return NameOf(kNoiseKindNames, kind);
}

class NoiseStream {
 public:
  virtual ~NoiseStream() = default;
  // Returns one noise sample with standard deviations sigma.
  virtual std::array<double, 3> Draw(const std::array<double, 3>& sigma) = 0;
};

// numpy's legacy RandomState normal generator (mtrand), reproduced exactly.
class NumpyLegacyGaussian {
 public:
  // Seeds as numpy.random.seed(seed) does for an integer seed.
  explicit NumpyLegacyGaussian(std::uint32_t seed) : engine_(seed) {}
  // numpy's random_sample(): a 53-bit double in [0, 1).
  double NextDouble();
  // numpy's legacy_gauss(): a standard normal.
  double NextGaussian();

 private:
  std::mt19937 engine_;  // std::mt19937(seed) is MT19937's init_genrand.
  bool has_cached_ = false;
  double cached_ = 0.0;
};

class NumpyLegacyNoise final : public NoiseStream {
 public:
  explicit NumpyLegacyNoise(std::uint32_t seed) : gaussian_(seed) {}
  std::array<double, 3> Draw(const std::array<double, 3>& sigma) override;

 private:
  NumpyLegacyGaussian gaussian_;
};

class DefaultNoise final : public NoiseStream {
 public:
  explicit DefaultNoise(std::uint64_t seed) : engine_(seed) {}
  std::array<double, 3> Draw(const std::array<double, 3>& sigma) override;

 private:
  double NextGaussian();
  std::mt19937_64 engine_;
  bool has_cached_ = false;
  double cached_ = 0.0;
};

class NoNoise final : public NoiseStream {
 public:
  std::array<double, 3> Draw(const std::array<double, 3>&) override {
    return {0.0, 0.0, 0.0};
  }
};

// kNumpyLegacy uses the low 32 bits of seed; the scenario loader refuses
// seeds that do not fit.
std::unique_ptr<NoiseStream> MakeNoiseStream(NoiseKind kind,
                                             std::uint64_t seed);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_MODEL_NOISE_H_
