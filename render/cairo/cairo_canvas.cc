#include "render/cairo/cairo_canvas.h"

#include <cairo-ft.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "render/text/freetype_face.h"
#include "src/base/angles.h"

namespace safetrack {
namespace {

// The key under which a Cairo font face holds the FreeType face it draws.
const cairo_user_data_key_t kFreeTypeFaceKey{};

void DestroyFreeTypeFace(void* face) {
  delete static_cast<EmbeddedFontFace*>(face);
}

void DestroyString(void* text) { delete static_cast<std::string*>(text); }

// Cairo keeps mime data as long as the surface, which may outlive the
// call (recording surfaces hold it until the document is finished), so it
// gets a copy of its own.
void AttachUri(cairo_surface_t* surface, const std::string& uri) {
  auto copy = std::make_unique<std::string>(uri);
  if (cairo_surface_set_mime_data(
          surface, CAIRO_MIME_TYPE_URI,
          reinterpret_cast<const unsigned char*>(copy->data()), copy->size(),
          DestroyString, copy.get()) == CAIRO_STATUS_SUCCESS) {
    copy.release();  // now owned by the surface
  }
}

// A Cairo image surface holding `image` premultiplied, as ARGB32 wants.
CairoSurfacePtr PremultipliedSurface(const ImageRgba& image) {
  CairoSurfacePtr surface(cairo_image_surface_create(
      CAIRO_FORMAT_ARGB32, image.width, image.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    return surface;  // drawing it puts the error on the context
  }
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + y * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p =
          &image.pixels[4u * (static_cast<unsigned>(y) * image.width + x)];
      const unsigned a = p[3];
      auto premultiply = [a](unsigned c) { return (c * a + 127) / 255; };
      row[x] = (a << 24) | (premultiply(p[0]) << 16) |
               (premultiply(p[1]) << 8) | premultiply(p[2]);
    }
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

}  // namespace

CairoCanvas::CairoCanvas() {
  // Cairo may keep the font face alive after this canvas is gone (its
  // scaled-font cache holds references), so the FreeType face and library
  // are handed to the font face and freed with it, not with the canvas.
  auto freetype = std::make_unique<EmbeddedFontFace>();
  font_face_.reset(cairo_ft_font_face_create_for_ft_face(freetype->face(),
                                                         FT_LOAD_NO_HINTING));
  if (cairo_font_face_set_user_data(font_face_.get(), &kFreeTypeFaceKey,
                                    freetype.get(), DestroyFreeTypeFace) !=
      CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot create the Cairo font face");
  }
  freetype.release();  // now owned by font_face_
  font_options_.reset(cairo_font_options_create());
  cairo_font_options_set_antialias(font_options_.get(), CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(font_options_.get(), CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(font_options_.get(),
                                      CAIRO_HINT_METRICS_OFF);
}

CairoCanvas::~CairoCanvas() = default;

void CairoCanvas::Begin(cairo_surface_t* surface, double scale) {
  cr_.reset(cairo_create(surface));
  cairo_t* cr = cr_.get();
  cairo_scale(cr, scale, scale);
  cairo_set_font_face(cr, font_face_.get());
  cairo_set_font_options(cr, font_options_.get());
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
}

void CairoCanvas::End() { cr_.reset(); }

cairo_status_t CairoCanvas::status() const {
  return cr_ == nullptr ? CAIRO_STATUS_SUCCESS : cairo_status(cr_.get());
}

void CairoCanvas::Fill(Color color) {
  if (cr_ == nullptr) return;
  cairo_t* cr = cr_.get();
  cairo_reset_clip(cr);
  cairo_save(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  SetColor(color);
  cairo_paint(cr);
  cairo_restore(cr);
}

void CairoCanvas::SetColor(Color color) {
  cairo_set_source_rgba(cr_.get(), color.r / 255.0, color.g / 255.0,
                        color.b / 255.0, color.a / 255.0);
}

void CairoCanvas::FillAndStroke(const std::optional<Color>& fill,
                                const std::optional<Stroke>& stroke) {
  cairo_t* cr = cr_.get();
  if (fill) {
    SetColor(*fill);
    if (stroke) {
      cairo_fill_preserve(cr);
    } else {
      cairo_fill(cr);
    }
  }
  if (stroke) {
    SetColor(stroke->color);
    cairo_set_line_width(cr, stroke->width_px);
    cairo_set_dash(cr, stroke->dash_px.data(),
                   static_cast<int>(stroke->dash_px.size()), 0.0);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void CairoCanvas::DrawPath(const std::vector<Point>& points, bool closed,
                           const std::optional<Color>& fill,
                           const std::optional<Stroke>& stroke) {
  if (cr_ == nullptr || points.empty()) return;
  cairo_t* cr = cr_.get();
  cairo_move_to(cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) {
    cairo_line_to(cr, points[i].x, points[i].y);
  }
  if (closed) cairo_close_path(cr);
  FillAndStroke(fill, stroke);
}

void CairoCanvas::DrawCircle(const Point& center, double radius,
                             const std::optional<Color>& fill,
                             const std::optional<Stroke>& stroke) {
  if (cr_ == nullptr || !(radius > 0)) return;
  cairo_new_sub_path(cr_.get());
  cairo_arc(cr_.get(), center.x, center.y, radius, 0.0, 2 * kPi);
  FillAndStroke(fill, stroke);
}

void CairoCanvas::DrawText(const Point& position, const std::string& text,
                           double size, Color color, TextAnchor anchor,
                           double rotation_degrees) {
  if (cr_ == nullptr || text.empty()) return;
  cairo_t* cr = cr_.get();
  cairo_set_font_size(cr, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  const Point offset =
      TextOriginOffset(anchor, extents.x_advance, font.ascent, font.descent);
  SetColor(color);
  if (rotation_degrees == 0.0) {
    // Unrotated text is placed without touching the matrix, so animation
    // frames stay identical to their goldens.
    cairo_move_to(cr, position.x + offset.x, position.y + offset.y);
    cairo_show_text(cr, text.c_str());
  } else {
    cairo_save(cr);
    cairo_translate(cr, position.x, position.y);
    // Screen y grows downwards, so counter-clockwise on screen is a
    // negative angle for Cairo.
    cairo_rotate(cr, -rotation_degrees * kPi / 180.0);
    cairo_move_to(cr, offset.x, offset.y);
    cairo_show_text(cr, text.c_str());
    cairo_restore(cr);
  }
  cairo_new_path(cr);
}

void CairoCanvas::DrawImage(const Rect& rect, const ImageRgba& image,
                            bool smooth, const std::string& uri) {
  if (cr_ == nullptr || image.width <= 0 || image.height <= 0 ||
      !(rect.width > 0) || !(rect.height > 0)) {
    return;
  }
  const CairoSurfacePtr source = PremultipliedSurface(image);
  if (!uri.empty()) AttachUri(source.get(), uri);
  cairo_t* cr = cr_.get();
  cairo_save(cr);
  cairo_translate(cr, rect.x, rect.y);
  cairo_scale(cr, rect.width / image.width, rect.height / image.height);
  cairo_set_source_surface(cr, source.get(), 0, 0);
  cairo_pattern_t* pattern = cairo_get_source(cr);
  // Nearest keeps heatmap cells sharp at any scale (the PDF surface writes
  // /Interpolate false; for SVG see svg_document.h). Smooth images pad
  // their edge pixels outwards, so the border does not fade into the
  // background.
  cairo_pattern_set_filter(pattern,
                           smooth ? CAIRO_FILTER_GOOD : CAIRO_FILTER_NEAREST);
  if (smooth) cairo_pattern_set_extend(pattern, CAIRO_EXTEND_PAD);
  cairo_rectangle(cr, 0, 0, image.width, image.height);
  cairo_fill(cr);
  cairo_restore(cr);
}

void CairoCanvas::SetClip(const std::optional<Rect>& rect) {
  if (cr_ == nullptr) return;
  cairo_t* cr = cr_.get();
  cairo_reset_clip(cr);
  if (!rect) return;
  cairo_rectangle(cr, rect->x, rect->y, rect->width, rect->height);
  cairo_clip(cr);
}

}  // namespace safetrack
