// The program's 3D view: the OpenGL one (view3d_gl.cc), or null in a build
// without OpenGL (view3d_none.cc); the build links one of the two. A header
// of its own so that those two files do not parse the command line's.
#ifndef SAFETRACK_SRC_CLI_VIEW3D_H_
#define SAFETRACK_SRC_CLI_VIEW3D_H_

namespace safetrack {

class View3d;

const View3d* InstalledView3d();

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CLI_VIEW3D_H_
