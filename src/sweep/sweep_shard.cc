#include "src/sweep/sweep_shard.h"

#include <stdexcept>

#include "src/base/input_error.h"

namespace safetrack {

std::vector<std::size_t> ShardRuns(std::size_t run_count, int index,
                                   int count) {
  std::vector<std::size_t> runs;
  for (std::size_t run = index; run < run_count; run += count) {
    runs.push_back(run);
  }
  return runs;
}

void ParseShard(const std::string& text, int* index, int* count) {
  const std::size_t slash = text.find('/');
  long long i = -1;
  long long n = -1;
  std::size_t used_i = 0;
  std::size_t used_n = 0;
  try {
    if (slash != std::string::npos && slash > 0) {
      i = std::stoll(text.substr(0, slash), &used_i);
      n = std::stoll(text.substr(slash + 1), &used_n);
    }
  } catch (const std::exception&) {
    i = -1;
  }
  if (slash == std::string::npos || used_i != slash ||
      used_n != text.size() - slash - 1 || n < 1 || n > 1'000'000 || i < 0 ||
      i >= n) {
    throw InputError("--shard: expected I/N with 0 <= I < N, found '" + text +
                     "'");
  }
  *index = static_cast<int>(i);
  *count = static_cast<int>(n);
}

bool SlurmArrayShard(const char* id, const char* count, const char* min,
                     const char* step, int* index, int* shard_count) {
  if (id == nullptr || *id == '\0') return false;
  auto number = [](const char* name, const char* text, long long fallback) {
    if (text == nullptr || *text == '\0') return fallback;
    std::size_t used = 0;
    long long value = -1;
    try {
      value = std::stoll(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || text[used] != '\0' || value < 0) {
      throw InputError(std::string(name) +
                       ": expected an integer >= 0, found '" + text + "'");
    }
    return value;
  };
  const long long task = number("SLURM_ARRAY_TASK_ID", id, 0);
  const long long tasks = number("SLURM_ARRAY_TASK_COUNT", count, -1);
  const long long first = number("SLURM_ARRAY_TASK_MIN", min, 0);
  const long long stride = number("SLURM_ARRAY_TASK_STEP", step, 1);
  if (tasks < 1) {
    throw InputError(
        "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not: pass "
        "--shard I/N");
  }
  if (stride < 1 || task < first || (task - first) % stride != 0 ||
      (task - first) / stride >= tasks) {
    throw InputError("the Slurm array task " + std::to_string(task) +
                     " is not one of " + std::to_string(tasks) +
                     " evenly spaced tasks from " + std::to_string(first) +
                     ": submit a contiguous array (--array=0-" +
                     std::to_string(tasks - 1) + ") or pass --shard I/N");
  }
  *index = static_cast<int>((task - first) / stride);
  *shard_count = static_cast<int>(tasks);
  return true;
}

}  // namespace safetrack
