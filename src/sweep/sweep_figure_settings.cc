#include "src/sweep/sweep_figure_settings.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>

#include "src/base/input_error.h"

namespace safetrack {
namespace {

using Json = nlohmann::ordered_json;

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string Listed(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

// What is wrong with naming `name` from `names` ("" when nothing is).
std::string NameProblem(const std::string& name,
                        const std::vector<std::string>& names,
                        const std::string& what, const std::string& plural) {
  if (Contains(names, name)) return "";
  if (names.empty()) return "no " + what + " \"" + name + "\": there are none";
  const std::string close = ClosestMatch(name, names);
  return "no " + what + " \"" + name + "\" (the " + plural + ": " +
         Listed(names) + ")" +
         (close.empty() ? "" : "; did you mean \"" + close + "\"?");
}

std::string ColumnProblem(const std::string& name,
                          const std::vector<std::string>& columns) {
  return NameProblem(name, columns, "column", "columns");
}

std::string MetricProblem(const std::string& name,
                          const std::vector<std::string>& metrics) {
  return NameProblem(name, metrics, "summarized metric", "summarized metrics");
}

constexpr const char* kAxisKeys[] = {"x", "series", "facet"};

const std::string& AxisName(const SweepFigureSettings& settings, int index) {
  return index == 0   ? settings.x
         : index == 1 ? settings.series
                      : settings.facet;
}

std::string* AxisField(SweepFigureSettings* settings, int index) {
  return index == 0   ? &settings->x
         : index == 1 ? &settings->series
                      : &settings->facet;
}

// "" or why axis `index` names the same grid axis as one before it.
std::string SameAxisProblem(const SweepFigureSettings& settings, int index,
                            const std::vector<std::string>& columns) {
  const std::string& name = AxisName(settings, index);
  for (int other = 0; other < index; ++other) {
    const std::string& before = AxisName(settings, other);
    if (!before.empty() &&
        FigureAxisColumn(before, columns) == FigureAxisColumn(name, columns)) {
      return "\"" + name + "\" is the axis `" + kAxisKeys[other] +
             "` already names";
    }
  }
  return "";
}

}  // namespace

std::string FigureAxisColumn(const std::string& name,
                             const std::vector<std::string>& column_names) {
  const std::string suffix = "_label";
  if (name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string base = name.substr(0, name.size() - suffix.size());
    if (Contains(column_names, base)) return base;
  }
  return name;
}

SweepFigureSettings ReadSweepFigureSettings(
    const TomlSection& top, const std::vector<std::string>& column_names,
    const std::vector<std::string>& metrics) {
  SweepFigureSettings out;
  if (!top.Has("figures")) return out;
  const TomlSection f = top.Child(top.Table("figures"), "figures");
  f.AllowOnly({"metrics", "x", "series", "facet", "style", "width", "height",
               "font_size", "dpi", "text_as_text"});
  if (f.Has("metrics")) {
    const toml::node& node = *f.table().get("metrics");
    const toml::array* list = node.as_array();
    if (node.is_string() && node.value<std::string>() == "all") {
      out.metrics = metrics;
    } else if (list != nullptr && !list->empty()) {
      for (const toml::node& item : *list) {
        if (!item.is_string()) {
          f.FailAt(item, "metrics",
                   "expected a metric name, found " + Describe(item));
        }
        const std::string name = *item.value<std::string>();
        const std::string problem = MetricProblem(name, metrics);
        if (!problem.empty()) f.FailAt(item, "metrics", problem);
        if (Contains(out.metrics, name)) {
          f.FailAt(item, "metrics", "\"" + name + "\" is listed twice");
        }
        out.metrics.push_back(name);
      }
    } else {
      f.FailAt(node, "metrics",
               "expected \"all\" or a non-empty array of summarized metric "
               "names, found " +
                   Describe(node));
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (!f.Has(kAxisKeys[i])) continue;
    *AxisField(&out, i) = f.String(kAxisKeys[i]);
    std::string problem = ColumnProblem(*AxisField(&out, i), column_names);
    if (problem.empty()) problem = SameAxisProblem(out, i, column_names);
    if (!problem.empty()) f.Fail(kAxisKeys[i], problem);
  }
  out.style = ReadFigureStyleKeys(f);
  return out;
}

FigureStyle ReadFigureStyleKeys(const TomlSection& f) {
  FigureStyle out;
  if (f.Has("style")) {
    out.preset = f.Choice("style", kFigureStylePresetNames);
  }
  for (auto [key, field] : {std::pair{"width", &out.width_pt},
                            std::pair{"height", &out.height_pt}}) {
    if (!f.Has(key)) continue;
    const toml::node& node = *f.table().get(key);
    double points = 0.0;
    if (node.is_number()) {
      points = f.Number(key);
    } else if (!node.is_string() ||
               !ParseFigureLength(*node.value<std::string>(), &points)) {
      f.FailAt(node, key,
               "expected a length such as \"3.5in\", \"252pt\", \"8.9cm\" or "
               "\"89mm\" (a number is points), found " +
                   Describe(node));
    }
    *field = points;
  }
  if (f.Has("font_size")) out.font_size_pt = f.Number("font_size");
  if (f.Has("dpi")) out.dpi = f.Number("dpi");
  if (f.Has("text_as_text")) out.text_as_text = f.Bool("text_as_text");
  std::string error;
  if (!out.IsValid(&error)) f.FailValidation(error);
  return out;
}

std::string FormatSweepFigureSettingsJson(const SweepFigureSettings& settings) {
  Json json = Json::object();
  if (!settings.metrics.empty()) json["metrics"] = settings.metrics;
  if (!settings.x.empty()) json["x"] = settings.x;
  if (!settings.series.empty()) json["series"] = settings.series;
  if (!settings.facet.empty()) json["facet"] = settings.facet;
  const FigureStyle& style = settings.style;
  if (style.preset) {
    json["style"] = std::string(NameOf(kFigureStylePresetNames, *style.preset));
  }
  if (style.width_pt) json["width_pt"] = *style.width_pt;
  if (style.height_pt) json["height_pt"] = *style.height_pt;
  if (style.font_size_pt) json["font_size_pt"] = *style.font_size_pt;
  if (style.dpi) json["dpi"] = *style.dpi;
  if (style.text_as_text) json["text_as_text"] = *style.text_as_text;
  return json.dump();
}

SweepFigureSettings ParseSweepFigureSettingsJson(
    const std::string& json_text, const std::vector<std::string>& column_names,
    const std::vector<std::string>& metrics, const std::string& source) {
  SweepFigureSettings out;
  const std::string where = source + ": figures";
  try {
    const Json json = Json::parse(json_text);
    if (!json.is_object()) throw InputError(where + ": expected an object");
    for (const auto& [key, value] : json.items()) {
      if (key == "metrics") {
        out.metrics = value.get<std::vector<std::string>>();
      } else if (key == "x" || key == "series" || key == "facet") {
        *AxisField(&out, key == "x"        ? 0
                         : key == "series" ? 1
                                           : 2) = value.get<std::string>();
      } else if (key == "style") {
        out.style.preset =
            ValueOf(kFigureStylePresetNames, value.get<std::string>());
        if (!out.style.preset) throw InputError(where + ".style: unknown");
      } else if (key == "width_pt") {
        out.style.width_pt = value.get<double>();
      } else if (key == "height_pt") {
        out.style.height_pt = value.get<double>();
      } else if (key == "font_size_pt") {
        out.style.font_size_pt = value.get<double>();
      } else if (key == "dpi") {
        out.style.dpi = value.get<double>();
      } else if (key == "text_as_text") {
        out.style.text_as_text = value.get<bool>();
      } else {
        throw InputError(where + ": unknown key \"" + key + "\"");
      }
    }
  } catch (const nlohmann::json::exception& error) {
    throw InputError(where + ": " + error.what());
  }
  for (const std::string& metric : out.metrics) {
    const std::string problem = MetricProblem(metric, metrics);
    if (!problem.empty()) throw InputError(where + ".metrics: " + problem);
  }
  for (int i = 0; i < 3; ++i) {
    const std::string& name = AxisName(out, i);
    if (name.empty()) continue;
    std::string problem = ColumnProblem(name, column_names);
    if (problem.empty()) problem = SameAxisProblem(out, i, column_names);
    if (!problem.empty()) {
      throw InputError(where + "." + kAxisKeys[i] + ": " + problem);
    }
  }
  std::string error;
  if (!out.style.IsValid(&error)) throw InputError(where + "." + error);
  return out;
}

}  // namespace safetrack
