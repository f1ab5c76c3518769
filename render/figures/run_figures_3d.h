// The report's 3D figures, PNG only: a 3D still of a run at its last step
// (the whole trail, from the fixed camera over the arena) and, for a GPI
// run, its value function as a shaded height surface. Drawn by the View3d
// that `run --view 3d` and `safetrack surface` use.
#ifndef SAFETRACK_RENDER_FIGURES_RUN_FIGURES_3D_H_
#define SAFETRACK_RENDER_FIGURES_RUN_FIGURES_3D_H_

#include <string>
#include <vector>

#include "render/animation/view3d.h"
#include "render/figures/run_figures.h"

namespace safetrack {

// Writes figures_dir/view3d.png (and gpi_surface.png for GPI runs). When
// there is no 3D view (`view3d` null) or no OpenGL context can be made,
// writes nothing and returns the reason in `note`, so the report says why
// the 3D view is missing instead of failing.
std::vector<WrittenFigure> WriteRun3dFigures(const RunFigureInput& run,
                                             const std::string& figures_dir,
                                             const View3d* view3d,
                                             std::string* note);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_RUN_FIGURES_3D_H_
