// The 3D view of a build without OpenGL: none. Requests for it report
// kNoView3dMessage (render/animation/view3d.h).
#include "src/cli/view3d.h"

namespace safetrack {

const View3d* InstalledView3d() { return nullptr; }

}  // namespace safetrack
