// The embedded font cut down to the glyphs some texts use, for documents
// that carry their font along (an SVG whose text is kept as text): HarfBuzz's
// subsetter keeps those code points' glyphs, metrics and cmap entries and
// drops the rest, so a figure's SVG carries tens of kilobytes of font
// instead of the whole 760 KB face.
#ifndef SAFETRACK_RENDER_TEXT_FONT_SUBSET_H_
#define SAFETRACK_RENDER_TEXT_FONT_SUBSET_H_

#include <string>
#include <vector>

namespace safetrack {

// The TrueType bytes of the embedded font (embedded_font.h) holding the
// glyphs of every code point of `texts` (UTF-8) and .notdef; the same texts
// give the same bytes. The whole font if HarfBuzz cannot subset it.
// Throws std::invalid_argument for invalid UTF-8.
std::string EmbeddedFontSubset(const std::vector<std::string>& texts);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_TEXT_FONT_SUBSET_H_
