#include "render/cairo/cairo_vector_renderer.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <utility>

#include "render/cairo/cairo_canvas.h"
#include "render/cairo/svg_document.h"
#include "render/codec/png_io.h"
#include "render/text/text_metrics.h"
#include "src/base/angles.h"

namespace safetrack {
namespace {

constexpr const char* kFixedCreationDate = "2000-01-01T00:00:00Z";
// 9999-12-31T23:59:59Z: later dates do not fit the four-digit year.
constexpr long long kLastEpochSecond = 253402300799LL;

cairo_status_t AppendToString(void* closure, const unsigned char* data,
                              unsigned int length) {
  static_cast<std::string*>(closure)->append(
      reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void ThrowOnError(cairo_status_t status) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") +
                             cairo_status_to_string(status));
  }
}

}  // namespace

std::string PdfCreationDate(const char* source_date_epoch) {
  if (source_date_epoch == nullptr || *source_date_epoch == '\0') {
    return kFixedCreationDate;
  }
  long long seconds = 0;
  for (const char* c = source_date_epoch; *c != '\0'; ++c) {
    if (!std::isdigit(static_cast<unsigned char>(*c))) {
      return kFixedCreationDate;
    }
    seconds = 10 * seconds + (*c - '0');
    if (seconds > kLastEpochSecond) return kFixedCreationDate;
  }
  const std::time_t time = static_cast<std::time_t>(seconds);
  std::tm utc{};
  if (gmtime_r(&time, &utc) == nullptr) return kFixedCreationDate;
  char text[80];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02dZ",
                utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour,
                utc.tm_min, utc.tm_sec);
  return text;
}

struct CairoVectorRenderer::State {
  VectorFormat format;
  CairoCanvas canvas;
  CairoSurfacePtr surface;
  int width_pt = 0;
  int height_pt = 0;
  bool finished = false;
  std::string bytes;  // Cairo's stream writes here
  SvgAdditions svg;   // the title; texts drawn and images for SVG only
  // Set when the SVG's texts are <text> elements: places them as the
  // canvas would.
  std::unique_ptr<TextMetrics> text_metrics;
};

namespace {

// The <text> of a DrawText call, and the corners of its box on the page
// (what its placeholder covers, so a clip keeps or drops both alike).
SvgText SvgTextOf(const Point& position, const std::string& text, double size,
                  Color color, TextAnchor anchor, double rotation_degrees,
                  const TextMetrics& metrics, std::vector<Point>* corners) {
  const double advance = metrics.WidthPx(text, size);
  const double ascent = metrics.AscentPx(size);
  const double descent = metrics.DescentPx(size);
  SvgText out;
  out.text = text;
  out.size = size;
  out.color = color;
  // The advance's start and the baseline relative to the anchor, as the
  // canvas places them; SVG's text-anchor aligns the advance the same way.
  const Point origin = TextOriginOffset(anchor, advance, ascent, descent);
  const double left = origin.x;
  const double baseline = origin.y;
  switch (anchor) {
    case TextAnchor::kTopLeft:
    case TextAnchor::kCenterLeft:
    case TextAnchor::kBottomLeft:
      out.anchor = "start";
      break;
    case TextAnchor::kTopCenter:
    case TextAnchor::kCenter:
    case TextAnchor::kBottomCenter:
      out.anchor = "middle";
      break;
    case TextAnchor::kTopRight:
    case TextAnchor::kCenterRight:
    case TextAnchor::kBottomRight:
      out.anchor = "end";
      break;
  }
  out.rotation_degrees = rotation_degrees;
  if (rotation_degrees == 0.0) {
    out.x = position.x;
    out.y = position.y + baseline;
  } else {
    out.pivot_x = position.x;
    out.pivot_y = position.y;
    out.x = 0.0;
    out.y = baseline;
  }
  // Counter-clockwise on screen (y down), as the canvas turns text.
  const double r = rotation_degrees * kPi / 180.0;
  const double c = std::cos(r), s = std::sin(r);
  corners->clear();
  for (const auto& [x, y] : {std::pair{left, baseline - ascent},
                             std::pair{left + advance, baseline - ascent},
                             std::pair{left + advance, baseline + descent},
                             std::pair{left, baseline + descent}}) {
    corners->push_back(
        {position.x + x * c + y * s, position.y - x * s + y * c});
  }
  return out;
}

}  // namespace

CairoVectorRenderer::CairoVectorRenderer(VectorFormat format, std::string title,
                                         bool text_as_text)
    : state_(std::make_unique<State>()) {
  state_->format = format;
  state_->svg.title = std::move(title);
  if (text_as_text && format == VectorFormat::kSvg) {
    state_->text_metrics = std::make_unique<TextMetrics>();
  }
}

CairoVectorRenderer::~CairoVectorRenderer() = default;

void CairoVectorRenderer::Clear(int width_px, int height_px, Color background) {
  State& s = *state_;
  if (s.finished) throw std::logic_error("vector document already finished");
  if (s.surface != nullptr) {
    if (width_px != s.width_pt || height_px != s.height_pt) {
      throw std::logic_error("vector document: the page size cannot change");
    }
    s.canvas.Fill(background);
    return;
  }
  if (s.format == VectorFormat::kPdf) {
    s.surface.reset(cairo_pdf_surface_create_for_stream(
        AppendToString, &s.bytes, width_px, height_px));
    cairo_surface_t* pdf = s.surface.get();
    if (!s.svg.title.empty()) {
      cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_TITLE,
                                     s.svg.title.c_str());
    }
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR,
                                   "safetrack");
    cairo_pdf_surface_set_metadata(
        pdf, CAIRO_PDF_METADATA_CREATE_DATE,
        PdfCreationDate(std::getenv("SOURCE_DATE_EPOCH")).c_str());
  } else {
    s.surface.reset(cairo_svg_surface_create_for_stream(
        AppendToString, &s.bytes, width_px, height_px));
  }
  s.width_pt = width_px;
  s.height_pt = height_px;
  s.canvas.Begin(s.surface.get(), 1.0);
  s.canvas.Fill(background);
}

void CairoVectorRenderer::DrawPath(const std::vector<Point>& points_px,
                                   bool closed,
                                   const std::optional<Color>& fill,
                                   const std::optional<Stroke>& stroke) {
  state_->canvas.DrawPath(points_px, closed, fill, stroke);
}

void CairoVectorRenderer::DrawCircle(const Point& center_px, double radius_px,
                                     const std::optional<Color>& fill,
                                     const std::optional<Stroke>& stroke) {
  state_->canvas.DrawCircle(center_px, radius_px, fill, stroke);
}

void CairoVectorRenderer::DrawText(const Point& position_px,
                                   const std::string& text, double size_px,
                                   Color color, TextAnchor anchor,
                                   double rotation_degrees) {
  State& s = *state_;
  if (!s.canvas.active()) return;
  if (!text.empty()) s.svg.texts.push_back(text);
  if (s.text_metrics != nullptr && !text.empty()) {
    std::vector<Point> corners;
    s.svg.text_elements.push_back(SvgTextOf(position_px, text, size_px, color,
                                            anchor, rotation_degrees,
                                            *s.text_metrics, &corners));
    s.canvas.DrawPath(corners, true,
                      SvgTextPlaceholderColor(s.svg.text_elements.size() - 1),
                      std::nullopt);
    return;
  }
  s.canvas.DrawText(position_px, text, size_px, color, anchor,
                    rotation_degrees);
}

void CairoVectorRenderer::DrawImage(const Rect& rect_px, const ImageRgba& image,
                                    bool smooth) {
  State& s = *state_;
  if (image.width <= 0 || image.height <= 0) return;
  if (!s.canvas.active() || s.format != VectorFormat::kSvg) {
    s.canvas.DrawImage(rect_px, image, smooth);
    return;
  }
  s.canvas.DrawImage(rect_px, image, smooth,
                     SvgImagePlaceholder(s.svg.images.size()));
  s.svg.images.push_back({EncodePng(image), smooth});
}

void CairoVectorRenderer::SetClip(const std::optional<Rect>& rect_px) {
  state_->canvas.SetClip(rect_px);
}

std::string CairoVectorRenderer::Finish() {
  State& s = *state_;
  if (s.surface == nullptr || s.finished) {
    throw std::logic_error("vector document: no page to finish");
  }
  s.finished = true;
  const cairo_status_t drawing = s.canvas.status();
  s.canvas.End();
  // Finishing writes the document; errors while drawing or writing stick to
  // the context and the surface, so each is checked once, here.
  cairo_surface_finish(s.surface.get());
  const cairo_status_t writing = cairo_surface_status(s.surface.get());
  s.surface.reset();
  ThrowOnError(drawing);
  ThrowOnError(writing);
  if (s.format == VectorFormat::kSvg) {
    return FinishSvgDocument(s.bytes, s.svg);
  }
  return std::move(s.bytes);
}

}  // namespace safetrack
