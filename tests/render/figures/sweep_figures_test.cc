// The sweep figures: their data from hand-made records (bars are the
// summary's means, error bars its confidence intervals, reported values only
// for their own metric, no timing figure without timing), the trajectory
// grid from short real runs, and the files written.
#include "render/figures/sweep_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/base/files.h"
#include "src/base/number_format.h"
#include "src/run/run_job.h"
#include "src/scenario/scenario.h"
#include "src/sweep/sweep_report.h"

namespace safetrack {
namespace {
namespace fs = std::filesystem;

// Three cases of three seeds. position_error_mean of case c, seed s is
// c + s / 10, starter_error_wrapped ten times that; solve_us_mean is
// 100 (c + 1) + s when timed, else null. Case "b" has no reported value.
struct HandSweep {
  SweepPlan plan;
  std::vector<RunRecord> records;
};

HandSweep MakeHandSweep(bool timed) {
  HandSweep sweep;
  SweepPlan& plan = sweep.plan;
  plan.name = "hand";
  plan.seeds = {1, 2, 3};
  plan.metrics = {"position_error_mean", "starter_error_wrapped"};
  plan.reported_metric = "starter_error_wrapped";
  plan.measure_time = timed;
  plan.cases = {{"a", 2.5, "", {}}, {"b", NAN, "", {}}, {"c", 31.0, "", {}}};
  for (std::size_t run = 0; run < plan.run_count(); ++run) {
    const double c = static_cast<double>(plan.case_of(run));
    const double s = static_cast<double>(plan.seed_of(run));
    RunRecord record;
    record.run = run;
    record.case_name = plan.cases[plan.case_of(run)].name;
    record.seed = plan.seed_of(run);
    record.metrics.position_error_mean = c + s / 10;
    record.metrics.starter_error_wrapped = 10 * c + s;
    record.metrics.solve_us_mean = timed ? 100 * (c + 1) + s : NAN;
    sweep.records.push_back(record);
  }
  return sweep;
}

SweepFigureRequest RequestOf(const HandSweep& sweep,
                             const std::string& metric = "") {
  SweepFigureRequest request;
  request.plan = &sweep.plan;
  request.records = &sweep.records;
  request.metric = metric;
  return request;
}

std::vector<std::string> Names(const SweepFigureSet& set) {
  std::vector<std::string> names;
  for (const SweepFigure& figure : set.figures) names.push_back(figure.name);
  return names;
}

TEST(SweepFiguresTest, BarsAreTheSummaryMeansWithTheirIntervals) {
  const HandSweep sweep = MakeHandSweep(true);
  const Figure figure = MetricByCaseFigure(RequestOf(sweep));
  ASSERT_EQ(figure.axes.size(), 1u);
  const Axes& axes = figure.axes[0];
  EXPECT_EQ(axes.x_categories, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(axes.y_label, "position_error_mean (m)");  // the first metric
  ASSERT_EQ(axes.bars.size(), 1u);
  const BarSeries& bars = axes.bars[0];
  const std::vector<CaseSummary> summary = Summarize(sweep.plan, sweep.records);
  ASSERT_EQ(bars.height.size(), summary.size());
  for (std::size_t c = 0; c < summary.size(); ++c) {
    const SampleStats& stats = summary[c].stats[0];
    EXPECT_EQ(bars.x[c], static_cast<double>(c));
    EXPECT_EQ(bars.height[c], stats.mean);
    EXPECT_EQ(bars.error[c], stats.ci95_high - stats.mean);
    EXPECT_NEAR(bars.error[c], stats.mean - stats.ci95_low, 1e-12);
  }
  // Case b: 1.1, 1.2, 1.3; t(0.975, 2) = 4.3027 times 0.1 / sqrt(3).
  EXPECT_NEAR(bars.height[1], 1.2, 1e-12);
  EXPECT_NEAR(bars.error[1], 4.302652729749464 * 0.1 / std::sqrt(3.0), 1e-9);
  EXPECT_NE(bars.label.find("95% CI"), std::string::npos) << bars.label;
  // The reported values are another metric's: not drawn.
  EXPECT_TRUE(axes.scatters.empty());
}

TEST(SweepFiguresTest, ReportedValuesBesideTheirOwnMetricOnly) {
  const HandSweep sweep = MakeHandSweep(true);
  const Figure figure =
      MetricByCaseFigure(RequestOf(sweep, "starter_error_wrapped"));
  const Axes& axes = figure.axes[0];
  ASSERT_EQ(axes.scatters.size(), 1u);
  const ScatterSeries& reported = axes.scatters[0];
  EXPECT_EQ(reported.y, (std::vector<double>{2.5, 31.0}));  // b has none
  ASSERT_EQ(reported.x.size(), 2u);
  EXPECT_GT(reported.x[0], 0.0);  // beside bar 0, not on it
  EXPECT_LT(reported.x[0], 0.5);
  EXPECT_GT(reported.x[1], 2.0);
  EXPECT_NEAR(axes.bars[0].height[2], 22.0, 1e-12);  // 21, 22, 23

  const SweepFigureSet other = BuildSweepFigures(RequestOf(sweep));
  ASSERT_FALSE(other.notes.empty());
  EXPECT_NE(other.notes[0].find("reported values are starter_error_wrapped"),
            std::string::npos)
      << other.notes[0];
  EXPECT_TRUE(BuildSweepFigures(RequestOf(sweep, "starter_error_wrapped"))
                  .notes.size() < other.notes.size());
}

TEST(SweepFiguresTest, ErrorAgainstTimeHasOneLabelledMarkerPerCase) {
  const HandSweep sweep = MakeHandSweep(true);
  const std::optional<Figure> figure = ErrorVsTimeFigure(RequestOf(sweep));
  ASSERT_TRUE(figure.has_value());
  const Axes& axes = figure->axes[0];
  ASSERT_EQ(axes.scatters.size(), 1u);
  const ScatterSeries& means = axes.scatters[0];
  ASSERT_EQ(means.x.size(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(means.x[c], 100.0 * (c + 1) + 2.0, 1e-12);  // mean time
    EXPECT_NEAR(means.y[c], c + 0.2, 1e-12);                // mean error
  }
  ASSERT_EQ(axes.labels.size(), 3u);
  EXPECT_NE(axes.labels[2].text.find("c"), std::string::npos);
  // One vertical whisker per case, each the metric's interval.
  ASSERT_EQ(axes.lines.size(), 1u);
  const LineSeries& whiskers = axes.lines[0];
  ASSERT_EQ(whiskers.y.size(), 9u);
  const SampleStats stats = Summarize(sweep.plan, sweep.records)[0].stats[0];
  EXPECT_EQ(whiskers.y[0], stats.ci95_low);
  EXPECT_EQ(whiskers.y[1], stats.ci95_high);
  EXPECT_EQ(whiskers.x[0], whiskers.x[1]);
  EXPECT_TRUE(std::isnan(whiskers.y[2]));
}

TEST(SweepFiguresTest, NoTimingFigureWithoutTiming) {
  const HandSweep sweep = MakeHandSweep(false);
  EXPECT_FALSE(HasSweepSolveTimes(RequestOf(sweep)));
  EXPECT_FALSE(ErrorVsTimeFigure(RequestOf(sweep)).has_value());
  const SweepFigureSet set = BuildSweepFigures(RequestOf(sweep));
  EXPECT_EQ(Names(set), (std::vector<std::string>{"metric_by_case"}));
  bool noted = false;
  for (const std::string& note : set.notes) {
    noted = noted || note.find("error_vs_time") != std::string::npos;
  }
  EXPECT_TRUE(noted);
}

// Short P runs of the default scenario, one per case, from two starts.
struct CaseRuns {
  std::vector<Scenario> scenarios;
  std::vector<TrajectoryRecord> records;
  void AddTo(SweepFigureRequest* request) const {
    for (std::size_t c = 0; c < scenarios.size(); ++c) {
      request->trajectories.push_back({&scenarios[c], &records[c]});
    }
  }
};

CaseRuns ShortRuns(std::size_t count) {
  CaseRuns runs;
  for (std::size_t c = 0; c < count; ++c) {
    Scenario scenario = DefaultScenario();
    scenario.controller = ControllerKind::kP;
    scenario.start.x = c % 2 == 0 ? 1.5 : 2.0;
    SetSteps(30, &scenario);
    runs.records.push_back(RunScenario(scenario, false).record);
    runs.scenarios.push_back(std::move(scenario));
  }
  return runs;
}

TEST(SweepFiguresTest, OneEqualAspectTrajectoryPanelPerCase) {
  HandSweep sweep = MakeHandSweep(true);
  while (sweep.plan.cases.size() < 14) {
    sweep.plan.cases.push_back(
        {"case " + std::to_string(sweep.plan.cases.size()), NAN, "", {}});
  }
  const CaseRuns runs = ShortRuns(14);
  SweepFigureRequest request = RequestOf(sweep);
  request.seed = 7;
  runs.AddTo(&request);
  const Figure figure = TrajectoryGridFigure(request);
  ASSERT_EQ(figure.axes.size(), 14u);
  EXPECT_EQ(figure.columns, 5);  // wider than tall: 5 x 3, not 4 x 4
  EXPECT_EQ(figure.rows, 3);
  EXPECT_NE(figure.title.find("seed 7"), std::string::npos) << figure.title;
  for (std::size_t c = 0; c < 14; ++c) {
    const Axes& panel = figure.axes[c];
    EXPECT_EQ(panel.title, sweep.plan.cases[c].name);
    EXPECT_TRUE(panel.equal_aspect);
    EXPECT_EQ(panel.legend, LegendPlace::kNone);
    std::size_t discs = 0;  // filled: the obstacles, not the margin rings
    for (const CircleShape& circle : panel.circles)
      discs += circle.fill ? 1 : 0;
    EXPECT_EQ(discs, runs.scenarios[c].world.obstacles.size());
    // The reference (dashed) and the robot's path.
    ASSERT_GE(panel.lines.size(), 2u);
    EXPECT_FALSE(panel.lines[panel.lines.size() - 2].dash_pt.empty());
    EXPECT_EQ(panel.lines.back().x.size(), runs.records[c].samples.size());
    EXPECT_EQ(panel.lines.back().x.front(),
              runs.records[c].samples.front().pose.x);
  }
  EXPECT_NO_THROW(BuildFigureScene(figure));

  request.trajectories.pop_back();
  EXPECT_THROW(TrajectoryGridFigure(request), std::invalid_argument);
}

// A temporary folder per test, removed afterwards.
class SweepFigureFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("sweep_figures_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(SweepFigureFilesTest, WritesEveryFigureAndDropsAStaleTimingFigure) {
  const HandSweep timed = MakeHandSweep(true);
  const CaseRuns runs = ShortRuns(3);
  SweepFigureRequest request = RequestOf(timed);
  runs.AddTo(&request);
  const SweepFiguresReport report = WriteSweepFigures(request, root_.string());
  EXPECT_EQ(report.written,
            (std::vector<std::string>{"metric_by_case", "error_vs_time",
                                      "trajectories"}));
  for (const std::string& name : report.written) {
    for (const char* extension : {".png", ".svg", ".pdf"}) {
      const fs::path path = root_ / "figures" / (name + extension);
      EXPECT_TRUE(fs::is_regular_file(path)) << path;
      EXPECT_GT(fs::file_size(path), 1000u) << path;
    }
  }

  const HandSweep untimed = MakeHandSweep(false);
  request.records = &untimed.records;
  request.plan = &untimed.plan;
  const SweepFiguresReport again = WriteSweepFigures(request, root_.string());
  EXPECT_EQ(again.written,
            (std::vector<std::string>{"metric_by_case", "trajectories"}));
  EXPECT_FALSE(fs::exists(root_ / "figures" / "error_vs_time.png"));
  EXPECT_FALSE(fs::exists(root_ / "figures" / "error_vs_time.pdf"));
  EXPECT_TRUE(fs::exists(root_ / "figures" / "trajectories.svg"));
}

}  // namespace
}  // namespace safetrack
