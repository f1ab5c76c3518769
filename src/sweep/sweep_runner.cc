#include "src/sweep/sweep_runner.h"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "src/base/files.h"
#include "src/base/folder_lock.h"
#include "src/base/input_error.h"
#include "src/scenario/controllers.h"
#include "src/scenario/gpi_job.h"
#include "src/sim/metrics.h"
#include "src/sim/simulator.h"
#include "src/sweep/sweep_report.h"
#include "src/sweep/sweep_shard.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Each case's reference, controller and simulation settings, built once.
class PreparedCases {
 public:
  PreparedCases(const ExpandedSweep& sweep, std::ostream* log,
                bool gpi_file_cache)
      : sweep_(sweep),
        cases_(sweep.scenarios.size()),
        kept_names_(KeptRunNames(sweep.plan)),
        gpi_solutions_(log, gpi_file_cache) {}

  void Need(std::size_t c) {
    Case& entry = cases_[c];
    if (entry.controller != nullptr) return;
    const Scenario& scenario = sweep_.scenarios[c];
    entry.reference = MakeReference(scenario.reference, scenario.dt_seconds);
    // The controller a run of the case would use; one GPI solve per
    // distinct problem, whatever the cases and seeds.
    entry.controller = MakeController(scenario, &gpi_solutions_);
    entry.simulation = MakeSimulationOptions(scenario);
    entry.simulation.measure_time = sweep_.plan.measure_time;
  }

  // One closed-loop run, as RunScenario makes it but with the shared
  // controller; writes the run's folder under `keep_folder` if not empty.
  RunRecord Run(std::size_t run, const std::string& keep_folder) const {
    const SweepPlan& plan = sweep_.plan;
    const std::size_t c = plan.case_of(run);
    const Case& entry = cases_[c];
    const Scenario& scenario = sweep_.scenarios[c];
    SimulationOptions options = entry.simulation;
    options.seed = plan.seed_of(run);
    const TrajectoryRecord trajectory =
        Simulate(options, *entry.reference, *entry.controller);
    Metrics metrics = ComputeMetrics(trajectory, scenario.world,
                                     scenario.limits, scenario.cost);
    metrics.seed = options.seed;
    metrics.controller = std::string(entry.controller->name());
    metrics.noise = std::string(ToString(scenario.noise));
    const std::string metrics_json = FormatMetricsJson(metrics);
    if (!keep_folder.empty()) {
      const fs::path folder =
          fs::path(keep_folder) / "runs" /
          (kept_names_[c] + "-" + std::to_string(options.seed));
      Scenario resolved = scenario;
      resolved.seed = options.seed;
      WriteFileAtomically((folder / "trajectory.csv").string(),
                          FormatTrajectoryCsv(trajectory));
      if (HasPlans(trajectory)) {
        WriteFileAtomically((folder / "plan.csv").string(),
                            FormatPlanCsv(trajectory));
      }
      for (const ScenarioFile& file : RunScenarioFiles(resolved)) {
        WriteFileAtomically((folder / file.name).string(), file.bytes);
      }
      WriteFileAtomically((folder / "metrics.json").string(), metrics_json);
    }
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[c].name;
    record.seed = options.seed;
    record.metrics = std::move(metrics);
    return record;
  }

 private:
  struct Case {
    std::unique_ptr<Reference> reference;
    std::unique_ptr<Controller> controller;
    SimulationOptions simulation;
  };
  const ExpandedSweep& sweep_;
  std::vector<Case> cases_;
  std::vector<std::string> kept_names_;  // the cases' runs/ folder names
  GpiSolutions gpi_solutions_;
};

// A line "523/1400 runs, 12 s, about 20 s left", redrawn at most 5 times a
// second.
class ProgressLine {
 public:
  ProgressLine(std::ostream* out, std::size_t total, std::size_t done)
      : out_(out), total_(total), done_before_(done) {}

  void Update(std::size_t done, bool last) {
    if (out_ == nullptr) return;
    const double elapsed = SecondsSince(start_);
    if (!last && elapsed - drawn_at_ < 0.2) return;
    drawn_at_ = elapsed;
    const std::size_t made = done - done_before_;
    char text[160];
    if (made > 0 && !last) {
      const double left = elapsed / made * (total_ - done);
      std::snprintf(text, sizeof text,
                    "\rsafetrack sweep: %zu/%zu runs, %.0f s, about %.0f s "
                    "left   ",
                    done, total_, elapsed, left);
    } else {
      std::snprintf(text, sizeof text,
                    "\rsafetrack sweep: %zu/%zu runs, %.1f s%s", done, total_,
                    elapsed, last ? "                    \n" : "   ");
    }
    *out_ << text << std::flush;
  }

 private:
  std::ostream* out_;
  std::size_t total_;
  std::size_t done_before_;
  Clock::time_point start_ = Clock::now();
  double drawn_at_ = -1.0;
};

// What the folder's plan.json says of the sweep to run into it.
enum class FolderPlan {
  kAbsent,  // a new sweep
  kSame,    // the same sweep (and shard): resume it
  kGrows,   // the same sweep at more seeds: run only the new seeds
};

// The seeds of `there` that `here` does not have.
std::vector<std::uint64_t> SeedsLeftOut(const SweepPlan& there,
                                        const SweepPlan& here) {
  std::vector<std::uint64_t> left_out;
  for (std::uint64_t seed : there.seeds) {
    if (std::find(here.seeds.begin(), here.seeds.end(), seed) ==
        here.seeds.end()) {
      left_out.push_back(seed);
    }
  }
  return left_out;
}

// Fails, saying why, when the folder at `path` holds another sweep than
// `plan`, or another shard of it, or the same sweep at seeds `plan` drops.
// `existing` receives the folder's plan when it has one.
FolderPlan CheckFolderPlan(const std::string& path, const SweepPlan& plan,
                           const SweepRunOptions& options,
                           PlanFile* existing_out = nullptr) {
  std::error_code error;
  if (!fs::exists(path, error)) return FolderPlan::kAbsent;
  const PlanFile existing = ReadPlanJson(path);
  if (existing_out != nullptr) *existing_out = existing;
  if (existing.hash != PlanHash(plan) &&
      SameSweepButSeeds(existing.plan, plan)) {
    const std::vector<std::uint64_t> left_out =
        SeedsLeftOut(existing.plan, plan);
    if (!left_out.empty()) {
      throw InputError(
          path + ": the folder holds this sweep at seeds " +
          SeedsText(existing.plan.seeds) + ", and this one leaves out seeds " +
          SeedsText(left_out) +
          "; a sweep's folder only grows: ask for all of its seeds and more, "
          "or use another --out");
    }
    if (existing.shard_count != 1 || options.shard_count != 1) {
      throw InputError(
          path +
          ": a shard's folder cannot grow by more seeds (which runs "
          "are its own depends on the seeds); run the new seeds as a sweep "
          "of their own (--seeds FIRST-LAST, into another --out) and "
          "`safetrack merge` the folders");
    }
    return FolderPlan::kGrows;
  }
  if (existing.hash != PlanHash(plan)) {
    throw InputError(path + ": the folder holds another sweep (\"" +
                     existing.plan.name + "\", plan " +
                     HashText(existing.hash) + "; this one is \"" + plan.name +
                     "\", plan " + HashText(PlanHash(plan)) +
                     "): " + PlanDifference(existing.plan, plan) +
                     "; use another --out, or remove the folder to start over");
  }
  if (existing.shard_index != options.shard_index ||
      existing.shard_count != options.shard_count) {
    throw InputError(path + ": the folder holds shard " +
                     std::to_string(existing.shard_index) + "/" +
                     std::to_string(existing.shard_count) +
                     " of this sweep, not " +
                     std::to_string(options.shard_index) + "/" +
                     std::to_string(options.shard_count));
  }
  return FolderPlan::kSame;
}

std::vector<std::size_t> PendingRuns(const std::vector<std::size_t>& shard,
                                     const RecordLog& log,
                                     std::size_t run_count) {
  std::vector<bool> done(run_count, false);
  for (const RunRecord& record : log.records) done[record.run] = true;
  std::vector<std::size_t> pending;
  for (std::size_t run : shard) {
    if (!done[run]) pending.push_back(run);
  }
  return pending;
}

// Fails on a --shard I/N outside 0 <= I < N.
void CheckShardOptions(const SweepRunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw InputError("--shard: expected I/N with 0 <= I < N");
  }
}

// Builds the case of each run (once per case), so that a case that cannot
// be built fails before any run.
void PrepareCasesOf(const std::vector<std::size_t>& runs, const SweepPlan& plan,
                    PreparedCases* cases) {
  for (std::size_t run : runs) cases->Need(plan.case_of(run));
}

// Creates the output folder, failing with the reason when it cannot.
void CreateFolder(const std::string& folder) {
  std::error_code error;
  fs::create_directories(fs::path(folder), error);
  if (error) {
    throw InputError(folder + ": cannot create folder: " + error.message());
  }
}

// Writes plan.json unless the folder already has it (a resumed sweep), or
// has it with other presentation settings outside the hash ([figures],
// table_statistic), which the sweep file's now replace, so that `merge`
// and `report` draw what the last run asked. A grown sweep's plan replaces
// the old one before any of its records is rewritten: the records are found
// by case and seed, so a sweep killed in between loses none of them.
void WritePlan(const std::string& path, const SweepPlan& plan,
               const SweepRunOptions& options, FolderPlan state,
               const PlanFile& existing) {
  const std::string text =
      FormatPlanJson(plan, options.shard_index, options.shard_count);
  if (state == FolderPlan::kSame &&
      FormatPlanJson(existing.plan, existing.shard_index,
                     existing.shard_count) == text) {
    return;
  }
  WriteFileAtomically(path, text);
}

// Rewrites the record log with only the records that were read back, to
// drop what cannot be trusted before appending to it.
void RewriteRecordLog(const std::string& path,
                      const std::vector<RunRecord>& records) {
  std::string text;
  for (const RunRecord& record : records) text += FormatRecordLine(record);
  WriteFileAtomically(path, text);
}

// Tells how much of the shard an earlier, interrupted (or smaller) sweep
// recorded.
void LogResume(std::ostream& log, const std::string& folder,
               const SweepRunReport& report) {
  if (report.grown_from_seeds > 0) {
    log << "safetrack sweep: growing " << folder << " from "
        << report.grown_from_seeds << " seeds";
  } else {
    log << "safetrack sweep: resuming in " << folder;
  }
  log << ": " << report.recorded << " of " << report.shard_runs
      << " runs already recorded";
  if (report.discarded_records > 0) {
    log << "; " << report.discarded_records
        << " damaged or foreign record(s) dropped, their runs "
           "are run again";
  }
  log << "\n";
}

// The worker threads: --jobs (default: every core), at most --timing-jobs
// of them when the runs measure their times.
std::size_t TimedJobs(const SweepRunOptions& options, bool measure_time) {
  const int jobs = options.jobs > 0 ? options.jobs : AvailableCores();
  if (!measure_time || options.timing_jobs <= 0) return jobs;
  return std::min(jobs, options.timing_jobs);
}

// Runs `pending` on TimedJobs threads, appending
// each record to the log at `log_path` as it is made; the first failure stops
// the others and is rethrown. `recorded` of the shard's `shard_run_count`
// runs were done before, for the progress line.
std::vector<RunRecord> RunPending(const PreparedCases& cases,
                                  const std::vector<std::size_t>& pending,
                                  const std::string& folder,
                                  const std::string& log_path,
                                  std::size_t shard_run_count,
                                  std::size_t recorded, bool measure_time,
                                  const SweepRunOptions& options) {
  std::vector<RunRecord> made;
  if (pending.empty()) return made;
  RecordWriter writer(log_path);
  const int jobs = static_cast<int>(
      std::min<std::size_t>(TimedJobs(options, measure_time), pending.size()));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards writer, made, progress and first_error
  std::exception_ptr first_error;
  ProgressLine progress(options.progress, shard_run_count, recorded);
  const std::string keep_folder = options.keep_runs ? folder : "";
  auto work = [&] {
    while (!failed) {
      const std::size_t i = next++;
      if (i >= pending.size()) return;
      try {
        RunRecord record = cases.Run(pending[i], keep_folder);
        if (measure_time) record.timing_jobs = jobs;
        const std::lock_guard<std::mutex> guard(mutex);
        writer.Append(record);
        made.push_back(std::move(record));
        progress.Update(recorded + made.size(), false);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(mutex);
        if (!first_error) first_error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
  if (first_error) std::rethrow_exception(first_error);
  writer.Close();
  progress.Update(recorded + made.size(), true);
  return made;
}

// The records read back followed by the ones just made, sorted by run.
std::vector<RunRecord> RecordsInRunOrder(std::vector<RunRecord> recorded,
                                         std::vector<RunRecord> made) {
  std::vector<RunRecord> records = std::move(recorded);
  for (RunRecord& record : made) records.push_back(std::move(record));
  std::sort(
      records.begin(), records.end(),
      [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
  return records;
}

}  // namespace

bool IsSweepFolder(const std::string& folder) {
  std::error_code error;
  const fs::path dir(folder);
  return fs::is_regular_file(dir / "plan.json", error) &&
         fs::is_regular_file(dir / "records.log", error) &&
         !fs::exists(dir / "trajectory.csv", error);
}

SweepFolder ReadSweepFolder(const std::string& folder) {
  const fs::path dir(folder);
  std::error_code error;
  if (!fs::is_regular_file(dir / "plan.json", error)) {
    throw InputError(folder +
                     ": no plan.json; not the output folder of "
                     "`safetrack sweep`");
  }
  const PlanFile plan = ReadPlanJson((dir / "plan.json").string());
  if (plan.shard_count > 1) {
    throw InputError(
        folder + ": holds shard " + std::to_string(plan.shard_index) + "/" +
        std::to_string(plan.shard_count) + " of sweep \"" + plan.plan.name +
        "\"; `safetrack merge` its shards and report the merged "
        "folder");
  }
  RecordLog log = ReadRecordLog((dir / "records.log").string(), plan.plan,
                                plan.shard_index, plan.shard_count);
  SweepFolder out;
  out.folder = folder;
  out.plan = plan.plan;
  out.discarded_records = log.damaged + log.mismatched + log.duplicates;
  out.records = RecordsInRunOrder(std::move(log.records), {});
  return out;
}

int AvailableCores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    return std::max(1, CPU_COUNT(&set));
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

SweepRunReport RunSweep(const ExpandedSweep& sweep, const std::string& folder,
                        const SweepRunOptions& options) {
  const Clock::time_point start = Clock::now();
  const SweepPlan& plan = sweep.plan;
  CheckShardOptions(options);
  const fs::path dir(folder);
  const std::string plan_path = (dir / "plan.json").string();
  const std::string log_path = (dir / "records.log").string();
  const std::vector<std::size_t> shard_runs =
      ShardRuns(plan.run_count(), options.shard_index, options.shard_count);

  // A first, read-only look, so that bad input fails before anything is
  // written.
  CheckFolderPlan(plan_path, plan, options);
  PreparedCases cases(sweep, options.log, options.gpi_file_cache);
  RecordLog log =
      ReadRecordLog(log_path, plan, options.shard_index, options.shard_count);
  PrepareCasesOf(PendingRuns(shard_runs, log, plan.run_count()), plan, &cases);

  CreateFolder(folder);
  const FolderLock lock(folder, "sweep");
  PlanFile existing;
  const FolderPlan state = CheckFolderPlan(plan_path, plan, options, &existing);
  SweepRunReport report;
  if (state == FolderPlan::kGrows) {
    report.grown_from_seeds = existing.plan.seeds.size();
  }
  WritePlan(plan_path, plan, options, state, existing);
  log = ReadRecordLog(log_path, plan, options.shard_index, options.shard_count);
  report.shard_runs = shard_runs.size();
  report.recorded = log.records.size();
  report.discarded_records = log.damaged + log.mismatched + log.duplicates;
  if (!log.clean) RewriteRecordLog(log_path, log.records);
  const std::vector<std::size_t> pending =
      PendingRuns(shard_runs, log, plan.run_count());
  PrepareCasesOf(pending, plan, &cases);
  if (options.log != nullptr && (report.recorded > 0 || !log.clean)) {
    LogResume(*options.log, folder, report);
  }

  std::vector<RunRecord> made =
      RunPending(cases, pending, folder, log_path, shard_runs.size(),
                 report.recorded, plan.measure_time, options);
  report.executed = made.size();
  report.records = RecordsInRunOrder(std::move(log.records), std::move(made));
  report.summary_markdown = WriteSweepOutputs(folder, plan, report.records);
  report.seconds = SecondsSince(start);
  return report;
}

CaseTrajectories SimulateCasesAtSeed(const std::vector<Scenario>& cases,
                                     std::uint64_t seed,
                                     GpiSolutions* solutions) {
  CaseTrajectories out;
  out.scenarios = cases;
  out.records.reserve(cases.size());
  for (Scenario& scenario : out.scenarios) {
    scenario.seed = seed;
    const std::unique_ptr<Reference> reference =
        MakeReference(scenario.reference, scenario.dt_seconds);
    const std::unique_ptr<Controller> controller =
        MakeController(scenario, solutions);
    SimulationOptions options = MakeSimulationOptions(scenario);
    options.measure_time = false;
    out.records.push_back(Simulate(options, *reference, *controller));
  }
  return out;
}

}  // namespace safetrack
