// The sweep's report page from hand-made records: its tables are
// summary.md's numbers with units, the paired table comes with a baseline,
// an unfinished sweep says so, and a long list of kept runs is cut with a
// note.
#include "render/report/sweep_report_page.h"

#include <gtest/gtest.h>

#include "src/sweep/sweep_report.h"

namespace safetrack {
namespace {

SweepPlan TwoCases() {
  SweepPlan plan;
  plan.name = "page";
  plan.seeds = {1, 2, 3};
  plan.metrics = {"position_error_mean", "collisions"};
  plan.cases = {{"p", NAN, "", {}}, {"cec", NAN, "", {}}};
  plan.baseline = "p";
  plan.measure_time = false;
  return plan;
}

std::vector<RunRecord> Records(const SweepPlan& plan, std::size_t count) {
  std::vector<RunRecord> records;
  for (std::size_t run = 0; run < count; ++run) {
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[plan.case_of(run)].name;
    record.seed = plan.seed_of(run);
    record.metrics.position_error_mean = 0.1 * (run + 1);
    record.metrics.collisions = run % 2;
    records.push_back(record);
  }
  return records;
}

const ReportTable* TableOf(const ReportDocument& document,
                           const std::string& id) {
  for (const ReportTable& table : document.tables) {
    if (table.id == id) return &table;
  }
  return nullptr;
}

TEST(SweepReportPageTest, TablesAreTheSummarysWithUnits) {
  const SweepPlan plan = TwoCases();
  const std::vector<RunRecord> records = Records(plan, 6);
  SweepReportRequest request;
  request.figures.plan = &plan;
  request.figures.records = &records;
  const ReportDocument document = MakeSweepDocument(request, {});
  EXPECT_EQ(document.title, "Sweep page");
  EXPECT_EQ(document.intro, "Sweep page: 2 cases x 3 seeds, 6 runs.");
  const ReportTable* summary = TableOf(document, "summary");
  ASSERT_NE(summary, nullptr);
  const TextTable expected = SummaryTable(plan, Summarize(plan, records));
  ASSERT_EQ(summary->rows.size(), expected.rows.size());
  for (std::size_t r = 0; r < expected.rows.size(); ++r) {
    for (std::size_t k = 0; k < expected.rows[r].size(); ++k) {
      EXPECT_EQ(summary->rows[r][k].text, expected.rows[r][k]);
    }
  }
  EXPECT_EQ(summary->header[2], "position_error_mean (m)");
  EXPECT_EQ(summary->header[4], "collisions = 0");
  const ReportTable* paired = TableOf(document, "paired");
  ASSERT_NE(paired, nullptr);
  ASSERT_EQ(paired->rows.size(), 1u);
  EXPECT_EQ(paired->rows[0][0].text, "cec");
  EXPECT_EQ(TableOf(document, "kept-runs"), nullptr);
}

TEST(SweepReportPageTest, AnUnfinishedSweepAndManyKeptRuns) {
  SweepPlan plan = TwoCases();
  plan.baseline.clear();
  plan.seeds.clear();
  for (std::uint64_t seed = 1; seed <= 300; ++seed) plan.seeds.push_back(seed);
  const std::vector<RunRecord> records = Records(plan, 10);
  SweepReportRequest request;
  request.figures.plan = &plan;
  request.figures.records = &records;
  request.discarded_records = 1;
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    request.kept_runs.push_back({plan.case_of(run), plan.seed_of(run),
                                 "runs/x-" + std::to_string(run)});
  }
  const ReportDocument document = MakeSweepDocument(request, {});
  EXPECT_NE(document.intro.find("600 runs, of which 10 are recorded: the "
                                "sweep is not finished"),
            std::string::npos)
      << document.intro;
  EXPECT_NE(document.intro.find("1 damaged or foreign line of records.log"),
            std::string::npos)
      << document.intro;
  EXPECT_EQ(TableOf(document, "paired"), nullptr);
  const ReportTable* kept = TableOf(document, "kept-runs");
  ASSERT_NE(kept, nullptr);
  ASSERT_EQ(kept->rows.size(), 500u);
  EXPECT_EQ(kept->rows[0][2].link, "runs/x-0/");
  ASSERT_EQ(document.notes.size(), 1u);
  EXPECT_NE(document.notes[0].find("the first 500 of 600"), std::string::npos);
}

}  // namespace
}  // namespace safetrack
