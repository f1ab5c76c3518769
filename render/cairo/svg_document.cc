#include "render/cairo/svg_document.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "render/text/font_subset.h"
#include "src/base/markup_escape.h"

namespace safetrack {
namespace {

constexpr const char* kPlaceholderScheme = "safetrack-image:";

std::string Base64(const std::string& bytes) {
  static const char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned value = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      value = (value << 8) |
              (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kDigits[(value >> (18 - 6 * k)) & 0x3Fu] : '=';
    }
  }
  return out;
}

bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
}

// The name starting at `begin`: letters, digits, '-' and '_'.
std::string NameAt(const std::string& svg, std::size_t begin) {
  std::size_t end = begin;
  while (end < svg.size() && IsNameChar(svg[end])) ++end;
  return svg.substr(begin, end - begin);
}

// Splits "image27" into "image" and true; names that are not letters
// followed by digits (Cairo's "glyph0-1", which are per document) are left.
bool CounterPrefix(const std::string& name, std::string* prefix) {
  std::size_t digits = name.size();
  while (digits > 0 &&
         std::isdigit(static_cast<unsigned char>(name[digits - 1])))
    --digits;
  if (digits == 0 || digits == name.size()) return false;
  for (std::size_t i = 0; i < digits; ++i) {
    if (!std::isalpha(static_cast<unsigned char>(name[i]))) return false;
  }
  *prefix = name.substr(0, digits);
  return true;
}

// Renumbers every counter-style id per prefix in order of definition, and
// every reference to it (href="#..." and url(#...)).
std::string RenumberIds(const std::string& svg) {
  std::map<std::string, std::string> renamed;
  std::map<std::string, int> next_number;
  const std::string definition = " id=\"";
  for (std::size_t at = svg.find(definition); at != std::string::npos;
       at = svg.find(definition, at + 1)) {
    const std::string name = NameAt(svg, at + definition.size());
    std::string prefix;
    if (renamed.count(name) != 0 || !CounterPrefix(name, &prefix)) continue;
    renamed[name] = prefix + std::to_string(next_number[prefix]++);
  }
  const std::string contexts[] = {definition, "href=\"#", "url(#"};
  std::string out;
  out.reserve(svg.size());
  std::size_t copied = 0;
  for (std::size_t at = 0; at < svg.size(); ++at) {
    for (const std::string& context : contexts) {
      if (svg.compare(at, context.size(), context) != 0) continue;
      const std::size_t name_begin = at + context.size();
      const std::string name = NameAt(svg, name_begin);
      const auto found = renamed.find(name);
      if (found == renamed.end()) break;
      out.append(svg, copied, name_begin - copied);
      out += found->second;
      copied = name_begin + name.size();
      at = copied - 1;
      break;
    }
  }
  out.append(svg, copied, std::string::npos);
  return out;
}

std::string ReplacePlaceholders(const std::string& svg,
                                const std::vector<SvgImage>& images) {
  const std::string href = std::string("xlink:href=\"") + kPlaceholderScheme;
  std::string out;
  std::size_t copied = 0;
  for (std::size_t at = svg.find(href); at != std::string::npos;
       at = svg.find(href, at + 1)) {
    const std::size_t digits = at + href.size();
    std::size_t end = digits;
    while (end < svg.size() &&
           std::isdigit(static_cast<unsigned char>(svg[end])))
      ++end;
    if (end == digits || end >= svg.size() || svg[end] != '"') continue;
    const std::size_t index = std::stoul(svg.substr(digits, end - digits));
    if (index >= images.size()) continue;
    out.append(svg, copied, at - copied);
    // The SVG 1.1 attribute for older renderers, and the CSS value current
    // browsers know (a declaration they do not know is dropped, leaving the
    // attribute in force).
    if (!images[index].smooth) {
      out +=
          "image-rendering=\"optimizeSpeed\" "
          "style=\"image-rendering:pixelated\" ";
    }
    out += "xlink:href=\"data:image/png;base64,";
    out += Base64(images[index].png);
    out += '"';
    copied = end + 1;
  }
  out.append(svg, copied, std::string::npos);
  return out;
}

constexpr double kPlaceholderOpacity = 1.0 / 255.0;

// The number after `key` in `style` ("fill-opacity:0.00392157;"), NaN if
// absent.
double StyleNumber(const std::string& style, const std::string& key) {
  const std::size_t at = style.find(key);
  if (at == std::string::npos) return NAN;
  return std::strtod(style.c_str() + at + key.size(), nullptr);
}

// Text `index` of a placeholder's style, if it is one: its opacity is
// 1/255 and its colour the index (SvgTextPlaceholderColor).
bool PlaceholderIndex(const std::string& style, std::size_t* index) {
  const double opacity = StyleNumber(style, "fill-opacity:");
  if (!(std::fabs(opacity - kPlaceholderOpacity) < 1e-5)) return false;
  const std::size_t rgb = style.find("fill:rgb(");
  if (rgb == std::string::npos) return false;
  const char* at = style.c_str() + rgb + 9;
  unsigned value = 0;
  for (int channel = 0; channel < 3; ++channel) {
    char* end = nullptr;
    const double percent = std::strtod(at, &end);
    if (end == at || *end != '%') return false;
    value = (value << 8) |
            static_cast<unsigned>(std::lround(percent * 255.0 / 100.0));
    at = end + 2;  // past "%," or "%)"
  }
  *index = value;
  return true;
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g",
                std::fabs(value) < 5e-7 ? 0.0 : value);
  return text;
}

std::string TextElement(const SvgText& t) {
  std::string out = "<text";
  if (t.rotation_degrees != 0.0) {
    out += " transform=\"translate(" + Number(t.pivot_x) + "," +
           Number(t.pivot_y) + ") rotate(" + Number(-t.rotation_degrees) +
           ")\"";
  }
  out += " x=\"" + Number(t.x) + "\" y=\"" + Number(t.y) + "\"";
  out += " style=\"font-family:'DejaVu Sans';font-size:" + Number(t.size) +
         "px;font-kerning:none;fill:rgb(" + std::to_string(t.color.r) + "," +
         std::to_string(t.color.g) + "," + std::to_string(t.color.b) + ");";
  if (t.color.a != 255)
    out += "fill-opacity:" + Number(t.color.a / 255.0) + ";";
  out += "\" text-anchor=\"" + std::string(t.anchor) +
         "\" xml:space=\"preserve\">" + EscapeXml(t.text) + "</text>";
  return out;
}

// Every placeholder <path> becomes its <text>; placeholders Cairo left
// out (clipped away) simply never appear.
std::string ReplaceTextPlaceholders(const std::string& svg,
                                    const std::vector<SvgText>& texts) {
  if (texts.empty()) return svg;
  std::string out;
  std::size_t copied = 0;
  for (std::size_t at = svg.find("<path "); at != std::string::npos;
       at = svg.find("<path ", at + 1)) {
    const std::size_t end = svg.find("/>", at);
    if (end == std::string::npos) break;
    const std::size_t style = svg.find("style=\"", at);
    std::size_t index = 0;
    if (style == std::string::npos || style > end ||
        !PlaceholderIndex(svg.substr(style, end - style), &index) ||
        index >= texts.size()) {
      continue;
    }
    out.append(svg, copied, at - copied);
    out += TextElement(texts[index]);
    copied = end + 2;
  }
  out.append(svg, copied, std::string::npos);
  return out;
}

// The font the <text> elements are drawn in, cut down to their glyphs.
std::string FontFaceStyle(const std::vector<SvgText>& texts) {
  std::vector<std::string> strings;
  for (const SvgText& text : texts) strings.push_back(text.text);
  const std::string font = EmbeddedFontSubset(strings);
  return "\n<defs>\n<style type=\"text/css\"><![CDATA[\n@font-face { "
         "font-family: 'DejaVu Sans'; src: url(data:font/ttf;base64," +
         Base64(font) + ") format('truetype'); }\n]]></style>\n</defs>";
}

}  // namespace

Color SvgTextPlaceholderColor(std::size_t index) {
  return {static_cast<std::uint8_t>((index >> 16) & 0xFFu),
          static_cast<std::uint8_t>((index >> 8) & 0xFFu),
          static_cast<std::uint8_t>(index & 0xFFu), 1};
}

std::string SvgImagePlaceholder(std::size_t index) {
  return kPlaceholderScheme + std::to_string(index);
}

std::string FinishSvgDocument(const std::string& svg,
                              const SvgAdditions& additions) {
  std::string out = ReplaceTextPlaceholders(
      ReplacePlaceholders(RenumberIds(svg), additions.images),
      additions.text_elements);
  const std::size_t root = out.find("<svg");
  const std::size_t root_end =
      root == std::string::npos ? root : out.find('>', root);
  if (root_end == std::string::npos) {
    throw std::runtime_error("cairo wrote an SVG without an <svg> element");
  }
  std::string head;
  if (!additions.title.empty()) {
    head += "\n<title>" + EscapeXml(additions.title) + "</title>";
  }
  if (!additions.texts.empty()) {
    head += "\n<desc>";
    for (std::size_t i = 0; i < additions.texts.size(); ++i) {
      if (i > 0) head += '\n';
      head += EscapeXml(additions.texts[i]);
    }
    head += "</desc>";
  }
  if (!additions.text_elements.empty()) {
    head += FontFaceStyle(additions.text_elements);
  }
  out.insert(root_end + 1, head);
  return out;
}

}  // namespace safetrack
