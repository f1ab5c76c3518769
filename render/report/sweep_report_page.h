// The report page of a sweep (`safetrack report SWEEP_DIR`): report.md and
// a self-contained report.html with the summary table (case, the axis
// columns, runs, each metric's mean ± the half-width of its 95% interval,
// the counts' share of seeds at zero), the paired comparison against the
// sweep's baseline, the sweep's figures (sweep_figures_output.h, written
// under figures/ beside the page) and links to the runs kept with
// --keep-runs. Everything comes in memory: the plan and records the caller
// read from the sweep's folder, and the trajectories it simulated for the
// figures. The tables are summary.md's (src/sweep/sweep_report.h), so the
// page shows the numbers the sweep printed.
#ifndef SAFETRACK_RENDER_REPORT_SWEEP_REPORT_PAGE_H_
#define SAFETRACK_RENDER_REPORT_SWEEP_REPORT_PAGE_H_

#include <string>
#include <vector>

#include "render/figures/sweep_figures_output.h"
#include "render/report/report_document.h"
#include "src/sweep/sweep_plan.h"

namespace safetrack {

struct SweepReportRequest {
  // The plan, the folder's records in run order, the figures' metric, seed
  // and trajectories.
  SweepFigureRequest figures;
  // Damaged or foreign lines of records.log that were left out, for a note.
  int discarded_records = 0;
  // The runs kept with --keep-runs, their folders relative to out_folder.
  std::vector<KeptRun> kept_runs;
  std::string out_folder;  // where figures/, report.md and report.html go
};

// The page's text, from the request and the figures already drawn (their
// titles and PNG bytes).
ReportDocument MakeSweepDocument(const SweepReportRequest& request,
                                 const SweepFiguresReport& figures);

// Writes figures/*.{png,svg,pdf} (unless `with_figures` is false),
// report.md and report.html into out_folder and returns their paths
// relative to it. Throws InputError when a file cannot be written.
std::vector<std::string> WriteSweepReport(const SweepReportRequest& request,
                                          bool with_figures = true);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_REPORT_SWEEP_REPORT_PAGE_H_
