// How a snapshot check is told: the terminal report a reviewer reads (one
// line per compared file, the details of every mismatch, where the diff
// figures are) and a JUnit XML report, one test case per compared file, so
// CI systems show the result natively.
#ifndef SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPORT_H_
#define SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPORT_H_

#include <string>
#include <string_view>

#include "src/snapshot/snapshot_check.h"

namespace safetrack {

// "match", "DIFFERS" or "ERROR", as the report prints a file's verdict.
std::string_view SnapshotStatusWord(SnapshotStatus status);

// With `verbose`, details of matching files are printed too.
std::string FormatSnapshotReport(const SnapshotCheckResult& result,
                                 bool verbose);

// A <testsuites> document with one <testsuite> named `suite_name`; a
// differing file is a <failure>, a file that cannot be compared an <error>.
// With a `review_page` (the path of `--html`'s page), each of them links
// its section there, in its message body and as an attachment
// ([[ATTACHMENT|path]] in <system-out>, as Jenkins and GitLab read it).
std::string FormatJunitXml(const SnapshotCheckResult& result,
                           const std::string& suite_name,
                           const std::string& review_page = "");

// The id of file `index` (of result.files) on the review page.
std::string SnapshotPageAnchor(std::size_t index);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPORT_H_
