#include "src/snapshot/snapshot_report.h"

#include <cstdio>

#include "src/base/markup_escape.h"

namespace safetrack {
namespace {

std::string Seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  return text;
}

}  // namespace

std::string FormatSnapshotReport(const SnapshotCheckResult& result,
                                 bool verbose) {
  std::string out = "safetrack snapshot check: " + result.fresh +
                    " against golden " + result.golden + "\n";
  std::size_t width = 0;
  for (const SnapshotFileResult& file : result.files) {
    width = std::max(width, file.name.size());
  }
  for (const SnapshotFileResult& file : result.files) {
    std::string name = file.name;
    name.resize(width, ' ');
    out += "  " + name + "  " + std::string(SnapshotStatusWord(file.status));
    out.append(8 - SnapshotStatusWord(file.status).size(), ' ');
    out += file.summary + "\n";
    if (file.status == SnapshotStatus::kDiffer || verbose) {
      for (const std::string& line : file.details)
        out += "      " + line + "\n";
    }
  }
  for (const std::string& name : result.not_in_golden) {
    out += "  (not in the golden, not compared: " + name + ")\n";
  }
  const int differ = result.count(SnapshotStatus::kDiffer);
  const int errors = result.count(SnapshotStatus::kError);
  const int total = static_cast<int>(result.files.size());
  if (differ == 0 && errors == 0) {
    out += "result: all " + std::to_string(total) + " files match\n";
  } else {
    out += "result: " + std::to_string(differ) + " of " +
           std::to_string(total) + " files differ";
    if (errors > 0) {
      out += ", " + std::to_string(errors) + " cannot be compared";
    }
    out += "\n";
  }
  if (!result.diff_folder.empty()) {
    out += "diff figures: " + result.diff_folder + "/\n";
  }
  if (!result.removed_diff_folder.empty()) {
    out += "removed the stale diff figures of an earlier mismatch from " +
           result.removed_diff_folder + "/\n";
  }
  return out;
}

std::string_view SnapshotStatusWord(SnapshotStatus status) {
  switch (status) {
    case SnapshotStatus::kMatch:
      return "match";
    case SnapshotStatus::kDiffer:
      return "DIFFERS";
    case SnapshotStatus::kError:
      return "ERROR";
  }
  return "?";
}

std::string SnapshotPageAnchor(std::size_t index) {
  return "file-" + std::to_string(index + 1);
}

std::string FormatJunitXml(const SnapshotCheckResult& result,
                           const std::string& suite_name,
                           const std::string& review_page) {
  double seconds = 0.0;
  for (const SnapshotFileResult& file : result.files) seconds += file.seconds;
  const std::string counts =
      " tests=\"" + std::to_string(result.files.size()) + "\" failures=\"" +
      std::to_string(result.count(SnapshotStatus::kDiffer)) + "\" errors=\"" +
      std::to_string(result.count(SnapshotStatus::kError)) + "\"";
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"safetrack snapshot\"" + counts + " time=\"" +
         Seconds(seconds) + "\">\n";
  out += "  <testsuite name=\"" + EscapeXml(suite_name) + "\"" + counts +
         " skipped=\"0\" time=\"" + Seconds(seconds) + "\">\n";
  for (std::size_t index = 0; index < result.files.size(); ++index) {
    const SnapshotFileResult& file = result.files[index];
    out += "    <testcase classname=\"snapshot." +
           std::string(ToString(file.kind)) + "\" name=\"" +
           EscapeXml(file.name) + "\" time=\"" + Seconds(file.seconds) + "\"";
    if (file.status == SnapshotStatus::kMatch) {
      out += "/>\n";
      continue;
    }
    const char* element =
        file.status == SnapshotStatus::kDiffer ? "failure" : "error";
    std::string body = file.summary + "\n";
    for (const std::string& line : file.details) body += line + "\n";
    for (const std::string& path : file.written) body += "diff: " + path + "\n";
    if (!review_page.empty()) {
      body += "review page: " + review_page + "#" + SnapshotPageAnchor(index) +
              "\n";
    }
    out += ">\n      <" + std::string(element) + " message=\"" +
           EscapeXml(file.summary) + "\" type=\"snapshot\">" + EscapeXml(body) +
           "</" + element + ">\n";
    if (!review_page.empty()) {
      out += "      <system-out>" +
             EscapeXml("[[ATTACHMENT|" + review_page + "]]") +
             "</system-out>\n";
    }
    out += "    </testcase>\n";
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace safetrack
