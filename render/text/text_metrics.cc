#include "render/text/text_metrics.h"

#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "render/text/freetype_face.h"

namespace safetrack {
namespace {

void CheckSize(double size_px) {
  if (!std::isfinite(size_px) || !(size_px > 0)) {
    throw std::invalid_argument("text size must be finite and positive");
  }
}

}  // namespace

std::vector<std::uint32_t> DecodeUtf8(const std::string& utf8) {
  std::vector<std::uint32_t> out;
  std::size_t i = 0;
  while (i < utf8.size()) {
    const unsigned char lead = static_cast<unsigned char>(utf8[i]);
    int length = 0;
    std::uint32_t code = 0;
    std::uint32_t minimum = 0;
    if (lead < 0x80) {
      length = 1, code = lead;
    } else if ((lead & 0xE0) == 0xC0) {
      length = 2, code = lead & 0x1Fu, minimum = 0x80;
    } else if ((lead & 0xF0) == 0xE0) {
      length = 3, code = lead & 0x0Fu, minimum = 0x800;
    } else if ((lead & 0xF8) == 0xF0) {
      length = 4, code = lead & 0x07u, minimum = 0x10000;
    } else {
      throw std::invalid_argument("invalid UTF-8 in text");
    }
    if (i + length > utf8.size()) {
      throw std::invalid_argument("truncated UTF-8 in text");
    }
    for (int k = 1; k < length; ++k) {
      const unsigned char next = static_cast<unsigned char>(utf8[i + k]);
      if ((next & 0xC0) != 0x80) {
        throw std::invalid_argument("invalid UTF-8 in text");
      }
      code = (code << 6) | (next & 0x3Fu);
    }
    if (code < minimum || code > 0x10FFFF ||
        (code >= 0xD800 && code <= 0xDFFF)) {
      throw std::invalid_argument("invalid UTF-8 in text");
    }
    out.push_back(code);
    i += length;
  }
  return out;
}

struct TextMetrics::Font {
  EmbeddedFontFace face;
  std::mutex mutex;  // FT_Load_Glyph changes the face's glyph slot
};

TextMetrics::TextMetrics() : font_(std::make_unique<Font>()) {}

TextMetrics::~TextMetrics() = default;

double TextMetrics::WidthPx(const std::string& utf8, double size_px) const {
  CheckSize(size_px);
  const std::vector<std::uint32_t> code_points = DecodeUtf8(utf8);
  std::lock_guard<std::mutex> lock(font_->mutex);
  FT_Face face = font_->face.face();
  // With hint metrics off Cairo takes each glyph's advance unscaled, in
  // font units, and scales it by the font size: no rounding to the pixel
  // grid, so the width is the same at any device scale. The text is one
  // glyph per code point (Cairo's toy text API does no shaping).
  const double units_per_em = face->units_per_EM;
  double width_px = 0.0;
  for (const std::uint32_t code : code_points) {
    const FT_UInt glyph = FT_Get_Char_Index(face, code);
    if (FT_Load_Glyph(face, glyph, FT_LOAD_NO_SCALE) != 0) {
      throw std::runtime_error("FreeType cannot load a glyph");
    }
    width_px += face->glyph->metrics.horiAdvance / units_per_em * size_px;
  }
  return width_px;
}

double TextMetrics::AscentPx(double size_px) const {
  CheckSize(size_px);
  const FT_Face face = font_->face.face();
  return face->ascender / static_cast<double>(face->units_per_EM) * size_px;
}

double TextMetrics::DescentPx(double size_px) const {
  CheckSize(size_px);
  const FT_Face face = font_->face.face();
  return -face->descender / static_cast<double>(face->units_per_EM) * size_px;
}

}  // namespace safetrack
