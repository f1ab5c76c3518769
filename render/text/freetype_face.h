// Internal to render/: the embedded font (embedded_font.h) opened as a
// FreeType face on a FreeType library of its own. FreeType faces and
// libraries must not be used from two threads at once, so every renderer
// and every TextMetrics opens its own instead of sharing one.
#ifndef SAFETRACK_RENDER_TEXT_FREETYPE_FACE_H_
#define SAFETRACK_RENDER_TEXT_FREETYPE_FACE_H_

#include <ft2build.h>
#include FT_FREETYPE_H

namespace safetrack {

class EmbeddedFontFace {
 public:
  // Throws std::runtime_error if FreeType cannot open the font.
  EmbeddedFontFace();
  ~EmbeddedFontFace();
  EmbeddedFontFace(const EmbeddedFontFace&) = delete;
  EmbeddedFontFace& operator=(const EmbeddedFontFace&) = delete;

  FT_Face face() const { return face_; }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_TEXT_FREETYPE_FACE_H_
