// Ticks, tick labels, the data-to-page transform and colormaps of the
// plotting layer (render/plot/plot.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/plot/plot.h"

namespace safetrack {
namespace {

// The number of whole multiples of `step` in [lo, hi].
double TickCount(double lo, double hi, double step) {
  return std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9) + 1;
}

struct ColorStop {
  double r, g, b;
};

// Eleven evenly spaced samples of matplotlib's colormaps (t = 0, 0.1 ...
// 1), interpolated linearly in between.
constexpr ColorStop kViridis[] = {
    {0x44, 0x01, 0x54}, {0x48, 0x24, 0x75}, {0x41, 0x44, 0x87},
    {0x35, 0x5f, 0x8d}, {0x2a, 0x78, 0x8e}, {0x21, 0x91, 0x8c},
    {0x22, 0xa8, 0x84}, {0x44, 0xbf, 0x70}, {0x7a, 0xd1, 0x51},
    {0xbd, 0xdf, 0x26}, {0xfd, 0xe7, 0x25}};
constexpr ColorStop kMagma[] = {
    {0x00, 0x00, 0x04}, {0x14, 0x0e, 0x36}, {0x3b, 0x0f, 0x70},
    {0x64, 0x1a, 0x80}, {0x8c, 0x29, 0x81}, {0xb7, 0x37, 0x79},
    {0xde, 0x49, 0x68}, {0xf7, 0x70, 0x5c}, {0xfe, 0x9f, 0x6d},
    {0xfe, 0xcf, 0x92}, {0xfc, 0xfd, 0xbf}};
// Moreland's diverging cool-warm map, for signed quantities such as ω.
constexpr ColorStop kCoolWarm[] = {
    {59, 76, 192},   {98, 130, 234},  {141, 176, 254},
    {184, 208, 249}, {221, 221, 221}, {245, 196, 173},
    {244, 154, 123}, {222, 96, 77},   {180, 4, 38}};

template <std::size_t N>
Color Interpolate(const ColorStop (&stops)[N], double t) {
  const double position = std::clamp(t, 0.0, 1.0) * (N - 1);
  const std::size_t i = std::min<std::size_t>(
      static_cast<std::size_t>(std::floor(position)), N - 2);
  const double f = position - static_cast<double>(i);
  auto mix = [f](double a, double b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  };
  return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g),
          mix(stops[i].b, stops[i + 1].b), 255};
}

}  // namespace

Ticks NiceTicks(double lo, double hi, int target_count) {
  Ticks ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-300) {
    ticks.values.push_back(lo);
    return ticks;
  }
  // The smallest nice step with at most target_count + 1 ticks, searched
  // upwards from a tenth of the even split.
  const double even = (hi - lo) / std::max(target_count, 1);
  double scale = std::pow(10.0, std::floor(std::log10(even)) - 1);
  for (bool found = false; !found; scale *= 10) {
    for (double mantissa : {1.0, 2.0, 5.0}) {
      ticks.step = mantissa * scale;
      if (TickCount(lo, hi, ticks.step) <= target_count + 1) {
        found = true;
        break;
      }
    }
  }
  // Ticks at whole multiples of the step, computed from an integer index
  // so that 0.1 * 3 prints as 0.3 and zero is exactly zero.
  const double first = std::ceil(lo / ticks.step - 1e-9);
  const double last = std::floor(hi / ticks.step + 1e-9);
  for (double i = first; i <= last; i += 1.0) {
    const double value = i * ticks.step;
    ticks.values.push_back(value == 0.0 ? 0.0 : value);
  }
  ticks.decimals =
      std::max(0, -static_cast<int>(std::floor(std::log10(ticks.step) + 1e-9)));
  return ticks;
}

std::string FormatTick(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(decimals, 0, 15),
                std::fabs(value));
  std::string text = buffer;
  const bool is_zero = text.find_first_not_of("0.") == std::string::npos;
  if (value < 0 && !is_zero) text = "\u2212" + text;
  return text;
}

AxesTransform::AxesTransform(const Rect& box_pt, double x_min, double x_max,
                             double y_min, double y_max)
    : box_(box_pt), x_min_(x_min), x_max_(x_max), y_min_(y_min), y_max_(y_max) {
  if (!(x_max_ > x_min_)) x_max_ = x_min_ + 1.0;
  if (!(y_max_ > y_min_)) y_max_ = y_min_ + 1.0;
}

Point AxesTransform::ToPage(double x, double y) const {
  return {
      box_.x + (x - x_min_) / (x_max_ - x_min_) * box_.width,
      box_.y + box_.height - (y - y_min_) / (y_max_ - y_min_) * box_.height};
}

Point AxesTransform::ToData(const Point& page) const {
  return {x_min_ + (page.x - box_.x) / box_.width * (x_max_ - x_min_),
          y_min_ + (box_.y + box_.height - page.y) / box_.height *
                       (y_max_ - y_min_)};
}

Color ColormapColor(Colormap colormap, double t) {
  if (!std::isfinite(t)) t = 0.0;
  switch (colormap) {
    case Colormap::kMagma:
      return Interpolate(kMagma, t);
    case Colormap::kCoolWarm:
      return Interpolate(kCoolWarm, t);
    case Colormap::kViridis:
      break;
  }
  return Interpolate(kViridis, t);
}

}  // namespace safetrack
