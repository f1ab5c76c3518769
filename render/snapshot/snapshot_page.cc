#include "render/snapshot/snapshot_page.h"

#include <algorithm>
#include <string>
#include <vector>

#include "render/report/report_document.h"
#include "src/snapshot/snapshot_report.h"

namespace safetrack {
namespace {

// The toggle is radio buttons and sibling selectors: it works with
// scripts disabled, as CI artifact viewers often serve pages.
constexpr char kStyle[] = R"css(
main { max-width: 1100px; }
h1 { font-size: 1.6em; line-height: 1.25; margin: 0 0 .35em; }
h2 { font-size: 1.2em; margin: 2em 0 .4em; padding-bottom: .25em;
  border-bottom: 1px solid #dde1e6; overflow-wrap: anywhere; }
p.lead { margin: 0 0 1em; color: #3c4453; overflow-wrap: anywhere; }
a { color: #0b5cad; }
code, .mono { font-family: "DejaVu Sans Mono", ui-monospace, monospace;
  font-size: .9em; }
.table-wrap { overflow-x: auto; }
table { border-collapse: collapse; font-size: .86em; line-height: 1.4; }
th, td { padding: .22em .7em; border-bottom: 1px solid #e6e9ed;
  text-align: left; vertical-align: top; }
thead th { background: #f3f5f7; border-bottom: 2px solid #c9ced6;
  white-space: nowrap; }
td.cell { font-family: "DejaVu Sans Mono", ui-monospace, monospace;
  font-size: .92em; overflow-wrap: anywhere; }
.verdict { display: inline-block; min-width: 4.6em; padding: 0 .45em;
  border-radius: 3px; font-size: .8em; font-weight: 600;
  text-align: center; letter-spacing: .03em; }
.verdict.match { background: #dff3e4; color: #17622f; }
.verdict.differ { background: #fde2e1; color: #a11a16; }
.verdict.error { background: #fff0c7; color: #7a5300; }
p.summary { margin: .3em 0 .8em; overflow-wrap: anywhere; }
pre { background: #f6f7f9; padding: .6em .8em; overflow-x: auto;
  font-size: .82em; }
.viewer { margin: .8em 0 0; }
.viewer > input { position: absolute; opacity: 0; }
.viewer > label { display: inline-block; padding: .2em .8em;
  border: 1px solid #c9ced6; border-radius: 3px; margin: 0 .3em .5em 0;
  cursor: pointer; font-size: .9em; user-select: none; }
.viewer > input:checked + label { background: #1f2530; color: #fff;
  border-color: #1f2530; }
.viewer > input:focus-visible + label { outline: 2px solid #0b5cad; }
.panes figure { display: none; margin: 0; }
.panes img { max-width: 100%; height: auto; border: 1px solid #dde1e6;
  image-rendering: pixelated; }
.panes figcaption { font-size: .85em; color: #5b6472; }
.show-golden:checked ~ .panes .golden,
.show-new:checked ~ .panes .new,
.show-diff:checked ~ .panes .diff { display: block; }
.show-all:checked ~ .panes { display: flex; gap: 8px; }
.show-all:checked ~ .panes figure { display: block; flex: 1 1 0;
  min-width: 0; }
figure.overlay { margin: .8em 0 0; }
figure.overlay img { max-width: 100%; height: auto; }
)css";

std::string StatusClass(SnapshotStatus status) {
  switch (status) {
    case SnapshotStatus::kMatch:
      return "match";
    case SnapshotStatus::kDiffer:
      return "differ";
    case SnapshotStatus::kError:
      return "error";
  }
  return "error";
}

// Errors, then mismatches, then matches; the check's order within each.
std::vector<std::size_t> ReviewOrder(const SnapshotCheckResult& result) {
  std::vector<std::size_t> order(result.files.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto rank = [&](std::size_t i) {
    switch (result.files[i].status) {
      case SnapshotStatus::kError:
        return 0;
      case SnapshotStatus::kDiffer:
        return 1;
      case SnapshotStatus::kMatch:
        return 2;
    }
    return 2;
  };
  std::stable_sort(
      order.begin(), order.end(),
      [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
  return order;
}

std::string Verdict(SnapshotStatus status) {
  return "<span class=\"verdict " + StatusClass(status) + "\">" +
         std::string(SnapshotStatusWord(status)) + "</span>";
}

void AddTable(const std::vector<std::vector<std::string>>& table,
              std::string* out) {
  *out += "<div class=\"table-wrap\"><table>\n<thead><tr>";
  for (const std::string& heading : table.front()) {
    *out += "<th>" + EscapeHtml(heading) + "</th>";
  }
  *out += "</tr></thead>\n<tbody>\n";
  for (std::size_t r = 1; r < table.size(); ++r) {
    *out += "<tr>";
    for (const std::string& cell : table[r]) {
      *out += "<td class=\"cell\">" + EscapeHtml(cell) + "</td>";
    }
    *out += "</tr>\n";
  }
  *out += "</tbody></table></div>\n";
}

const SnapshotFigure* FindFigure(const SnapshotFileResult& file,
                                 const std::string& role) {
  for (const SnapshotFigure& figure : file.figures) {
    if (figure.role == role) return &figure;
  }
  return nullptr;
}

std::string Image(const SnapshotFigure& figure, const std::string& alt) {
  return "<img alt=\"" + EscapeHtml(alt) + "\" src=\"data:image/png;base64," +
         EncodeBase64(figure.png) + "\">";
}

// The golden, new and diff images behind the toggle; diff shown first.
void AddViewer(const SnapshotFileResult& file, std::size_t index,
               std::string* out) {
  const SnapshotFigure* golden = FindFigure(file, "golden");
  const SnapshotFigure* fresh = FindFigure(file, "new");
  const SnapshotFigure* diff = FindFigure(file, "diff");
  if (golden == nullptr || fresh == nullptr || diff == nullptr) return;
  const std::string group = SnapshotPageAnchor(index) + "-view";
  const std::string frame =
      file.worst_frame >= 0
          ? " (frame " + std::to_string(file.worst_frame) + ", the worst)"
          : "";
  *out += "<div class=\"viewer\">\n";
  const struct {
    const char* key;
    const char* label;
  } toggles[] = {{"diff", "diff"},
                 {"golden", "golden"},
                 {"new", "new"},
                 {"all", "side by side"}};
  for (const auto& toggle : toggles) {
    const std::string id = group + "-" + toggle.key;
    *out += "<input type=\"radio\" class=\"show-" + std::string(toggle.key) +
            "\" name=\"" + group + "\" id=\"" + id + "\"" +
            (std::string(toggle.key) == "diff" ? " checked" : "") +
            "><label for=\"" + id + "\">" + toggle.label + "</label>\n";
  }
  *out += "<div class=\"panes\">\n";
  for (const auto& [figure, role, caption] :
       {std::tuple{golden, "golden", "golden"}, std::tuple{fresh, "new", "new"},
        std::tuple{diff, "diff",
                   "diff: red where a channel moved more than the threshold, "
                   "pale orange for smaller changes"}}) {
    *out += "<figure class=\"" + std::string(role) + "\">" +
            Image(*figure, file.name + ", " + role + frame) + "<figcaption>" +
            EscapeHtml(std::string(caption) + frame) +
            "</figcaption></figure>\n";
  }
  *out += "</div>\n</div>\n";
}

void AddFile(const SnapshotFileResult& file, std::size_t index,
             std::string* out) {
  *out += "<section id=\"" + SnapshotPageAnchor(index) + "\" class=\"file " +
          StatusClass(file.status) + "\">\n<h2>" + Verdict(file.status) + " " +
          EscapeHtml(file.name) + "</h2>\n<p class=\"summary\">" +
          EscapeHtml(file.summary) + "</p>\n";
  if (file.status != SnapshotStatus::kMatch) {
    if (!file.table.empty()) {
      AddTable(file.table, out);
    } else if (!file.details.empty()) {
      *out += "<pre>";
      for (const std::string& line : file.details) {
        *out += EscapeHtml(line) + "\n";
      }
      *out += "</pre>\n";
    }
    // Lines beside the table (columns not compared, only in one file).
    if (!file.table.empty()) {
      for (const std::string& line : file.details) {
        if (line.rfind("not compared:", 0) == 0 ||
            line.rfind("only in ", 0) == 0) {
          *out += "<p class=\"summary\">" + EscapeHtml(line) + "</p>\n";
        }
      }
    }
    AddViewer(file, index, out);
    if (const SnapshotFigure* overlay = FindFigure(file, "overlay")) {
      *out += "<figure class=\"overlay\">" +
              Image(*overlay, file.name + ": golden and new paths") +
              "</figure>\n";
    }
  }
  *out += "</section>\n";
}

}  // namespace

std::string FormatSnapshotPage(const SnapshotCheckResult& result) {
  const int differ = result.count(SnapshotStatus::kDiffer);
  const int errors = result.count(SnapshotStatus::kError);
  const std::string verdict =
      errors + differ == 0
          ? "all " + std::to_string(result.files.size()) + " files match"
          : std::to_string(differ) + " of " +
                std::to_string(result.files.size()) + " files differ" +
                (errors > 0
                     ? ", " + std::to_string(errors) + " cannot be compared"
                     : "");
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta "
      "charset=\"utf-8\">\n<meta name=\"viewport\" "
      "content=\"width=device-width, initial-scale=1\">\n<title>Snapshot "
      "check: " +
      EscapeHtml(verdict) + "</title>\n<style>" + kPageFrameStyle + kStyle +
      "</style>\n</head>\n<body>\n<main>\n<h1>Snapshot check: " +
      EscapeHtml(verdict) + "</h1>\n<p class=\"lead\"><code>" +
      EscapeHtml(result.fresh) + "</code> against the golden <code>" +
      EscapeHtml(result.golden) + "</code></p>\n";
  const std::vector<std::size_t> order = ReviewOrder(result);
  out +=
      "<div class=\"table-wrap\"><table>\n<thead><tr><th>file</th>"
      "<th>verdict</th><th>summary</th></tr></thead>\n<tbody>\n";
  for (std::size_t index : order) {
    const SnapshotFileResult& file = result.files[index];
    out += "<tr><td class=\"cell\"><a href=\"#" + SnapshotPageAnchor(index) +
           "\">" + EscapeHtml(file.name) + "</a></td><td>" +
           Verdict(file.status) + "</td><td>" + EscapeHtml(file.summary) +
           "</td></tr>\n";
  }
  out += "</tbody></table></div>\n";
  for (const std::string& name : result.not_in_golden) {
    out += "<p class=\"summary\">Not in the golden, not compared: <code>" +
           EscapeHtml(name) + "</code></p>\n";
  }
  for (std::size_t index : order) AddFile(result.files[index], index, &out);
  out += "</main>\n</body>\n</html>\n";
  return out;
}

}  // namespace safetrack
