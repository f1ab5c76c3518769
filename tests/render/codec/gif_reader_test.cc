#include "render/codec/gif_reader.h"

#include <gif_lib.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

// A GIF written with giflib directly: `frames` frames of one pixel each on
// a canvas of `side` x `side`, a few hundred bytes however large the canvas.
std::string TinyFramesOnACanvas(int side, int frames) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("safetrack_gif_reader_test_" + std::to_string(::getpid()) + ".gif"))
          .string();
  int error = 0;
  GifFileType* gif = EGifOpenFileName(path.c_str(), false, &error);
  EXPECT_NE(gif, nullptr);
  GifColorType colors[2] = {{0, 0, 0}, {255, 255, 255}};
  ColorMapObject* map = GifMakeMapObject(2, colors);
  EGifSetGifVersion(gif, true);
  EXPECT_EQ(EGifPutScreenDesc(gif, side, side, 1, 0, map), GIF_OK);
  GifPixelType pixel = 1;
  for (int i = 0; i < frames; ++i) {
    EXPECT_EQ(EGifPutImageDesc(gif, i % side, 0, 1, 1, false, nullptr), GIF_OK);
    EXPECT_EQ(EGifPutLine(gif, &pixel, 1), GIF_OK);
  }
  EGifCloseFile(gif, &error);
  GifFreeMapObject(map);
  return path;
}

TEST(GifReaderTest, ReadsFramesOnTheirCanvas) {
  const std::string path = TinyFramesOnACanvas(16, 3);
  const DecodedGif gif = ReadGif(path);
  std::filesystem::remove(path);
  EXPECT_EQ(gif.width, 16);
  EXPECT_EQ(gif.height, 16);
  ASSERT_EQ(gif.frames.size(), 3u);
  EXPECT_EQ(gif.frames[2].pixels[4 * 2], 255);  // the third frame's pixel
}

// 100 one-pixel frames on an 8000 x 8000 canvas: a file of about a
// kilobyte that would hold 25 GB of decoded frames (snapshot check took
// over 4 GB before it was refused).
TEST(GifReaderTest, RefusesWhatWouldDecodeToGigabytes) {
  const std::string path = TinyFramesOnACanvas(8000, 100);
  EXPECT_LT(std::filesystem::file_size(path), 4096u);
  try {
    ReadGif(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("100 frames of 8000 x 8000 pixels would take over "
                        "1 GiB decoded (at most 4 frames of that size)"),
              std::string::npos)
        << error.what();
  }
  std::filesystem::remove(path);
}

// An interlaced image is written in its four passes (rows 0, 8, ...; 4, 12,
// ...; 2, 6, ...; 1, 3, ...) and read back in row order.
TEST(GifReaderTest, ReadsInterlacedImagesInRowOrder) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("safetrack_gif_interlaced_" + std::to_string(::getpid()) + ".gif"))
          .string();
  int error = 0;
  GifFileType* gif = EGifOpenFileName(path.c_str(), false, &error);
  ASSERT_NE(gif, nullptr);
  GifColorType colors[16];
  for (int i = 0; i < 16; ++i) {
    colors[i] = {static_cast<GifByteType>(16 * i), 0, 0};
  }
  ColorMapObject* map = GifMakeMapObject(16, colors);
  EXPECT_EQ(EGifPutScreenDesc(gif, 4, 11, 4, 0, map), GIF_OK);
  EXPECT_EQ(EGifPutImageDesc(gif, 0, 0, 4, 11, true, nullptr), GIF_OK);
  const int offsets[] = {0, 4, 2, 1}, jumps[] = {8, 8, 4, 2};
  for (int pass = 0; pass < 4; ++pass) {
    for (int y = offsets[pass]; y < 11; y += jumps[pass]) {
      GifPixelType row[4] = {static_cast<GifPixelType>(y), 0, 0, 0};
      EXPECT_EQ(EGifPutLine(gif, row, 4), GIF_OK);
    }
  }
  EGifCloseFile(gif, &error);
  GifFreeMapObject(map);
  const DecodedGif decoded = ReadGif(path);
  std::filesystem::remove(path);
  ASSERT_EQ(decoded.frames.size(), 1u);
  for (int y = 0; y < 11; ++y) {
    EXPECT_EQ(decoded.frames[0].pixels[4 * (y * 4)], 16 * y) << "row " << y;
  }
}

// An image descriptor of 65535 x 65535 in a 270-byte file: giflib's
// DGifSlurp asked for its 4 GB raster before reading a pixel.
TEST(GifReaderTest, RefusesAnImageLargerThanACanvasMayBe) {
  std::string bytes = "GIF89a";
  bytes += std::string("\x10\x00\x10\x00\x80\x00\x00", 7);  // 16 x 16
  bytes += std::string("\x00\x00\x00\xff\xff\xff", 6);
  bytes += std::string("\x2c\x00\x00\x00\x00\xff\xff\xff\xff\x00", 10);
  bytes += std::string("\x02\x02\x44\x01\x00", 5);
  bytes += ";";
  try {
    DecodeGif(bytes, "huge_image.gif");
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "huge_image.gif: GIF image too large");
  }
}

// Frames drawn with each disposal (none, to background, to previous) and
// a transparent colour: the stream shows what DecodeGif shows, and every
// pixel that moved between two frames lies in the stream's changed().
TEST(GifFrameStreamTest, ChangedHoldsEveryPixelThatMoved) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("safetrack_gif_stream_" + std::to_string(::getpid()) + ".gif"))
          .string();
  int error = 0;
  GifFileType* gif = EGifOpenFileName(path.c_str(), false, &error);
  ASSERT_NE(gif, nullptr);
  GifColorType colors[4] = {{0, 0, 0}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
  ColorMapObject* map = GifMakeMapObject(4, colors);
  EGifSetGifVersion(gif, true);
  ASSERT_EQ(EGifPutScreenDesc(gif, 12, 10, 2, 0, map), GIF_OK);
  struct Image {
    int left, top, width, height, disposal, color;
  };
  const Image images[] = {
      {0, 0, 12, 10, DISPOSAL_UNSPECIFIED, 1},
      {2, 3, 4, 2, DISPOSE_BACKGROUND, 2},
      {7, 1, 3, 5, DISPOSE_PREVIOUS, 3},
      {1, 6, 2, 2, DISPOSE_DO_NOT, 2},
      {9, 8, 5, 5, DISPOSAL_UNSPECIFIED, 3},  // partly off the canvas
  };
  for (const Image& image : images) {
    GraphicsControlBlock control{image.disposal, false, 4, 0};
    GifByteType extension[4];
    EGifGCBToExtension(&control, extension);
    ASSERT_EQ(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, extension),
              GIF_OK);
    ASSERT_EQ(EGifPutImageDesc(gif, image.left, image.top, image.width,
                               image.height, false, nullptr),
              GIF_OK);
    for (int y = 0; y < image.height; ++y) {
      // Index 0, transparent, in every third pixel.
      std::vector<GifPixelType> row(image.width);
      for (int x = 0; x < image.width; ++x) {
        row[x] = (x + y) % 3 == 0 ? 0 : image.color;
      }
      ASSERT_EQ(EGifPutLine(gif, row.data(), image.width), GIF_OK);
    }
  }
  EGifCloseFile(gif, &error);
  GifFreeMapObject(map);
  const DecodedGif decoded = ReadGif(path);
  GifFrameStream stream(ReadFile(path), path);
  std::filesystem::remove(path);
  ASSERT_EQ(stream.frame_count(), 5);
  ASSERT_EQ(decoded.frames.size(), 5u);
  ImageRgba previous(12, 10);
  for (int f = 0; f < 5; ++f) {
    ASSERT_TRUE(stream.Next()) << f;
    EXPECT_EQ(stream.canvas().pixels, decoded.frames[f].pixels) << f;
    EXPECT_EQ(stream.delay_cs(), 4);
    const PixelRect changed = stream.changed();
    int moved = 0;
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 12; ++x) {
        if (stream.canvas().At(x, y) == previous.At(x, y)) continue;
        ++moved;
        EXPECT_TRUE(x >= changed.left && x <= changed.right &&
                    y >= changed.top && y <= changed.bottom)
            << "frame " << f << " pixel " << x << "," << y;
      }
    }
    EXPECT_GT(moved, 0) << f;
    EXPECT_LE(changed.right, 11);
    EXPECT_LE(changed.bottom, 9);
    previous = stream.canvas();
  }
  EXPECT_FALSE(stream.Next());
  // The frame after a disposal to the background shows the cleared image
  // (transparent black) where its own image does not draw.
  EXPECT_EQ(decoded.frames[2].At(3, 3), (Color{0, 0, 0, 0}));
  // The frame after a disposal to the previous one shows frame 1 again.
  EXPECT_EQ(decoded.frames[3].At(8, 2), decoded.frames[1].At(8, 2));
}

}  // namespace
}  // namespace safetrack
