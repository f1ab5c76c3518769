// Internal to render/: the drawing code CairoRenderer (raster) and
// CairoVectorRenderer (SVG, PDF) share, so raster and vector output are the
// same drawing on different Cairo surfaces. It owns the font (the embedded
// font through FreeType, with fixed font options: grey antialiasing, no
// hinting, no hint metrics, so text does not depend on the machine) and a
// cairo_t on the surface it was given; the renderers own their surfaces.
// Cairo's error status is sticky: drawing calls do not check it, the
// renderers check status() once when they hand out the result.
#ifndef SAFETRACK_RENDER_CAIRO_CAIRO_CANVAS_H_
#define SAFETRACK_RENDER_CAIRO_CAIRO_CANVAS_H_

#include <cairo.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/canvas/image.h"
#include "render/canvas/scene.h"

namespace safetrack {

struct CairoContextDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};
struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* surface) const {
    cairo_surface_destroy(surface);
  }
};
struct CairoFontFaceDeleter {
  void operator()(cairo_font_face_t* face) const {
    cairo_font_face_destroy(face);
  }
};
struct CairoFontOptionsDeleter {
  void operator()(cairo_font_options_t* options) const {
    cairo_font_options_destroy(options);
  }
};
using CairoContextPtr = std::unique_ptr<cairo_t, CairoContextDeleter>;
using CairoSurfacePtr = std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter>;

class CairoCanvas {
 public:
  // Throws std::runtime_error if the embedded font cannot be loaded.
  CairoCanvas();
  ~CairoCanvas();
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  // Draws on `surface` from now on (the canvas keeps a reference), with one
  // user unit (pixel or point of the scene) mapped to `scale` device units.
  void Begin(cairo_surface_t* surface, double scale);
  // Releases the surface; drawing calls do nothing until the next Begin.
  void End();
  bool active() const { return cr_ != nullptr; }
  // The context's sticky error status; success while not active.
  cairo_status_t status() const;
  // The context (null while not active), to measure text exactly as
  // DrawText does, in tests.
  cairo_t* context() const { return cr_.get(); }

  // Replaces everything on the surface with `color` and removes the clip.
  void Fill(Color color);
  void DrawPath(const std::vector<Point>& points, bool closed,
                const std::optional<Color>& fill,
                const std::optional<Stroke>& stroke);
  void DrawCircle(const Point& center, double radius,
                  const std::optional<Color>& fill,
                  const std::optional<Stroke>& stroke);
  void DrawText(const Point& position, const std::string& text, double size,
                Color color, TextAnchor anchor, double rotation_degrees);
  // A non-empty `uri` is attached as the image's CAIRO_MIME_TYPE_URI: the
  // SVG surface then writes it as the <image>'s href instead of the pixels
  // (the vector backend's placeholder, see svg_document.h); other surfaces
  // ignore it.
  void DrawImage(const Rect& rect, const ImageRgba& image, bool smooth,
                 const std::string& uri = std::string());
  void SetClip(const std::optional<Rect>& rect);

 private:
  void SetColor(Color color);
  void FillAndStroke(const std::optional<Color>& fill,
                     const std::optional<Stroke>& stroke);

  std::unique_ptr<cairo_font_face_t, CairoFontFaceDeleter> font_face_;
  std::unique_ptr<cairo_font_options_t, CairoFontOptionsDeleter> font_options_;
  CairoContextPtr cr_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CAIRO_CAIRO_CANVAS_H_
