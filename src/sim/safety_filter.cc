#include "src/sim/safety_filter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace safetrack {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct SafetyModeName {
  SafetyMode mode;
  std::string_view name;
};
constexpr std::array<SafetyModeName, 3> kSafetyModes = {
    {{SafetyMode::kAuto, "auto"},
     {SafetyMode::kOn, "on"},
     {SafetyMode::kOff, "off"}}};

// The level b the barrier must keep along the step, from its value h at
// the start: (1 - alpha) h outside the margin, h (no deeper) inside it.
double Level(double h, double alpha) { return h >= 0 ? (1.0 - alpha) * h : h; }

// Sets of path lengths s (signed, along the heading d) as sorted disjoint
// closed intervals.
using PathSet = std::vector<Interval>;

PathSet Intersect(const PathSet& a, const PathSet& b) {
  PathSet out;
  for (const Interval& x : a) {
    for (const Interval& y : b) {
      const Interval both{std::max(x.lower, y.lower),
                          std::min(x.upper, y.upper)};
      if (both.lower <= both.upper) out.push_back(both);
    }
  }
  std::sort(out.begin(), out.end(), [](const Interval& x, const Interval& y) {
    return x.lower < y.lower;
  });
  return out;
}

// Where a barrier affine in s, h(s) = h0 + slope s, ends >= b (h0 >= b).
PathSet LineSet(double h0, double b, double slope) {
  const double room = h0 - b;  // >= 0
  if (slope < 0) return {{-kInfinity, room / -slope}};
  if (slope > 0) return {{-room / slope, kInfinity}};
  return {{-kInfinity, kInfinity}};
}

// The roots s_1 <= s_2 of |e + s d| = R (|d| = 1, |e| >= R), that is of
// s^2 + 2 beta s + gamma with beta = d'e and gamma = |e|^2 - R^2 >= 0, in
// stable forms; false if the line does not cross the circle.
bool CircleRoots(double beta, double gamma, double* s1, double* s2) {
  const double discriminant = beta * beta - gamma;
  if (discriminant <= 0) return false;
  const double root = std::sqrt(discriminant);
  if (beta < 0) {
    *s1 = gamma / (root - beta);
    *s2 = root - beta;
  } else {
    *s1 = -(beta + root);
    *s2 = -gamma / (beta + root);
  }
  return true;
}

// Where a step along d from p = c + e may end, for one circle of radius r
// with the margin m and the level b: its end outside the circle of radius
// r + m + b, and the whole segment outside the obstacle itself (from
// outside it; from inside it, which only noise can cause, the end alone).
PathSet CircleSet(double ex, double ey, double dx, double dy, double distance,
                  double radius, double margin_m, double level) {
  const double beta = dx * ex + dy * ey;
  const double outer = radius + margin_m + level;
  double s1 = 0, s2 = 0;
  const double gamma = std::max(0.0, (distance - outer) * (distance + outer));
  if (!CircleRoots(beta, gamma, &s1, &s2)) return {{-kInfinity, kInfinity}};
  PathSet ends = {{-kInfinity, s1}, {s2, kInfinity}};
  if (distance < radius) return ends;
  // The segment from 0 to s must not reach the obstacle: s up to its first
  // crossing on the side of s.
  double h1 = 0, h2 = 0;
  const double inner = std::max(0.0, (distance - radius) * (distance + radius));
  if (!CircleRoots(beta, inner, &h1, &h2)) return ends;
  const PathSet segment =
      h1 >= 0 ? PathSet{{-kInfinity, h1}} : PathSet{{h2, kInfinity}};
  return Intersect(ends, segment);
}

}  // namespace

std::string_view ToString(SafetyMode mode) {
  for (const SafetyModeName& entry : kSafetyModes) {
    if (entry.mode == mode) return entry.name;
  }
  return "?";
}

bool ParseSafetyMode(std::string_view name, SafetyMode* mode) {
  for (const SafetyModeName& entry : kSafetyModes) {
    if (entry.name == name) {
      *mode = entry.mode;
      return true;
    }
  }
  return false;
}

bool SafetyOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(margin_m >= 0 && std::isfinite(margin_m))) {
    return fail("margin: expected a number >= 0");
  }
  if (!(margin_sigma_multiple >= 0 && std::isfinite(margin_sigma_multiple))) {
    return fail("margin_sigma_multiple: expected a number >= 0");
  }
  if (!(decay > 0 && decay <= 1)) {
    return fail("decay: expected a fraction in (0, 1]");
  }
  return true;
}

SafetyFilter::SafetyFilter(const SafetyOptions& options, const World& world,
                           const ControlLimits& limits, double dt_seconds,
                           double position_sigma_m)
    : world_(world),
      limits_(limits),
      dt_seconds_(dt_seconds),
      alpha_(options.decay),
      margin_m_(options.margin_m +
                options.margin_sigma_multiple * position_sigma_m) {}

double SafetyFilter::Barrier(double x, double y) const {
  return world_.Clearance(x, y) - margin_m_;
}

std::vector<Interval> SafetyFilter::AdmissibleSpeeds(const Pose& pose) const {
  const double dx = std::cos(pose.theta_radians);
  const double dy = std::sin(pose.theta_radians);
  PathSet path = {{-kInfinity, kInfinity}};  // s = dt v
  for (const CircleObstacle& obstacle : world_.obstacles) {
    const double ex = pose.x - obstacle.center_x;
    const double ey = pose.y - obstacle.center_y;
    const double distance = std::hypot(ex, ey);
    const double h = distance - obstacle.radius - margin_m_;
    path = Intersect(path, CircleSet(ex, ey, dx, dy, distance, obstacle.radius,
                                     margin_m_, Level(h, alpha_)));
  }
  // The walls, each h = (signed distance inside) - m, affine in s.
  const Interval& xs = world_.x_limits;
  const Interval& ys = world_.y_limits;
  const double wall_h[4] = {
      pose.x - xs.lower - margin_m_, xs.upper - pose.x - margin_m_,
      pose.y - ys.lower - margin_m_, ys.upper - pose.y - margin_m_};
  const double wall_slope[4] = {dx, -dx, dy, -dy};
  for (int i = 0; i < 4; ++i) {
    path = Intersect(
        path, LineSet(wall_h[i], Level(wall_h[i], alpha_), wall_slope[i]));
  }
  std::vector<Interval> speeds;
  for (const Interval& s : path) {
    const Interval v{std::max(limits_.v.lower, s.lower / dt_seconds_),
                     std::min(limits_.v.upper, s.upper / dt_seconds_)};
    if (v.lower <= v.upper) speeds.push_back(v);
  }
  if (speeds.empty()) {
    // Only when the limits exclude standing still.
    const double least = limits_.v.Clamp(0.0);
    speeds.push_back({least, least});
  }
  return speeds;
}

SafetyFilterResult SafetyFilter::Filter(const Pose& pose,
                                        const Control& requested) const {
  SafetyFilterResult result;
  result.control = requested;
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) ||
      !std::isfinite(pose.theta_radians)) {
    return result;  // nothing to reason about; the simulator reports it
  }
  // The admissible v closest to the requested one (the lower on a tie).
  double best = requested.v;
  double best_change = kInfinity;
  for (const Interval& speeds : AdmissibleSpeeds(pose)) {
    const double v = speeds.Clamp(requested.v);
    const double change = std::abs(v - requested.v);
    if (change < best_change) {
      best = v;
      best_change = change;
    }
  }
  result.control.v = best;
  result.intervened = best != requested.v;
  if (result.intervened) {
    double way_out;
    if (WayOut(pose, &way_out)) {
      // Held back inside the margin: turn towards the way out, as fast
      // as the limits allow without turning past it.
      const double error =
          std::remainder(way_out - pose.theta_radians, 2 * M_PI);
      result.control.w_radians = limits_.w.Clamp(error / dt_seconds_);
    }
  }
  return result;
}

bool SafetyFilter::WayOut(const Pose& pose, double* heading_radians) const {
  // The outward normals of the boundaries whose margin the robot is inside.
  double nx = 0.0, ny = 0.0;
  for (const CircleObstacle& o : world_.obstacles) {
    const double ex = pose.x - o.center_x, ey = pose.y - o.center_y;
    const double distance = std::hypot(ex, ey);
    if (distance - o.radius < margin_m_ && distance > 0) {
      nx += ex / distance;
      ny += ey / distance;
    }
  }
  if (pose.x - world_.x_limits.lower < margin_m_) nx += 1.0;
  if (world_.x_limits.upper - pose.x < margin_m_) nx -= 1.0;
  if (pose.y - world_.y_limits.lower < margin_m_) ny += 1.0;
  if (world_.y_limits.upper - pose.y < margin_m_) ny -= 1.0;
  if (std::hypot(nx, ny) < 1e-9) return false;  // none, or they cancel
  *heading_radians = std::atan2(ny, nx);
  return true;
}

}  // namespace safetrack
