#include "src/base/markup_escape.h"

#include <cstring>

namespace safetrack {

std::string EscapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += (u < 0x20 && c != '\n' && c != '\t' && c != '\r') ? '?' : c;
    }
  }
  return out;
}

std::string EscapeMarkdown(const std::string& text) {
  // CommonMark lets any ASCII punctuation be backslash-escaped; these are the
  // characters that can change meaning in the middle of a line or a cell.
  static constexpr char kSpecial[] = "\\`*_[]<>&|~#!";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '\n' || c == '\r' || c == '\t') {
      out += ' ';
    } else {
      if (std::strchr(kSpecial, c) != nullptr && c != '\0') out += '\\';
      out += c;
    }
  }
  return out;
}

}  // namespace safetrack
