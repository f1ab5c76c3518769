// What a sweep file's [figures] table asks of the sweep's figures: which
// metrics get a figure, which grid axes go along x, make the series and
// split the facets, and the figures' style (src/scenario/figure_style.h):
//
//   [figures]
//   metrics = ["position_error_mean", "solve_us_mean"]  # or "all": every
//                             # summarized metric; default: reported_metric,
//                             # else the first summarized
//   x = "cec.horizon"         # grid axes by column name (NAME or
//   series = "cec.margin"     # NAME_label); default: chosen from the grid
//   facet = "cec.R"
//   style = "column"          # and width, height, font_size, dpi,
//                             # text_as_text
//
// Kept in plan.json (only when set, so plans without a [figures] table
// keep their JSON) but not in the plan's hash: drawing a sweep otherwise
// is no reason to refuse its records.
#ifndef SAFETRACK_SRC_SWEEP_SWEEP_FIGURE_SETTINGS_H_
#define SAFETRACK_SRC_SWEEP_SWEEP_FIGURE_SETTINGS_H_

#include <string>
#include <vector>

#include "src/scenario/figure_style.h"
#include "src/scenario/toml_section.h"

namespace safetrack {

struct SweepFigureSettings {
  std::vector<std::string> metrics;  // empty: the default
  std::string x, series, facet;      // column names; empty: automatic
  FigureStyle style;

  bool empty() const {
    return metrics.empty() && x.empty() && series.empty() && facet.empty() &&
           style.empty();
  }
};

// The [figures] table of the sweep file whose top level is `top`, checked
// against the plan's columns and summarized metrics; throws InputError
// naming the file, line and key (an unknown column or metric, one axis
// named twice, a style value out of range). Empty without the table.
SweepFigureSettings ReadSweepFigureSettings(
    const TomlSection& top, const std::vector<std::string>& column_names,
    const std::vector<std::string>& metrics);

// The style keys of such a table (style, width, height, font_size, dpi,
// text_as_text; others are the caller's to allow or refuse), validated;
// throws InputError naming the key. Python's style mappings are read so.
FigureStyle ReadFigureStyleKeys(const TomlSection& section);

// plan.json's "figures" object as JSON text, and back, checked as the file
// is (InputError naming `source`).
std::string FormatSweepFigureSettingsJson(const SweepFigureSettings& settings);
SweepFigureSettings ParseSweepFigureSettingsJson(
    const std::string& json_text, const std::vector<std::string>& column_names,
    const std::vector<std::string>& metrics, const std::string& source);

// The grid axis a column name stands for: NAME for NAME_label when NAME is
// a column too, else the name itself.
std::string FigureAxisColumn(const std::string& name,
                             const std::vector<std::string>& column_names);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SWEEP_SWEEP_FIGURE_SETTINGS_H_
