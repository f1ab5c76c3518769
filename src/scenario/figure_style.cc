#include "src/scenario/figure_style.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "src/base/input_error.h"
#include "src/base/number_format.h"

namespace safetrack {
namespace {

constexpr double kPointsPerInch = 72.0;

bool InRange(const std::optional<double>& value, double lo, double hi) {
  return !value || (std::isfinite(*value) && *value >= lo && *value <= hi);
}

std::string Short(double value) { return FormatSignificant(value, 6); }

}  // namespace

void FigureStyle::Overlay(const FigureStyle& over) {
  if (over.preset) preset = over.preset;
  if (over.width_pt) width_pt = over.width_pt;
  if (over.height_pt) height_pt = over.height_pt;
  if (over.font_size_pt) font_size_pt = over.font_size_pt;
  if (over.dpi) dpi = over.dpi;
  if (over.text_as_text) text_as_text = over.text_as_text;
}

bool FigureStyle::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  const std::string sides = "expected a length from " +
                            FormatFigureLength(kMinFigureSidePt) + " to " +
                            FormatFigureLength(kMaxFigureSidePt);
  if (!InRange(width_pt, kMinFigureSidePt, kMaxFigureSidePt)) {
    return fail("width: " + sides);
  }
  if (!InRange(height_pt, kMinFigureSidePt, kMaxFigureSidePt)) {
    return fail("height: " + sides);
  }
  if (!InRange(font_size_pt, kMinFigureFontPt, kMaxFigureFontPt)) {
    return fail("font_size: expected points from " + Short(kMinFigureFontPt) +
                " to " + Short(kMaxFigureFontPt));
  }
  if (!InRange(dpi, kMinFigureDpi, kMaxFigureDpi)) {
    return fail("dpi: expected a number from " + Short(kMinFigureDpi) + " to " +
                Short(kMaxFigureDpi));
  }
  return true;
}

ResolvedFigureStyle ResolveFigureStyle(const FigureStyle& style) {
  ResolvedFigureStyle out;
  switch (style.preset.value_or(FigureStylePreset::kScreen)) {
    case FigureStylePreset::kScreen:
      break;
    case FigureStylePreset::kColumn:
      out.width_pt = 3.5 * kPointsPerInch;
      out.font_size_pt = 8.0;
      out.dpi = 300.0;
      break;
    case FigureStylePreset::kPage:
      out.width_pt = 7.0 * kPointsPerInch;
      out.font_size_pt = 9.0;
      out.dpi = 300.0;
      break;
  }
  if (style.width_pt) out.width_pt = style.width_pt;
  if (style.height_pt) out.height_pt = style.height_pt;
  if (style.font_size_pt) out.font_size_pt = style.font_size_pt;
  if (style.dpi) out.dpi = *style.dpi;
  if (style.text_as_text) out.text_as_text = *style.text_as_text;
  return out;
}

ResolvedFigureStyle ResolveFigureStyle(FigureStyle style, double default_dpi,
                                       const std::string& what) {
  if (!style.dpi && !style.preset) style.dpi = default_dpi;
  std::string error;
  if (!style.IsValid(&error)) throw InputError(what + ": " + error);
  return ResolveFigureStyle(style);
}

bool ParseFigureLength(std::string_view text, double* points) {
  const std::string copy(text);
  if (copy.empty() || std::isspace(static_cast<unsigned char>(copy[0]))) {
    return false;
  }
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  const std::string unit(end);
  if (end == copy.c_str() || !std::isfinite(value)) return false;
  double scale = 0.0;
  if (unit.empty() || unit == "pt") {
    scale = 1.0;
  } else if (unit == "in") {
    scale = kPointsPerInch;
  } else if (unit == "cm") {
    scale = kPointsPerInch / 2.54;
  } else if (unit == "mm") {
    scale = kPointsPerInch / 25.4;
  } else {
    return false;
  }
  *points = value * scale;
  return true;
}

std::string FormatFigureLength(double points) {
  return Short(points) + " pt (" + Short(points / kPointsPerInch) + " in)";
}

}  // namespace safetrack
