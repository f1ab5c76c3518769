// How figures are sized for where they go (a screen, one column of a paper,
// a full page): the page size, the font size, the PNG's resolution and
// whether SVG text stays text. One options struct for the sweeps' figures and
// the run reports alike, read from a sweep file's [figures] table and from the
// figure flags of `sweep`, `merge` and `report`; validated once (IsValid),
// drawn by render/ (render/figures/figure_file.h, ApplyFigureStyle).
//
//   [figures]
//   style = "column"      # "screen" (the default), "column" or "page"
//   width = "3.5in"       # a length: in, pt, cm or mm (a number: points)
//   height = "2.4in"      # default: the figure's own shape at that width
//   font_size = 8         # points, the axis titles' size
//   dpi = 300             # the PNG's pixels per inch
//   text_as_text = true   # SVG: <text> with the font embedded
//
// Presets: screen keeps every figure's own size and font (today's look,
// 150 dpi); column is 3.5 in (252 pt) wide with 8 pt text, page 7 in
// (504 pt) with 9 pt text, both at 300 dpi. Keys given replace the preset's.
#ifndef SAFETRACK_SRC_SCENARIO_FIGURE_STYLE_H_
#define SAFETRACK_SRC_SCENARIO_FIGURE_STYLE_H_

#include <optional>
#include <string>
#include <string_view>

#include "src/base/name_table.h"

namespace safetrack {

enum class FigureStylePreset { kScreen, kColumn, kPage };
inline constexpr NameTable<FigureStylePreset, 3> kFigureStylePresetNames{{
    {FigureStylePreset::kScreen, "screen"},
    {FigureStylePreset::kColumn, "column"},
    {FigureStylePreset::kPage, "page"},
}};

// The ranges IsValid accepts.
inline constexpr double kMinFigureSidePt = 36.0;    // 0.5 in
inline constexpr double kMaxFigureSidePt = 2880.0;  // 40 in
inline constexpr double kMinFigureFontPt = 4.0;
inline constexpr double kMaxFigureFontPt = 36.0;
inline constexpr double kMinFigureDpi = 10.0;
inline constexpr double kMaxFigureDpi = 1200.0;

// What was asked; unset fields come from the preset (or, for the screen
// preset's sizes, from each figure).
struct FigureStyle {
  std::optional<FigureStylePreset> preset;
  std::optional<double> width_pt;
  std::optional<double> height_pt;
  std::optional<double> font_size_pt;
  std::optional<double> dpi;
  std::optional<bool> text_as_text;

  bool empty() const {
    return !preset && !width_pt && !height_pt && !font_size_pt && !dpi &&
           !text_as_text;
  }
  // The fields set in `over` replace these (flags over a sweep file's).
  void Overlay(const FigureStyle& over);
  // False with "key: expected ..." (the [figures] key: width, height,
  // font_size, dpi) for a value out of range.
  bool IsValid(std::string* error) const;
};

// A style with the preset applied. Unset sizes keep the figure's own.
struct ResolvedFigureStyle {
  std::optional<double> width_pt;
  std::optional<double> height_pt;
  std::optional<double> font_size_pt;
  double dpi = 150.0;
  bool text_as_text = false;
};
ResolvedFigureStyle ResolveFigureStyle(const FigureStyle& style);
// The same, checked, for run figures: `default_dpi` is the PNGs'
// resolution where the style sets neither a dpi nor a preset. Throws
// InputError("WHAT: dpi: expected ...") for an invalid style.
ResolvedFigureStyle ResolveFigureStyle(FigureStyle style, double default_dpi,
                                       const std::string& what);

// "3.5in", "252pt", "8.9cm", "89mm" (or "252", points) in points; false for
// anything else (no unit check of the range: IsValid does that).
bool ParseFigureLength(std::string_view text, double* points);

// A length for messages: "252 pt (3.5 in)".
std::string FormatFigureLength(double points);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SCENARIO_FIGURE_STYLE_H_
