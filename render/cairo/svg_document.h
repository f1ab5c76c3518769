// Internal to render/: what CairoVectorRenderer does to Cairo's SVG output
// to make it reproducible, faithful and accessible.
//  - Cairo names elements after process-wide counters (image and surface
//    ids), so the same drawing would get other ids in a later render: ids
//    are renumbered in order of appearance.
//  - Cairo 1.16 writes no filter for images, so nearest-neighbour heatmaps
//    would be smoothed by viewers. The renderer gives each image a
//    placeholder href (SvgImagePlaceholder); here it becomes the image's
//    PNG, with image-rendering set for nearest-neighbour images. Images
//    Cairo left out (clipped away) simply never appear.
//  - Cairo draws glyphs as paths, so a <title> and a <desc> listing the
//    texts drawn are added right after the root element's start tag.
//  - Text kept as text (CairoVectorRenderer's text_as_text): the renderer
//    draws each text as a placeholder box in a colour that numbers it
//    (SvgTextPlaceholderColor), so it keeps its place in the drawing order
//    and its clip; here each becomes a <text> element, and the embedded
//    font is added once as an @font-face, so the SVG shows the same font
//    everywhere and its text can be edited and searched.
#ifndef SAFETRACK_RENDER_CAIRO_SVG_DOCUMENT_H_
#define SAFETRACK_RENDER_CAIRO_SVG_DOCUMENT_H_

#include <cstddef>
#include <string>
#include <vector>

#include "render/canvas/image.h"

namespace safetrack {

struct SvgImage {
  std::string png;  // the PNG file's bytes
  bool smooth = false;
};

// One text as a <text> element: the page position of its baseline's
// anchor (start, middle or end of the advance) after `rotation_degrees`
// counter-clockwise about `pivot`.
struct SvgText {
  std::string text;
  double x = 0.0, y = 0.0;  // the anchor, in the text's own frame
  double pivot_x = 0.0, pivot_y = 0.0;
  double rotation_degrees = 0.0;
  double size = 0.0;
  Color color;
  const char* anchor = "start";  // SVG text-anchor: start, middle, end
};

struct SvgAdditions {
  std::string title;                   // no <title> if empty
  std::vector<std::string> texts;      // one <desc> line each; none if empty
  std::vector<SvgImage> images;        // by placeholder index
  std::vector<SvgText> text_elements;  // by placeholder colour
};

// The href Cairo is given for image `index` of SvgAdditions::images.
std::string SvgImagePlaceholder(std::size_t index);
// The colour of text `index`'s placeholder: the index in red, green and
// blue, at an opacity of 1/255 that nothing else is drawn with.
Color SvgTextPlaceholderColor(std::size_t index);

// Cairo's finished SVG with ids renumbered, image and text placeholders
// replaced and <title> / <desc> inserted; throws std::runtime_error if `svg`
// has no root <svg> start tag.
std::string FinishSvgDocument(const std::string& svg,
                              const SvgAdditions& additions);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CAIRO_SVG_DOCUMENT_H_
