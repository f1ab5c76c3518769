// Cameras of the 3D view. A CameraView is one perspective camera (eye,
// target, up, vertical field of view) with the matrices OpenGL needs and the
// projection of a world point to a pixel, which tests use to find where
// things must appear. A CameraPath gives the camera of every step of a run:
// `orbit` circles the arena once over the run, `chase` sits behind and above
// the robot and follows it smoothly (an exponential filter over the steps,
// so each frame is still a pure function of the record), `fixed` stays
// where it is put.
#ifndef SAFETRACK_RENDER_GL_GL_CAMERA_H_
#define SAFETRACK_RENDER_GL_GL_CAMERA_H_

#include <array>
#include <string_view>
#include <vector>

#include "render/canvas/scene.h"
#include "render/gl/gl_mesh.h"
#include "src/model/world.h"
#include "src/scenario/render_settings.h"
#include "src/sim/trajectory.h"

namespace safetrack {

// Column-major, as OpenGL takes it.
using Mat4 = std::array<float, 16>;

struct CameraView {
  Vec3 eye{0.0, -6.5, 6.0};
  Vec3 target{0.0, 0.0, 0.0};
  Vec3 up{0.0, 0.0, 1.0};  // replaced by +y when looking straight down
  double fov_y_degrees = 45.0;
  double near_m = 0.05;
  double far_m = 200.0;

  Mat4 ViewProjection(double aspect) const;
  // The pixel (x right, y down, pixel centres at .5) where `world` appears
  // in a width x height image, and its depth in front of the eye.
  Point ToPixel(const Vec3& world, int width, int height,
                double* depth = nullptr) const;
};

struct CameraSettings {
  CameraMode mode = CameraMode::kOrbit;
  double fov_y_degrees = 45.0;
  Vec3 eye{0.0, -6.5, 6.0};  // kFixed
  Vec3 target{0.0, 0.0, 0.0};
};

class CameraPath {
 public:
  CameraPath(const World& world, const TrajectoryRecord& record,
             const CameraSettings& settings);
  // The camera at step `step` of the record.
  CameraView At(int step) const;

 private:
  CameraSettings settings_;
  Point center_;
  double orbit_radius_ = 0.0;
  double orbit_height_ = 0.0;
  int steps_ = 1;
  struct Follow {
    Point position;
    Point heading;  // a smoothed unit direction
  };
  std::vector<Follow> follow_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_CAMERA_H_
