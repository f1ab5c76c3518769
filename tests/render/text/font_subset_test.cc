// The font an SVG with text kept as text carries: every code point of its
// texts maps to a glyph of the same advance as in the whole font, the rest
// are gone, the bytes are the same for the same texts, and the subset is a
// small part of the font.
#include "render/text/font_subset.h"

#include <ft2build.h>
#include <gtest/gtest.h>
#include FT_FREETYPE_H

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/text/embedded_font.h"
#include "render/text/freetype_face.h"
#include "render/text/text_metrics.h"

namespace safetrack {
namespace {

// A FreeType face over font bytes held by the caller.
class MemoryFace {
 public:
  explicit MemoryFace(const std::string& bytes) {
    EXPECT_EQ(FT_Init_FreeType(&library_), 0);
    EXPECT_EQ(FT_New_Memory_Face(library_,
                                 reinterpret_cast<const FT_Byte*>(bytes.data()),
                                 static_cast<FT_Long>(bytes.size()), 0, &face_),
              0);
  }
  ~MemoryFace() {
    if (face_ != nullptr) FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }
  MemoryFace(const MemoryFace&) = delete;
  MemoryFace& operator=(const MemoryFace&) = delete;
  FT_Face face() const { return face_; }

 private:
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
};

// The advance of a code point's glyph in font units, or -1 without one.
long Advance(FT_Face face, std::uint32_t code) {
  const FT_UInt glyph = FT_Get_Char_Index(face, code);
  if (glyph == 0) return -1;
  if (FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE) != 0) return -1;
  return face->glyph->advance.x;
}

TEST(FontSubsetTest, KeepsTheGlyphsOfTheTextsAndNothingElse) {
  const std::vector<std::string> texts = {"mean position error (m)", "−0.05",
                                          "µs; σ = 0.1", "cec.R = 0.3"};
  const std::string subset = EmbeddedFontSubset(texts);
  ASSERT_LT(subset.size(), EmbeddedFontSize() / 10);
  const MemoryFace small(subset);
  ASSERT_NE(small.face(), nullptr);
  const EmbeddedFontFace whole;
  EXPECT_EQ(small.face()->units_per_EM, whole.face()->units_per_EM);
  for (const std::string& text : texts) {
    for (std::uint32_t code : DecodeUtf8(text)) {
      EXPECT_EQ(Advance(small.face(), code), Advance(whole.face(), code))
          << "U+" << std::hex << code;
      EXPECT_GT(Advance(small.face(), code), -1) << "U+" << std::hex << code;
    }
  }
  // Letters the texts do not use are gone.
  for (std::uint32_t code : {U'Q', U'Z', U'ß', U'€'}) {
    EXPECT_NE(Advance(whole.face(), code), -1);
    EXPECT_EQ(Advance(small.face(), code), -1) << "U+" << std::hex << code;
  }
  EXPECT_EQ(EmbeddedFontSubset(texts), subset);
}

TEST(FontSubsetTest, RefusesInvalidText) {
  EXPECT_THROW(EmbeddedFontSubset({"ok", std::string("\xC3\x28")}),
               std::invalid_argument);
}

}  // namespace
}  // namespace safetrack
