#include "render/canvas/scene.h"

#include <algorithm>

#include "render/canvas/renderer.h"

namespace safetrack {

Point TextOriginOffset(TextAnchor anchor, double advance, double ascent,
                       double descent) {
  const double middle = (ascent - descent) / 2;
  switch (anchor) {
    case TextAnchor::kTopLeft:
      return {0.0, ascent};
    case TextAnchor::kTopCenter:
      return {-advance / 2, ascent};
    case TextAnchor::kTopRight:
      return {-advance, ascent};
    case TextAnchor::kCenterLeft:
      return {0.0, middle};
    case TextAnchor::kCenter:
      return {-advance / 2, middle};
    case TextAnchor::kCenterRight:
      return {-advance, middle};
    case TextAnchor::kBottomLeft:
      return {0.0, -descent};
    case TextAnchor::kBottomCenter:
      return {-advance / 2, -descent};
    case TextAnchor::kBottomRight:
      return {-advance, -descent};
  }
  return {0.0, ascent};
}

ViewTransform::ViewTransform(const Viewport& view, int width_px,
                             int height_px) {
  const double width_m = std::max(view.x_max - view.x_min, 1e-9);
  const double height_m = std::max(view.y_max - view.y_min, 1e-9);
  scale_ = std::min(width_px / width_m, height_px / height_m);
  offset_x_ = 0.5 * (width_px - scale_ * width_m) - scale_ * view.x_min;
  offset_y_ = 0.5 * (height_px - scale_ * height_m) + scale_ * view.y_max;
}

Point ViewTransform::ToPixel(const Point& world) const {
  return {offset_x_ + scale_ * world.x, offset_y_ - scale_ * world.y};
}

Point ViewTransform::ToWorld(const Point& pixel) const {
  return {(pixel.x - offset_x_) / scale_, (offset_y_ - pixel.y) / scale_};
}

void RenderScene(const Scene& scene, Renderer* renderer, bool clear) {
  const ViewTransform transform(scene.view, scene.width_px, scene.height_px);
  auto to_pixel = [&transform](const Point& p, Space space) {
    return space == Space::kWorld ? transform.ToPixel(p) : p;
  };
  if (clear) renderer->Clear(scene.width_px, scene.height_px, scene.background);
  std::vector<Point> pixels;
  for (const SceneItem& item : scene.items) {
    if (const auto* path = std::get_if<PathItem>(&item)) {
      pixels.clear();
      for (const Point& p : path->points) {
        pixels.push_back(to_pixel(p, path->space));
      }
      renderer->DrawPath(pixels, path->closed, path->fill, path->stroke);
    } else if (const auto* circle = std::get_if<CircleItem>(&item)) {
      const double radius = circle->space == Space::kWorld
                                ? circle->radius * transform.pixels_per_metre()
                                : circle->radius;
      renderer->DrawCircle(to_pixel(circle->center, circle->space), radius,
                           circle->fill, circle->stroke);
    } else if (const auto* text = std::get_if<TextItem>(&item)) {
      renderer->DrawText(to_pixel(text->position, text->space), text->text,
                         text->size_px, text->color, text->anchor,
                         text->rotation_degrees);
    } else if (const auto* image = std::get_if<ImageItem>(&item)) {
      // Images and clips are in screen pixels only (figures lay out in
      // points), so they pass through untransformed.
      if (image->image != nullptr) {
        renderer->DrawImage(image->rect_px, *image->image, image->smooth);
      }
    } else if (const auto* clip = std::get_if<ClipItem>(&item)) {
      renderer->SetClip(clip->rect_px);
    }
  }
}

}  // namespace safetrack
