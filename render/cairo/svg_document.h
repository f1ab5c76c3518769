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
#ifndef SAFETRACK_RENDER_CAIRO_SVG_DOCUMENT_H_
#define SAFETRACK_RENDER_CAIRO_SVG_DOCUMENT_H_

#include <cstddef>
#include <string>
#include <vector>

namespace safetrack {

struct SvgImage {
  std::string png;  // the PNG file's bytes
  bool smooth = false;
};

struct SvgAdditions {
  std::string title;               // no <title> if empty
  std::vector<std::string> texts;  // one <desc> line each; none if empty
  std::vector<SvgImage> images;    // by placeholder index
};

// The href Cairo is given for image `index` of SvgAdditions::images.
std::string SvgImagePlaceholder(std::size_t index);

// Cairo's finished SVG with ids renumbered, image placeholders replaced and
// <title> / <desc> inserted; throws std::runtime_error if `svg` has no root
// <svg> start tag.
std::string FinishSvgDocument(const std::string& svg,
                              const SvgAdditions& additions);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CAIRO_SVG_DOCUMENT_H_
