#include "src/sweep/sweep_records.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <unordered_map>

#include "src/base/files.h"
#include "src/base/hash.h"
#include "src/base/input_error.h"
#include "src/control/gpi/gpi_problem.h"

namespace safetrack {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kHashDigits = 16;

}  // namespace

std::string FormatRecordLine(const RunRecord& record) {
  Json json;
  json["run"] = record.run;
  json["case"] = record.case_name;
  json["seed"] = record.seed;
  if (record.timing_jobs > 0) json["timing_jobs"] = record.timing_jobs;
  json["metrics"] = Json::parse(FormatMetricsJson(record.metrics));
  const std::string text = json.dump();
  return HashText(Fnv1a64(text.data(), text.size())) + " " + text + "\n";
}

bool ParseRecordLine(std::string_view line, RunRecord* record) {
  if (line.size() < kHashDigits + 3 || line[kHashDigits] != ' ') return false;
  const std::string_view text = line.substr(kHashDigits + 1);
  if (line.substr(0, kHashDigits) !=
      HashText(Fnv1a64(text.data(), text.size()))) {
    return false;
  }
  try {
    const Json json = Json::parse(text);
    if (!json.is_object() || !json.at("run").is_number_unsigned() ||
        !json.at("case").is_string() || !json.at("seed").is_number_unsigned() ||
        !json.at("metrics").is_object()) {
      return false;
    }
    record->run = json.at("run").get<std::size_t>();
    record->case_name = json.at("case").get<std::string>();
    record->seed = json.at("seed").get<std::uint64_t>();
    record->timing_jobs = 0;
    if (json.contains("timing_jobs")) {
      const Json& jobs = json.at("timing_jobs");
      if (!jobs.is_number_unsigned() || jobs.get<std::uint64_t>() < 1 ||
          jobs.get<std::uint64_t>() > 1'000'000) {
        return false;
      }
      record->timing_jobs = jobs.get<int>();
    }
    if (!ParseMetricsJson(json.at("metrics").dump(), &record->metrics)) {
      return false;
    }
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return true;
}

RecordLog ReadRecordLog(const std::string& path, const SweepPlan& plan,
                        int shard_index, int shard_count) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return RecordLog();
  return ParseRecordLog(ReadFile(path, std::size_t{1} << 34), plan, shard_index,
                        shard_count);
}

RecordLog ParseRecordLog(std::string_view text, const SweepPlan& plan,
                         int shard_index, int shard_count) {
  RecordLog log;
  std::set<std::size_t> seen;
  // Each case's and seed's index, to find a record's run by what it is: a
  // sweep that grew by more seeds numbers its runs anew.
  std::unordered_map<std::string, std::size_t> case_index;
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    case_index.emplace(plan.cases[c].name, c);
  }
  std::unordered_map<std::uint64_t, std::size_t> seed_index;
  for (std::size_t i = 0; i < plan.seeds.size(); ++i) {
    seed_index.emplace(plan.seeds[i], i);
  }
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      log.clean = false;  // a half-written last line
      ++log.damaged;
      break;
    }
    RunRecord record;
    const bool parsed =
        ParseRecordLine(text.substr(begin, end - begin), &record);
    const auto c =
        parsed ? case_index.find(record.case_name) : case_index.end();
    const auto seed = parsed ? seed_index.find(record.seed) : seed_index.end();
    const std::size_t run = c != case_index.end() && seed != seed_index.end()
                                ? c->second * plan.seeds.size() + seed->second
                                : plan.run_count();
    if (!parsed) {
      ++log.damaged;
    } else if (run >= plan.run_count() ||
               run % shard_count != static_cast<std::size_t>(shard_index)) {
      ++log.mismatched;
    } else if (!seen.insert(run).second) {
      ++log.duplicates;
    } else {
      if (record.run != run) {
        ++log.renumbered;
        record.run = run;
      }
      log.records.push_back(std::move(record));
    }
    begin = end + 1;
  }
  if (log.damaged > 0 || log.mismatched > 0 || log.duplicates > 0 ||
      log.renumbered > 0) {
    log.clean = false;
  }
  return log;
}

RecordWriter::RecordWriter(const std::string& path,
                           std::chrono::milliseconds sync_interval)
    : path_(path),
      sync_interval_(sync_interval),
      last_sync_(std::chrono::steady_clock::now()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw InputError(path +
                     ": cannot open for appending: " + std::strerror(errno));
  }
}

RecordWriter::~RecordWriter() {
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
  }
}

void RecordWriter::Append(const RunRecord& record) {
  if (!WriteAll(fd_, FormatRecordLine(record))) {
    throw InputError(path_ + ": write failed: " + std::strerror(errno));
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sync_ >= sync_interval_) {
    ::fdatasync(fd_);
    last_sync_ = now;
  }
}

void RecordWriter::Close() {
  if (fd_ < 0) return;
  const bool synced = ::fdatasync(fd_) == 0 || errno == EINVAL;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!synced || !closed) {
    throw InputError(path_ + ": cannot write to disk: " + std::strerror(errno));
  }
}

}  // namespace safetrack
