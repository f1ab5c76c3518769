#include "render/animation/gif_sink.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "render/animation/animation.h"
#include "render/codec/gif_reader.h"
#include "render/codec/palette.h"
#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

struct TestRun {
  World world;
  TrajectoryRecord record;
  FrameStyle style;
};

TestRun SmallRun(int steps) {
  TestRun run;
  run.world.obstacles = {{-2.0, -2.0, 0.5}, {1.0, 2.0, 0.5}};
  for (int k = 0; k <= steps; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.5 * k;
    const double a = 0.2 * k;
    s.pose = {2.0 * std::cos(a), 1.5 * std::sin(a), a + M_PI / 2};
    s.reference = {2.0 * std::cos(a + 0.1), 1.5 * std::sin(a + 0.1), a};
    s.has_control = k < steps;
    s.control = {0.5, 0.1 * k};
    s.plan_poses = {{s.pose.x + 0.1, s.pose.y + 0.2, 0}};
    run.record.samples.push_back(s);
  }
  run.style.width_px = 200;
  run.style.height_px = 180;
  run.style.font_size_px = 9;
  return run;
}

fs::path TempPath(const std::string& name) {
  return fs::temp_directory_path() /
         ("safetrack_gif_test_" + std::to_string(::getpid()) + "_" + name);
}

DecodedGif WriteAndRead(const TestRun& run, const AnimationOptions& options,
                        const fs::path& path) {
  GifSink sink(path.string());
  RenderAnimation(run.world, run.record, run.style, options, &sink);
  return ReadGif(path.string());
}

TEST(GifSinkTest, FramesDelaysAndLoopReadBack) {
  const TestRun run = SmallRun(30);
  AnimationOptions options;
  options.fps = 15;
  const fs::path path = TempPath("a.gif");
  const DecodedGif gif = WriteAndRead(run, options, path);
  EXPECT_EQ(gif.width, 200);
  EXPECT_EQ(gif.height, 180);
  EXPECT_EQ(gif.loop_count, 0);  // forever
  ASSERT_EQ(gif.frames.size(), 31u);
  int total = 0;
  for (int delay : gif.delays_cs) {
    EXPECT_TRUE(delay == 6 || delay == 7) << delay;  // 100 / 15 alternates
    total += delay;
  }
  EXPECT_EQ(total, static_cast<int>(std::lround(100.0 * 31 / 15)));
  fs::remove(path);
}

// Samples unevenly spaced in time keep their timing: at the pace of the
// median spacing (0.5 s a frame at 10 fps: 10 cs), a gap of 2 s shows for
// 40 cs; evenly spaced samples are untouched.
TEST(GifSinkTest, UnevenTimesKeepTheirTiming) {
  TestRun run = SmallRun(20);
  for (int k = 11; k <= 20; ++k) run.record.samples[k].t_seconds += 1.5;
  AnimationOptions options;
  options.fps = 10;
  const fs::path path = TempPath("uneven.gif");
  const DecodedGif gif = WriteAndRead(run, options, path);
  ASSERT_EQ(gif.delays_cs.size(), 21u);
  for (int k = 0; k < 21; ++k) {
    EXPECT_EQ(gif.delays_cs[k], k == 10 ? 40 : 10) << "frame " << k;
  }
  fs::remove(path);
  // The end times themselves: every stride-th sample, the last frame one
  // spacing long; a burst of samples faster than a centisecond still gives
  // each frame 1 cs.
  const std::vector<double> times = {0.0, 0.5, 1.0, 3.0, 3.5, 3.5001, 4.0};
  EXPECT_EQ(FrameEndsCs(times, {0, 2, 4, 6}, 2, 10.0),
            (std::vector<int>{10, 35, 40, 50}));
  EXPECT_EQ(FrameEndsCs(times, {0, 1, 2, 3, 4, 5, 6}, 1, 10.0),
            (std::vector<int>{10, 20, 60, 70, 71, 80, 90}));
  EXPECT_TRUE(FrameEndsCs({0.0, 0.1, 0.2, 0.3}, {0, 1, 2, 3}, 1, 15.0).empty());
}

TEST(GifSinkTest, DecodedFramesMatchTheDrawnFrames) {
  const TestRun run = SmallRun(12);
  const fs::path path = TempPath("b.gif");
  const DecodedGif gif = WriteAndRead(run, AnimationOptions{}, path);
  ASSERT_EQ(gif.frames.size(), 13u);
  for (int k = 0; k <= 12; ++k) {
    const ImageRgba drawn = RenderFrame(run.world, run.record, k, run.style);
    double squared = 0.0;
    int largest = 0;
    for (std::size_t i = 0; i < drawn.pixels.size(); i += 4) {
      for (int c = 0; c < 3; ++c) {
        const int d = int(drawn.pixels[i + c]) - gif.frames[k].pixels[i + c];
        squared += d * d;
        largest = std::max(largest, std::abs(d));
      }
    }
    const double rms = std::sqrt(squared / (3.0 * drawn.width * drawn.height));
    EXPECT_LT(rms, 1.0) << "frame " << k;
    // No pixel far off: an antialiased edge may land on a palette colour
    // up to 27 levels away; a wrong disposal or offset is 100 and more.
    EXPECT_LE(largest, 32) << "frame " << k;
    // Flat scene colours are exact: the white background stays 255.
    EXPECT_EQ(gif.frames[k].At(1, drawn.height - 2),
              (Color{255, 255, 255, 255}));
  }
  fs::remove(path);
}

TEST(GifSinkTest, StrideLoopCountAndIdenticalFramesMerge) {
  TestRun run = SmallRun(20);
  for (int k = 5; k <= 9; ++k) run.record.samples[k] = run.record.samples[4];
  for (int k = 5; k <= 9; ++k) run.record.samples[k].step = 4;  // same frame
  AnimationOptions options;
  options.fps = 10;
  options.loop_count = 3;
  const fs::path path = TempPath("c.gif");
  const DecodedGif gif = WriteAndRead(run, options, path);
  EXPECT_EQ(gif.loop_count, 3);
  // Steps 4-9 draw the same picture: one GIF frame shown 6 times as long.
  EXPECT_EQ(gif.frames.size(), 21u - 5u);
  EXPECT_EQ(gif.delays_cs[4], 60);
  options.stride = 4;
  options.loop_count = 1;
  const DecodedGif strided = WriteAndRead(SmallRun(20), options, path);
  EXPECT_EQ(strided.frames.size(), 6u);  // steps 0, 4, ..., 20
  EXPECT_EQ(strided.loop_count, 1);      // no loop extension: plays once
  fs::remove(path);
}

TEST(GifSinkTest, SameInputSameBytesWhateverTheThreadCount) {
  const TestRun run = SmallRun(25);
  AnimationOptions options;
  options.threads = 1;
  const fs::path one = TempPath("one.gif"), two = TempPath("two.gif");
  WriteAndRead(run, options, one);
  options.threads = 3;
  WriteAndRead(run, options, two);
  EXPECT_EQ(ReadFile(one.string()), ReadFile(two.string()));
  fs::remove(one);
  fs::remove(two);
}

TEST(GifSinkTest, OrderedDitheringStaysCloseAndDeterministic) {
  const TestRun run = SmallRun(8);
  AnimationOptions options;
  options.dither = true;
  const fs::path a = TempPath("dither_a.gif"), b = TempPath("dither_b.gif");
  const DecodedGif gif = WriteAndRead(run, options, a);
  options.threads = 1;
  WriteAndRead(run, options, b);
  EXPECT_EQ(ReadFile(a.string()), ReadFile(b.string()));
  ASSERT_EQ(gif.frames.size(), 9u);
  const ImageRgba drawn = RenderFrame(run.world, run.record, 8, run.style);
  double squared = 0.0;
  for (std::size_t i = 0; i < drawn.pixels.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      const int d = int(drawn.pixels[i + c]) - gif.frames[8].pixels[i + c];
      squared += d * d;
    }
  }
  EXPECT_LT(std::sqrt(squared / (3.0 * drawn.width * drawn.height)), 4.0);
  fs::remove(a);
  fs::remove(b);
}

TEST(GifSinkTest, UnwritablePathFailsCleanly) {
  const TestRun run = SmallRun(3);
  const fs::path blocker = TempPath("blocker");
  WriteFileAtomically(blocker.string(), "a file, not a folder");
  const std::string path = (blocker / "x.gif").string();
  GifSink sink(path);
  try {
    RenderAnimation(run.world, run.record, run.style, AnimationOptions{},
                    &sink);
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos)
        << error.what();
  }
  fs::remove(blocker);
}

TEST(GifSinkTest, NothingUnderTheFinalNameUntilFinished) {
  const fs::path path = TempPath("d.gif");
  {
    GifSink sink(path.string());
    FrameSetup setup;
    setup.width_px = 8;
    setup.height_px = 8;
    sink.Setup(setup);
    sink.AddFrame(ImageRgba(8, 8));
    EXPECT_FALSE(fs::exists(path));
  }  // abandoned without Finish()
  EXPECT_FALSE(fs::exists(path));
  for (const auto& entry : fs::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".d.gif.tmp"),
              std::string::npos);
  }
}

TEST(PaletteTest, KeepsExactColoursAndMapsThemToThemselves) {
  ColorHistogram histogram;
  for (int i = 0; i < 2000; ++i) {
    histogram.AddColor(PackRgb(i % 256, (i * 7) % 256, (i * 13) % 256), 1);
  }
  histogram.AddColor(PackRgb(255, 255, 255), 100000);
  const std::vector<Rgb> exact = {PackRgb(214, 39, 40), PackRgb(31, 119, 180)};
  const std::vector<Rgb> palette = BuildPalette(histogram, exact, 255);
  EXPECT_LE(palette.size(), 255u);
  EXPECT_EQ(palette, BuildPalette(histogram, exact, 255));  // deterministic
  PaletteMapper mapper(palette);
  for (Rgb color : {exact[0], exact[1], PackRgb(255, 255, 255)}) {
    EXPECT_EQ(palette[mapper.Index(color)], color);
  }
}

TEST(PaletteTest, SmallHistogramsAreKeptWhole) {
  ColorHistogram histogram;
  for (Rgb c : {1u, 2u, 3u, 0xABCDEFu}) histogram.AddColor(c, 5);
  const std::vector<Rgb> palette = BuildPalette(histogram, {}, 255);
  EXPECT_EQ(palette.size(), 4u);
}

}  // namespace
}  // namespace safetrack
