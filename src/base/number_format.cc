#include "src/base/number_format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace safetrack {

std::string FormatDouble(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> buffer;
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string FormatSignificant(double value, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", std::clamp(digits, 1, 17), value);
  return text;
}

std::string FormatDuration(double seconds) {
  const char* unit = " s";
  if (seconds >= 7200) {
    seconds /= 3600;
    unit = " h";
  } else if (seconds >= 120) {
    seconds /= 60;
    unit = " min";
  }
  // %g would write 610 as 6.1e+02: whole numbers from 10 on.
  char text[64];
  std::snprintf(text, sizeof text, seconds < 10 ? "%.2g" : "%.0f", seconds);
  return text + std::string(unit);
}

}  // namespace safetrack
