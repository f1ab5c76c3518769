// What `safetrack report` and `safetrack run` ask of the renderer: the
// figures of one run or of runs compared, and a report page (report.md and
// a self-contained report.html) that shows them (run_report.cc). The runs
// come in memory: `safetrack run` hands over what it has just simulated and
// written, `safetrack report` what LoadRunFolder read.
#ifndef SAFETRACK_RENDER_REPORT_REPORT_OUTPUT_H_
#define SAFETRACK_RENDER_REPORT_REPORT_OUTPUT_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "src/run/run_folder.h"
#include "src/scenario/figure_style.h"

namespace safetrack {

struct GpiSolution;
class View3d;

// The most runs one report compares: one colour each.
inline constexpr std::size_t kMaxReportedRuns = 8;

struct ReportRequest {
  // The runs: one, its report; several, the runs compared. Each names its
  // folder (the labels of runs compared, the link to its animation.gif).
  std::vector<RunFolder> runs;
  // Where figures/, report.md and report.html go; empty means the first
  // run's folder (required when comparing).
  std::string out_folder;
  double dpi = 150.0;  // when `style` sets neither a dpi nor a preset
  // The figures' size, font and text (src/scenario/figure_style.h); unset,
  // each figure as built. The 3D view's images keep their own size.
  FigureStyle style;
  bool progress = false;  // a line per stage on stderr
  // The solution of a GPI run's scenario, for its value and policy figures
  // (the command line's GpiSolutions); unset, GPI runs get none.
  std::function<std::shared_ptr<const GpiSolution>(const Scenario&)>
      gpi_solution;
  // Draws the 3D figures; not owned, null in a build without OpenGL (the
  // report then says the 3D view is not available).
  const View3d* view3d = nullptr;
};

// Writes out_folder/figures/*.{png,svg,pdf}, report.md and report.html and
// returns their paths relative to out_folder ('/'-separated). Throws
// InputError on a bad request or an unwritable output.
std::vector<std::string> WriteReport(const ReportRequest& request);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_REPORT_REPORT_OUTPUT_H_
