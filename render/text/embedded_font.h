// The font every text in safetrack is drawn with (DejaVu Sans, shipped in
// assets/fonts/ and compiled in), so text renders the same on every machine
// whatever its fontconfig says.
#ifndef SAFETRACK_RENDER_TEXT_EMBEDDED_FONT_H_
#define SAFETRACK_RENDER_TEXT_EMBEDDED_FONT_H_

#include <cstddef>

namespace safetrack {

const unsigned char* EmbeddedFontData();
std::size_t EmbeddedFontSize();

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_TEXT_EMBEDDED_FONT_H_
