#include "src/base/terminal_text.h"

#include <algorithm>
#include <cstdio>

namespace safetrack {

std::string ForTerminal(std::string_view message) {
  std::string out;
  const std::size_t shown = std::min(message.size(), kMaxMessageBytes);
  out.reserve(shown + 64);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(message[i]);
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (shown < message.size()) {
    out += "... (" + std::to_string(message.size() - shown) +
           " more bytes not shown)";
  }
  return out;
}

}  // namespace safetrack
