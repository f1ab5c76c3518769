#include "render/codec/gif_reader.h"

#include <gif_lib.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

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

}  // namespace
}  // namespace safetrack
