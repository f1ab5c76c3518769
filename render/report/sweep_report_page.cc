#include "render/report/sweep_report_page.h"

#include <cctype>
#include <filesystem>

#include "src/base/files.h"
#include "src/base/interrupt.h"
#include "src/sim/metrics.h"
#include "src/sweep/sweep_report.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

// The most kept runs the page lists; the rest are counted in a note.
constexpr std::size_t kListedKeptRuns = 500;

// A sweep's text table as the page's: metric names with their units.
ReportTable PageTable(const TextTable& text, const std::string& id,
                      const std::string& title, const std::string& caption) {
  ReportTable table;
  table.id = id;
  table.title = title;
  table.caption = caption;
  table.numeric = text.numeric;
  for (const std::string& header : text.header) {
    const std::string unit =
        FindMetricField(header) != nullptr ? MetricUnit(header) : std::string();
    table.header.push_back(unit.empty() ? header : header + " (" + unit + ")");
  }
  for (const std::vector<std::string>& row : text.rows) {
    std::vector<ReportCell> cells;
    for (const std::string& cell : row) cells.push_back({cell, ""});
    table.rows.push_back(std::move(cells));
  }
  return table;
}

std::string Plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string Intro(const SweepReportRequest& request) {
  const SweepPlan& plan = *request.figures.plan;
  const std::size_t recorded = request.figures.records->size();
  std::string text = "Sweep " + plan.name + ": " +
                     Plural(plan.cases.size(), "case", "cases") + " x " +
                     Plural(plan.seeds.size(), "seed", "seeds") + ", " +
                     Plural(plan.run_count(), "run", "runs");
  if (recorded < plan.run_count()) {
    text += ", of which " + std::to_string(recorded) +
            " are recorded: the sweep is not finished, and the tables and "
            "figures show the runs recorded";
  }
  text += ".";
  if (request.discarded_records > 0) {
    text += " " +
            Plural(request.discarded_records, "damaged or foreign line",
                   "damaged or foreign lines") +
            " of records.log were left out (running the sweep again runs "
            "their runs).";
  }
  if (!plan.notes.empty()) text += " " + plan.notes;
  return text;
}

// What a sweep figure shows, by its name (a file stem, which may carry its
// metric after the kind: metric_by_case-position_error_mean).
std::string FigureCaption(const std::string& name, std::uint64_t seed) {
  auto is = [&](const char* kind) { return name.rfind(kind, 0) == 0; };
  if (is("metric_by_case")) {
    return "Each case's mean over its seeds, with the 95% confidence "
           "interval of the mean as error bars.";
  }
  if (is("difference_from_baseline")) {
    return "Each case's mean difference from the baseline on the seeds both "
           "ran, with its paired 95% confidence interval; the baseline is the "
           "dashed line at zero.";
  }
  if (is("error_vs_time")) {
    return "Each case's mean against its mean controller time per step.";
  }
  if (is("trajectories")) {
    return "Each case's run at seed " + std::to_string(seed) +
           ": the reference dashed, the robot's path, the obstacles.";
  }
  return "";
}

ReportTable KeptRunsTable(const SweepReportRequest& request,
                          std::string* note) {
  const SweepPlan& plan = *request.figures.plan;
  ReportTable table;
  table.id = "kept-runs";
  table.title = "Kept runs";
  table.caption =
      "Each run's trajectory.csv, metrics.json and scenario.toml as "
      "--keep-runs wrote them; safetrack report of two or more of these "
      "folders compares them side by side.";
  table.header = {"case", "seed", "folder"};
  table.numeric = {false, true, false};
  for (std::size_t i = 0; i < request.kept_runs.size() && i < kListedKeptRuns;
       ++i) {
    const KeptRun& run = request.kept_runs[i];
    table.rows.push_back({{plan.cases[run.case_index].name, ""},
                          {std::to_string(run.seed), ""},
                          {run.folder, run.folder + "/"}});
  }
  if (request.kept_runs.size() > kListedKeptRuns) {
    *note = "Kept runs: the first " + std::to_string(kListedKeptRuns) + " of " +
            std::to_string(request.kept_runs.size()) +
            " are listed; the others are in runs/ too.";
  }
  return table;
}

}  // namespace

ReportDocument MakeSweepDocument(const SweepReportRequest& request,
                                 const SweepFiguresReport& figures) {
  const SweepPlan& plan = *request.figures.plan;
  const std::vector<CaseSummary> summary =
      Summarize(plan, *request.figures.records);
  ReportDocument document;
  document.title = "Sweep " + plan.name;
  document.intro = Intro(request);
  std::string caption = SummaryTableCaption(plan.table_statistic);
  caption[0] = static_cast<char>(std::toupper(caption[0]));
  if (plan.measure_time) caption += " " + TimingNote(summary);
  document.tables.push_back(
      PageTable(SummaryTable(plan, summary), "summary", "Summary", caption));
  if (plan.BaselineIndex() < plan.cases.size()) {
    document.tables.push_back(PageTable(PairedTable(plan, summary), "paired",
                                        "Against the baseline",
                                        PairedTableCaption(plan)));
  }
  if (!request.kept_runs.empty()) {
    std::string note;
    document.tables.push_back(KeptRunsTable(request, &note));
    if (!note.empty()) document.notes.push_back(note);
  }
  for (std::size_t i = 0; i < figures.written.size(); ++i) {
    document.figures.push_back(
        {figures.written[i], figures.titles[i],
         FigureCaption(figures.written[i], request.figures.seed),
         figures.png[i], true});
  }
  for (const std::string& note : figures.notes) document.notes.push_back(note);
  return document;
}

std::vector<std::string> WriteSweepReport(const SweepReportRequest& request,
                                          bool with_figures) {
  const fs::path out(request.out_folder);
  SweepFiguresReport figures;
  if (with_figures) {
    figures = WriteSweepFigures(request.figures, request.out_folder);
  }
  const ReportDocument document = MakeSweepDocument(request, figures);
  ThrowIfInterrupted();
  WriteFileAtomically((out / "report.md").string(),
                      FormatReportMarkdown(document));
  WriteFileAtomically((out / "report.html").string(),
                      FormatReportHtml(document));
  std::vector<std::string> files;
  for (const std::string& name : figures.written) {
    for (const char* extension : {"png", "svg", "pdf"}) {
      files.push_back("figures/" + name + "." + extension);
    }
  }
  files.push_back("report.md");
  files.push_back("report.html");
  return files;
}

}  // namespace safetrack
