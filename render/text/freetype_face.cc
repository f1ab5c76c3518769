#include "render/text/freetype_face.h"

#include <stdexcept>

#include "render/text/embedded_font.h"

namespace safetrack {

EmbeddedFontFace::EmbeddedFontFace() {
  if (FT_Init_FreeType(&library_) != 0) {
    throw std::runtime_error("cannot initialise FreeType");
  }
  // The face reads the font from the embedded bytes, which live as long as
  // the program, so nothing is copied.
  if (FT_New_Memory_Face(library_, EmbeddedFontData(),
                         static_cast<FT_Long>(EmbeddedFontSize()), 0,
                         &face_) != 0) {
    FT_Done_FreeType(library_);
    throw std::runtime_error("cannot load the embedded font");
  }
}

EmbeddedFontFace::~EmbeddedFontFace() {
  FT_Done_Face(face_);
  FT_Done_FreeType(library_);
}

}  // namespace safetrack
