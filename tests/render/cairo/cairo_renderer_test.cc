#include "render/cairo/cairo_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/animation/animation.h"
#include "render/animation/frame_scene.h"
#include "render/codec/png_io.h"
#include "render/text/freetype_face.h"
#include "src/base/input_error.h"
#include "src/scenario/scenario.h"
#include "tests/support/golden_frames.h"

namespace safetrack {
namespace {

constexpr Color kWhite{255, 255, 255, 255};

TEST(CairoRendererTest, DrawsFlatColoursAtKnownPixels) {
  CairoRenderer renderer;
  renderer.Clear(100, 80, kWhite);
  renderer.DrawCircle({30, 40}, 15, Color{127, 127, 127, 255}, std::nullopt);
  renderer.DrawPath({{60, 10}, {90, 10}, {90, 30}, {60, 30}}, true,
                    Color{214, 39, 40, 255}, std::nullopt);
  const ImageRgba image = renderer.TakeImage();
  ASSERT_EQ(image.width, 100);
  ASSERT_EQ(image.height, 80);
  EXPECT_EQ(image.At(30, 40), (Color{127, 127, 127, 255}));
  EXPECT_EQ(image.At(75, 20), (Color{214, 39, 40, 255}));
  EXPECT_EQ(image.At(2, 2), kWhite);
  EXPECT_EQ(image.At(30, 60), kWhite);  // just outside the disc
}

TEST(CairoRendererTest, TranslucentFillBlendsOverTheBackground) {
  CairoRenderer renderer;
  renderer.Clear(20, 20, kWhite);
  renderer.DrawPath({{0, 0}, {20, 0}, {20, 20}, {0, 20}}, true,
                    Color{0, 0, 0, 128}, std::nullopt);
  const Color c = renderer.TakeImage().At(10, 10);
  EXPECT_NEAR(c.r, 127, 1);
  EXPECT_EQ(c.a, 255);
}

// The ink of `image` (pixels darker than mid grey) cropped to its bounding
// box: width, height and the mask, row by row.
struct Ink {
  int width = 0;
  int height = 0;
  std::vector<bool> mask;
};

template <typename Dark>
Ink InkOf(int width, int height, Dark dark) {
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!dark(x, y)) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x);
      y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  Ink ink;
  if (x1 < 0) return ink;
  ink.width = x1 - x0 + 1;
  ink.height = y1 - y0 + 1;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) ink.mask.push_back(dark(x, y));
  }
  return ink;
}

// The text as FreeType rasterizes the embedded font itself (unhinted, the
// glyphs placed by their advances as the renderers place them), on a white
// canvas.
Ink FreeTypeInk(const std::string& text, int size_px) {
  const EmbeddedFontFace font;
  FT_Face face = font.face();
  EXPECT_EQ(FT_Set_Pixel_Sizes(face, 0, size_px), 0);
  const int width = 400, height = 120, baseline = 90;
  std::vector<int> coverage(width * height, 0);
  double pen = 10.0;
  for (const char c : text) {
    EXPECT_EQ(FT_Load_Char(face, c, FT_LOAD_RENDER | FT_LOAD_NO_HINTING), 0);
    const FT_GlyphSlot glyph = face->glyph;
    const FT_Bitmap& bitmap = glyph->bitmap;
    for (unsigned row = 0; row < bitmap.rows; ++row) {
      for (unsigned col = 0; col < bitmap.width; ++col) {
        const int x = static_cast<int>(pen) + glyph->bitmap_left + col;
        const int y = baseline - glyph->bitmap_top + row;
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        coverage[y * width + x] =
            std::max(coverage[y * width + x],
                     static_cast<int>(bitmap.buffer[row * bitmap.pitch + col]));
      }
    }
    pen += glyph->advance.x / 64.0;
  }
  return InkOf(width, height,
               [&](int x, int y) { return coverage[y * width + x] >= 128; });
}

// Cairo draws text with the embedded font, not whatever fontconfig would
// pick: its glyphs are the shapes FreeType makes of that font (the same ink
// box within a pixel, nine tenths of the ink shared). DejaVu Serif or
// Liberation Sans, the usual fallbacks, differ by more.
TEST(CairoRendererTest, TextUsesTheEmbeddedFont) {
  const std::string text = "Rg&Q7w";
  CairoRenderer renderer;
  renderer.Clear(400, 120, kWhite);
  renderer.DrawText({10, 10}, text, 64, Color{0, 0, 0, 255},
                    TextAnchor::kTopLeft, 0.0);
  const ImageRgba image = renderer.TakeImage();
  const Ink drawn =
      InkOf(400, 120, [&](int x, int y) { return image.At(x, y).r < 128; });
  const Ink reference = FreeTypeInk(text, 64);
  ASSERT_GT(reference.width, 100);
  EXPECT_NEAR(drawn.width, reference.width, 1);
  EXPECT_NEAR(drawn.height, reference.height, 1);
  int both = 0, either = 0;
  const int w = std::min(drawn.width, reference.width);
  const int h = std::min(drawn.height, reference.height);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool a = drawn.mask[y * drawn.width + x];
      const bool b = reference.mask[y * reference.width + x];
      both += a && b;
      either += a || b;
    }
  }
  EXPECT_GT(static_cast<double>(both) / either, 0.9);
}

TEST(CairoRendererTest, LayersRestoreExactly) {
  CairoRenderer renderer;
  renderer.Clear(30, 30, kWhite);
  renderer.DrawCircle({15, 15}, 8, Color{10, 20, 30, 255}, std::nullopt);
  const std::vector<unsigned char> layer = renderer.SaveLayer();
  const ImageRgba before = renderer.TakeImage();
  renderer.DrawCircle({5, 5}, 4, Color{200, 0, 0, 255}, std::nullopt);
  renderer.RestoreLayer(layer);
  EXPECT_EQ(renderer.TakeImage().pixels, before.pixels);
}

// A frame of a fixed run against the committed golden image. Text is drawn
// with the embedded font and fixed font options, so this holds whatever the
// machine's font configuration; the tolerance absorbs differences in
// antialiasing between Cairo and pixman builds.
TEST(CairoRendererTest, FrameMatchesTheGoldenImage) {
  TrajectoryRecord record;
  for (int k = 0; k <= 20; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.5 * k;
    const double a = 0.15 * k;
    s.pose = {2.0 * std::cos(a) - 0.1, 2.0 * std::sin(a), a + M_PI / 2};
    s.reference = {2.0 * std::cos(a + 0.1), 2.0 * std::sin(a + 0.1),
                   a + 0.1 + M_PI / 2};
    s.has_control = k < 20;
    s.control = {0.6, 0.3};
    s.requested = s.control;
    if (k == 12) {
      s.plan_poses = {{s.pose.x - 0.2, s.pose.y + 0.3, 0},
                      {s.pose.x - 0.5, s.pose.y + 0.5, 0}};
    }
    record.samples.push_back(s);
  }
  World world;
  world.obstacles = {{-2.0, -2.0, 0.5}, {1.0, 2.0, 0.5}};
  RenderSettings settings;
  settings.width_px = 320;
  settings.height_px = 320;
  const FrameStyle style = MakeFrameStyle(settings, 0.15);
  const ImageRgba frame = RenderFrame(world, record, 12, style);
  const std::string golden_path =
      SAFETRACK_SOURCE_DIR "/tests/golden/frame_320.png";
  test_support::OfferGoldenCandidate(frame, "frame_320.png");
  const ImageRgba golden = ReadPng(golden_path);
  ASSERT_EQ(golden.width, frame.width);
  ASSERT_EQ(golden.height, frame.height);
  int differing = 0;
  int largest = 0;
  for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
    const int d = std::abs(int(frame.pixels[i]) - int(golden.pixels[i]));
    largest = std::max(largest, d);
    differing += d > 24;
  }
  EXPECT_LT(differing, static_cast<int>(frame.pixels.size() / 200))
      << "largest channel difference " << largest;
}

// What is drawn is what is used: the ring round an obstacle in a frame is
// the clearance the controller keeps (cec.margin plus 3 sigma_p, 0.16 m by
// default), not cec.margin alone, measured in pixels along a ray from the
// obstacle's centre.
TEST(CairoRendererTest, TheMarginRingIsTheClearanceTheControllerKeeps) {
  const Scenario scenario = DefaultScenario();
  const double kept_m =
      scenario.cec.margin_m +
      scenario.cec.margin_sigma_multiple * PositionSigma(scenario);
  ASSERT_NEAR(DrawnMargin(scenario), kept_m, 1e-12);
  ASSERT_GT(kept_m - scenario.cec.margin_m, 0.1);
  TrajectoryRecord record;
  for (int k = 0; k < 2; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.5 * k;
    s.pose = {0.1 * k, -0.5, 0.0};
    s.reference = s.pose;
    s.has_control = k == 0;
    record.samples.push_back(s);
  }
  RenderSettings settings;
  settings.width_px = 600;
  settings.height_px = 600;
  const FrameStyle style = MakeFrameStyle(settings, DrawnMargin(scenario));
  const ImageRgba frame = RenderFrame(scenario.world, record, 1, style);
  const Scene scene = BuildStaticScene(scenario.world, record, style);
  const ViewTransform view(scene.view, frame.width, frame.height);
  const CircleObstacle& obstacle = scenario.world.obstacles.front();
  const Point centre = view.ToPixel({obstacle.center_x, obstacle.center_y});
  // Upwards from the centre: the obstacle, the ring, then the ground.
  const int x = static_cast<int>(std::lround(centre.x));
  const Color ground =
      frame.At(x, static_cast<int>(centre.y) -
                      static_cast<int>(3 * view.pixels_per_metre()));
  int edge = 0;
  for (int r = static_cast<int>(obstacle.radius * view.pixels_per_metre());
       r < 2 * view.pixels_per_metre(); ++r) {
    if (frame.At(x, static_cast<int>(std::lround(centre.y)) - r) == ground) {
      edge = r;
      break;
    }
  }
  const double expected_px =
      (obstacle.radius + kept_m) * view.pixels_per_metre();
  EXPECT_NEAR(edge, expected_px, 1.5)
      << "cec.margin alone would be "
      << (obstacle.radius + scenario.cec.margin_m) * view.pixels_per_metre();
}

TEST(PngIoTest, RoundTripsAndRejectsGarbage) {
  ImageRgba image(7, 5);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<std::uint8_t>(i * 37);
  }
  const std::string bytes = EncodePng(image);
  EXPECT_EQ(EncodePng(image), bytes);  // deterministic
  const ImageRgba back = DecodePng(bytes, "mem.png");
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_THROW(DecodePng("not a png at all", "x.png"), InputError);
  EXPECT_THROW(DecodePng(bytes.substr(0, bytes.size() / 2), "cut.png"),
               InputError);
}

}  // namespace
}  // namespace safetrack
