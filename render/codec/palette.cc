#include "render/codec/palette.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace safetrack {
namespace {

int Distance2(Rgb a, Rgb b) {
  const int dr = static_cast<int>((a >> 16) & 0xFF) - ((b >> 16) & 0xFF);
  const int dg = static_cast<int>((a >> 8) & 0xFF) - ((b >> 8) & 0xFF);
  const int db = static_cast<int>(a & 0xFF) - (b & 0xFF);
  return dr * dr + dg * dg + db * db;
}

struct WeightedColor {
  Rgb color;
  double weight;
};

// A colour covering at least this share of all pixels is kept exact.
constexpr double kExactShare = 1e-4;
constexpr int kLloydIterations = 10;

}  // namespace

void ColorHistogram::Add(const ImageRgba& image, std::uint64_t weight) {
  const std::uint8_t* p = image.pixels.data();
  const std::size_t count =
      static_cast<std::size_t>(image.width) * image.height;
  Rgb previous = 0xFFFFFFFF;
  std::uint64_t run = 0;
  for (std::size_t i = 0; i < count; ++i, p += 4) {
    const Rgb color = PackRgb(p[0], p[1], p[2]);
    if (color == previous) {
      ++run;
      continue;
    }
    if (run > 0) counts_[previous] += run * weight;
    previous = color;
    run = 1;
  }
  if (run > 0) counts_[previous] += run * weight;
}

namespace {

// The histogram's colours by weight, then colour, so the result does not
// depend on the hash map's order; `total` receives the pixel count.
std::vector<WeightedColor> SortedColors(const ColorHistogram& histogram,
                                        double* total) {
  std::vector<WeightedColor> colors;
  colors.reserve(histogram.counts().size());
  *total = 0.0;
  for (const auto& [color, count] : histogram.counts()) {
    colors.push_back({color, static_cast<double>(count)});
    *total += count;
  }
  std::sort(colors.begin(), colors.end(),
            [](const WeightedColor& a, const WeightedColor& b) {
              return a.weight != b.weight ? a.weight > b.weight
                                          : a.color < b.color;
            });
  return colors;
}

// Farthest-point seeding, weighted: each new centre is the colour with the
// largest weight * squared distance to its nearest centre, until the
// palette has max_colors or every colour is a centre.
void SeedFarthestPoints(const std::vector<WeightedColor>& colors,
                        int max_colors, std::vector<Rgb>* palette) {
  std::vector<int> nearest(colors.size(), std::numeric_limits<int>::max());
  auto update_nearest = [&](Rgb centre) {
    for (std::size_t i = 0; i < colors.size(); ++i) {
      nearest[i] = std::min(nearest[i], Distance2(colors[i].color, centre));
    }
  };
  for (Rgb centre : *palette) update_nearest(centre);
  while (static_cast<int>(palette->size()) < max_colors) {
    double best = 0.0;
    std::size_t best_index = 0;
    for (std::size_t i = 0; i < colors.size(); ++i) {
      const double score = colors[i].weight * nearest[i];
      if (score > best) {
        best = score;
        best_index = i;
      }
    }
    if (best == 0.0) break;
    palette->push_back(colors[best_index].color);
    update_nearest(colors[best_index].color);
  }
}

// Lloyd iterations move the centres from `fixed` on to their clusters'
// means.
void RefineByLloyd(const std::vector<WeightedColor>& colors, std::size_t fixed,
                   std::vector<Rgb>* palette) {
  std::vector<double> sums(4 * palette->size());
  for (int iteration = 0; iteration < kLloydIterations; ++iteration) {
    std::fill(sums.begin(), sums.end(), 0.0);
    for (const WeightedColor& c : colors) {
      int best = std::numeric_limits<int>::max();
      std::size_t best_index = 0;
      for (std::size_t j = 0; j < palette->size(); ++j) {
        const int d = Distance2(c.color, (*palette)[j]);
        if (d < best) {
          best = d;
          best_index = j;
        }
      }
      double* s = &sums[4 * best_index];
      s[0] += c.weight * ((c.color >> 16) & 0xFF);
      s[1] += c.weight * ((c.color >> 8) & 0xFF);
      s[2] += c.weight * (c.color & 0xFF);
      s[3] += c.weight;
    }
    bool moved = false;
    for (std::size_t j = fixed; j < palette->size(); ++j) {
      const double* s = &sums[4 * j];
      if (s[3] == 0.0) continue;
      auto channel = [&](int k) {
        return static_cast<std::uint8_t>(std::lround(s[k] / s[3]));
      };
      const Rgb mean = PackRgb(channel(0), channel(1), channel(2));
      moved |= mean != (*palette)[j];
      (*palette)[j] = mean;
    }
    if (!moved) break;
  }
}

}  // namespace

std::vector<Rgb> BuildPalette(const ColorHistogram& histogram,
                              const std::vector<Rgb>& exact, int max_colors) {
  double total = 0.0;
  const std::vector<WeightedColor> colors = SortedColors(histogram, &total);
  std::vector<Rgb> palette;
  auto contains = [&palette](Rgb color) {
    return std::find(palette.begin(), palette.end(), color) != palette.end();
  };
  for (Rgb color : exact) {
    if (static_cast<int>(palette.size()) < max_colors && !contains(color)) {
      palette.push_back(color);
    }
  }
  if (static_cast<int>(colors.size() + palette.size()) <= max_colors) {
    for (const WeightedColor& c : colors) {
      if (!contains(c.color)) palette.push_back(c.color);
    }
    return palette;
  }
  // Frequent colours (flat areas) are kept exact, up to half the palette.
  for (const WeightedColor& c : colors) {
    if (static_cast<int>(palette.size()) >= max_colors / 2 ||
        c.weight < kExactShare * total) {
      break;
    }
    if (!contains(c.color)) palette.push_back(c.color);
  }
  const std::size_t fixed = palette.size();
  SeedFarthestPoints(colors, max_colors, &palette);
  RefineByLloyd(colors, fixed, &palette);
  return palette;
}

PaletteMapper::PaletteMapper(std::vector<Rgb> palette)
    : palette_(std::move(palette)),
      cache_keys_(1 << 16, 0),
      cache_values_(1 << 16, 0) {}

std::uint8_t PaletteMapper::Index(Rgb color) {
  const std::uint32_t slot = ((color * 2654435761u) >> 16) & 0xFFFF;
  if (cache_keys_[slot] == color + 1) return cache_values_[slot];
  int best = std::numeric_limits<int>::max();
  std::uint8_t best_index = 0;
  for (std::size_t j = 0; j < palette_.size(); ++j) {
    const int d = Distance2(color, palette_[j]);
    if (d < best) {
      best = d;
      best_index = static_cast<std::uint8_t>(j);
      if (d == 0) break;
    }
  }
  cache_keys_[slot] = color + 1;
  cache_values_[slot] = best_index;
  return best_index;
}

}  // namespace safetrack
