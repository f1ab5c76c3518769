#include "render/codec/gif_encoder.h"

#include <fcntl.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "render/codec/gif_reader.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "tests/support/require.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 40;
constexpr int kHeight = 30;
constexpr int kFrames = 120;

GifStreamOptions Options(int threads) {
  GifStreamOptions options;
  options.width_px = kWidth;
  options.height_px = kHeight;
  options.loop_count = 0;
  options.threads = threads;
  for (Rgb i = 0; i < 200; ++i) options.palette.push_back(i * 0x010101);
  return options;
}

// Frame f: a random rectangle of random indices (some transparent, 200).
GifImage Frame(std::mt19937* random, int f) {
  GifImage image;
  if (f == 0) {
    image.width = kWidth;
    image.height = kHeight;
  } else {
    image.left = static_cast<int>((*random)() % kWidth);
    image.top = static_cast<int>((*random)() % kHeight);
    image.width = 1 + static_cast<int>((*random)() % (kWidth - image.left));
    image.height = 1 + static_cast<int>((*random)() % (kHeight - image.top));
  }
  image.delay_cs = 6 + f % 2;
  image.indices.resize(static_cast<std::size_t>(image.width) * image.height);
  for (auto& index : image.indices) {
    index = static_cast<std::uint8_t>((*random)() % 201);
  }
  return image;
}

std::string Encode(int threads, const std::string& name) {
  const fs::path path = fs::temp_directory_path() / name;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  EXPECT_GE(fd, 0);
  GifEncoder encoder(fd, path.string(), Options(threads));
  std::mt19937 random(7);
  for (int f = 0; f < kFrames; ++f) {
    GifImage image = Frame(&random, f);
    encoder.Add(&image);
  }
  encoder.Finish();
  return path.string();
}

TEST(GifEncoderTest, SameBytesWhateverTheThreadCount) {
  const std::string one = ReadFile(Encode(1, "gif_encoder_1.gif"));
  EXPECT_EQ(ReadFile(Encode(2, "gif_encoder_2.gif")), one);
  EXPECT_EQ(ReadFile(Encode(4, "gif_encoder_4.gif")), one);
}

TEST(GifEncoderTest, FramesDecodeInOrderWithTheirPixels) {
  const DecodedGif gif = ReadGif(Encode(3, "gif_encoder_3.gif"));
  ASSERT_EQ(gif.image_blocks, kFrames);
  EXPECT_EQ(gif.loop_count, 0);
  // Replay the frames over a shown image of palette indices.
  std::mt19937 random(7);
  std::vector<int> shown(kWidth * kHeight, -1);
  for (int f = 0; f < kFrames; ++f) {
    const GifImage image = Frame(&random, f);
    EXPECT_EQ(gif.delays_cs[f], image.delay_cs);
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const int index = image.indices[y * image.width + x];
        if (index != 200)
          shown[(image.top + y) * kWidth + image.left + x] = index;
      }
    }
    // Every pixel shown so far, in every channel (the palette is grey:
    // index i is (i, i, i)).
    int wrong = 0;
    for (int p = 0; p < kWidth * kHeight; ++p) {
      if (shown[p] < 0) continue;
      for (int c = 0; c < 3; ++c) {
        wrong += gif.frames[f].pixels[4 * p + c] != shown[p];
      }
      wrong += gif.frames[f].pixels[4 * p + 3] != 255;
    }
    EXPECT_EQ(wrong, 0) << "frame " << f;
  }
}

TEST(GifEncoderTest, AbandonedMidwayStopsWithoutWriting) {
  const fs::path path = fs::temp_directory_path() / "gif_encoder_abandoned.gif";
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  ASSERT_GE(fd, 0);
  {
    GifEncoder encoder(fd, path.string(), Options(2));
    std::mt19937 random(7);
    for (int f = 0; f < 40; ++f) {
      GifImage image = Frame(&random, f);
      encoder.Add(&image);
    }
  }  // no Finish: the threads stop and the file is closed
  EXPECT_LT(fs::file_size(path),
            ReadFile(Encode(1, "gif_encoder_1.gif")).size());
}

TEST(GifEncoderTest, AFullDiskIsAnInputErrorNamingTheFile) {
  const int fd = ::open("/dev/full", O_WRONLY);
  if (fd < 0) SAFETRACK_SKIP_OR_FAIL("no /dev/full");
  try {
    GifEncoder encoder(fd, "out/animation.gif", Options(2));
    FAIL() << "writing to /dev/full succeeded";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("out/animation.gif: cannot write"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace safetrack
