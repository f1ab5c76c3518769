#include "render/text/embedded_font.h"

// The assembler includes the font file's bytes; SAFETRACK_FONT_PATH is set by
// CMake to assets/fonts/DejaVuSans.ttf.
__asm__(
    ".section .rodata\n"
    ".balign 16\n"
    "safetrack_font_begin:\n"
    ".incbin \"" SAFETRACK_FONT_PATH
    "\"\n"
    "safetrack_font_end:\n"
    ".byte 0\n"
    ".previous\n");

extern "C" const unsigned char safetrack_font_begin[];
extern "C" const unsigned char safetrack_font_end[];

namespace safetrack {

const unsigned char* EmbeddedFontData() { return safetrack_font_begin; }

std::size_t EmbeddedFontSize() {
  return static_cast<std::size_t>(safetrack_font_end - safetrack_font_begin);
}

}  // namespace safetrack
