// Figure styles: what the presets resolve to, flags over a file's keys,
// lengths in their units, and the ranges IsValid refuses with the key named.
#include "src/scenario/figure_style.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace safetrack {
namespace {

TEST(FigureStyleTest, PresetsResolveToTheirSizes) {
  const ResolvedFigureStyle screen = ResolveFigureStyle({});
  EXPECT_FALSE(screen.width_pt.has_value());  // each figure's own
  EXPECT_FALSE(screen.font_size_pt.has_value());
  EXPECT_EQ(screen.dpi, 150.0);
  EXPECT_FALSE(screen.text_as_text);
  FigureStyle style;
  style.preset = FigureStylePreset::kColumn;
  const ResolvedFigureStyle column = ResolveFigureStyle(style);
  EXPECT_EQ(column.width_pt, 252.0);  // 3.5 in
  EXPECT_EQ(column.font_size_pt, 8.0);
  EXPECT_EQ(column.dpi, 300.0);
  EXPECT_FALSE(column.height_pt.has_value());
  style.preset = FigureStylePreset::kPage;
  EXPECT_EQ(ResolveFigureStyle(style).width_pt, 504.0);  // 7 in
  EXPECT_EQ(ResolveFigureStyle(style).font_size_pt, 9.0);
  // Keys given replace the preset's.
  style.width_pt = 300.0;
  style.dpi = 600.0;
  style.text_as_text = true;
  const ResolvedFigureStyle given = ResolveFigureStyle(style);
  EXPECT_EQ(given.width_pt, 300.0);
  EXPECT_EQ(given.dpi, 600.0);
  EXPECT_EQ(given.font_size_pt, 9.0);
  EXPECT_TRUE(given.text_as_text);
  for (const auto& entry : kFigureStylePresetNames) {
    EXPECT_EQ(ValueOf(kFigureStylePresetNames, entry.name), entry.value);
  }
}

TEST(FigureStyleTest, FlagsOverlayAFilesStyle) {
  FigureStyle file;
  file.preset = FigureStylePreset::kPage;
  file.width_pt = 360.0;
  file.font_size_pt = 10.0;
  FigureStyle flags;
  flags.width_pt = 252.0;
  flags.text_as_text = true;
  file.Overlay(flags);
  EXPECT_EQ(file.preset, FigureStylePreset::kPage);  // kept
  EXPECT_EQ(file.width_pt, 252.0);                   // replaced
  EXPECT_EQ(file.font_size_pt, 10.0);
  EXPECT_EQ(file.text_as_text, true);
  EXPECT_TRUE(FigureStyle{}.empty());
  EXPECT_FALSE(file.empty());
}

TEST(FigureStyleTest, LengthsInTheirUnits) {
  double points = 0.0;
  ASSERT_TRUE(ParseFigureLength("3.5in", &points));
  EXPECT_EQ(points, 252.0);
  ASSERT_TRUE(ParseFigureLength("252pt", &points));
  EXPECT_EQ(points, 252.0);
  ASSERT_TRUE(ParseFigureLength("252", &points));
  EXPECT_EQ(points, 252.0);
  ASSERT_TRUE(ParseFigureLength("8.89cm", &points));
  EXPECT_NEAR(points, 252.0, 1e-9);
  ASSERT_TRUE(ParseFigureLength("88.9mm", &points));
  EXPECT_NEAR(points, 252.0, 1e-9);
  for (const char* bad : {"", "in", "3.5 in", " 3in", "3furlongs", "nan", "inf",
                          "3.5In", "1e999pt"}) {
    EXPECT_FALSE(ParseFigureLength(bad, &points)) << bad;
  }
}

TEST(FigureStyleTest, OutOfRangeValuesAreRefusedByKey) {
  auto error_of = [](const FigureStyle& style) {
    std::string error;
    return style.IsValid(&error) ? std::string("valid") : error;
  };
  FigureStyle style;
  EXPECT_EQ(error_of(style), "valid");
  style.width_pt = 20.0;
  EXPECT_EQ(error_of(style),
            "width: expected a length from 36 pt (0.5 in) to 2880 pt (40 in)");
  style.width_pt = 252.0;
  style.height_pt = NAN;
  EXPECT_EQ(error_of(style).rfind("height: expected", 0), 0u);
  style.height_pt.reset();
  style.font_size_pt = 3.0;
  EXPECT_EQ(error_of(style), "font_size: expected points from 4 to 36");
  style.font_size_pt = 8.0;
  style.dpi = 2000.0;
  EXPECT_EQ(error_of(style), "dpi: expected a number from 10 to 1200");
  style.dpi = 300.0;
  EXPECT_EQ(error_of(style), "valid");
}

}  // namespace
}  // namespace safetrack
