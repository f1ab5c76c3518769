// The renderer interface: a handful of drawing calls in pixel coordinates,
// in the spirit of matplotlib's backends. Scenes never see a backend; a
// backend never sees a trajectory. Implementations: CairoRenderer (raster)
// and RecordingRenderer (lists the calls, for tests).
#ifndef SAFETRACK_RENDER_RENDERER_H_
#define SAFETRACK_RENDER_RENDERER_H_

#include <optional>
#include <string>
#include <vector>

#include "scene.h"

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
  virtual void DrawText(const Point& position_px, const std::string& text,
                        double size_px, Color color, TextAnchor anchor) = 0;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_RENDERER_H_
