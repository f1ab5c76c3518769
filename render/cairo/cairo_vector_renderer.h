// The Cairo vector backend: draws one page of an SVG or PDF document into
// memory through CairoCanvas (cairo_canvas.h), the drawing code the raster
// backend uses too, so a figure looks the same in every format. The page is
// measured in points (1/72 inch): Clear's width and height are its size and
// every coordinate is in points.
//
// Output is reproducible, the same drawing giving the same bytes in any
// process: the PDF's creation date is fixed (PdfCreationDate), and the
// SVG's element ids, which Cairo numbers from process-wide counters, are
// renumbered in document order. Cairo draws glyphs as paths in SVG, so the
// SVG gets a <title> and a <desc> listing every text drawn, to keep it
// accessible and searchable; with text_as_text the SVG's texts are <text>
// elements in the embedded font instead, cut to their glyphs
// (svg_document.h, render/text/font_subset.h). PDF text is always text
// (extractable, with ToUnicode maps, the font embedded as a subset).
#ifndef SAFETRACK_RENDER_CAIRO_CAIRO_VECTOR_RENDERER_H_
#define SAFETRACK_RENDER_CAIRO_CAIRO_VECTOR_RENDERER_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/canvas/image.h"
#include "render/canvas/renderer.h"

namespace safetrack {

enum class VectorFormat { kSvg, kPdf };

class CairoVectorRenderer final : public Renderer {
 public:
  // `title` goes into the PDF's metadata and the SVG's <title>; the PDF's
  // creator is "safetrack". `text_as_text` writes the SVG's texts as
  // <text> elements (PDF text is text either way).
  CairoVectorRenderer(VectorFormat format, std::string title,
                      bool text_as_text = false);
  ~CairoVectorRenderer() override;
  CairoVectorRenderer(const CairoVectorRenderer&) = delete;
  CairoVectorRenderer& operator=(const CairoVectorRenderer&) = delete;

  // The first Clear starts the page, width_px x height_px points; later
  // ones repaint it and must keep its size (std::logic_error otherwise).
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

  // Ends the document and returns its bytes; the renderer draws nothing
  // afterwards. Throws std::runtime_error if Cairo reported an error and
  // std::logic_error if no page was started or it was already finished.
  std::string Finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The PDF creation date, in the ISO 8601 form Cairo's metadata takes
// ("2000-01-01T00:00:00Z"): from `source_date_epoch` (the SOURCE_DATE_EPOCH
// convention of reproducible builds: decimal seconds since 1970 UTC) when it
// is set and valid (digits only, up to year 9999), else the fixed date
// 2000-01-01T00:00:00Z, never the clock. Cairo 1.16 ignores the variable
// itself, so the renderer sets the date explicitly, passing
// std::getenv("SOURCE_DATE_EPOCH").
std::string PdfCreationDate(const char* source_date_epoch);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CAIRO_CAIRO_VECTOR_RENDERER_H_
