// A reference trajectory: the pose (r_k, alpha_k) the robot should be at on
// step k. Controllers read it ahead (receding horizon) and by phase (dynamic
// programming over a periodic reference), so every reference says whether and
// after how many steps it repeats exactly.
#ifndef SAFETRACK_SRC_MODEL_REFERENCE_H_
#define SAFETRACK_SRC_MODEL_REFERENCE_H_

#include <memory>
#include <string>
#include <vector>

#include "src/base/name_table.h"
#include "src/model/unicycle.h"

namespace safetrack {

class Reference {
 public:
  virtual ~Reference() = default;
  // The reference pose at step k >= 0; theta_radians is the heading alpha_k.
  virtual Pose At(int step) const = 0;
  // Number of steps after which At() repeats exactly, or 0 if it never does.
  virtual int period_steps() const = 0;
};

enum class ReferenceKind { kLissajous, kCircle, kFigure8, kCsv };
inline constexpr NameTable<ReferenceKind, 4> kReferenceKindNames{{
    {ReferenceKind::kLissajous, "lissajous"},
    {ReferenceKind::kCircle, "circle"},
    {ReferenceKind::kFigure8, "figure8"},
    {ReferenceKind::kCsv, "csv"},
}};
inline std::string_view ToString(ReferenceKind kind) {
  return NameOf(kReferenceKindNames, kind);
}

// Parameters of every reference kind; each kind reads only its own fields.
struct ReferenceConfig {
  ReferenceKind kind = ReferenceKind::kLissajous;
  // lissajous / figure8:
  //   r(t) = center + (A sin(a t + phase), B sin(b t)), a = 2 pi / period_s,
  //   b = frequency_ratio * a, evaluated at t = (k mod T) dt with
  //   T = round(2 pi / (a dt)), and alpha = atan2 of the analytic velocity.
  // circle: r(t) = center + radius (cos phi, sin phi), phi = phase +
  //   direction * 2 pi t / period_s, alpha = phi + direction * pi / 2.
  double center_x = 0.0;
  double center_y = 0.0;
  double amplitude_x = 2.0;
  double amplitude_y = 2.0;
  double period_s = 50.0;
  double frequency_ratio = 3.0;
  double phase_radians = 1.5707963267948966;
  double radius = 2.0;
  int direction = 1;  // +1 counter-clockwise, -1 clockwise
  // csv: one pose per step; with loop the waypoints repeat, otherwise the
  // last pose holds.
  std::string csv_path;
  std::vector<Pose> waypoints;
  bool loop = true;
};

// The starter's reference: a 1:3 Lissajous curve of period 100 steps.
class LissajousReference final : public Reference {
 public:
  LissajousReference(const ReferenceConfig& config, double dt_seconds);
  Pose At(int step) const override;
  int period_steps() const override { return period_steps_; }

 private:
  ReferenceConfig config_;
  double dt_seconds_;
  double a_;       // rad/s
  double b_;       // rad/s
  double period_;  // steps, as the double the starter's modulo uses
  int period_steps_;
};

class CircleReference final : public Reference {
 public:
  CircleReference(const ReferenceConfig& config, double dt_seconds);
  Pose At(int step) const override;
  int period_steps() const override { return period_steps_; }

 private:
  ReferenceConfig config_;
  double dt_seconds_;
  int period_steps_;
};

class WaypointReference final : public Reference {
 public:
  // waypoints must not be empty.
  WaypointReference(std::vector<Pose> waypoints, bool loop);
  Pose At(int step) const override;
  int period_steps() const override {
    return loop_ ? static_cast<int>(waypoints_.size()) : 0;
  }

 private:
  std::vector<Pose> waypoints_;
  bool loop_;
};

std::unique_ptr<Reference> MakeReference(const ReferenceConfig& config,
                                         double dt_seconds);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_MODEL_REFERENCE_H_
