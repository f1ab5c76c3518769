// The review page of a snapshot check (`snapshot check --html DIR`): one
// self-contained HTML file (images as data: URIs, inline CSS, no script,
// no outside resource) that a CI job keeps as an artifact. Failing files
// come first: per file its verdict and summary, the table of its largest
// differences, and for images and GIFs the golden, new and diff images of
// the worst frame behind a toggle (golden | new | diff | side by side), for
// trajectories the overlay of both paths. Every piece of text from the
// files is escaped.
#ifndef SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_PAGE_H_
#define SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_PAGE_H_

#include <string>

#include "src/snapshot/snapshot_check.h"

namespace safetrack {

// `result` made with keep_figures (else the page has no images).
std::string FormatSnapshotPage(const SnapshotCheckResult& result);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_PAGE_H_
