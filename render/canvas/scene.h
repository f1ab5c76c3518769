// A scene: a backend-independent list of primitives (paths, circles, text,
// images, clip rectangles) with styles, in world coordinates (metres, y up)
// or in screen pixels for overlays and figures. Scene builders produce scenes
// and never see a backend; RenderScene maps a scene onto any Renderer with an
// equal-aspect view.
#ifndef SAFETRACK_RENDER_CANVAS_SCENE_H_
#define SAFETRACK_RENDER_CANVAS_SCENE_H_

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "render/canvas/image.h"

namespace safetrack {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

struct Stroke {
  Color color;
  double width_px = 1.0;
  std::vector<double> dash_px;  // on/off lengths; empty for a solid line
};

enum class Space { kWorld, kScreen };

// An axis-aligned rectangle in screen pixels (y grows downwards).
struct Rect {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;
};

struct PathItem {
  std::vector<Point> points;
  bool closed = false;
  std::optional<Color> fill;
  std::optional<Stroke> stroke;
  Space space = Space::kWorld;
};

struct CircleItem {
  Point center;
  double radius = 0.0;  // metres in world space, pixels in screen space
  std::optional<Color> fill;
  std::optional<Stroke> stroke;
  Space space = Space::kWorld;
};

enum class TextAnchor {
  kTopLeft,
  kTopCenter,
  kCenter,
  kBottomCenter,
  kTopRight,
  kCenterRight,
  kCenterLeft,
  kBottomLeft,
  kBottomRight
};

// Where a text's origin (the start of its baseline) goes relative to its
// anchor point, in the text's own frame (y down). Anchors align the advance
// box horizontally and the font's ascent and descent vertically, so lines
// of a block line up whatever their glyphs. Every backend places text so.
Point TextOriginOffset(TextAnchor anchor, double advance, double ascent,
                       double descent);

struct TextItem {
  Point position;
  std::string text;  // UTF-8, one line
  double size_px = 14.0;
  Color color;
  TextAnchor anchor = TextAnchor::kTopLeft;
  Space space = Space::kScreen;
  // Counter-clockwise as seen on screen, about `position`; the anchor is
  // taken in the text's own rotated frame (90 makes a y-axis label).
  double rotation_degrees = 0.0;
};

// A raster image stretched over a screen rectangle: heatmaps in figures.
// `smooth` false scales with nearest-neighbour sampling, so cells stay sharp.
struct ImageItem {
  Rect rect_px;
  std::shared_ptr<const ImageRgba> image;
  bool smooth = false;
};

// Clips every later item to a screen rectangle, until the next ClipItem;
// an empty `rect_px` removes the clip.
struct ClipItem {
  std::optional<Rect> rect_px;
};

using SceneItem =
    std::variant<PathItem, CircleItem, TextItem, ImageItem, ClipItem>;

// The world rectangle a scene shows; it is fitted into the image with equal
// aspect ratio and centred.
struct Viewport {
  double x_min = -1.0, x_max = 1.0;
  double y_min = -1.0, y_max = 1.0;
};

struct Scene {
  int width_px = 800;
  int height_px = 800;
  Color background{255, 255, 255, 255};
  Viewport view;
  std::vector<SceneItem> items;
};

// World-to-pixel mapping with equal aspect ratio (pixel y grows downwards).
class ViewTransform {
 public:
  ViewTransform(const Viewport& view, int width_px, int height_px);
  Point ToPixel(const Point& world) const;
  Point ToWorld(const Point& pixel) const;
  double pixels_per_metre() const { return scale_; }

 private:
  double scale_;
  double offset_x_;
  double offset_y_;
};

class Renderer;
// Draws the scene's items in order; `background` is drawn first unless
// `clear` is false (for layering onto an image the renderer already holds).
void RenderScene(const Scene& scene, Renderer* renderer, bool clear = true);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CANVAS_SCENE_H_
