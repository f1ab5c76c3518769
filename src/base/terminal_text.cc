#include "src/base/terminal_text.h"

#include <algorithm>
#include <cstdio>

namespace safetrack {
namespace {

bool IsControl(unsigned char c) {
  return (c < 0x20 && c != '\n' && c != '\t') || c == 0x7f;
}

std::string Escaped(unsigned char c) {
  char escaped[8];
  std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
  return escaped;
}

}  // namespace

std::string ForTerminal(std::string_view message) {
  std::string out;
  const std::size_t shown = std::min(message.size(), kMaxMessageBytes);
  out.reserve(shown + 64);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(message[i]);
    if (IsControl(c)) {
      out += Escaped(c);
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

TerminalStreambuf::int_type TerminalStreambuf::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return 0;
  const char ch = traits_type::to_char_type(c);
  return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
}

std::streamsize TerminalStreambuf::xsputn(const char* text,
                                          std::streamsize count) {
  // Runs of plain text go through as they are; each control character
  // as its escape.
  std::streamsize start = 0;
  for (std::streamsize i = 0; i <= count; ++i) {
    if (i < count && !IsControl(static_cast<unsigned char>(text[i]))) continue;
    if (target_->sputn(text + start, i - start) != i - start) return start;
    if (i == count) break;
    const std::string escaped = Escaped(static_cast<unsigned char>(text[i]));
    if (target_->sputn(escaped.data(), escaped.size()) !=
        static_cast<std::streamsize>(escaped.size())) {
      return i;
    }
    start = i + 1;
  }
  return count;
}

}  // namespace safetrack
