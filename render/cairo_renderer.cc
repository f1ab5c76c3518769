#include "cairo_renderer.h"

#include <cairo-ft.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstring>
#include <stdexcept>

#include "embedded_font.h"

namespace safetrack {

struct CairoRenderer::State {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  cairo_font_face_t* font_face = nullptr;
  cairo_font_options_t* font_options = nullptr;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  int width = 0;
  int height = 0;

  ~State() {
    if (cr != nullptr) cairo_destroy(cr);
    if (surface != nullptr) cairo_surface_destroy(surface);
    if (font_options != nullptr) cairo_font_options_destroy(font_options);
    if (font_face != nullptr) cairo_font_face_destroy(font_face);
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

CairoRenderer::CairoRenderer() : state_(std::make_unique<State>()) {
  // Each renderer owns its FreeType face: faces must not be shared between
  // threads, and renderers draw frames in parallel.
  if (FT_Init_FreeType(&state_->library) != 0 ||
      FT_New_Memory_Face(state_->library, EmbeddedFontData(),
                         static_cast<FT_Long>(EmbeddedFontSize()), 0,
                         &state_->face) != 0) {
    throw std::runtime_error("cannot load the embedded font");
  }
  state_->font_face =
      cairo_ft_font_face_create_for_ft_face(state_->face, FT_LOAD_NO_HINTING);
  state_->font_options = cairo_font_options_create();
  cairo_font_options_set_antialias(state_->font_options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(state_->font_options,
                                    CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(state_->font_options,
                                      CAIRO_HINT_METRICS_OFF);
}

CairoRenderer::~CairoRenderer() = default;

void CairoRenderer::Clear(int width_px, int height_px, Color background) {
  if (state_->surface == nullptr || state_->width != width_px ||
      state_->height != height_px) {
    if (state_->cr != nullptr) cairo_destroy(state_->cr);
    if (state_->surface != nullptr) cairo_surface_destroy(state_->surface);
    state_->surface =
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px);
    state_->cr = cairo_create(state_->surface);
    state_->width = width_px;
    state_->height = height_px;
    cairo_set_font_face(state_->cr, state_->font_face);
    cairo_set_font_options(state_->cr, state_->font_options);
    cairo_set_line_join(state_->cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(state_->cr, CAIRO_LINE_CAP_ROUND);
  }
  cairo_t* cr = state_->cr;
  cairo_save(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  SetColor(background);
  cairo_paint(cr);
  cairo_restore(cr);
}

void CairoRenderer::SetColor(Color color) {
  cairo_set_source_rgba(state_->cr, color.r / 255.0, color.g / 255.0,
                        color.b / 255.0, color.a / 255.0);
}

void CairoRenderer::FillAndStroke(const std::optional<Color>& fill,
                                  const std::optional<Stroke>& stroke) {
  cairo_t* cr = state_->cr;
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

void CairoRenderer::DrawPath(const std::vector<Point>& points_px, bool closed,
                             const std::optional<Color>& fill,
                             const std::optional<Stroke>& stroke) {
  if (state_->cr == nullptr || points_px.empty()) return;
  cairo_t* cr = state_->cr;
  cairo_move_to(cr, points_px[0].x, points_px[0].y);
  for (std::size_t i = 1; i < points_px.size(); ++i) {
    cairo_line_to(cr, points_px[i].x, points_px[i].y);
  }
  if (closed) cairo_close_path(cr);
  FillAndStroke(fill, stroke);
}

void CairoRenderer::DrawCircle(const Point& center_px, double radius_px,
                               const std::optional<Color>& fill,
                               const std::optional<Stroke>& stroke) {
  if (state_->cr == nullptr || !(radius_px > 0)) return;
  cairo_new_sub_path(state_->cr);
  cairo_arc(state_->cr, center_px.x, center_px.y, radius_px, 0.0,
            2 * 3.141592653589793);
  FillAndStroke(fill, stroke);
}

void CairoRenderer::DrawText(const Point& position_px, const std::string& text,
                             double size_px, Color color, TextAnchor anchor) {
  if (state_->cr == nullptr || text.empty()) return;
  cairo_t* cr = state_->cr;
  cairo_set_font_size(cr, size_px);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  // Anchors align the advance box horizontally and the font's ascent /
  // descent vertically, so lines of a block line up whatever their glyphs.
  double x = position_px.x;
  double y = position_px.y;
  switch (anchor) {
    case TextAnchor::kTopLeft:
      y += font.ascent;
      break;
    case TextAnchor::kTopCenter:
      x -= extents.x_advance / 2;
      y += font.ascent;
      break;
    case TextAnchor::kTopRight:
      x -= extents.x_advance;
      y += font.ascent;
      break;
    case TextAnchor::kCenter:
      x -= extents.x_advance / 2;
      y += (font.ascent - font.descent) / 2;
      break;
    case TextAnchor::kCenterLeft:
      y += (font.ascent - font.descent) / 2;
      break;
    case TextAnchor::kCenterRight:
      x -= extents.x_advance;
      y += (font.ascent - font.descent) / 2;
      break;
    case TextAnchor::kBottomCenter:
      x -= extents.x_advance / 2;
      y -= font.descent;
      break;
  }
  SetColor(color);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

std::vector<unsigned char> CairoRenderer::SaveLayer() const {
  if (state_->surface == nullptr) return {};
  cairo_surface_flush(state_->surface);
  const unsigned char* data = cairo_image_surface_get_data(state_->surface);
  const int stride = cairo_image_surface_get_stride(state_->surface);
  return std::vector<unsigned char>(data, data + stride * state_->height);
}

void CairoRenderer::RestoreLayer(const std::vector<unsigned char>& layer) {
  if (state_->surface == nullptr) return;
  cairo_surface_flush(state_->surface);
  const int stride = cairo_image_surface_get_stride(state_->surface);
  if (layer.size() != static_cast<std::size_t>(stride) * state_->height) {
    throw std::logic_error("RestoreLayer: layer of another size");
  }
  std::memcpy(cairo_image_surface_get_data(state_->surface), layer.data(),
              layer.size());
  cairo_surface_mark_dirty(state_->surface);
}

ImageRgba CairoRenderer::TakeImage() const {
  ImageRgba image;
  TakeImage(&image);
  return image;
}

void CairoRenderer::TakeImage(ImageRgba* image) const {
  if (state_->surface == nullptr) throw std::logic_error("nothing drawn");
  const cairo_status_t status = cairo_status(state_->cr);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") +
                             cairo_status_to_string(status));
  }
  cairo_surface_flush(state_->surface);
  const int width = state_->width;
  const int height = state_->height;
  const unsigned char* data = cairo_image_surface_get_data(state_->surface);
  const int stride = cairo_image_surface_get_stride(state_->surface);
  image->width = width;
  image->height = height;
  image->pixels.resize(4u * width * height);
  // ARGB32 is premultiplied native-endian 0xAARRGGBB; straight RGBA bytes
  // are a byte swizzle for opaque pixels and need un-premultiplying only
  // where alpha is partial.
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
    std::uint8_t* out = &image->pixels[4u * y * width];
    for (int x = 0; x < width; ++x) {
      const std::uint32_t argb = row[x];
      const std::uint32_t rgba = ((argb >> 16) & 0xFFu) | (argb & 0xFF00u) |
                                 ((argb & 0xFFu) << 16) | (argb & 0xFF000000u);
      std::memcpy(out + 4 * x, &rgba, 4);
    }
    for (int x = 0; x < width; ++x) {
      const unsigned a = row[x] >> 24;
      if (a == 255 || a == 0) continue;
      std::uint8_t* p = out + 4 * x;
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>((p[c] * 255 + a / 2) / a);
    }
  }
}

}  // namespace safetrack
