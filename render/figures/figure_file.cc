#include "render/figures/figure_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/cairo/cairo_renderer.h"
#include "render/cairo/cairo_vector_renderer.h"
#include "render/codec/png_io.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/base/number_format.h"
#include "src/scenario/render_settings.h"

namespace safetrack {
namespace {

constexpr double kPointsPerInch = 72.0;
constexpr double kMinDpi = 10.0;
constexpr double kMaxDpi = 1200.0;

std::string FormatDpi(double value) { return FormatSignificant(value, 6); }

void CheckPageSize(const Scene& scene) {
  if (scene.width_px < 1 || scene.height_px < 1) {
    throw InputError("figure size must be at least 1 x 1 points, found " +
                     std::to_string(scene.width_px) + " x " +
                     std::to_string(scene.height_px));
  }
}

// The PNG's pixels per point; throws InputError for a DPI out of range or
// an image larger than any other safetrack writes.
double PngScale(const Scene& scene, double dpi) {
  if (!std::isfinite(dpi) || dpi < kMinDpi || dpi > kMaxDpi) {
    throw InputError("figure dpi must be within " + FormatDpi(kMinDpi) +
                     " ... " + FormatDpi(kMaxDpi) + ", found " +
                     FormatDpi(dpi));
  }
  const double scale = dpi / kPointsPerInch;
  const long width = std::lround(scene.width_px * scale);
  const long height = std::lround(scene.height_px * scale);
  if (width > kMaxImageSide || height > kMaxImageSide || width < 1 ||
      height < 1) {
    throw InputError("figure of " + std::to_string(scene.width_px) + " x " +
                     std::to_string(scene.height_px) + " points at " +
                     FormatDpi(dpi) + " dpi would be " + std::to_string(width) +
                     " x " + std::to_string(height) +
                     " pixels; the limit is 1 ... " +
                     std::to_string(kMaxImageSide) + " per side");
  }
  return scale;
}

}  // namespace

const char* FigureFormatExtension(FigureFormat format) {
  switch (format) {
    case FigureFormat::kPng:
      return "png";
    case FigureFormat::kSvg:
      return "svg";
    case FigureFormat::kPdf:
      return "pdf";
  }
  return "png";
}

std::string RenderFigureBytes(const Scene& scene, FigureFormat format,
                              const FigureFileOptions& options) {
  CheckPageSize(scene);
  if (format == FigureFormat::kPng) {
    CairoRenderer renderer;
    renderer.set_scale(PngScale(scene, options.dpi));
    RenderScene(scene, &renderer);
    return EncodePng(renderer.TakeImage());
  }
  CairoVectorRenderer renderer(
      format == FigureFormat::kPdf ? VectorFormat::kPdf : VectorFormat::kSvg,
      options.title, options.text_as_text);
  RenderScene(scene, &renderer);
  return renderer.Finish();
}

FigureFileOptions FigureFileOptionsOf(const ResolvedFigureStyle& style) {
  FigureFileOptions options;
  options.dpi = style.dpi;
  options.text_as_text = style.text_as_text;
  return options;
}

void ApplyFigureStyle(const ResolvedFigureStyle& style, Figure* figure) {
  constexpr double kBodyFontPt = 9.0;  // Figure's default font size
  if (style.width_pt) {
    figure->height_pt = style.height_pt.value_or(
        figure->height_pt * *style.width_pt / figure->width_pt);
    figure->width_pt = *style.width_pt;
    figure->fixed_width = true;
  } else if (style.height_pt) {
    figure->height_pt = *style.height_pt;
  }
  if (style.height_pt) figure->fixed_height = true;
  if (style.font_size_pt) {
    figure->font_size_pt *= *style.font_size_pt / kBodyFontPt;
  }
}

std::vector<std::string> WriteFigureFiles(const Scene& scene,
                                          const std::string& path_stem,
                                          const FigureFileOptions& options,
                                          std::string* png_bytes) {
  std::vector<FigureFormat> formats;
  for (const FigureFormat format : options.formats) {
    if (std::find(formats.begin(), formats.end(), format) == formats.end()) {
      formats.push_back(format);
    }
  }
  // Every file is rendered before any is written, so a figure that cannot
  // be drawn (a bad DPI, say) leaves no partial set of files behind.
  std::vector<std::string> contents;
  for (const FigureFormat format : formats) {
    ThrowIfInterrupted();  // each format takes a fraction of a second
    contents.push_back(RenderFigureBytes(scene, format, options));
  }
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < formats.size(); ++i) {
    const std::string path =
        path_stem + "." + FigureFormatExtension(formats[i]);
    WriteFileAtomically(path, contents[i]);  // InputError names the path
    paths.push_back(path);
    if (png_bytes != nullptr && formats[i] == FigureFormat::kPng) {
      *png_bytes = std::move(contents[i]);
    }
  }
  return paths;
}

}  // namespace safetrack
