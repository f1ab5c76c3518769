#include "render/gl/gl_camera.h"

#include <algorithm>
#include <cmath>

#include "src/base/angles.h"

namespace safetrack {
namespace {

// Chase camera: distance behind, height above and look-ahead, in metres,
// and the time constants (in steps) of its position and heading filters.
constexpr double kChaseBehindM = 1.8;
constexpr double kChaseAboveM = 1.4;
constexpr double kChaseAheadM = 0.8;
constexpr double kChasePositionSteps = 2.0;
constexpr double kChaseHeadingSteps = 8.0;

struct Basis {
  Vec3 right, up, back;
};

Basis CameraBasis(const CameraView& view) {
  const Vec3 back = Normalized(view.eye - view.target);
  Vec3 up = view.up;
  if (std::abs(Dot(Normalized(up), back)) > 0.999) up = {0.0, 1.0, 0.0};
  const Vec3 right = Normalized(Cross(up, back));
  return {right, Cross(back, right), back};
}

}  // namespace

Mat4 CameraView::ViewProjection(double aspect) const {
  const Basis b = CameraBasis(*this);
  // View matrix rows: right, up, back, translated by -eye.
  const double view[4][4] = {
      {b.right.x, b.right.y, b.right.z, -Dot(b.right, eye)},
      {b.up.x, b.up.y, b.up.z, -Dot(b.up, eye)},
      {b.back.x, b.back.y, b.back.z, -Dot(b.back, eye)},
      {0, 0, 0, 1}};
  const double f = 1.0 / std::tan(fov_y_degrees * kPi / 360.0);
  const double projection[4][4] = {{f / aspect, 0, 0, 0},
                                   {0, f, 0, 0},
                                   {0, 0, (far_m + near_m) / (near_m - far_m),
                                    2 * far_m * near_m / (near_m - far_m)},
                                   {0, 0, -1, 0}};
  Mat4 out{};
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += projection[row][k] * view[k][col];
      out[col * 4 + row] = static_cast<float>(sum);
    }
  }
  return out;
}

Point CameraView::ToPixel(const Vec3& world, int width, int height,
                          double* depth) const {
  const Basis b = CameraBasis(*this);
  const Vec3 d = world - eye;
  const double ahead = -Dot(d, b.back);
  if (depth != nullptr) *depth = ahead;
  const double f = 1.0 / std::tan(fov_y_degrees * kPi / 360.0);
  const double aspect = static_cast<double>(width) / height;
  const double ndc_x = f / aspect * Dot(d, b.right) / ahead;
  const double ndc_y = f * Dot(d, b.up) / ahead;
  return {(ndc_x + 1) / 2 * width, (1 - ndc_y) / 2 * height};
}

CameraPath::CameraPath(const World& world, const TrajectoryRecord& record,
                       const CameraSettings& settings)
    : settings_(settings) {
  center_ = {(world.x_limits.lower + world.x_limits.upper) / 2,
             (world.y_limits.lower + world.y_limits.upper) / 2};
  const double half_diagonal =
      std::hypot(world.x_limits.upper - world.x_limits.lower,
                 world.y_limits.upper - world.y_limits.lower) /
      2;
  // Far enough that the arena fits the field of view from 40 degrees up.
  const double fit =
      half_diagonal / std::tan(settings.fov_y_degrees * kPi / 360.0) * 1.05;
  orbit_radius_ = fit * std::cos(40.0 * kPi / 180.0);
  orbit_height_ = fit * std::sin(40.0 * kPi / 180.0);
  steps_ = std::max<int>(1, static_cast<int>(record.samples.size()));
  const double keep = std::exp(-1.0 / kChasePositionSteps);
  const double keep_heading = std::exp(-1.0 / kChaseHeadingSteps);
  Follow state{};
  for (std::size_t i = 0; i < record.samples.size(); ++i) {
    const Pose& pose = record.samples[i].pose;
    const Point position{std::isfinite(pose.x) ? pose.x : center_.x,
                         std::isfinite(pose.y) ? pose.y : center_.y};
    const double theta =
        std::isfinite(pose.theta_radians) ? pose.theta_radians : 0.0;
    const Point heading{std::cos(theta), std::sin(theta)};
    if (i == 0) {
      state = {position, heading};
    } else {
      state.position = {keep * state.position.x + (1 - keep) * position.x,
                        keep * state.position.y + (1 - keep) * position.y};
      Point h{keep_heading * state.heading.x + (1 - keep_heading) * heading.x,
              keep_heading * state.heading.y + (1 - keep_heading) * heading.y};
      const double length = std::hypot(h.x, h.y);
      state.heading =
          length > 1e-9 ? Point{h.x / length, h.y / length} : state.heading;
    }
    follow_.push_back(state);
  }
}

CameraView CameraPath::At(int step) const {
  CameraView view;
  view.fov_y_degrees = settings_.fov_y_degrees;
  switch (settings_.mode) {
    case CameraMode::kFixed:
      view.eye = settings_.eye;
      view.target = settings_.target;
      break;
    case CameraMode::kOrbit: {
      // One turn over the run, starting from the south (-y) side.
      const double angle = -kPi / 2 + 2 * kPi * step / steps_;
      view.eye = {center_.x + orbit_radius_ * std::cos(angle),
                  center_.y + orbit_radius_ * std::sin(angle), orbit_height_};
      view.target = {center_.x, center_.y, 0.0};
      break;
    }
    case CameraMode::kChase: {
      const Follow& f =
          follow_.empty()
              ? Follow{center_, {1.0, 0.0}}
              : follow_[std::clamp<int>(step, 0, follow_.size() - 1)];
      view.eye = {f.position.x - kChaseBehindM * f.heading.x,
                  f.position.y - kChaseBehindM * f.heading.y, kChaseAboveM};
      view.target = {f.position.x + kChaseAheadM * f.heading.x,
                     f.position.y + kChaseAheadM * f.heading.y, 0.0};
      break;
    }
  }
  return view;
}

}  // namespace safetrack
