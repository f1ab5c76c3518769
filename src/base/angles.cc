#include "src/base/angles.h"

#include <cmath>

namespace safetrack {

double FloorMod(double a, double b) {
  double mod = std::fmod(a, b);
  if (mod == 0.0) return std::copysign(0.0, b);
  if ((b < 0) != (mod < 0)) mod += b;
  return mod;
}

double WrapToPi(double angle_radians) {
  return FloorMod(angle_radians + kPi, 2 * kPi) - kPi;
}

}  // namespace safetrack
