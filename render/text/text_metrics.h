// Text measurement for layout code that must not depend on Cairo (figure
// axes sizing their margins so labels never overlap): advance widths and the
// font's ascent and descent, measured with FreeType on the embedded font
// (embedded_font.h) exactly as the Cairo renderers measure when they place
// text (no hint metrics: advances in font units scaled by the size, one
// glyph per code point, no kerning), so they hold at every DPI.
// Sizes are in the same unit text is drawn in: pixels for frames, points
// for figures.
#ifndef SAFETRACK_RENDER_TEXT_TEXT_METRICS_H_
#define SAFETRACK_RENDER_TEXT_TEXT_METRICS_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace safetrack {

// The code points of strict UTF-8 (no overlong forms, surrogates or values
// past U+10FFFF), as Cairo's text functions require; throws
// std::invalid_argument otherwise.
std::vector<std::uint32_t> DecodeUtf8(const std::string& utf8);

class TextMetrics {
 public:
  // Throws std::runtime_error if the embedded font cannot be loaded.
  TextMetrics();
  ~TextMetrics();
  TextMetrics(const TextMetrics&) = delete;
  TextMetrics& operator=(const TextMetrics&) = delete;

  // The advance width of one line of UTF-8 text: what anchors centre and
  // right-align. Throws std::invalid_argument for invalid UTF-8 (Cairo
  // refuses to draw it) or a size that is not finite and positive.
  double WidthPx(const std::string& utf8, double size_px) const;
  // The font's ascent above and descent below the baseline (both
  // positive), whatever the glyphs: what the top and bottom anchors use.
  double AscentPx(double size_px) const;
  double DescentPx(double size_px) const;

 private:
  // Each instance opens its own FreeType face, so instances in different
  // threads are independent; a mutex makes one instance shareable too.
  struct Font;
  std::unique_ptr<Font> font_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_TEXT_TEXT_METRICS_H_
