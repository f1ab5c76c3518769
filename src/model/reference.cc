#include "src/model/reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/base/angles.h"

namespace safetrack {
namespace {

// The period in steps if period_s is a whole number of steps, else 0.
int WholeStepPeriod(double period_s, double dt_seconds) {
  const double steps = period_s / dt_seconds;
  const double rounded = std::round(steps);
  if (rounded < 1 || rounded > 1e9) return 0;
  return std::abs(steps - rounded) < 1e-9 * rounded ? static_cast<int>(rounded)
                                                    : 0;
}

}  // namespace

LissajousReference::LissajousReference(const ReferenceConfig& config,
                                       double dt_seconds)
    : config_(config),
      dt_seconds_(dt_seconds),
      a_(2 * kPi / config.period_s),
      b_(config.frequency_ratio * a_),
      period_(std::round(2 * kPi / (a_ * dt_seconds))),
      period_steps_(0) {
  // The curve repeats after `period_` steps only if the frequency ratio is a
  // whole number; the starter wraps k regardless, and so do we.
  const double ratio = config.frequency_ratio;
  if (period_ >= 1 && std::round(ratio) == ratio) {
    period_steps_ = static_cast<int>(period_);
  }
}

// Written term by term as the starter's lissajous(k) so values match it.
Pose LissajousReference::At(int step) const {
  const double k = FloorMod(static_cast<double>(step), period_);
  const double ax = config_.amplitude_x;
  const double ay = config_.amplitude_y;
  const double phase = config_.phase_radians;
  const double x =
      config_.center_x + ax * std::sin(a_ * k * dt_seconds_ + phase);
  const double y = config_.center_y + ay * std::sin(b_ * k * dt_seconds_);
  const double vx = ax * a_ * std::cos(a_ * k * dt_seconds_ + phase);
  const double vy = ay * b_ * std::cos(b_ * k * dt_seconds_);
  return {x, y, std::atan2(vy, vx)};
}

CircleReference::CircleReference(const ReferenceConfig& config,
                                 double dt_seconds)
    : config_(config),
      dt_seconds_(dt_seconds),
      period_steps_(WholeStepPeriod(config.period_s, dt_seconds)) {}

Pose CircleReference::At(int step) const {
  const int k = period_steps_ > 0 ? step % period_steps_ : step;
  const double direction = config_.direction;
  const double phi = config_.phase_radians +
                     direction * 2 * kPi * (k * dt_seconds_) / config_.period_s;
  return {config_.center_x + config_.radius * std::cos(phi),
          config_.center_y + config_.radius * std::sin(phi),
          WrapToPi(phi + direction * kPi / 2)};
}

WaypointReference::WaypointReference(std::vector<Pose> waypoints, bool loop)
    : waypoints_(std::move(waypoints)), loop_(loop) {
  if (waypoints_.empty()) {
    throw std::invalid_argument("WaypointReference needs at least one pose");
  }
}

Pose WaypointReference::At(int step) const {
  const int count = static_cast<int>(waypoints_.size());
  if (step < 0) step = 0;
  return waypoints_[loop_ ? step % count : std::min(step, count - 1)];
}

std::unique_ptr<Reference> MakeReference(const ReferenceConfig& config,
                                         double dt_seconds) {
  switch (config.kind) {
    case ReferenceKind::kLissajous:
    case ReferenceKind::kFigure8:
      return std::make_unique<LissajousReference>(config, dt_seconds);
    case ReferenceKind::kCircle:
      return std::make_unique<CircleReference>(config, dt_seconds);
    case ReferenceKind::kCsv:
      return std::make_unique<WaypointReference>(config.waypoints, config.loop);
  }
  throw std::logic_error("unknown reference kind");
}

}  // namespace safetrack
