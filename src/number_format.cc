#include "number_format.h"

#include <algorithm>
#include <cstdio>

namespace safetrack {

std::string FormatSignificant(double value, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", std::clamp(digits, 1, 17), value);
  return text;
}

}  // namespace safetrack
