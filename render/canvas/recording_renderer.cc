#include "render/canvas/recording_renderer.h"

namespace safetrack {

void RecordingRenderer::Clear(int width_px, int height_px, Color background) {
  RecordedCall call(RecordedCall::Kind::kClear);
  call.points = {
      {static_cast<double>(width_px), static_cast<double>(height_px)}};
  call.fill = background;
  calls_.push_back(call);
}

void RecordingRenderer::DrawPath(const std::vector<Point>& points_px,
                                 bool closed, const std::optional<Color>& fill,
                                 const std::optional<Stroke>& stroke) {
  RecordedCall call(RecordedCall::Kind::kPath);
  call.points = points_px;
  call.closed = closed;
  call.fill = fill;
  call.stroke = stroke;
  calls_.push_back(call);
}

void RecordingRenderer::DrawCircle(const Point& center_px, double radius_px,
                                   const std::optional<Color>& fill,
                                   const std::optional<Stroke>& stroke) {
  RecordedCall call(RecordedCall::Kind::kCircle);
  call.points = {center_px};
  call.size = radius_px;
  call.fill = fill;
  call.stroke = stroke;
  calls_.push_back(call);
}

void RecordingRenderer::DrawText(const Point& position_px,
                                 const std::string& text, double size_px,
                                 Color color, TextAnchor anchor,
                                 double rotation_degrees) {
  RecordedCall call(RecordedCall::Kind::kText);
  call.points = {position_px};
  call.size = size_px;
  call.fill = color;
  call.text = text;
  call.anchor = anchor;
  call.rotation_degrees = rotation_degrees;
  calls_.push_back(call);
}

void RecordingRenderer::DrawImage(const Rect& rect_px, const ImageRgba& image,
                                  bool smooth) {
  RecordedCall call(RecordedCall::Kind::kImage);
  call.rect = rect_px;
  call.image_width = image.width;
  call.image_height = image.height;
  call.smooth = smooth;
  calls_.push_back(call);
}

void RecordingRenderer::SetClip(const std::optional<Rect>& rect_px) {
  RecordedCall call(RecordedCall::Kind::kClip);
  call.rect = rect_px;
  calls_.push_back(call);
}

}  // namespace safetrack
