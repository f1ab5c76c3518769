// libFuzzer target for records.log, as `safetrack sweep` (resuming),
// `merge` and `report` of a sweep folder read it: ParseRecordLog against a
// small plan (2 cases x 3 seeds) as a whole sweep and as shard 1/2. A line's
// checksum is easy to recompute, so when the first byte is odd every line
// gets its right checksum, and the JSON behind it is what is fuzzed. Bad
// lines may only be counted and dropped: any exception, crash, leak,
// undefined behaviour or hang is a finding, and so is a record kept that
// is not a run of the plan's shard (its case and seed), a run kept twice,
// or a kept record that does not format back to a line that reads the
// same.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>

#include "src/base/hash.h"
#include "src/sweep/sweep_plan.h"
#include "src/sweep/sweep_records.h"

namespace {

safetrack::SweepPlan SmallPlan() {
  safetrack::SweepPlan plan;
  plan.name = "fuzz";
  plan.seeds = {1, 2, 7};
  plan.metrics = {"collisions"};
  plan.cases = {{"a", NAN, "", {}}, {"b", NAN, "", {}}};
  return plan;
}

void Check(const safetrack::RecordLog& log, const safetrack::SweepPlan& plan,
           int shard_index, int shard_count) {
  std::set<std::size_t> runs;
  for (const safetrack::RunRecord& record : log.records) {
    if (record.run >= plan.run_count() ||
        record.run % shard_count != static_cast<std::size_t>(shard_index) ||
        record.case_name != plan.cases[plan.case_of(record.run)].name ||
        record.seed != plan.seed_of(record.run) ||
        !runs.insert(record.run).second) {
      std::abort();
    }
    const std::string line = safetrack::FormatRecordLine(record);
    safetrack::RunRecord back;
    if (!safetrack::ParseRecordLine(
            std::string_view(line).substr(0, line.size() - 1), &back) ||
        safetrack::FormatRecordLine(back) != line) {
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  if (size == 0) return 0;
  const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::string text = input;
  if (data[0] & 1) {
    text.clear();
    std::size_t begin = 0;
    while (begin <= input.size()) {
      std::size_t end = input.find('\n', begin);
      const bool last = end == std::string::npos;
      if (last) end = input.size();
      const std::string line = input.substr(begin, end - begin);
      text +=
          safetrack::HashText(safetrack::Fnv1a64(line.data(), line.size())) +
          " " + line + (last ? "" : "\n");
      begin = end + 1;
    }
  }
  static const safetrack::SweepPlan plan = SmallPlan();
  Check(safetrack::ParseRecordLog(text, plan, 0, 1), plan, 0, 1);
  Check(safetrack::ParseRecordLog(text, plan, 1, 2), plan, 1, 2);
  return 0;
}
