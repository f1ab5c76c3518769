// The 3D view of a build with OpenGL (the safetrack::gl library).
#include "render/gl/gl_view3d.h"
#include "src/cli/view3d.h"

namespace safetrack {

const View3d* InstalledView3d() {
  static const GlView3d view;
  return &view;
}

}  // namespace safetrack
