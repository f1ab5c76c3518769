// report.md and report.html from a ReportDocument. The two share their
// structure (scenario table, metrics table, animations, figures) so a reader
// of either sees the same report; they differ in how images are reached:
// relative links in Markdown, data: URIs in HTML.
#include "render/report/report_document.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>

#include "src/base/markup_escape.h"
#include "src/sim/metrics.h"

namespace safetrack {
namespace {

constexpr char kBase64Alphabet[] =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
// Shown where a run has no value of a row the other runs have.
constexpr char kMissing[] = "—";

// The rows of a side-by-side table: every name in order of first appearance
// over the runs, and each run's value of it (null when the run lacks it).
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<const ReportValue*>> cells;  // [row][run]
};

// Which table of the runs to draw, and how.
struct TableSpec {
  std::vector<ReportValue> ReportRun::*values;
  const char* first_header;
  bool with_units;   // a unit column after the names (metrics)
  bool right_align;  // run columns right-aligned (numbers)
};
constexpr TableSpec kParameterTable{&ReportRun::parameters, "parameter", false,
                                    false};
constexpr TableSpec kMetricTable{&ReportRun::metrics, "metric", true, true};

Table SideBySide(const std::vector<ReportRun>& runs,
                 std::vector<ReportValue> ReportRun::*values) {
  Table table;
  std::map<std::string, std::size_t> row_of;
  for (std::size_t run = 0; run < runs.size(); ++run) {
    for (const ReportValue& value : runs[run].*values) {
      auto [it, added] = row_of.emplace(value.name, table.names.size());
      if (added) {
        table.names.push_back(value.name);
        table.cells.emplace_back(runs.size(), nullptr);
      }
      // A repeated name within one run keeps its first value.
      if (table.cells[it->second][run] == nullptr) {
        table.cells[it->second][run] = &value;
      }
    }
  }
  return table;
}

// Whether the runs compared differ in a scenario row: some run lacks it or
// has another value. Only parameter rows are marked (metrics always
// differ).
bool RowChanged(const Table& table, std::size_t row, const TableSpec& spec) {
  if (spec.with_units || table.cells[row].size() < 2) return false;
  const ReportValue* first = table.cells[row][0];
  for (const ReportValue* cell : table.cells[row]) {
    if (cell == nullptr || first == nullptr || cell->value != first->value) {
      return true;
    }
  }
  return false;
}

std::string Intro(const ReportDocument& document, bool html) {
  auto escape = html ? EscapeHtml : EscapeMarkdown;
  const auto strong = [html](const std::string& text) {
    return html ? "<strong>" + text + "</strong>" : "**" + text + "**";
  };
  if (!document.intro.empty()) return escape(document.intro);
  if (document.runs.size() == 1) {
    return "The run in folder " + strong(escape(document.runs[0].folder)) +
           ": its scenario, metrics, animation and figures.";
  }
  std::string text =
      "A comparison of " + std::to_string(document.runs.size()) + " runs: ";
  for (std::size_t i = 0; i < document.runs.size(); ++i) {
    if (i > 0) text += i + 1 == document.runs.size() ? " and " : ", ";
    text += strong(escape(document.runs[i].label));
  }
  return text + ".";
}

// ---- Markdown ----

// A row name (a scenario or metrics key) as a code span in a table cell:
// literal text, where only the '|' that would end the cell needs escaping
// (GitHub's tables unescape it inside code too). Names with a backtick fall
// back to escaped text.
std::string MarkdownName(const std::string& name) {
  if (name.empty() || name.find('`') != std::string::npos) {
    return EscapeMarkdown(name);
  }
  std::string out = "`";
  for (const char c : name) {
    if (c == '|') out += '\\';
    out += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  }
  return out + "`";
}

void MarkdownTable(const ReportDocument& document, const TableSpec& spec,
                   std::string* out) {
  const Table table = SideBySide(document.runs, spec.values);
  *out += std::string("| ") + spec.first_header + " |";
  std::string rule = "|---|";
  if (spec.with_units) {
    *out += " unit |";
    rule += "---|";
  }
  for (const ReportRun& run : document.runs) {
    *out += " " + EscapeMarkdown(run.label) + " |";
    rule += spec.right_align ? "---:|" : "---|";
  }
  *out += "\n" + rule + "\n";
  for (std::size_t row = 0; row < table.names.size(); ++row) {
    // A row in which the runs differ is marked, so a reader sees at once
    // what was changed between them.
    const bool changed = RowChanged(table, row, spec);
    *out += "| " + std::string(changed ? "**" : "") +
            MarkdownName(table.names[row]) + (changed ? "** ≠" : "") + " |";
    if (spec.with_units) {
      *out += " " + EscapeMarkdown(MetricUnit(table.names[row])) + " |";
    }
    for (const ReportValue* cell : table.cells[row]) {
      *out += " " + (cell ? EscapeMarkdown(cell->value) : kMissing) + " |";
    }
    *out += "\n";
  }
}

void MarkdownOwnTable(const ReportTable& table, std::string* out) {
  *out += "\n## " + EscapeMarkdown(table.title) + "\n\n";
  if (!table.caption.empty()) *out += EscapeMarkdown(table.caption) + "\n\n";
  std::string rule = "|";
  *out += "|";
  for (std::size_t k = 0; k < table.header.size(); ++k) {
    *out += " " + EscapeMarkdown(table.header[k]) + " |";
    rule += table.numeric[k] ? "---:|" : "---|";
  }
  *out += "\n" + rule + "\n";
  for (const std::vector<ReportCell>& row : table.rows) {
    *out += "|";
    for (const ReportCell& cell : row) {
      const std::string text = EscapeMarkdown(cell.text);
      *out += " " +
              (cell.link.empty()
                   ? text
                   : "[" + text + "](" + EncodeUrlPath(cell.link) + ")") +
              " |";
    }
    *out += "\n";
  }
}

// ---- HTML ----

}  // namespace

const char kPageFrameStyle[] = R"css(
:root { color-scheme: light; }
body { margin: 0; background: #eef0f3; color: #1f2530;
  font: 16px/1.55 system-ui, -apple-system, "Segoe UI", Roboto,
    "DejaVu Sans", sans-serif; }
main { box-sizing: border-box; max-width: 960px; margin: 0 auto;
  padding: 28px 32px 40px; background: #fff;
  box-shadow: 0 0 0 1px #dde1e6; })css";

namespace {

constexpr char kStyle[] = R"css(
h1 { font-size: 1.75em; line-height: 1.25; margin: 0 0 .35em; }
h2 { font-size: 1.3em; margin: 1.8em 0 .6em; padding-bottom: .25em;
  border-bottom: 1px solid #dde1e6; }
h3 { font-size: 1.05em; margin: 0 0 .5em; }
p.lead { margin: 0 0 .5em; color: #3c4453; }
nav { font-size: .92em; color: #5b6472; }
nav a { margin-right: 1em; }
a { color: #0b5cad; }
.table-wrap { overflow-x: auto; }
.side-by-side { display: flex; flex-wrap: wrap; gap: 0 40px;
  align-items: flex-start; }
.side-by-side section { flex: 1 1 380px; }
table { border-collapse: collapse; font-size: .88em; line-height: 1.4; }
th, td { padding: .22em .75em; border-bottom: 1px solid #e6e9ed;
  text-align: left; vertical-align: top; }
thead th { background: #f3f5f7; border-bottom: 2px solid #c9ced6; }
td.key { font-family: "DejaVu Sans Mono", ui-monospace, monospace;
  font-size: .92em; white-space: nowrap; }
td.unit { color: #5b6472; white-space: nowrap; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums;
  white-space: nowrap; }
td.missing { color: #9aa1ab; text-align: center; }
tr.changed td { background: #fff6d6; }
tr.changed td.key { font-weight: 600; }
figure { margin: 0 0 2.2em; }
figure img { display: block; width: 100%; height: auto;
  border: 1px solid #e6e9ed; }
figcaption { margin-top: .55em; font-size: .94em; color: #3c4453; }
figcaption .files { white-space: nowrap; color: #5b6472; }
.animations { display: flex; flex-wrap: wrap; gap: 20px; }
.animations figure { flex: 1 1 300px; max-width: 480px; margin: 0; }
footer { margin-top: 2.5em; font-size: .85em; color: #7a828e; }
)css";

void HtmlTable(const ReportDocument& document, const TableSpec& spec,
               std::string* out) {
  const Table table = SideBySide(document.runs, spec.values);
  *out += std::string("<div class=\"table-wrap\"><table>\n<thead><tr><th>") +
          spec.first_header + "</th>";
  if (spec.with_units) *out += "<th>unit</th>";
  for (const ReportRun& run : document.runs) {
    *out += std::string(spec.right_align ? "<th class=\"num\">" : "<th>") +
            EscapeHtml(run.label) + "</th>";
  }
  *out += "</tr></thead>\n<tbody>\n";
  for (std::size_t row = 0; row < table.names.size(); ++row) {
    const bool changed = RowChanged(table, row, spec);
    *out += std::string(changed ? "<tr class=\"changed\" title=\"the runs "
                                  "differ here\">"
                                : "<tr>") +
            "<td class=\"key\">" + EscapeHtml(table.names[row]) +
            (changed ? " ≠" : "") + "</td>";
    if (spec.with_units) {
      *out += "<td class=\"unit\">" + EscapeHtml(MetricUnit(table.names[row])) +
              "</td>";
    }
    for (const ReportValue* cell : table.cells[row]) {
      if (cell == nullptr) {
        *out += std::string("<td class=\"missing\">") + kMissing + "</td>";
      } else {
        *out += std::string("<td") + (cell->numeric ? " class=\"num\"" : "") +
                ">" + EscapeHtml(cell->value) + "</td>";
      }
    }
    *out += "</tr>\n";
  }
  *out += "</tbody></table></div>\n";
}

void HtmlOwnTable(const ReportTable& table, std::string* out) {
  *out += "<h2 id=\"" + EscapeHtml(table.id) + "\">" + EscapeHtml(table.title) +
          "</h2>\n";
  if (!table.caption.empty()) {
    *out += "<p>" + EscapeHtml(table.caption) + "</p>\n";
  }
  *out += "<div class=\"table-wrap\"><table>\n<thead><tr>";
  for (std::size_t k = 0; k < table.header.size(); ++k) {
    *out += std::string(table.numeric[k] ? "<th class=\"num\">" : "<th>") +
            EscapeHtml(table.header[k]) + "</th>";
  }
  *out += "</tr></thead>\n<tbody>\n";
  for (const std::vector<ReportCell>& row : table.rows) {
    *out += "<tr>";
    for (std::size_t k = 0; k < row.size(); ++k) {
      const bool numeric = k < table.numeric.size() && table.numeric[k];
      const std::string text = EscapeHtml(row[k].text);
      *out += std::string(numeric ? "<td class=\"num\">" : "<td>") +
              (row[k].link.empty()
                   ? text
                   : "<a href=\"" + EscapeHtml(EncodeUrlPath(row[k].link)) +
                         "\">" + text + "</a>") +
              "</td>";
    }
    *out += "</tr>\n";
  }
  *out += "</tbody></table></div>\n";
}

bool HasAnimations(const ReportDocument& document) {
  for (const ReportRun& run : document.runs) {
    if (!run.animation_path.empty()) return true;
  }
  return false;
}

}  // namespace

std::string FormatReportMarkdown(const ReportDocument& document) {
  std::string out =
      "# " + EscapeMarkdown(document.title) + "\n\n" + Intro(document, false);
  if (!document.runs.empty()) {
    out += "\n\n## " + EscapeMarkdown(document.parameters_title) + "\n\n";
    MarkdownTable(document, kParameterTable, &out);
    out += "\n## Metrics\n\n";
    MarkdownTable(document, kMetricTable, &out);
  } else {
    out += "\n";
  }
  for (const ReportTable& table : document.tables) {
    MarkdownOwnTable(table, &out);
  }
  if (HasAnimations(document)) {
    out += "\n## Animation\n";
    for (const ReportRun& run : document.runs) {
      if (run.animation_path.empty()) continue;
      const std::string label = EscapeMarkdown(run.label);
      out += "\n";
      if (document.runs.size() > 1) out += "**" + label + "**\n\n";
      out += "![Animation of " + label + "](" +
             EncodeUrlPath(run.animation_path) + ")\n";
    }
  }
  if (!document.figures.empty()) out += "\n## Figures\n";
  for (const ReportFigure& figure : document.figures) {
    const std::string stem = "figures/" + EncodeUrlPath(figure.name);
    const std::string title = EscapeMarkdown(figure.title);
    out += "\n### " + title + "\n\n![" + title + "](" + stem + ".png)\n\n" +
           EscapeMarkdown(figure.caption);
    if (figure.vector) {
      out += " ([SVG](" + stem + ".svg), [PDF](" + stem + ".pdf))";
    }
    out += "\n";
  }
  for (const std::string& note : document.notes) {
    out += "\n> " + EscapeMarkdown(note) + "\n";
  }
  out += "\n---\n\nWritten by `safetrack report`.\n";
  return out;
}

std::string FormatReportHtml(const ReportDocument& document) {
  const std::string title = EscapeHtml(document.title);
  // The policy makes the page refuse any script or outside resource even if
  // escaping were ever bypassed; images may only be data: URIs.
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src "
      "'none'; img-src data:; style-src 'unsafe-inline'\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, "
      "initial-scale=1\">\n<title>" +
      title + "</title>\n<style>" + kPageFrameStyle + kStyle +
      "</style>\n</head>\n<body>\n<main>\n";
  out += "<h1>" + title + "</h1>\n<p class=\"lead\">" + Intro(document, true) +
         "</p>\n<nav>";
  if (!document.runs.empty()) {
    out += "<a href=\"#scenario\">" + EscapeHtml(document.parameters_title) +
           "</a><a href=\"#metrics\">Metrics</a>";
  }
  for (const ReportTable& table : document.tables) {
    out += "<a href=\"#" + EscapeHtml(table.id) + "\">" +
           EscapeHtml(table.title) + "</a>";
  }
  if (HasAnimations(document)) out += "<a href=\"#animation\">Animation</a>";
  if (!document.figures.empty()) out += "<a href=\"#figures\">Figures</a>";
  out += "</nav>\n";
  if (!document.runs.empty()) {
    // One run's scenario and metrics fit side by side; a comparison's
    // tables are as wide as the runs are many, so they stack.
    out += std::string("<div class=\"") +
           (document.runs.size() == 1 ? "tables side-by-side" : "tables") +
           "\">\n<section>\n<h2 id=\"scenario\">" +
           EscapeHtml(document.parameters_title) + "</h2>\n";
    HtmlTable(document, kParameterTable, &out);
    out += "</section>\n<section>\n<h2 id=\"metrics\">Metrics</h2>\n";
    HtmlTable(document, kMetricTable, &out);
    out += "</section>\n</div>\n";
  }
  for (const ReportTable& table : document.tables) HtmlOwnTable(table, &out);
  if (HasAnimations(document)) {
    out += "<h2 id=\"animation\">Animation</h2>\n<div class=\"animations\">\n";
    for (const ReportRun& run : document.runs) {
      if (run.animation_path.empty()) continue;
      const std::string label = EscapeHtml(run.label);
      out += "<figure><img alt=\"Animation of " + label +
             "\" src=\"data:image/gif;base64," +
             EncodeBase64(run.animation_gif) + "\"><figcaption><strong>" +
             label + "</strong> <span class=\"files\">(<a href=\"" +
             EscapeHtml(EncodeUrlPath(run.animation_path)) +
             "\">animation.gif</a>)</span></figcaption></figure>\n";
    }
    out += "</div>\n";
  }
  if (!document.figures.empty()) out += "<h2 id=\"figures\">Figures</h2>\n";
  for (const ReportFigure& figure : document.figures) {
    const std::string name = EscapeHtml(figure.name);
    const std::string stem =
        "figures/" + EscapeHtml(EncodeUrlPath(figure.name));
    const std::string figure_title = EscapeHtml(figure.title);
    out += "<figure id=\"fig-" + name + "\">\n<h3>" + figure_title +
           "</h3>\n<img alt=\"" + figure_title +
           "\" src=\"data:image/png;base64," + EncodeBase64(figure.png) +
           "\">\n<figcaption>" + EscapeHtml(figure.caption);
    if (figure.vector) {
      out += " <span class=\"files\">(<a href=\"" + stem +
             ".svg\">SVG</a>, <a href=\"" + stem + ".pdf\">PDF</a>)</span>";
    }
    out += "</figcaption>\n</figure>\n";
  }
  for (const std::string& note : document.notes) {
    out += "<p class=\"note\">" + EscapeHtml(note) + "</p>\n";
  }
  out +=
      "<footer>Written by <code>safetrack report</code>.</footer>\n"
      "</main>\n</body>\n</html>\n";
  return out;
}

std::string EscapeHtml(const std::string& text) { return EscapeXml(text); }

std::string EncodeUrlPath(const std::string& path) {
  std::string out;
  for (const char c : path) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if ((byte >= 'A' && byte <= 'Z') || (byte >= 'a' && byte <= 'z') ||
        (byte >= '0' && byte <= '9') || std::strchr("-._~/", c) != nullptr) {
      if (byte != 0) {
        out += c;
        continue;
      }
    }
    char escape[4];
    std::snprintf(escape, sizeof escape, "%%%02X", byte);
    out += escape;
  }
  return out;
}

std::string EncodeBase64(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t group = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      const std::uint32_t byte =
          j < n ? static_cast<unsigned char>(bytes[i + j]) : 0;
      group = (group << 8) | byte;
    }
    for (std::size_t j = 0; j < 4; ++j) {
      out += j <= n ? kBase64Alphabet[(group >> (18 - 6 * j)) & 63] : '=';
    }
  }
  return out;
}

bool DecodeBase64(const std::string& text, std::string* bytes) {
  bytes->clear();
  if (text.size() % 4 != 0) return false;
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t group = 0;
    int padding = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      const char c = text[i + j];
      const bool last_group = i + 4 == text.size();
      std::uint32_t digit = 0;
      if (c == '=' && last_group && j >= 2 && (j == 3 || text[i + 3] == '=')) {
        ++padding;
      } else if (padding > 0 || c == '\0') {
        return false;
      } else {
        const char* found = std::strchr(kBase64Alphabet, c);
        if (found == nullptr) return false;
        digit = static_cast<std::uint32_t>(found - kBase64Alphabet);
      }
      group = (group << 6) | digit;
    }
    // Canonical: the bits the padding drops must be zero.
    if ((padding == 1 && (group & 0xff) != 0) ||
        (padding == 2 && (group & 0xffff) != 0)) {
      return false;
    }
    for (int j = 0; j < 3 - padding; ++j) {
      *bytes += static_cast<char>((group >> (16 - 8 * j)) & 0xff);
    }
  }
  return true;
}

}  // namespace safetrack
