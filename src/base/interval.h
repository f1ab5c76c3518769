// A closed range [lower, upper] of reals: control limits, axis ranges.
#ifndef SAFETRACK_SRC_BASE_INTERVAL_H_
#define SAFETRACK_SRC_BASE_INTERVAL_H_

namespace safetrack {

struct Interval {
  double lower = 0.0;
  double upper = 0.0;
  double Clamp(double value) const {
    return value < lower ? lower : (value > upper ? upper : value);
  }
  bool Contains(double value) const { return value >= lower && value <= upper; }
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_INTERVAL_H_
