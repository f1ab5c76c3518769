#include "render/codec/png_io.h"

#include <gtest/gtest.h>

#include <string>

#include "src/base/input_error.h"
#include "src/scenario/render_settings.h"

namespace safetrack {
namespace {

TEST(PngIoTest, RoundTripsEveryPixel) {
  ImageRgba image(3, 2);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<std::uint8_t>(i * 11);
  }
  const ImageRgba back = DecodePng(EncodePng(image), "test.png");
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.pixels, image.pixels);
}

// A PNG wider than anything safetrack draws is refused before its pixels
// are decoded (a 50 KB file can declare 16384 x 16384: a gigabyte).
TEST(PngIoTest, RefusesImagesLargerThanSafetrackDraws) {
  const std::string wide = EncodePng(ImageRgba(kMaxImageSide + 1, 1));
  try {
    DecodePng(wide, "wide.png");
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("at most 8192 x 8192 pixels"),
              std::string::npos)
        << error.what();
  }
  EXPECT_EQ(DecodePng(EncodePng(ImageRgba(kMaxImageSide, 1)), "edge.png").width,
            kMaxImageSide);
}

}  // namespace
}  // namespace safetrack
