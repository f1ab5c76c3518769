// A renderer that draws nothing and lists the calls it receives, so scene
// builders can be tested without a backend.
#ifndef SAFETRACK_RENDER_CANVAS_RECORDING_RENDERER_H_
#define SAFETRACK_RENDER_CANVAS_RECORDING_RENDERER_H_

#include <string>
#include <vector>

#include "render/canvas/renderer.h"

namespace safetrack {

struct RecordedCall {
  enum class Kind { kClear, kPath, kCircle, kText, kImage, kClip };
  explicit RecordedCall(Kind k) : kind(k) {}
  Kind kind;
  std::vector<Point> points;  // path vertices, or the circle / text position
  double size = 0.0;          // circle radius or text size, px
  bool closed = false;
  std::optional<Color> fill;
  std::optional<Stroke> stroke;
  std::string text;
  TextAnchor anchor = TextAnchor::kTopLeft;
  double rotation_degrees = 0.0;
  std::optional<Rect> rect;  // the image's rectangle, or the clip (none: off)
  int image_width = 0;       // the image's size in its own pixels
  int image_height = 0;
  bool smooth = false;
};

class RecordingRenderer final : public Renderer {
 public:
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

  const std::vector<RecordedCall>& calls() const { return calls_; }

 private:
  std::vector<RecordedCall> calls_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CANVAS_RECORDING_RENDERER_H_
