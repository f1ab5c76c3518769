#include "src/sim/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "src/base/input_error.h"

namespace safetrack {
namespace {

TrajectoryRecord RandomRecord(int steps, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(-1e3, 1e3);
  TrajectoryRecord record;
  for (int k = 0; k <= steps; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.1 * k;
    s.pose = {uniform(engine), uniform(engine) * 1e-9, uniform(engine)};
    s.reference = {uniform(engine), uniform(engine), 1.0 / 3.0};
    if (k < steps) {
      s.has_control = true;
      s.control = {uniform(engine), uniform(engine)};
      s.requested = {s.control.v * 2, s.control.w_radians};
      s.solve_us = uniform(engine) + 1e3;
      s.status = static_cast<SolverStatus>(k % kSolverStatusCount);
      s.iterations = k;
    }
    record.samples.push_back(s);
  }
  return record;
}

void ExpectSameBits(double a, double b) {
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << a << " vs " << b;
}

TEST(TrajectoryCsvTest, RoundTripsEveryValueExactly) {
  const TrajectoryRecord record = RandomRecord(50, 1);
  const std::string text = FormatTrajectoryCsv(record);
  const TrajectoryRecord back = ParseTrajectoryCsv(text, "test.csv");
  ASSERT_EQ(back.samples.size(), record.samples.size());
  for (std::size_t k = 0; k < record.samples.size(); ++k) {
    const TrajectorySample& a = record.samples[k];
    const TrajectorySample& b = back.samples[k];
    EXPECT_EQ(a.step, b.step);
    ExpectSameBits(a.t_seconds, b.t_seconds);
    ExpectSameBits(a.pose.x, b.pose.x);
    ExpectSameBits(a.pose.y, b.pose.y);
    ExpectSameBits(a.pose.theta_radians, b.pose.theta_radians);
    ExpectSameBits(a.reference.theta_radians, b.reference.theta_radians);
    EXPECT_EQ(a.has_control, b.has_control);
    if (!a.has_control) continue;
    ExpectSameBits(a.control.v, b.control.v);
    ExpectSameBits(a.requested.v, b.requested.v);
    ExpectSameBits(a.solve_us, b.solve_us);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.iterations, b.iterations);
  }
  EXPECT_EQ(FormatTrajectoryCsv(back), text);
}

TEST(TrajectoryCsvTest, HeaderStartsWithThePublicColumns) {
  const std::string text = FormatTrajectoryCsv(RandomRecord(1, 2));
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w,solve_us,status,"
            "iterations,v_cmd,w_cmd,safety");
}

TEST(TrajectoryCsvTest, SafetyColumnRoundTripsAndIsChecked) {
  TrajectoryRecord record = RandomRecord(2, 4);
  record.samples[1].safety_intervened = true;
  const std::string text = FormatTrajectoryCsv(record);
  const TrajectoryRecord back = ParseTrajectoryCsv(text, "t.csv");
  EXPECT_FALSE(back.samples[0].safety_intervened);
  EXPECT_TRUE(back.samples[1].safety_intervened);
  const std::string header =
      "step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w,safety\n";
  try {
    ParseTrajectoryCsv(
        header + "0,0,0,0,0,0,0,0,0.5,0,2\n1,0.5,0,0,0,0,0,0,,,\n", "t.csv");
    ADD_FAILURE() << "safety 2 was accepted";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "t.csv:2: column 11 ('safety'): expected 0 or 1, found 2");
  }
}

TEST(TrajectoryCsvTest, FinalRowHasEmptyControlCells) {
  const std::string text = FormatTrajectoryCsv(RandomRecord(1, 3));
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  // Eight empty cells after theta_ref: v ... safety.
  EXPECT_EQ(last.substr(last.size() - 10), "3,,,,,,,,\n");
}

TEST(TrajectoryCsvTest, ReadsTheTenColumnsOtherToolsWrite) {
  const std::string text =
      "step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w\r\n"
      "0,0,1.5,0,1.57,2,0,1.57,0.5,0.1\r\n"
      "1,0.5,1.6,0.2,1.6,1.99,0.37,1.59,,\r\n";
  const TrajectoryRecord record = ParseTrajectoryCsv(text, "other.csv");
  ASSERT_EQ(record.samples.size(), 2u);
  EXPECT_TRUE(record.samples[0].has_control);
  EXPECT_EQ(record.samples[0].control.v, 0.5);
  EXPECT_EQ(record.samples[0].requested.v, 0.5);
  EXPECT_TRUE(std::isnan(record.samples[0].solve_us));
  EXPECT_FALSE(record.samples[1].has_control);
}

// Spreadsheet programs start a UTF-8 CSV with a byte order mark.
TEST(TrajectoryCsvTest, ReadsAFileWithAByteOrderMark) {
  const std::string text =
      "\xEF\xBB\xBFstep,t,x,y,theta,x_ref,y_ref,theta_ref,v,w\r\n"
      "0,0,1.5,0,1.57,2,0,1.57,0.5,0.1\r\n"
      "1,0.5,1.6,0.2,1.6,1.99,0.37,1.59,,\r\n";
  const TrajectoryRecord record = ParseTrajectoryCsv(text, "excel.csv");
  ASSERT_EQ(record.samples.size(), 2u);
  EXPECT_EQ(record.samples[0].pose.x, 1.5);
  EXPECT_EQ(record.samples[1].step, 1);
}

void ExpectError(const std::string& text, const std::string& fragment) {
  try {
    ParseTrajectoryCsv(text, "bad.csv");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
        << error.what();
  }
}

TEST(TrajectoryCsvTest, RejectsBadInputNamingLineAndColumn) {
  const std::string header = "step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w\n";
  ExpectError("", "bad.csv: empty file");
  ExpectError("step,t,x,y,theta,x_ref,y_ref,v,w\n",
              "bad.csv:1: missing column 'theta_ref'");
  ExpectError(header + "0,0,abc,0,0,0,0,0,0,0\n",
              "bad.csv:2: column 3 ('x'): expected a number, found 'abc'");
  ExpectError(header + "0,0,1,0,0,0,0,0,0\n",
              "bad.csv:2: expected 10 fields as in the header, found 9");
  ExpectError(header + "0,0,1,0,0,0,0,0,0,0\n2,0,1,0,0,0,0,0,0,0\n",
              "bad.csv:3: column 1 ('step'): expected step 1, found 2");
  ExpectError(header + "0,nan,1,0,0,0,0,0,0,0\n",
              "column 2 ('t'): expected a finite number");
  ExpectError(
      "step,t,x,y,theta,x_ref,y_ref,theta_ref,v,w,status\n"
      "0,0,1,0,0,0,0,0,0,0,bogus\n",
      "unknown solver status 'bogus'");
  ExpectError(header + std::string(70000, '1') + "\n", "longer than");
}

}  // namespace
}  // namespace safetrack
