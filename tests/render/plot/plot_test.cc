#include "render/plot/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "render/plot/plot_draw.h"
#include "render/text/text_metrics.h"

namespace safetrack {
namespace {

TEST(NiceTicksTest, KnownRanges) {
  Ticks t = NiceTicks(0.0, 10.0, 5);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  EXPECT_EQ(t.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(t.decimals, 0);

  t = NiceTicks(-3.2, 3.2, 5);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  EXPECT_EQ(t.values, (std::vector<double>{-2, 0, 2}));

  t = NiceTicks(0.013, 0.087, 5);
  EXPECT_DOUBLE_EQ(t.step, 0.02);
  ASSERT_EQ(t.values.size(), 4u);
  EXPECT_NEAR(t.values[0], 0.02, 1e-15);
  EXPECT_NEAR(t.values[3], 0.08, 1e-15);
  EXPECT_EQ(t.decimals, 2);

  t = NiceTicks(0.0, 120.0, 7);
  EXPECT_DOUBLE_EQ(t.step, 20.0);
  EXPECT_EQ(t.values.size(), 7u);

  // Reversed bounds and a flat range.
  EXPECT_EQ(NiceTicks(10.0, 0.0, 5).values, NiceTicks(0.0, 10.0, 5).values);
  EXPECT_EQ(NiceTicks(4.0, 4.0, 5).values, (std::vector<double>{4.0}));
  EXPECT_TRUE(NiceTicks(NAN, 1.0, 5).values.empty());
}

TEST(NiceTicksTest, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  for (double hi : {0.7, 3.0, 13.0, 240.0, 1e5, 0.004}) {
    for (int target : {2, 4, 6, 9}) {
      const Ticks t = NiceTicks(0.0, hi, target);
      const double mantissa =
          t.step / std::pow(10.0, std::floor(std::log10(t.step)));
      EXPECT_TRUE(std::fabs(mantissa - 1) < 1e-9 ||
                  std::fabs(mantissa - 2) < 1e-9 ||
                  std::fabs(mantissa - 5) < 1e-9)
          << hi << " " << target << " " << t.step;
      for (double v : t.values) {
        EXPECT_GE(v, -1e-12);
        EXPECT_LE(v, hi * (1 + 1e-12));
      }
      EXPECT_GE(t.values.size(), 2u);
    }
  }
}

TEST(FormatTickTest, MinusSignAndNoNegativeZero) {
  EXPECT_EQ(FormatTick(-2.0, 0), "\u22122");
  EXPECT_EQ(FormatTick(-0.0, 1), "0.0");
  EXPECT_EQ(FormatTick(-1e-17, 2), "0.00");
  EXPECT_EQ(FormatTick(0.30000000000000004, 1), "0.3");
  EXPECT_EQ(FormatTick(1500.0, 0), "1500");
}

TEST(AxesTransformTest, RoundTripsAndPutsYUp) {
  const AxesTransform t({50, 20, 200, 100}, -3.0, 3.0, 0.0, 2.0);
  const Point corner = t.ToPage(-3.0, 0.0);
  EXPECT_DOUBLE_EQ(corner.x, 50.0);
  EXPECT_DOUBLE_EQ(corner.y, 120.0);  // y_min is at the bottom of the box
  const Point top_right = t.ToPage(3.0, 2.0);
  EXPECT_DOUBLE_EQ(top_right.x, 250.0);
  EXPECT_DOUBLE_EQ(top_right.y, 20.0);
  for (double x : {-2.5, 0.0, 1.7}) {
    for (double y : {0.1, 1.0, 1.9}) {
      const Point back = t.ToData(t.ToPage(x, y));
      EXPECT_NEAR(back.x, x, 1e-12);
      EXPECT_NEAR(back.y, y, 1e-12);
    }
  }
}

TEST(ColormapTest, EndsMatchMatplotlib) {
  EXPECT_EQ(ColormapColor(Colormap::kViridis, 0.0), (Color{68, 1, 84, 255}));
  EXPECT_EQ(ColormapColor(Colormap::kViridis, 1.0), (Color{253, 231, 37, 255}));
  EXPECT_EQ(ColormapColor(Colormap::kViridis, 2.0),
            ColormapColor(Colormap::kViridis, 1.0));
  EXPECT_EQ(ColormapColor(Colormap::kMagma, 0.0), (Color{0, 0, 4, 255}));
}

// The page box of a text item, as the renderers place it.
Rect TextBox(const TextItem& item, const TextMetrics& metrics) {
  const double w = metrics.WidthPx(item.text, item.size_px);
  const double a = metrics.AscentPx(item.size_px);
  const double d = metrics.DescentPx(item.size_px);
  double x0 = 0, y0 = 0;
  switch (item.anchor) {
    case TextAnchor::kTopLeft:
      x0 = 0, y0 = 0;
      break;
    case TextAnchor::kTopCenter:
      x0 = -w / 2, y0 = 0;
      break;
    case TextAnchor::kTopRight:
      x0 = -w, y0 = 0;
      break;
    case TextAnchor::kCenter:
      x0 = -w / 2, y0 = -(a + d) / 2;
      break;
    case TextAnchor::kCenterLeft:
      x0 = 0, y0 = -(a + d) / 2;
      break;
    case TextAnchor::kCenterRight:
      x0 = -w, y0 = -(a + d) / 2;
      break;
    case TextAnchor::kBottomCenter:
      x0 = -w / 2, y0 = -(a + d);
      break;
    case TextAnchor::kBottomLeft:
      x0 = 0, y0 = -(a + d);
      break;
    case TextAnchor::kBottomRight:
      x0 = -w, y0 = -(a + d);
      break;
  }
  const double r = item.rotation_degrees * 3.141592653589793 / 180;
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (double cx : {x0, x0 + w}) {
    for (double cy : {y0, y0 + a + d}) {
      const double px = cx * std::cos(r) + cy * std::sin(r);
      const double py = -cx * std::sin(r) + cy * std::cos(r);
      lo_x = std::min(lo_x, px), hi_x = std::max(hi_x, px);
      lo_y = std::min(lo_y, py), hi_y = std::max(hi_y, py);
    }
  }
  return {item.position.x + lo_x, item.position.y + lo_y, hi_x - lo_x,
          hi_y - lo_y};
}

bool Overlap(const Rect& a, const Rect& b) {
  constexpr double kSlack = 0.5;  // points: glyph boxes include side bearings
  return a.x + kSlack < b.x + b.width && b.x + kSlack < a.x + a.width &&
         a.y + kSlack < b.y + b.height && b.y + kSlack < a.y + a.height;
}

std::vector<Rect> TextBoxes(const Scene& scene) {
  const TextMetrics metrics;
  std::vector<Rect> boxes;
  for (const SceneItem& item : scene.items) {
    if (const auto* text = std::get_if<TextItem>(&item)) {
      boxes.push_back(TextBox(*text, metrics));
    }
  }
  return boxes;
}

void ExpectNoOverlappingText(const Scene& scene) {
  const std::vector<Rect> boxes = TextBoxes(scene);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Rect& b = boxes[i];
    EXPECT_GE(b.x, 0.0) << i;
    EXPECT_GE(b.y, 0.0) << i;
    EXPECT_LE(b.x + b.width, scene.width_px + 1e-9) << i;
    EXPECT_LE(b.y + b.height, scene.height_px + 1e-9) << i;
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      EXPECT_FALSE(Overlap(b, boxes[j])) << "texts " << i << " and " << j;
    }
  }
}

Figure TwoPanelFigure() {
  Figure figure;
  figure.height_pt = 360;
  figure.rows = 2;
  figure.share_x = true;
  figure.title = "Tracking error";
  std::vector<double> t, e, h;
  for (int k = 0; k <= 120; ++k) {
    t.push_back(0.1 * k);
    e.push_back(0.05 + 0.04 * std::sin(0.3 * k));
    h.push_back(-1200.0 + 25.0 * k);  // wide labels on the second panel
  }
  Axes& top = figure.AddAxes();
  top.y_label = "position error (m)";
  top.lines.push_back({t, e, kSeriesColors[0], "CEC"});
  std::vector<double> e_p = e;
  for (double& v : e_p) v *= 2;
  top.lines.push_back({t, e_p, kSeriesColors[1], "P"});
  Axes& bottom = figure.AddAxes();
  bottom.x_label = "time (s)";
  bottom.y_label = "heading error (rad)";
  bottom.lines.push_back({t, h, kSeriesColors[0], "CEC"});
  return figure;
}

TEST(BuildFigureSceneTest, LabelsNeverOverlapAndStayOnThePage) {
  ExpectNoOverlappingText(BuildFigureScene(TwoPanelFigure()));

  // Long category names are turned upright instead of colliding.
  Figure bars;
  Axes& axes = bars.AddAxes();
  axes.y_label = "mean position error (m)";
  for (int i = 0; i < 14; ++i) {
    axes.x_categories.push_back("case-" + std::to_string(i) + "-gamma-0.9");
  }
  BarSeries series;
  for (int i = 0; i < 14; ++i) {
    series.x.push_back(i);
    series.height.push_back(0.1 + 0.01 * i);
    series.error.push_back(0.01);
  }
  axes.bars.push_back(series);
  ExpectNoOverlappingText(BuildFigureScene(bars));
}

// The frame boxes of a scene's axes: their closed 4-point spines.
std::vector<Rect> FrameBoxes(const Scene& scene) {
  std::vector<Rect> frames;
  for (const SceneItem& item : scene.items) {
    const auto* path = std::get_if<PathItem>(&item);
    if (path && path->closed && !path->fill && path->points.size() == 4 &&
        path->stroke && path->stroke->width_px == 0.8) {
      frames.push_back({path->points[0].x, path->points[0].y,
                        path->points[1].x - path->points[0].x,
                        path->points[2].y - path->points[0].y});
    }
  }
  return frames;
}

// The box of the text item that says `text`.
std::optional<Rect> TextBoxOf(const Scene& scene, const std::string& text) {
  const TextMetrics metrics;
  for (const SceneItem& item : scene.items) {
    const auto* t = std::get_if<TextItem>(&item);
    if (t && t->text == text) return TextBox(*t, metrics);
  }
  return std::nullopt;
}

TEST(BuildFigureSceneTest, ALegendTooBigForAnyCornerGoesBelowTheAxes) {
  const std::string wide =
      "a legend entry far wider than a third of the page can hold";
  // Three panels in a row: the first one's legend would cover its
  // neighbour. One narrow panel filled with data: beside it would leave the
  // axes a sliver.
  Figure row;
  row.columns = 3;
  for (int p = 0; p < 3; ++p) {
    Axes& axes = row.AddAxes();
    axes.lines.push_back(
        {{0, 1, 2}, {0, 1, 2}, kSeriesColors[0], p == 0 ? wide : ""});
  }
  Figure narrow;
  narrow.width_pt = 252;
  narrow.height_pt = 200;
  Axes& axes = narrow.AddAxes();
  std::vector<double> x, y;
  for (int k = 0; k <= 40; ++k) {
    x.push_back(k), y.push_back(k % 2);  // every corner crossed
  }
  axes.lines.push_back({x, y, kSeriesColors[0], "position error of the run"});
  for (const Figure* figure : {&row, &narrow}) {
    const Scene scene = BuildFigureScene(*figure);
    ExpectNoOverlappingText(scene);
    const std::vector<Rect> frames = FrameBoxes(scene);
    ASSERT_EQ(frames.size(), figure->axes.size());
    const std::optional<Rect> entry =
        TextBoxOf(scene, figure->axes[0].lines[0].label);
    ASSERT_TRUE(entry.has_value());
    EXPECT_GE(entry->y, frames[0].y + frames[0].height);
    // The first panel's box is as wide as the others: nothing beside it.
    for (const Rect& frame : frames) {
      EXPECT_NEAR(frame.width, frames.back().width, 1.0);
    }
    if (figure == &narrow) {
      EXPECT_GT(frames[0].width, 0.6 * 252);
    }
  }
}

// A legend below one of several rows goes under the whole grid, so that
// its panel is as tall as the others.
TEST(BuildFigureSceneTest, ALegendUnderAGridLeavesItsPanelsEqual) {
  for (int with_legend : {0, 2}) {
    Figure figure;
    figure.width_pt = 252;
    figure.height_pt = 500;
    figure.rows = 3;
    for (int p = 0; p < 3; ++p) {
      Axes& axes = figure.AddAxes();
      axes.x_label = "x";
      axes.lines.push_back({{0, 1}, {0, 1}, kSeriesColors[0], "first series"});
      axes.lines.push_back({{0, 1}, {1, 0}, kSeriesColors[1], "second series"});
      axes.legend = p == with_legend ? LegendPlace::kBelow : LegendPlace::kNone;
    }
    const Scene scene = BuildFigureScene(figure);
    ExpectNoOverlappingText(scene);
    const std::vector<Rect> frames = FrameBoxes(scene);
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_NEAR(frames[2].height, frames[0].height, 1e-9) << with_legend;
    EXPECT_NEAR(frames[1].height, frames[0].height, 1e-9) << with_legend;
    const std::optional<Rect> entry = TextBoxOf(scene, "second series");
    ASSERT_TRUE(entry.has_value());
    EXPECT_GT(entry->y, frames[2].y + frames[2].height) << with_legend;
    EXPECT_LE(entry->y + entry->height, scene.height_px);
  }
}

// Wrapped axis titles: their lines apart (not merely touching, as boxes of
// exactly one line's height would), upright ones too.
TEST(BuildFigureSceneTest, WrappedAxisTitlesKeepTheirLinesApart) {
  Figure figure;
  figure.width_pt = 160;
  figure.height_pt = 120;
  Axes& axes = figure.AddAxes();
  axes.x_label = "difference in mean position error from the baseline (m)";
  axes.y_label = "difference in mean position error (m)";
  axes.lines.push_back({{0, 1}, {0, 1}, kSeriesColors[0], ""});
  const Scene scene = BuildFigureScene(figure);
  const TextMetrics metrics;
  std::vector<std::pair<std::string, Rect>> titles;
  for (const SceneItem& item : scene.items) {
    const auto* text = std::get_if<TextItem>(&item);
    if (text && text->text.find_first_of("abcdefghijklmnopqrstuvwxyz") !=
                    std::string::npos) {
      titles.push_back({text->text, TextBounds(*text, metrics)});
    }
  }
  ASSERT_GE(titles.size(), 4u);  // both titles wrapped
  for (std::size_t i = 0; i < titles.size(); ++i) {
    for (std::size_t j = i + 1; j < titles.size(); ++j) {
      EXPECT_FALSE(RectsOverlap(titles[i].second, titles[j].second))
          << titles[i].first << " / " << titles[j].first;
    }
  }
  ExpectNoOverlappingText(scene);
}

TEST(BuildFigureSceneTest, StackedPanelsShareTheirLeftEdgeAndHeight) {
  // The frames are the closed 4-point paths; both panels' boxes start at
  // the same x although their tick labels differ in width.
  const Scene scene = BuildFigureScene(TwoPanelFigure());
  std::vector<double> lefts;
  for (const SceneItem& item : scene.items) {
    const auto* path = std::get_if<PathItem>(&item);
    if (path && path->closed && !path->fill && path->points.size() == 4 &&
        path->stroke && path->stroke->width_px == 0.8) {
      lefts.push_back(path->points[0].x);
    }
  }
  ASSERT_EQ(lefts.size(), 2u);
  EXPECT_DOUBLE_EQ(lefts[0], lefts[1]);
  // And they are as tall as each other, although only the bottom one has
  // tick labels and an axis name under it.
  const std::vector<Rect> frames = FrameBoxes(scene);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_NEAR(frames[0].height, frames[1].height, 1e-9);
  EXPECT_LT(frames[0].y + frames[0].height, frames[1].y);
}

TEST(BuildFigureSceneTest, EqualAspectBoxIsSquareForASquareRange) {
  Figure figure;
  Axes& axes = figure.AddAxes();
  axes.equal_aspect = true;
  axes.x_min = -3, axes.x_max = 3, axes.y_min = -3, axes.y_max = 3;
  axes.lines.push_back({{-1, 1}, {-1, 1}});
  const Scene scene = BuildFigureScene(figure);
  for (const SceneItem& item : scene.items) {
    if (const auto* clip = std::get_if<ClipItem>(&item)) {
      if (!clip->rect_px) continue;
      EXPECT_NEAR(clip->rect_px->width, clip->rect_px->height, 1e-9);
      return;
    }
  }
  FAIL() << "no clip rectangle for the axes box";
}

TEST(BuildFigureSceneTest, LineBreaksAtNaNAndIsClippedToTheBox) {
  Figure figure;
  Axes& axes = figure.AddAxes();
  axes.x_min = 0, axes.x_max = 10;
  axes.lines.push_back({{0, 1, 2, 3, 4}, {0, 1, NAN, 3, 4}});
  const Scene scene = BuildFigureScene(figure);
  int polylines = 0;
  bool clipped = false;
  for (const SceneItem& item : scene.items) {
    if (const auto* clip = std::get_if<ClipItem>(&item)) {
      clipped = clip->rect_px.has_value();
    }
    const auto* path = std::get_if<PathItem>(&item);
    if (path && clipped && path->stroke &&
        path->stroke->color == kSeriesColors[0]) {
      ++polylines;
      EXPECT_EQ(path->points.size(), 2u);
    }
  }
  EXPECT_EQ(polylines, 2);
}

TEST(BuildFigureSceneTest, HeatmapBecomesAnImageWithAColourBar) {
  Figure figure;
  Axes& axes = figure.AddAxes();
  HeatmapSeries heat;
  heat.columns = 3;
  heat.rows = 2;
  heat.values = {0, 1, 2, 3, 4, NAN};
  heat.colorbar_label = "V";
  axes.heatmaps.push_back(heat);
  const Scene scene = BuildFigureScene(figure);
  std::vector<const ImageItem*> images;
  for (const SceneItem& item : scene.items) {
    if (const auto* image = std::get_if<ImageItem>(&item)) {
      images.push_back(image);
    }
  }
  ASSERT_EQ(images.size(), 2u);  // the cells and the colour ramp
  const ImageRgba& cells = *images[0]->image;
  ASSERT_EQ(cells.width, 3);
  ASSERT_EQ(cells.height, 2);
  // Row 0 (y_min) is the bottom image row; the NaN cell is transparent.
  EXPECT_EQ(cells.At(0, 1), ColormapColor(Colormap::kViridis, 0.0));
  EXPECT_EQ(cells.At(1, 0), ColormapColor(Colormap::kViridis, 1.0));
  EXPECT_EQ(cells.At(2, 0).a, 0);
  EXPECT_FALSE(images[0]->smooth);
}

TEST(BuildFigureSceneTest, RejectsMalformedFigures) {
  Figure figure;
  figure.AddAxes().lines.push_back({{0, 1}, {0}});
  EXPECT_THROW(BuildFigureScene(figure), std::invalid_argument);
  Figure crowded;
  crowded.AddAxes();
  crowded.AddAxes();
  EXPECT_THROW(BuildFigureScene(crowded), std::invalid_argument);
}

}  // namespace
}  // namespace safetrack
