#include "src/base/angles.h"

#include <gtest/gtest.h>

#include <cmath>

namespace safetrack {
namespace {

// Expected values are Python's `a % b` for floats.
TEST(FloorModTest, TakesTheSignOfTheDivisorAsPython) {
  EXPECT_EQ(FloorMod(5.0, 3.0), 2.0);
  EXPECT_EQ(FloorMod(-1.0, 3.0), 2.0);
  EXPECT_EQ(FloorMod(1.0, -3.0), -2.0);
  EXPECT_EQ(FloorMod(-7.5, 2.0), 0.5);
  EXPECT_EQ(FloorMod(7.0, 100.0), 7.0);
  EXPECT_EQ(FloorMod(123.0, 100.0), 23.0);
}

TEST(FloorModTest, ZeroResultTakesTheSignOfTheDivisor) {
  EXPECT_FALSE(std::signbit(FloorMod(-6.0, 3.0)));
  EXPECT_TRUE(std::signbit(FloorMod(6.0, -3.0)));
}

TEST(WrapToPiTest, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapToPi(0.25), 0.25);
  EXPECT_DOUBLE_EQ(WrapToPi(-0.25), -0.25);
  EXPECT_DOUBLE_EQ(WrapToPi(kPi), -kPi);  // pi itself maps to -pi
  EXPECT_DOUBLE_EQ(WrapToPi(-kPi), -kPi);
  EXPECT_NEAR(WrapToPi(2 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(WrapToPi(-2 * kPi - 0.5), -0.5, 1e-12);
  EXPECT_NEAR(WrapToPi(7 * kPi / 2), -kPi / 2, 1e-12);
}

// ((x + pi) % (2 pi)) - pi as Python evaluates it, printed with float.hex().
TEST(WrapToPiTest, MatchesThePythonExpressionBitForBit) {
  EXPECT_EQ(WrapToPi(3.5), -0x1.643f6a8885a30p+1);
  EXPECT_EQ(WrapToPi(-3.2), 0x1.8aa5d0eeec096p+1);
  EXPECT_EQ(WrapToPi(10.0), -0x1.487ed5110b460p+1);
  EXPECT_EQ(WrapToPi(-10.0), 0x1.487ed5110b460p+1);
  EXPECT_EQ(WrapToPi(1e-17), 0.0);
}

}  // namespace
}  // namespace safetrack
