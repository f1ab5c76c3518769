// What `safetrack report` and `safetrack run` ask of the renderer: the
// figures of one run or of runs compared, and a report page (report.md and
// a self-contained report.html) that shows them (run_report.cc).
#ifndef SAFETRACK_RENDER_REPORT_REPORT_OUTPUT_H_
#define SAFETRACK_RENDER_REPORT_REPORT_OUTPUT_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace safetrack {

struct GpiSolution;
struct Scenario;

struct ReportRequest {
  // Run folders, each with trajectory.csv, metrics.json and scenario.toml
  // (plan.csv and animation.gif when present). One folder: its report;
  // several: the runs compared.
  std::vector<std::string> run_folders;
  // Where figures/, report.md and report.html go; empty means the run folder
  // (required when comparing).
  std::string out_folder;
  double dpi = 150.0;
  bool progress = false;  // a line per stage on stderr
  // The solution of a GPI run's scenario, for its value and policy figures
  // (the command line's GpiSolutions); unset, GPI runs get none.
  std::function<std::shared_ptr<const GpiSolution>(const Scenario&)>
      gpi_solution;
};

// Writes out_folder/figures/*.{png,svg,pdf}, report.md and report.html and
// returns their paths relative to out_folder ('/'-separated). Throws
// InputError naming the folder and file when a run folder is missing a file
// or holds a bad one.
std::vector<std::string> WriteReport(const ReportRequest& request);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_REPORT_REPORT_OUTPUT_H_
