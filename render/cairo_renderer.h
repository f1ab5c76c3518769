// The Cairo backend: draws into an in-memory ARGB32 image surface, with text
// from the embedded font through FreeType and fixed font options (grey
// antialiasing, no hinting, no hint metrics) so output does not depend on
// the machine. Cairo's error status is sticky; it is checked once, when the
// image is taken.
#ifndef SAFETRACK_RENDER_CAIRO_RENDERER_H_
#define SAFETRACK_RENDER_CAIRO_RENDERER_H_

#include <memory>
#include <string>
#include <vector>

#include "image.h"
#include "renderer.h"

namespace safetrack {

class CairoRenderer final : public Renderer {
 public:
  CairoRenderer();
  ~CairoRenderer() override;
  CairoRenderer(const CairoRenderer&) = delete;
  CairoRenderer& operator=(const CairoRenderer&) = delete;

  void Clear(int width_px, int height_px, Color background) override;
  void DrawPath(const std::vector<Point>& points_px, bool closed,
                const std::optional<Color>& fill,
                const std::optional<Stroke>& stroke) override;
  void DrawCircle(const Point& center_px, double radius_px,
                  const std::optional<Color>& fill,
                  const std::optional<Stroke>& stroke) override;
  void DrawText(const Point& position_px, const std::string& text,
                double size_px, Color color, TextAnchor anchor) override;

  // The surface's raw pixels, to start later frames from (a cached layer).
  std::vector<unsigned char> SaveLayer() const;
  // Starts a frame from a layer SaveLayer() returned at the same size.
  void RestoreLayer(const std::vector<unsigned char>& layer);

  // The drawn image; throws std::runtime_error if Cairo reported an error.
  ImageRgba TakeImage() const;
  void TakeImage(ImageRgba* image) const;

 private:
  struct State;
  void SetColor(Color color);
  void FillAndStroke(const std::optional<Color>& fill,
                     const std::optional<Stroke>& stroke);
  std::unique_ptr<State> state_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CAIRO_RENDERER_H_
