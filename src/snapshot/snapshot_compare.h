// The numeric half of a snapshot check: a trajectory CSV compared column by
// column and a metrics JSON key by key against golden copies, under a
// SnapshotOptions tolerance policy, with what a reviewer needs to see (the
// first step where the runs diverge, the largest deviation per column and
// where, the metrics that moved). Also the golden-safe copies of both files,
// with timing data removed, that `snapshot update` writes.
//
// Anything that makes two files incomparable (unreadable text, different
// columns, unless allowed, or keys) throws InputError with one message
// naming the file.
#ifndef SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_COMPARE_H_
#define SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_COMPARE_H_

#include <string>
#include <vector>

#include "src/snapshot/snapshot_options.h"

namespace safetrack {

// A CSV as text cells: a header and rows of the same width. Cells are split
// at every comma (safetrack's CSVs quote nothing).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
// Throws InputError naming `source` and the line of a ragged row.
CsvTable ParseCsvTable(const std::string& text, const std::string& source);
std::string FormatCsvTable(const CsvTable& table);

struct ColumnDeviation {
  std::string column;
  bool ignored = false;
  Tolerance tolerance;
  // Largest |golden - new| over the rows where both cells are numbers, the
  // step where it occurs and both cells there (step -1 if none differ).
  double largest = 0.0;
  long long largest_step = -1;
  std::string golden_cell;
  std::string fresh_cell;
  // Rows outside the tolerance (or with different text cells) and the
  // first of them, -1 if none.
  int exceeding_rows = 0;
  long long first_exceeding_step = -1;
};

struct TrajectoryComparison {
  int golden_rows = 0;
  int fresh_rows = 0;
  // The columns both files have, in the golden's order.
  std::vector<ColumnDeviation> columns;
  // With options.allow_extra_columns, the columns only one file has (in
  // its order); not compared, and no reason for a mismatch.
  std::vector<std::string> only_in_golden;
  std::vector<std::string> only_in_fresh;
  // The first step where some compared column is out of tolerance (the
  // first extra row if only the lengths differ), and that column.
  long long first_diverging_step = -1;
  std::string first_diverging_column;
  bool matches() const;
};

// Columns are matched by name, in any order. Rows are named by their `step`
// cell when both tables have one, else by their index. Throws InputError
// if a column is only in one file (unless options.allow_extra_columns), a
// header names a column twice, or a column named in options.columns is in
// neither file.
TrajectoryComparison CompareTrajectoryCsv(const std::string& golden_text,
                                          const std::string& golden_source,
                                          const std::string& fresh_text,
                                          const std::string& fresh_source,
                                          const SnapshotOptions& options);

struct MetricChange {
  std::string key;
  std::string golden;  // the JSON values, as text
  std::string fresh;
  double difference = 0.0;  // |golden - new|, NaN unless both are numbers
  Tolerance tolerance;
  bool exceeds = false;
};

struct MetricsComparison {
  int compared_keys = 0;
  int ignored_keys = 0;
  std::vector<MetricChange> changes;  // every compared key whose value moved
  bool matches() const;
};

// Nested objects are compared by dotted key. Throws InputError if either
// text is not a JSON object or the key sets differ (ignored keys aside).
MetricsComparison CompareMetricsJson(const std::string& golden_text,
                                     const std::string& golden_source,
                                     const std::string& fresh_text,
                                     const std::string& fresh_source,
                                     const SnapshotOptions& options);

// The text with timing data removed: timing columns' cells emptied (the
// rest of the CSV byte for byte) and timing metrics set to null (the JSON
// written as safetrack writes it).
std::string StripTimingFromCsv(const std::string& text,
                               const std::string& source);
std::string StripTimingFromMetricsJson(const std::string& text,
                                       const std::string& source);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_COMPARE_H_
