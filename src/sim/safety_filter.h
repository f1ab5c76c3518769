// The safety filter: a discrete-time control barrier function on the robot's
// clearance, applied by the simulator to every controller's output before
// the control is applied, so that no controller drives into an obstacle or
// a wall that it could have avoided.
//
// Each obstacle and each arena wall i gives a barrier
//
//   h_i(p) = clearance_i(p) - m,   m = margin + margin_sigma_multiple sigma_p,
//
// positive where the robot is farther than the safety margin m from it
// (sigma_p is the per-step position noise, 0 without noise). The filtered
// control keeps, for every i,
//
//   h_i(p_{k+1}) >= b_i,   b_i = (1 - alpha) h_i(p_k)  if h_i(p_k) >= 0,
//                          b_i = h_i(p_k)              inside the margin,
//
// the discrete-time CBF condition with decay alpha outside the margin, and
// "no deeper" where noise has already pushed the robot inside it; and the
// whole segment from p_k to p_{k+1} outside every obstacle, so a step
// cannot cut through one. Under the Euler model p_{k+1} = p_k + dt v
// (cos theta_k, sin theta_k) depends on v alone, so the conditions admit a
// union of intervals of v (in closed form: the roots of a circle's and a
// line's crossing along the heading) that always holds v = 0: turning in
// place keeps p and is always admissible. The filter returns the
// admissible v closest to the requested one, with w as requested: the
// admissible control closest in any norm, equal to the request when it is
// admissible. One exception: when it holds the robot back (lowers v) while
// the robot is inside the margin, it also turns it towards the way out (the
// sum of the outward normals of the boundaries whose margin it is in), as
// fast as the limits allow without turning past it, so that noise does not
// walk a robot that waits there facing in. If the limits exclude v = 0
// (v_min > 0) and every admissible v, the filter applies v_min, the least
// motion the limits allow.
#ifndef SAFETRACK_SRC_SIM_SAFETY_FILTER_H_
#define SAFETRACK_SRC_SIM_SAFETY_FILTER_H_

#include <string>
#include <string_view>
#include <vector>

#include "src/model/unicycle.h"
#include "src/model/world.h"

namespace safetrack {

// Whether the simulator filters the controller's output. kAuto: on for the
// planning controllers (cec, gpi), off for the starter's P controller so
// that its replay of the Python starter stays exact.
enum class SafetyMode { kAuto, kOn, kOff };

std::string_view ToString(SafetyMode mode);
// Parses a name written by ToString; returns false if it is not one.
bool ParseSafetyMode(std::string_view name, SafetyMode* mode);

// The [safety] scenario keys.
struct SafetyOptions {
  SafetyMode mode = SafetyMode::kAuto;
  double margin_m = 0.02;
  double margin_sigma_multiple = 2.0;
  // alpha in (0, 1]: the fraction of the distance to the margin the robot
  // may close in one step; 1 lets it reach the margin in one step.
  double decay = 1.0;

  bool IsValid(std::string* error) const;
};

// The filter's outcome for one step.
struct SafetyFilterResult {
  Control control;
  bool intervened = false;  // the control differs from the requested one
};

class SafetyFilter {
 public:
  // `options` must be valid; sigma_p is the per-step position noise the
  // margin allows for.
  SafetyFilter(const SafetyOptions& options, const World& world,
               const ControlLimits& limits, double dt_seconds,
               double position_sigma_m);

  double margin_m() const { return margin_m_; }

  // The smallest barrier value min_i h_i(p) at a position.
  double Barrier(double x, double y) const;

  // The admissible values of v at `pose` as sorted disjoint intervals
  // inside the limits (one of them holds 0 when the limits do).
  std::vector<Interval> AdmissibleSpeeds(const Pose& pose) const;

  // The heading out of the margins the robot is inside (the sum of their
  // outward normals); false when it is inside none or they cancel.
  bool WayOut(const Pose& pose, double* heading_radians) const;

  // `requested` must be inside the limits (the simulator clips first).
  SafetyFilterResult Filter(const Pose& pose, const Control& requested) const;

 private:
  World world_;
  ControlLimits limits_;
  double dt_seconds_;
  double alpha_;
  double margin_m_;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SIM_SAFETY_FILTER_H_
