// An RGBA8 image: what renderers draw into and frame sinks consume. Pixels
// are row-major, top row first, straight (not premultiplied) alpha.
#ifndef SAFETRACK_RENDER_CANVAS_IMAGE_H_
#define SAFETRACK_RENDER_CANVAS_IMAGE_H_

#include <cstdint>
#include <vector>

namespace safetrack {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Color& o) const {
    return r == o.r && g == o.g && b == o.b && a == o.a;
  }
  bool operator!=(const Color& o) const { return !(*this == o); }
  Color WithAlpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
};

// Inclusive pixel bounds; empty when right < left.
struct PixelRect {
  int left = 0, top = 0, right = -1, bottom = -1;
  bool empty() const { return right < left || bottom < top; }
  // The smallest rectangle holding both.
  PixelRect Union(const PixelRect& other) const {
    if (empty()) return other;
    if (other.empty()) return *this;
    return {left < other.left ? left : other.left,
            top < other.top ? top : other.top,
            right > other.right ? right : other.right,
            bottom > other.bottom ? bottom : other.bottom};
  }
};

struct ImageRgba {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // 4 * width * height bytes

  ImageRgba() = default;
  ImageRgba(int w, int h) : width(w), height(h), pixels(4u * w * h, 0) {}
  Color At(int x, int y) const {
    const std::uint8_t* p =
        &pixels[4u * (static_cast<unsigned>(y) * width + x)];
    return {p[0], p[1], p[2], p[3]};
  }
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CANVAS_IMAGE_H_
