// Pixel-by-pixel image comparison for snapshot checks, and the images that
// show a reviewer what changed: a diff image (differences highlighted over a
// faded golden) and a side-by-side golden | new | diff strip. A pixel's
// difference is its largest channel difference (alpha included).
#ifndef SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_DIFF_H_
#define SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_DIFF_H_

#include <cstdint>
#include <vector>

#include "render/canvas/image.h"

namespace safetrack {

struct ImageDifference {
  long long differing_pixels = 0;  // difference above the threshold
  double differing_fraction = 0.0;
  int largest = 0;  // the largest channel difference, 0 ... 255
  int largest_x = 0;
  int largest_y = 0;
};

// The differences of two sequences of frames of one size (two GIFs), frame
// by frame, where only part of each frame changes: each pixel's difference
// is kept, so a frame costs only the rectangle that changed in either
// sequence. Update(full frame) on each frame gives MeasureImageDifference's
// counts exactly, and its largest difference where that first grew.
class RunningImageDifference {
 public:
  RunningImageDifference(int width, int height, int pixel_threshold);

  // Compares `rect` of the current frames again (they must have the
  // constructor's size); the rest keeps its differences. Returns the
  // frame's differing pixels and fraction, and the largest difference
  // within `rect` with its place.
  ImageDifference Update(const ImageRgba& golden, const ImageRgba& fresh,
                         const PixelRect& rect);

 private:
  int width_;
  int height_;
  int pixel_threshold_;
  std::vector<std::uint8_t> difference_;  // per pixel, 0 ... 255
  long long differing_pixels_ = 0;
};

// The images must have the same size.
ImageDifference MeasureImageDifference(const ImageRgba& golden,
                                       const ImageRgba& fresh,
                                       int pixel_threshold);

// The golden faded towards white, pixels above the threshold in red and
// smaller non-zero differences in pale orange.
ImageRgba MakeDiffImage(const ImageRgba& golden, const ImageRgba& fresh,
                        int pixel_threshold);

// golden | new | diff side by side under a strip of labels; the three
// images must have the same size.
ImageRgba MakeSideBySide(const ImageRgba& golden, const ImageRgba& fresh,
                         const ImageRgba& diff);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_DIFF_H_
