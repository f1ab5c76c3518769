// How a snapshot check is told: the terminal report a reviewer reads (one
// line per compared file, the details of every mismatch, where the diff
// figures are) and a JUnit XML report, one test case per compared file, so
// CI systems show the result natively.
#ifndef SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPORT_H_
#define SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPORT_H_

#include <string>

#include "src/snapshot/snapshot_check.h"

namespace safetrack {

// With `verbose`, details of matching files are printed too.
std::string FormatSnapshotReport(const SnapshotCheckResult& result,
                                 bool verbose);

// A <testsuites> document with one <testsuite> named `suite_name`; a
// differing file is a <failure>, a file that cannot be compared an <error>.
std::string FormatJunitXml(const SnapshotCheckResult& result,
                           const std::string& suite_name);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPORT_H_
