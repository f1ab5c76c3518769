#include "render/cairo/cairo_renderer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "render/cairo/cairo_canvas.h"

namespace safetrack {

struct CairoRenderer::State {
  CairoCanvas canvas;
  CairoSurfacePtr surface;
  double scale = 1.0;          // requested for the next Clear
  double surface_scale = 1.0;  // the one the canvas draws with
  int width_px = 0;            // the surface's size in device pixels
  int height_px = 0;
};

CairoRenderer::CairoRenderer() : state_(std::make_unique<State>()) {}

CairoRenderer::~CairoRenderer() = default;

void CairoRenderer::set_scale(double pixels_per_unit) {
  if (!std::isfinite(pixels_per_unit) || !(pixels_per_unit > 0)) {
    throw std::invalid_argument("CairoRenderer: scale must be positive");
  }
  state_->scale = pixels_per_unit;
}

double CairoRenderer::scale() const { return state_->scale; }

void CairoRenderer::Clear(int width_px, int height_px, Color background) {
  State& s = *state_;
  const int width = static_cast<int>(std::lround(width_px * s.scale));
  const int height = static_cast<int>(std::lround(height_px * s.scale));
  // Animations clear once per frame at one size: the surface is reused.
  if (s.surface == nullptr || s.width_px != width || s.height_px != height ||
      s.surface_scale != s.scale) {
    s.canvas.End();
    s.surface.reset(
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
    s.canvas.Begin(s.surface.get(), s.scale);
    s.width_px = width;
    s.height_px = height;
    s.surface_scale = s.scale;
  }
  s.canvas.Fill(background);
}

void CairoRenderer::DrawPath(const std::vector<Point>& points_px, bool closed,
                             const std::optional<Color>& fill,
                             const std::optional<Stroke>& stroke) {
  state_->canvas.DrawPath(points_px, closed, fill, stroke);
}

void CairoRenderer::DrawCircle(const Point& center_px, double radius_px,
                               const std::optional<Color>& fill,
                               const std::optional<Stroke>& stroke) {
  state_->canvas.DrawCircle(center_px, radius_px, fill, stroke);
}

void CairoRenderer::DrawText(const Point& position_px, const std::string& text,
                             double size_px, Color color, TextAnchor anchor,
                             double rotation_degrees) {
  state_->canvas.DrawText(position_px, text, size_px, color, anchor,
                          rotation_degrees);
}

void CairoRenderer::DrawImage(const Rect& rect_px, const ImageRgba& image,
                              bool smooth) {
  state_->canvas.DrawImage(rect_px, image, smooth);
}

void CairoRenderer::SetClip(const std::optional<Rect>& rect_px) {
  state_->canvas.SetClip(rect_px);
}

std::vector<unsigned char> CairoRenderer::SaveLayer() const {
  std::vector<unsigned char> layer;
  SaveLayer(&layer);
  return layer;
}

void CairoRenderer::SaveLayer(std::vector<unsigned char>* layer) const {
  cairo_surface_t* surface = state_->surface.get();
  if (surface == nullptr) {
    layer->clear();
    return;
  }
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  layer->assign(data, data + stride * state_->height_px);
}

void CairoRenderer::RestoreLayer(const std::vector<unsigned char>& layer) {
  cairo_surface_t* surface = state_->surface.get();
  if (surface == nullptr) return;
  cairo_surface_flush(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  if (layer.size() != static_cast<std::size_t>(stride) * state_->height_px) {
    throw std::logic_error("RestoreLayer: layer of another size");
  }
  std::memcpy(cairo_image_surface_get_data(surface), layer.data(),
              layer.size());
  cairo_surface_mark_dirty(surface);
  state_->canvas.SetClip(std::nullopt);
}

ImageRgba CairoRenderer::TakeImage() const {
  ImageRgba image;
  TakeImage(&image);
  return image;
}

void CairoRenderer::TakeImage(ImageRgba* image) const {
  cairo_surface_t* surface = state_->surface.get();
  if (surface == nullptr) throw std::logic_error("nothing drawn");
  const cairo_status_t status = state_->canvas.status();
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") +
                             cairo_status_to_string(status));
  }
  cairo_surface_flush(surface);
  const int width = state_->width_px;
  const int height = state_->height_px;
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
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
