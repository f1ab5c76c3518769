#include "render/cairo/cairo_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/animation/animation.h"
#include "render/animation/frame_scene.h"
#include "render/codec/png_io.h"
#include "src/base/input_error.h"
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

TEST(CairoRendererTest, TextUsesTheEmbeddedFont) {
  CairoRenderer renderer;
  renderer.Clear(120, 40, kWhite);
  renderer.DrawText({4, 4}, "t = 12.5 s", 16, Color{0, 0, 0, 255},
                    TextAnchor::kTopLeft, 0.0);
  const ImageRgba image = renderer.TakeImage();
  int dark = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 120; ++x) dark += image.At(x, y).r < 128;
  }
  EXPECT_GT(dark, 40);   // glyphs were drawn
  EXPECT_LT(dark, 800);  // and only glyphs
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
