// The Cairo raster backend: draws into an in-memory ARGB32 image surface
// through CairoCanvas (cairo_canvas.h), which it shares with the vector
// backend (cairo_vector_renderer.h). Text is drawn with the embedded font and
// fixed font options, so output does not depend on the machine. Cairo's
// error status is sticky; it is checked once, when the image is taken.
#ifndef SAFETRACK_RENDER_CAIRO_CAIRO_RENDERER_H_
#define SAFETRACK_RENDER_CAIRO_CAIRO_RENDERER_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/canvas/image.h"
#include "render/canvas/renderer.h"

namespace safetrack {

class CairoRenderer final : public Renderer {
 public:
  CairoRenderer();
  ~CairoRenderer() override;
  CairoRenderer(const CairoRenderer&) = delete;
  CairoRenderer& operator=(const CairoRenderer&) = delete;

  // Device pixels per drawing unit, from the next Clear on (default 1): a
  // figure laid out in points renders at `dpi` with dpi / 72. Throws
  // std::invalid_argument unless finite and positive.
  void set_scale(double pixels_per_unit);
  double scale() const;

  // Starts a frame of round(width * scale) x round(height * scale) pixels
  // filled with `background`, with no clip; the other calls take
  // coordinates in units of width and height.
  void Clear(int width_px, int height_px, Color background) override;
  void DrawPath(const std::vector<Point>& points_px, bool closed,
                const std::optional<Color>& fill,
                const std::optional<Stroke>& stroke) override;
  void DrawCircle(const Point& center_px, double radius_px,
                  const std::optional<Color>& fill,
                  const std::optional<Stroke>& stroke) override;
  void DrawText(const Point& position_px, const std::string& text,
                double size_px, Color color, TextAnchor anchor,
                double rotation_degrees) override;
  void DrawImage(const Rect& rect_px, const ImageRgba& image,
                 bool smooth) override;
  void SetClip(const std::optional<Rect>& rect_px) override;

  // The surface's raw pixels, to start later frames from (a cached layer);
  // the second form reuses the vector's memory.
  std::vector<unsigned char> SaveLayer() const;
  void SaveLayer(std::vector<unsigned char>* layer) const;
  // Starts a frame from a layer SaveLayer() returned at the same size, with
  // no clip.
  void RestoreLayer(const std::vector<unsigned char>& layer);

  // The drawn image; throws std::runtime_error if Cairo reported an error.
  ImageRgba TakeImage() const;
  void TakeImage(ImageRgba* image) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CAIRO_CAIRO_RENDERER_H_
