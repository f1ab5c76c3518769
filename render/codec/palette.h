// Palette building for GIF: the frames are flat colours plus antialiasing
// ramps, so a palette built from the frames' own colour histogram beats
// generic quantization. Colours that cover a visible share of the image and
// the scene's key colours are kept exact; the remaining entries are placed
// by weighted k-means (Lloyd) over the rest of the histogram, seeded
// deterministically by farthest-point selection, so that the antialiasing
// ramps are matched closely.
#ifndef SAFETRACK_RENDER_CODEC_PALETTE_H_
#define SAFETRACK_RENDER_CODEC_PALETTE_H_

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "render/canvas/image.h"

namespace safetrack {

// Colours as 0xRRGGBB.
using Rgb = std::uint32_t;
inline Rgb PackRgb(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return (Rgb{r} << 16) | (Rgb{g} << 8) | b;
}

class ColorHistogram {
 public:
  // Counts the opaque colours of `image` (alpha is ignored), `weight` each.
  void Add(const ImageRgba& image, std::uint64_t weight = 1);
  void AddColor(Rgb color, std::uint64_t weight) { counts_[color] += weight; }
  const std::unordered_map<Rgb, std::uint64_t>& counts() const {
    return counts_;
  }

 private:
  std::unordered_map<Rgb, std::uint64_t> counts_;
};

// At most max_colors colours; every `exact` colour that fits is included
// as it is. Deterministic for the same inputs.
std::vector<Rgb> BuildPalette(const ColorHistogram& histogram,
                              const std::vector<Rgb>& exact, int max_colors);

// Nearest-colour lookup with a cache, for mapping many pixels.
class PaletteMapper {
 public:
  explicit PaletteMapper(std::vector<Rgb> palette);
  std::uint8_t Index(Rgb color);
  const std::vector<Rgb>& palette() const { return palette_; }

 private:
  std::vector<Rgb> palette_;
  std::vector<std::uint32_t> cache_keys_;  // color + 1; 0 marks empty
  std::vector<std::uint8_t> cache_values_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CODEC_PALETTE_H_
