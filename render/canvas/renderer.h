// The renderer interface: a handful of drawing calls in pixel coordinates,
// in the spirit of matplotlib's backends. Scenes never see a backend; a
// backend never sees a trajectory. Implementations: CairoRenderer (raster),
// CairoVectorRenderer (SVG and PDF) and RecordingRenderer (lists the calls,
// for tests).
#ifndef SAFETRACK_RENDER_CANVAS_RENDERER_H_
#define SAFETRACK_RENDER_CANVAS_RENDERER_H_

#include <optional>
#include <string>
#include <vector>

#include "render/canvas/scene.h"

namespace safetrack {

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Starts a frame of the given size filled with `background`.
  virtual void Clear(int width_px, int height_px, Color background) = 0;
  virtual void DrawPath(const std::vector<Point>& points_px, bool closed,
                        const std::optional<Color>& fill,
                        const std::optional<Stroke>& stroke) = 0;
  virtual void DrawCircle(const Point& center_px, double radius_px,
                          const std::optional<Color>& fill,
                          const std::optional<Stroke>& stroke) = 0;
  // `rotation_degrees` turns the text counter-clockwise on screen about
  // `position_px`; the anchor is taken in the text's rotated frame.
  virtual void DrawText(const Point& position_px, const std::string& text,
                        double size_px, Color color, TextAnchor anchor,
                        double rotation_degrees) = 0;
  // Stretches `image` over `rect_px`, nearest-neighbour unless `smooth`.
  virtual void DrawImage(const Rect& rect_px, const ImageRgba& image,
                         bool smooth) = 0;
  // Clips later drawing to `rect_px` (replacing any earlier clip), or
  // removes the clip for std::nullopt. Clear removes it as well.
  virtual void SetClip(const std::optional<Rect>& rect_px) = 0;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CANVAS_RENDERER_H_
