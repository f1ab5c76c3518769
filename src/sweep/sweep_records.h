// The durable record of a sweep's finished runs: records.log in the output
// folder, one line per run appended as soon as the run ends,
//
//   <FNV-1a 64 of the JSON, 16 hex digits> {"run":7,"case":"1","seed":8,
//                                           "timing_jobs":2,
//                                           "metrics":{...metrics.json...}}
//
// (timing_jobs only when the run measured time),
// so a sweep killed at any moment loses at most the runs in progress. On
// reading, a record is the run of its case and seed in the plan (its run
// number is corrected when the plan has grown); a line whose checksum or
// JSON fails, or whose case or seed is not in the plan or the shard (a
// half-written last line, a damaged disk block, a record of another shard) is
// not trusted: its run is run again, and the file is rewritten without it
// before anything is appended. A lock file keeps two processes from writing one
// folder at once.
#ifndef SAFETRACK_SRC_SWEEP_SWEEP_RECORDS_H_
#define SAFETRACK_SRC_SWEEP_SWEEP_RECORDS_H_

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "src/sim/metrics.h"
#include "src/sweep/sweep_plan.h"

namespace safetrack {

struct RunRecord {
  std::size_t run = 0;
  std::string case_name;
  std::uint64_t seed = 0;
  Metrics metrics;  // the run's metrics.json
  // How many runs were measuring their times at once when this one ran (the
  // sweep's worker threads); 0 when the run measured no time or its record
  // is older than the field.
  int timing_jobs = 0;
};

// The line for a record, with its checksum and the final newline.
std::string FormatRecordLine(const RunRecord& record);
// Parses a line without its newline; false if it is damaged.
bool ParseRecordLine(std::string_view line, RunRecord* record);

struct RecordLog {
  std::vector<RunRecord> records;  // valid and first of their run, file order
  int damaged = 0;     // lines that failed the checksum or did not parse
  int mismatched = 0;  // valid lines that do not fit the plan or shard
  int duplicates = 0;  // later records of a run already recorded
  // Records whose run number is not their case and seed's in the plan (a
  // sweep grown by more seeds): given the plan's number.
  int renumbered = 0;
  bool clean = true;  // nothing of the above and a final newline
};

// Reads `path` (an absent file is an empty log) against the plan and the
// runs of shard `index` of `count`.
RecordLog ReadRecordLog(const std::string& path, const SweepPlan& plan,
                        int shard_index, int shard_count);
// The same of a log's text.
RecordLog ParseRecordLog(std::string_view text, const SweepPlan& plan,
                         int shard_index, int shard_count);

// Appends records to a log. Each line is written with one write(2) as soon as
// Append is called, so it survives the process being killed; the file is
// flushed to disk (fdatasync) at most every `sync_interval` and on Close.
class RecordWriter {
 public:
  explicit RecordWriter(const std::string& path,
                        std::chrono::milliseconds sync_interval =
                            std::chrono::milliseconds(1000));
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  void Append(const RunRecord& record);
  void Close();

 private:
  std::string path_;
  int fd_ = -1;
  std::chrono::milliseconds sync_interval_;
  std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_RECORDS_H_
