// The text of a run report: report.md, which links its images relatively,
// and report.html, which is self-contained (images as data: URIs, inline
// CSS, no scripts, no external resources) so it can be mailed or archived as
// one file. Both are built from plain data that render/report/run_report.cc
// reads from run folders; everything in that data came from files a user may
// have written, so every piece of text is escaped for the format it lands in
// and a scenario name cannot inject markup or script into a report.
#ifndef SAFETRACK_RENDER_REPORT_REPORT_DOCUMENT_H_
#define SAFETRACK_RENDER_REPORT_REPORT_DOCUMENT_H_

#include <string>
#include <vector>

namespace safetrack {

// One row of a run's table (a scenario parameter or a metric). Rows of the
// same name in different runs share a line of the side-by-side table.
struct ReportValue {
  std::string name;      // e.g. "time.dt" or "position_error_mean"
  std::string value;     // already formatted, e.g. "0.5 s" or "0.1019"
  bool numeric = false;  // right-aligned in the table
};

struct ReportRun {
  std::string label;   // column header and legend name
  std::string folder;  // the run folder's name, for the introduction
  std::vector<ReportValue> parameters;
  std::vector<ReportValue> metrics;
  // The run's animation.gif relative to the report's folder (a path, not
  // yet URL-encoded), empty when the run has none; and its bytes for the
  // HTML page.
  std::string animation_path;
  std::string animation_gif;
};

struct ReportFigure {
  std::string name;  // files figures/<name>.png, .svg and .pdf
  std::string title;
  std::string caption;
  std::string png;     // the PNG bytes, embedded in the HTML page
  bool vector = true;  // also .svg and .pdf files to link
};

// A cell of a table of the report's own, with a link (a path relative to
// the report's folder, not yet URL-encoded) when it names a file or folder.
struct ReportCell {
  std::string text;
  std::string link;
};

// A table of the report's own (a sweep's summary), after the runs' tables
// and before the figures.
struct ReportTable {
  std::string id;       // the HTML anchor, e.g. "summary"
  std::string title;    // its heading
  std::string caption;  // a sentence under the heading (plain text)
  std::vector<std::string> header;
  std::vector<bool> numeric;  // per column: numbers, right-aligned
  std::vector<std::vector<ReportCell>> rows;
};

struct ReportDocument {
  std::string title;
  // The opening sentence (plain text); empty for the standard one of a run
  // folder or a comparison.
  std::string intro;
  // The heading of the parameter table: what the runs were made with, or
  // for a trajectory from elsewhere what is known of it.
  std::string parameters_title = "Scenario";
  // One: a run report; several: a comparison; none: a page of `tables`
  // alone (a sweep's), without parameter, metric or animation sections.
  std::vector<ReportRun> runs;
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
  std::vector<std::string> notes;  // e.g. why a figure is missing
};

// The CSS every safetrack page begins with (the page's colours, font and
// its white text column); the run report and the snapshot review page add
// their own rules after it.
extern const char kPageFrameStyle[];

std::string FormatReportMarkdown(const ReportDocument& document);
std::string FormatReportHtml(const ReportDocument& document);

// Text for HTML element content and attribute values: & < > " ' become
// character references.
std::string EscapeHtml(const std::string& text);
// A relative path as a URL path: bytes other than unreserved characters and
// '/' are percent-encoded.
std::string EncodeUrlPath(const std::string& path);

// Standard base64 (RFC 4648, with padding).
std::string EncodeBase64(const std::string& bytes);
// The inverse; returns false on text that is not canonical padded base64.
bool DecodeBase64(const std::string& text, std::string* bytes);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_REPORT_REPORT_DOCUMENT_H_
