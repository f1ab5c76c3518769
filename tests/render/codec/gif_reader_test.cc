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

}  // namespace
}  // namespace safetrack
