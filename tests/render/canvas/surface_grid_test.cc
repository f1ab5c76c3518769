#include "render/canvas/surface_grid.h"

#include <gtest/gtest.h>

#include <string>

#include "src/base/input_error.h"

namespace safetrack {
namespace {

SurfaceGrid Ramp(int columns, int rows) {
  SurfaceGrid grid;
  for (int c = 0; c < columns; ++c) grid.x.push_back(0.5 * c);
  for (int r = 0; r < rows; ++r) grid.y.push_back(-1.0 + r);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) grid.values.push_back(1000.0 * r + c);
  }
  return grid;
}

TEST(ThinSurfaceGridTest, KeepsASmallGridAsItIs) {
  const SurfaceGrid grid = Ramp(7, 5);
  const SurfaceGrid thin = ThinSurfaceGrid(grid, 7);
  EXPECT_EQ(thin.x, grid.x);
  EXPECT_EQ(thin.y, grid.y);
  EXPECT_EQ(thin.values, grid.values);
}

TEST(ThinSurfaceGridTest, KeepsEveryKthNodeAndTheCornersWithinTheSide) {
  for (int n : {513, 514, 1000, 1023, 1024, 1025, 2047, 4096}) {
    const SurfaceGrid grid = Ramp(n, 3);
    const SurfaceGrid thin = ThinSurfaceGrid(grid, 512);
    ASSERT_LE(thin.x.size(), 512u) << n;
    // The fewest nodes dropped: one more column would not fit.
    const std::size_t k = static_cast<std::size_t>(thin.x[1] / 0.5);
    if (k > 1) {
      EXPECT_GT((n - 2) / (k - 1) + 2, 512u) << n;
    }
    EXPECT_EQ(thin.x.front(), grid.x.front());
    EXPECT_EQ(thin.x.back(), grid.x.back());
    EXPECT_EQ(thin.y, grid.y);  // 3 rows fit
    ASSERT_EQ(thin.values.size(), thin.x.size() * thin.y.size());
    for (std::size_t r = 0; r < thin.y.size(); ++r) {
      for (std::size_t c = 0; c < thin.x.size(); ++c) {
        // The value at the kept node, unchanged.
        EXPECT_EQ(thin.At(c, r), 1000.0 * r + thin.x[c] / 0.5) << n;
      }
    }
  }
}

TEST(ParseSurfaceCsvTest, ReadsRowsAndRefusesRaggedOrNonFiniteValues) {
  const SurfaceGrid grid = ParseSurfaceCsv("# z\n1, 2, 3\n4 5 6\n", "s.csv");
  EXPECT_EQ(grid.x.size(), 3u);
  EXPECT_EQ(grid.y.size(), 2u);
  EXPECT_EQ(grid.At(2, 1), 6.0);
  EXPECT_THROW(ParseSurfaceCsv("1,2\n3\n", "s.csv"), InputError);
  EXPECT_THROW(ParseSurfaceCsv("1,2\n3,inf\n", "s.csv"), InputError);
}

TEST(ParseSurfaceCsvTest, RefusesMoreValuesThanASurfaceMayHave) {
  // One row of kMaxSurfaceValues + 1 zeros: refused as it is read, naming
  // the line and the limit.
  std::string text(2 * (kMaxSurfaceValues + 1), ' ');
  for (std::size_t i = 0; i < text.size(); i += 2) text[i] = '0';
  try {
    ParseSurfaceCsv("0 0\n" + text, "big.csv");
    FAIL() << "accepted more than kMaxSurfaceValues values";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "big.csv:2: more than 16777216 values (4096 x 4096), the most "
              "a surface may have");
  }
}

}  // namespace
}  // namespace safetrack
