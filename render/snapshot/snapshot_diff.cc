#include "render/snapshot/snapshot_diff.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "render/cairo/cairo_renderer.h"

namespace safetrack {
namespace {

constexpr int kGapPx = 8;
constexpr int kLabelStripPx = 28;
constexpr double kFadedInk = 0.25;  // share of the golden's darkness kept
const Color kOverThreshold{220, 0, 0, 255};
const Color kUnderThreshold{255, 200, 130, 255};

int PixelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int largest = 0;
  for (int c = 0; c < 4; ++c)
    largest = std::max(largest, std::abs(a[c] - b[c]));
  return largest;
}

void CheckSameSize(const ImageRgba& a, const ImageRgba& b) {
  if (a.width != b.width || a.height != b.height) {
    throw std::invalid_argument("images of different sizes");
  }
}

void Put(ImageRgba* image, std::size_t index, Color color) {
  image->pixels[index] = color.r;
  image->pixels[index + 1] = color.g;
  image->pixels[index + 2] = color.b;
  image->pixels[index + 3] = color.a;
}

void Blit(const ImageRgba& source, int left, int top, ImageRgba* target) {
  for (int y = 0; y < source.height; ++y) {
    std::copy_n(&source.pixels[4u * y * source.width], 4u * source.width,
                &target->pixels[4u * ((top + y) * target->width + left)]);
  }
}

}  // namespace

RunningImageDifference::RunningImageDifference(int width, int height,
                                               int pixel_threshold)
    : width_(width),
      height_(height),
      pixel_threshold_(pixel_threshold),
      difference_(static_cast<std::size_t>(width) * height, 0) {}

ImageDifference RunningImageDifference::Update(const ImageRgba& golden,
                                               const ImageRgba& fresh,
                                               const PixelRect& rect) {
  CheckSameSize(golden, fresh);
  if (golden.width != width_ || golden.height != height_) {
    throw std::invalid_argument("frames of another size");
  }
  ImageDifference result;
  const int left = std::max(0, rect.left);
  const int right = std::min(width_ - 1, rect.right);
  for (int y = std::max(0, rect.top); y <= std::min(height_ - 1, rect.bottom);
       ++y) {
    if (left > right) break;
    // Most rows of two similar frames are equal where they were equal
    // before: a byte comparison settles them.
    const std::size_t row = static_cast<std::size_t>(y) * width_;
    const std::uint8_t* was = &difference_[row + left];
    if (std::memcmp(&golden.pixels[4 * (row + left)],
                    &fresh.pixels[4 * (row + left)],
                    4 * static_cast<std::size_t>(right - left + 1)) == 0 &&
        std::all_of(was, was + (right - left + 1),
                    [](std::uint8_t d) { return d == 0; })) {
      continue;
    }
    for (int x = left; x <= right; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
      const int d =
          PixelDifference(&golden.pixels[4 * i], &fresh.pixels[4 * i]);
      differing_pixels_ +=
          (d > pixel_threshold_) - (difference_[i] > pixel_threshold_);
      difference_[i] = static_cast<std::uint8_t>(d);
      if (d > result.largest) {
        result.largest = d;
        result.largest_x = x;
        result.largest_y = y;
      }
    }
  }
  result.differing_pixels = differing_pixels_;
  const std::size_t count = difference_.size();
  result.differing_fraction =
      count == 0 ? 0.0 : double(differing_pixels_) / double(count);
  return result;
}

ImageDifference MeasureImageDifference(const ImageRgba& golden,
                                       const ImageRgba& fresh,
                                       int pixel_threshold) {
  CheckSameSize(golden, fresh);
  RunningImageDifference difference(golden.width, golden.height,
                                    pixel_threshold);
  return difference.Update(golden, fresh,
                           {0, 0, golden.width - 1, golden.height - 1});
}

ImageRgba MakeDiffImage(const ImageRgba& golden, const ImageRgba& fresh,
                        int pixel_threshold) {
  CheckSameSize(golden, fresh);
  ImageRgba diff(golden.width, golden.height);
  for (std::size_t i = 0; i < diff.pixels.size(); i += 4) {
    const int d = PixelDifference(&golden.pixels[i], &fresh.pixels[i]);
    if (d > pixel_threshold) {
      Put(&diff, i, kOverThreshold);
    } else if (d > 0) {
      Put(&diff, i, kUnderThreshold);
    } else {
      // Composite over white, then keep a quarter of the ink.
      const double alpha = golden.pixels[i + 3] / 255.0;
      for (int c = 0; c < 3; ++c) {
        const double over_white =
            255.0 - alpha * (255.0 - golden.pixels[i + c]);
        diff.pixels[i + c] = static_cast<std::uint8_t>(
            255.0 - kFadedInk * (255.0 - over_white) + 0.5);
      }
      diff.pixels[i + 3] = 255;
    }
  }
  return diff;
}

ImageRgba MakeSideBySide(const ImageRgba& golden, const ImageRgba& fresh,
                         const ImageRgba& diff) {
  CheckSameSize(golden, fresh);
  CheckSameSize(golden, diff);
  const int width = 3 * golden.width + 2 * kGapPx;
  const Color strip{240, 240, 240, 255};
  CairoRenderer renderer;
  renderer.Clear(width, kLabelStripPx, strip);
  const char* labels[] = {"golden", "new", "diff"};
  for (int panel = 0; panel < 3; ++panel) {
    const double center = panel * (golden.width + kGapPx) + golden.width / 2.0;
    renderer.DrawText({center, kLabelStripPx / 2.0}, labels[panel], 15.0,
                      Color{30, 30, 30, 255}, TextAnchor::kCenter, 0.0);
  }
  const ImageRgba labels_image = renderer.TakeImage();
  ImageRgba out(width, kLabelStripPx + golden.height);
  for (std::size_t i = 0; i < out.pixels.size(); i += 4) Put(&out, i, strip);
  Blit(labels_image, 0, 0, &out);
  Blit(golden, 0, kLabelStripPx, &out);
  Blit(fresh, golden.width + kGapPx, kLabelStripPx, &out);
  Blit(diff, 2 * (golden.width + kGapPx), kLabelStripPx, &out);
  return out;
}

}  // namespace safetrack
