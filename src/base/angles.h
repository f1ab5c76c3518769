// Angle helpers that reproduce numpy's floating-point semantics exactly, so a
// controller ported from the course's Python starter takes the same branch on
// the same inputs.
#ifndef SAFETRACK_SRC_BASE_ANGLES_H_
#define SAFETRACK_SRC_BASE_ANGLES_H_

namespace safetrack {

inline constexpr double kPi = 3.141592653589793;

// Python's / numpy's `a % b` for doubles: the result has the sign of b
// (floor modulo), computed as numpy's npy_divmod does, from fmod.
double FloorMod(double a, double b);

// Wraps an angle to [-pi, pi) as the starter does: ((x + pi) mod 2pi) - pi.
double WrapToPi(double angle_radians);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_ANGLES_H_
