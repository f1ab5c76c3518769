#include "src/base/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace safetrack {
namespace {

TEST(FormatDoubleTest, ShortestRoundTrip) {
  EXPECT_EQ(FormatDouble(0.5), "0.5");
  EXPECT_EQ(FormatDouble(2.0), "2");
  EXPECT_EQ(FormatDouble(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatDouble(NAN), "nan");
  EXPECT_EQ(FormatDouble(-INFINITY), "-inf");
}

TEST(FormatSignificantTest, KeepsShortNumbersShort) {
  EXPECT_EQ(FormatSignificant(0.1, 3), "0.1");
  EXPECT_EQ(FormatSignificant(240.0, 6), "240");
  EXPECT_EQ(FormatSignificant(-0.0925448, 3), "-0.0925");
}

TEST(FormatSignificantTest, RoundsToTheDigitsAndSwitchesToExponents) {
  EXPECT_EQ(FormatSignificant(123456.0, 3), "1.23e+05");
  EXPECT_EQ(FormatSignificant(1e-5, 3), "1e-05");
  EXPECT_EQ(FormatSignificant(0.123456789, 6), "0.123457");
}

TEST(FormatSignificantTest, ClampsTheDigitsAndWritesNonFiniteValues) {
  EXPECT_EQ(FormatSignificant(0.26, 0), "0.3");
  EXPECT_EQ(FormatSignificant(0.1, 40), "0.10000000000000001");
  EXPECT_EQ(FormatSignificant(std::numeric_limits<double>::infinity(), 3),
            "inf");
  EXPECT_EQ(FormatSignificant(std::nan(""), 3), "nan");
}

TEST(FormatDurationTest, PicksAUnitAndWritesWholeNumbersFromTen) {
  EXPECT_EQ(FormatDuration(0.616), "0.62 s");
  EXPECT_EQ(FormatDuration(16.4), "16 s");
  EXPECT_EQ(FormatDuration(610.0), "10 min");
  EXPECT_EQ(FormatDuration(2560.0), "43 min");
  EXPECT_EQ(FormatDuration(6000.0), "100 min");
  EXPECT_EQ(FormatDuration(7200.0), "2 h");
  EXPECT_EQ(FormatDuration(30000.0), "8.3 h");
}

}  // namespace
}  // namespace safetrack
