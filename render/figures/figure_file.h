// Writing a figure's scene to files: PNG (raster, at a chosen DPI), SVG and
// PDF (vector, through Cairo's SVG and PDF surfaces). A figure scene is laid
// out in points (1/72 inch): its width_px and height_px are the page size in
// points and every coordinate is in points, so the vector files have the
// intended physical size and the PNG is the same drawing scaled by dpi / 72.
// Output is reproducible: the same scene gives the same bytes, in any
// process. The PDF's creation date is SOURCE_DATE_EPOCH when that is set
// and valid, else fixed at 2000-01-01T00:00:00Z, never the clock (see
// PdfCreationDate in cairo_vector_renderer.h); SVG element ids are
// renumbered so Cairo's process-wide counters do not show.
#ifndef SAFETRACK_RENDER_FIGURES_FIGURE_FILE_H_
#define SAFETRACK_RENDER_FIGURES_FIGURE_FILE_H_

#include <string>
#include <vector>

#include "render/canvas/scene.h"
#include "render/plot/plot.h"
#include "src/scenario/figure_style.h"

namespace safetrack {

enum class FigureFormat { kPng, kSvg, kPdf };

// The file extension of a format, without the dot ("png", "svg", "pdf").
const char* FigureFormatExtension(FigureFormat format);

struct FigureFileOptions {
  double dpi = 150.0;  // PNG only
  std::vector<FigureFormat> formats{FigureFormat::kPng, FigureFormat::kSvg,
                                    FigureFormat::kPdf};
  // The document title in the PDF metadata and the SVG <title>.
  std::string title;
  // SVG text as <text> elements in the embedded font, not glyph outlines
  // (PDF text is text, its font embedded, either way).
  bool text_as_text = false;
};

// The file options of a style: its dpi and text_as_text, every format.
FigureFileOptions FigureFileOptionsOf(const ResolvedFigureStyle& style);

// Sizes a figure as the style asks: its width (the height following in the
// figure's own proportion unless the style gives one too), and its font
// scaled so that the figure's body text (9 pt in Figure's default) becomes
// the style's font size; a style that sets nothing leaves it as it is. The
// sizes given are kept (Figure::fixed_width, fixed_height).
void ApplyFigureStyle(const ResolvedFigureStyle& style, Figure* figure);

// The bytes of one file of the figure. Throws InputError for a figure
// smaller than 1 x 1 points and, for PNG, a dpi outside 10 ... 1200 or an
// image larger than kMaxImageSide (render_settings.h) pixels a side.
std::string RenderFigureBytes(const Scene& scene, FigureFormat format,
                              const FigureFileOptions& options);

// Writes `path_stem` + ".png" / ".svg" / ".pdf" for each requested format
// (once each, in the order given), each complete-or-absent; returns the
// paths written. Every file is rendered before the first is written, so a
// figure that cannot be drawn writes nothing. Throws InputError naming the
// path when a file cannot be written. `png_bytes`, when set and PNG is among
// the formats, receives the PNG's bytes.
std::vector<std::string> WriteFigureFiles(const Scene& scene,
                                          const std::string& path_stem,
                                          const FigureFileOptions& options,
                                          std::string* png_bytes = nullptr);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_FIGURES_FIGURE_FILE_H_
