#include "src/sweep/sweep_plan.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "src/base/files.h"
#include "src/base/hash.h"
#include "src/base/input_error.h"
#include "src/base/number_format.h"
#include "src/control/gpi/gpi_problem.h"
#include "src/scenario/toml_section.h"
#include "src/sim/metrics.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::int64_t kMaxSeedCount = 10'000'000;
// Every case is a resolved scenario held in memory and written into
// plan.json, so a few grid lines must not expand into millions of them.
constexpr std::size_t kMaxCases = 10'000;

std::string QuotedTomlString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", byte);
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// The node as TOML value text, for a --set assignment; `plain` leaves a
// top-level string unquoted (for case names). Empty for inline tables.
std::string ValueText(const toml::node& node, bool plain) {
  if (const auto* text = node.as_string()) {
    return plain ? text->get() : QuotedTomlString(text->get());
  }
  if (const auto* integer = node.as_integer()) {
    return std::to_string(integer->get());
  }
  if (const auto* number = node.as_floating_point()) {
    return FormatDouble(number->get());
  }
  if (const auto* flag = node.as_boolean()) {
    return flag->get() ? "true" : "false";
  }
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::string item = ValueText(*array->get(i), false);
      if (item.empty()) return "";
      out += (i > 0 ? "," : "") + item;
    }
    return out + "]";
  }
  return "";
}

// Applies "key=value" overrides, naming the sweep file's line on error.
void ApplyAssignment(const TomlSection& section, const toml::node& where,
                     std::string_view key, const std::string& assignment,
                     Scenario* scenario) {
  try {
    ApplyOverride(assignment, scenario);
  } catch (const InputError& error) {
    section.FailAt(where, key, error.what());
  }
}

std::vector<std::pair<std::string, const toml::node*>> Assignments(
    const TomlSection& section, std::string_view key) {
  std::vector<std::pair<std::string, const toml::node*>> out;
  if (!section.Has(key)) return out;
  const toml::node& node = *section.table().get(key);
  const toml::array* array = node.as_array();
  if (array == nullptr) {
    section.FailAt(node, key,
                   "expected an array of \"section.key=value\" strings, "
                   "found " +
                       Describe(node));
  }
  for (const toml::node& item : *array) {
    const auto* text = item.as_string();
    if (text == nullptr || text->get().find('=') == std::string::npos) {
      section.FailAt(item, key,
                     "expected \"section.key=value\" strings (as --set), "
                     "found " +
                         Describe(item));
    }
    out.emplace_back(text->get(), &item);
  }
  // A key set twice is ambiguous to a reader (the last one wins): refused.
  std::set<std::string> set_keys;
  for (const auto& [assignment, item] : out) {
    std::string set_key = assignment.substr(0, assignment.find('='));
    set_key.erase(0, set_key.find_first_not_of(" \t"));
    set_key.erase(set_key.find_last_not_of(" \t") + 1);
    if (!set_keys.insert(set_key).second) {
      section.FailAt(*item, key,
                     set_key + " is set twice in this list; set each key once");
    }
  }
  return out;
}

struct SweepAxis {
  std::vector<std::string> keys;
  std::string name;  // its column: `name`, else the keys joined by ","
  // Per point: the assignments, the label used in case names, and the
  // value as the column shows it.
  std::vector<std::vector<std::string>> assignments;
  std::vector<std::string> labels;
  std::vector<std::string> values;
  bool labelled = false;  // the file gave `labels`
  const toml::node* where = nullptr;
};

SweepAxis ReadAxis(const TomlSection& s) {
  s.AllowOnly({"key", "keys", "values", "name", "labels"});
  SweepAxis axis;
  axis.where = s.table().get("values");
  if (s.Has("key") == s.Has("keys")) {
    s.Fail("key", "a grid axis needs exactly one of key or keys");
  }
  if (s.Has("key")) {
    axis.keys.push_back(s.String("key"));
  } else {
    const toml::node& node = *s.table().get("keys");
    const toml::array* keys = node.as_array();
    if (keys == nullptr || keys->empty()) {
      s.FailAt(node, "keys", "expected a non-empty array of keys");
    }
    for (const toml::node& key : *keys) {
      if (!key.is_string()) {
        s.FailAt(key, "keys", "expected key strings, found " + Describe(key));
      }
      axis.keys.push_back(key.as_string()->get());
    }
  }
  if (axis.where == nullptr) s.Fail("values", "missing; a grid axis needs it");
  const toml::array* values = axis.where->as_array();
  if (values == nullptr || values->empty()) {
    s.FailAt(*axis.where, "values", "expected a non-empty array");
  }
  const bool several = axis.keys.size() > 1;
  std::string name = s.Has("name") ? s.String("name") : "";
  if (name.empty()) {
    for (std::size_t k = 0; k < axis.keys.size(); ++k) {
      name += (k > 0 ? "," : "") + axis.keys[k];
    }
  }
  for (const toml::node& value : *values) {
    std::vector<const toml::node*> parts;
    if (several) {
      const toml::array* tuple = value.as_array();
      if (tuple == nullptr || tuple->size() != axis.keys.size()) {
        s.FailAt(value, "values",
                 "expected an array of " + std::to_string(axis.keys.size()) +
                     " values (one per key) per point, found " +
                     Describe(value));
      }
      for (const toml::node& part : *tuple) parts.push_back(&part);
    } else {
      parts.push_back(&value);
    }
    std::vector<std::string> point;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const std::string text = ValueText(*parts[k], false);
      if (text.empty()) {
        s.FailAt(value, "values",
                 "expected numbers, strings, booleans or "
                 "arrays of them, found a table");
      }
      point.push_back(axis.keys[k] + "=" + text);
    }
    axis.assignments.push_back(point);
    axis.labels.push_back(name + "=" + ValueText(value, true));
    axis.values.push_back(ValueText(value, true));
  }
  axis.name = name;
  if (s.Has("labels")) {
    const toml::node& node = *s.table().get("labels");
    const toml::array* labels = node.as_array();
    if (labels == nullptr || labels->size() != values->size()) {
      s.FailAt(node, "labels",
               "expected " + std::to_string(values->size()) +
                   " strings, one per value");
    }
    for (std::size_t i = 0; i < labels->size(); ++i) {
      const auto* label = labels->get(i)->as_string();
      if (label == nullptr || label->get().empty()) {
        s.FailAt(*labels->get(i), "labels", "expected non-empty strings");
      }
      axis.labels[i] = label->get();
    }
    axis.labelled = true;
  }
  return axis;
}

std::vector<std::uint64_t> ReadSeeds(const TomlSection& s) {
  if (!s.Has("seeds")) return {1};
  const toml::node& node = *s.table().get("seeds");
  std::vector<std::uint64_t> seeds;
  if (node.is_integer()) {
    const std::int64_t count = s.Integer("seeds", 1, kMaxSeedCount);
    for (std::int64_t i = 1; i <= count; ++i) seeds.push_back(i);
  } else if (node.is_table()) {
    const TomlSection range = s.Child(*node.as_table(), "seeds");
    range.AllowOnly({"first", "count"});
    const std::int64_t first =
        range.Has("first") ? range.Integer("first", 0, 1LL << 53) : 1;
    const std::int64_t count = range.Integer("count", 1, kMaxSeedCount);
    for (std::int64_t i = 0; i < count; ++i) seeds.push_back(first + i);
  } else if (const toml::array* list = node.as_array()) {
    std::set<std::uint64_t> seen;
    for (const toml::node& item : *list) {
      const auto* seed = item.as_integer();
      if (seed == nullptr || seed->get() < 0) {
        s.FailAt(item, "seeds",
                 "expected integers >= 0, found " + Describe(item));
      }
      if (!seen.insert(seed->get()).second) {
        s.FailAt(item, "seeds",
                 "seed " + std::to_string(seed->get()) + " is listed twice");
      }
      seeds.push_back(seed->get());
    }
    if (seeds.empty()) s.FailAt(node, "seeds", "expected at least one seed");
  } else {
    s.FailAt(node, "seeds",
             "expected a count, a list of seeds or {first, count}, found " +
                 Describe(node));
  }
  return seeds;
}

std::string MetricName(const TomlSection& s, const toml::node& node,
                       std::string_view key) {
  const auto* text = node.as_string();
  std::vector<std::string> names;
  for (const MetricField& field : MetricFields()) names.push_back(field.name);
  if (text == nullptr) {
    s.FailAt(node, key, "expected a metric name, found " + Describe(node));
  }
  if (std::find(names.begin(), names.end(), text->get()) == names.end()) {
    const std::string close = ClosestMatch(text->get(), names);
    s.FailAt(node, key,
             "unknown metric \"" + text->get() + "\"" +
                 (close.empty() ? " (the numbers of metrics.json)"
                                : "; did you mean \"" + close + "\"?"));
  }
  return text->get();
}

Json PlanContentJson(const SweepPlan& plan) {
  Json json;
  json["format"] = "safetrack-sweep-plan";
  json["version"] = 1;
  json["name"] = plan.name;
  json["notes"] = plan.notes;
  json["measure_time"] = plan.measure_time;
  json["seeds"] = plan.seeds;
  json["metrics"] = plan.metrics;
  json["reported_metric"] = plan.reported_metric;
  // Only when there are columns, so plans without them keep their hashes.
  if (!plan.column_names.empty()) json["columns"] = plan.column_names;
  if (!plan.baseline.empty()) json["baseline"] = plan.baseline;
  Json cases = Json::array();
  for (const SweepCase& c : plan.cases) {
    Json entry;
    entry["name"] = c.name;
    entry["reported"] =
        std::isnan(c.reported) ? Json(nullptr) : Json(c.reported);
    entry["scenario"] = c.scenario_toml;
    if (!plan.column_names.empty()) entry["columns"] = c.columns;
    cases.push_back(entry);
  }
  json["cases"] = cases;
  return json;
}

// The sweep's name, checked because it names the default output folder.
std::string ReadSweepName(const TomlSection& s) {
  const std::string name = s.Has("name") ? s.String("name") : "sweep";
  if (name.empty() || name.size() > 64 ||
      name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnop"
                             "qrstuvwxyz0123456789_-.") != std::string::npos) {
    s.Fail("name", "expected 1-64 of A-Z a-z 0-9 _ - .");
  }
  return name;
}

// The scenario every case starts from: the file's scenario (relative to the
// sweep file's folder) or the default, with the top-level `set` applied.
Scenario ReadBaseScenario(const TomlSection& s,
                          const std::string& base_folder) {
  Scenario base = DefaultScenario();
  if (s.Has("scenario")) {
    const std::filesystem::path path =
        std::filesystem::path(base_folder) / s.String("scenario");
    base = LoadScenario(path.lexically_normal().string());
  }
  for (const auto& [assignment, node] : Assignments(s, "set")) {
    ApplyAssignment(s, *node, "set", assignment, &base);
  }
  return base;
}

}  // namespace

void ParseSeedRange(const std::string& text, SweepLoadOptions* options) {
  constexpr std::uint64_t kMostSeeds = 10'000'000;
  auto number = [&](const std::string& digits, std::uint64_t* value) {
    if (digits.empty() || digits.size() > 12 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      return false;
    }
    *value = std::stoull(digits);
    return *value >= 1;
  };
  const std::size_t dash = text.find('-');
  std::uint64_t first = 1, last = 0;
  const bool parsed = dash == std::string::npos
                          ? number(text, &last)
                          : number(text.substr(0, dash), &first) &&
                                number(text.substr(dash + 1), &last) &&
                                last >= first;
  if (!parsed || last - first + 1 > kMostSeeds) {
    throw InputError(
        "--seeds: expected N (seeds 1 ... N) or FIRST-LAST with "
        "1 <= FIRST <= LAST, at most 10000000 seeds; found \"" +
        text + "\"");
  }
  options->first_seed = first;
  options->seed_count = static_cast<int>(last - first + 1);
}

namespace {

// The file's seeds, checked even when options.seed_count > 0 replaces them
// (as --seeds does).
std::vector<std::uint64_t> ReadPlanSeeds(const TomlSection& s,
                                         const SweepLoadOptions& options) {
  std::vector<std::uint64_t> seeds = ReadSeeds(s);
  if (options.seed_count > 0) {
    seeds.clear();
    for (int i = 0; i < options.seed_count; ++i) {
      seeds.push_back(options.first_seed + i);
    }
  }
  return seeds;
}

// The summarized metrics: the file's list, each once, or the defaults.
std::vector<std::string> ReadMetrics(const TomlSection& s) {
  if (!s.Has("metrics")) return DefaultSweepMetrics();
  std::vector<std::string> metrics;
  const toml::node& node = *s.table().get("metrics");
  const toml::array* list = node.as_array();
  if (list == nullptr || list->empty()) {
    s.FailAt(node, "metrics", "expected a non-empty array of metric names");
  }
  for (const toml::node& item : *list) {
    const std::string name = MetricName(s, item, "metrics");
    if (std::find(metrics.begin(), metrics.end(), name) != metrics.end()) {
      s.FailAt(item, "metrics", "\"" + name + "\" is listed twice");
    }
    metrics.push_back(name);
  }
  return metrics;
}

// The metric that `reported` values are, "" if the file names none; it must
// be summarized, so that the report can set the two side by side.
std::string ReadReportedMetric(const TomlSection& s,
                               const std::vector<std::string>& metrics) {
  if (!s.Has("reported_metric")) return "";
  const std::string reported =
      MetricName(s, *s.table().get("reported_metric"), "reported_metric");
  if (std::find(metrics.begin(), metrics.end(), reported) == metrics.end()) {
    s.Fail("reported_metric", "must be one of the summarized metrics");
  }
  return reported;
}

// A [[case]] of the file: a name, overrides and a reported value.
struct FileCase {
  std::string name;
  double reported = NAN;
  Scenario scenario;
};

// One [[case]] table, its `set` applied to a copy of `base`; `reported` is
// allowed only when the file names the metric it is.
FileCase ReadFileCase(const TomlSection& c, const Scenario& base,
                      bool has_reported_metric) {
  c.AllowOnly({"name", "set", "reported"});
  FileCase entry;
  entry.name = c.String("name");
  if (entry.name.empty() ||
      entry.name.find_first_of("\r\n\t") != std::string::npos) {
    c.Fail("name", "expected a non-empty name on one line");
  }
  if (c.Has("reported")) {
    if (!has_reported_metric) {
      c.Fail("reported", "needs reported_metric at the top level");
    }
    entry.reported = c.Number("reported");
  }
  entry.scenario = base;
  for (const auto& [assignment, node] : Assignments(c, "set")) {
    ApplyAssignment(c, *node, "set", assignment, &entry.scenario);
  }
  return entry;
}

// The file's [[case]] tables in order, or one unnamed case of the base
// scenario when there are none, so that the grid always has a case to vary.
std::vector<FileCase> ReadFileCases(const TomlSection& s, const Scenario& base,
                                    bool has_reported_metric) {
  std::vector<FileCase> file_cases;
  if (const toml::node* cases = s.table().get("case")) {
    const toml::array* list = cases->as_array();
    if (list == nullptr || !list->is_array_of_tables()) {
      s.FailAt(*cases, "case", "expected [[case]] tables");
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
      const TomlSection c = s.Child(*list->get(i)->as_table(),
                                    "case[" + std::to_string(i + 1) + "]");
      file_cases.push_back(ReadFileCase(c, base, has_reported_metric));
    }
  }
  if (file_cases.empty()) file_cases.push_back({"", NAN, base});
  return file_cases;
}

// The file's [[grid]] axes in order (none when it has no grid).
std::vector<SweepAxis> ReadGrid(const TomlSection& s) {
  std::vector<SweepAxis> axes;
  if (const toml::node* grid = s.table().get("grid")) {
    const toml::array* list = grid->as_array();
    if (list == nullptr || !list->is_array_of_tables()) {
      s.FailAt(*grid, "grid", "expected [[grid]] tables");
    }
    for (std::size_t i = 0; i < list->size(); ++i) {
      const TomlSection axis_section = s.Child(
          *list->get(i)->as_table(), "grid[" + std::to_string(i + 1) + "]");
      SweepAxis axis = ReadAxis(axis_section);
      // Two axes on one key: the later would silently win at every point.
      for (std::size_t a = 0; a < axes.size(); ++a) {
        for (const std::string& key : axis.keys) {
          if (std::find(axes[a].keys.begin(), axes[a].keys.end(), key) !=
              axes[a].keys.end()) {
            axis_section.Fail(
                axis_section.Has("key") ? "key" : "keys",
                key + " is already varied by grid[" + std::to_string(a + 1) +
                    "]; give each key one axis (an axis may set several "
                    "keys together with keys = [...])");
          }
        }
      }
      axes.push_back(std::move(axis));
    }
  }
  return axes;
}

// The number of grid points, the product of the axes' sizes (1 without
// axes); call it only once CheckSweepSize has bounded the product.
std::size_t GridPointCount(const std::vector<SweepAxis>& axes) {
  std::size_t points = 1;
  for (const SweepAxis& axis : axes) points *= axis.labels.size();
  return points;
}

// Fails when the sweep expands into more than kMaxCases cases or more runs
// than the file's max_runs (default kDefaultMaxSweepRuns), before any case
// is built: the message says what it would cost.
void CheckSweepSize(const TomlSection& s, std::size_t file_case_count,
                    const std::vector<SweepAxis>& axes, std::size_t seed_count,
                    int steps_per_run) {
  // Stops as soon as the limit is passed, so the product cannot overflow.
  std::size_t case_count = file_case_count;
  for (const SweepAxis& axis : axes) {
    if (case_count > kMaxCases) break;
    case_count *= axis.labels.size();
  }
  if (case_count > kMaxCases) {
    s.Fail("grid", "the sweep has more than " + std::to_string(kMaxCases) +
                       " cases (file cases times grid points)");
  }
  const std::size_t max_runs =
      s.Has("max_runs")
          ? static_cast<std::size_t>(s.Integer(
                "max_runs", 1, static_cast<std::int64_t>(kMaxSweepRunsCeiling)))
          : kDefaultMaxSweepRuns;
  const std::size_t runs = case_count * seed_count;
  if (runs > max_runs) {
    s.Fail(s.Has("max_runs") ? "max_runs" : "seeds",
           std::to_string(case_count) + " cases x " +
               std::to_string(seed_count) + " seeds are " +
               std::to_string(runs) + " runs (about " +
               FormatSignificant(static_cast<double>(runs) * steps_per_run, 2) +
               " simulated steps), more than max_runs = " +
               std::to_string(max_runs) +
               "; fewer cases or seeds, or a larger max_runs (at most " +
               std::to_string(kMaxSweepRunsCeiling) + ") runs it");
  }
}

// Applies grid point `point` of `points` to the scenario and appends its
// labels to the case name; the first axis varies slowest.
void ApplyGridPoint(const TomlSection& s, const std::vector<SweepAxis>& axes,
                    std::size_t point, std::size_t points, Scenario* scenario,
                    std::string* name, std::vector<std::string>* columns) {
  std::size_t stride = points;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const SweepAxis& axis = axes[a];
    stride /= axis.labels.size();
    const std::size_t index = point / stride % axis.labels.size();
    const TomlSection axis_section =
        s.Child(s.table(), "grid[" + std::to_string(a + 1) + "]");
    for (const std::string& assignment : axis.assignments[index]) {
      ApplyAssignment(axis_section, *axis.where, "values", assignment,
                      scenario);
    }
    *name += (name->empty() ? "" : " ") + axis.labels[index];
    columns->push_back(axis.values[index]);
    if (axis.labelled) columns->push_back(axis.labels[index]);
  }
}

// The plan's columns: each axis (and its labels' column), then the file's
// `columns` keys, refusing a name given twice.
std::vector<std::string> ColumnNames(const TomlSection& s,
                                     const std::vector<SweepAxis>& axes,
                                     std::vector<std::string>* keys) {
  std::vector<std::string> names;
  for (const SweepAxis& axis : axes) {
    names.push_back(axis.name);
    if (axis.labelled) names.push_back(axis.name + "_label");
  }
  if (s.Has("columns")) {
    const toml::node& node = *s.table().get("columns");
    const toml::array* list = node.as_array();
    if (list == nullptr) {
      s.FailAt(node, "columns",
               "expected an array of scenario keys, found " + Describe(node));
    }
    for (const toml::node& item : *list) {
      const auto* key = item.as_string();
      if (key == nullptr || key->get().find('.') == std::string::npos) {
        s.FailAt(item, "columns",
                 "expected scenario keys such as \"cec.gamma\", found " +
                     Describe(item));
      }
      keys->push_back(key->get());
      names.push_back(key->get());
    }
  }
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (!seen.insert(name).second) {
      s.Fail(s.Has("columns") ? "columns" : "grid",
             "the column " + name +
                 " is named twice (a grid axis is a column already)");
    }
  }
  return names;
}

// A case's value of scenario key `key` ("section.key"), read from its
// resolved scenario (parsed once per case).
std::string ScenarioValueText(const TomlSection& s, const toml::table& table,
                              const std::string& key,
                              const std::string& case_name) {
  const toml::node_view<const toml::node> node =
      table.at_path(std::string_view(key));
  const std::string text = node ? ValueText(*node.node(), true) : "";
  if (text.empty()) {
    s.Fail("columns", key + ": not a scenario key with a value (in case \"" +
                          case_name + "\")");
  }
  return text;
}

// Fails when the case's numpy-legacy noise cannot take the plan's largest
// seed.
void CheckNumpySeeds(const TomlSection& s, const Scenario& scenario,
                     const std::string& case_name,
                     const std::vector<std::uint64_t>& seeds) {
  if (scenario.noise == NoiseKind::kNumpyLegacy &&
      *std::max_element(seeds.begin(), seeds.end()) > kMaxNumpyLegacySeed) {
    s.Fail("seeds", "the numpy-legacy noise of case \"" + case_name +
                        "\" takes seeds up to " +
                        std::to_string(kMaxNumpyLegacySeed));
  }
}

// Adds every file case times grid point to the plan's cases and the
// scenarios, file case by file case, failing on a repeated case name.
void ExpandCases(const TomlSection& s, const std::vector<FileCase>& file_cases,
                 const std::vector<SweepAxis>& axes, ExpandedSweep* out) {
  SweepPlan& plan = out->plan;
  std::vector<std::string> column_keys;
  plan.column_names = ColumnNames(s, axes, &column_keys);
  const std::size_t points = GridPointCount(axes);
  std::set<std::string> names;
  for (const FileCase& file_case : file_cases) {
    for (std::size_t point = 0; point < points; ++point) {
      SweepCase sweep_case;
      sweep_case.name = file_case.name;
      sweep_case.reported = file_case.reported;
      Scenario scenario = file_case.scenario;
      ApplyGridPoint(s, axes, point, points, &scenario, &sweep_case.name,
                     &sweep_case.columns);
      if (sweep_case.name.empty()) sweep_case.name = plan.name;
      if (!names.insert(sweep_case.name).second) {
        s.Fail("case", "two cases are named \"" + sweep_case.name + "\"");
      }
      CheckNumpySeeds(s, scenario, sweep_case.name, plan.seeds);
      scenario.seed = 0;  // set per run
      sweep_case.scenario_toml = FormatScenarioToml(scenario);
      if (!column_keys.empty()) {
        const toml::table resolved = toml::parse(sweep_case.scenario_toml);
        for (const std::string& key : column_keys) {
          sweep_case.columns.push_back(
              ScenarioValueText(s, resolved, key, sweep_case.name));
        }
      }
      plan.cases.push_back(std::move(sweep_case));
      out->scenarios.push_back(std::move(scenario));
    }
  }
}

}  // namespace

std::vector<std::string> DefaultSweepMetrics() {
  return {"starter_error_wrapped", "position_error_mean",
          "position_error_max",    "collisions",
          "min_clearance",         "solve_us_mean"};
}

ExpandedSweep ParseSweep(const std::string& text, const std::string& source,
                         const std::string& base_folder,
                         const SweepLoadOptions& options) {
  const toml::table root = ParseTomlDocument(text, source);
  const TomlSection s(root, "", source);
  s.AllowOnly({"name", "scenario", "set", "seeds", "metrics", "reported_metric",
               "notes", "case", "grid", "max_runs", "columns", "baseline",
               "figures", "table_statistic"});
  ExpandedSweep out;
  SweepPlan& plan = out.plan;
  plan.measure_time = options.measure_time;
  plan.name = ReadSweepName(s);
  plan.notes = s.Has("notes") ? s.String("notes") : "";
  const Scenario base = ReadBaseScenario(s, base_folder);
  plan.seeds = ReadPlanSeeds(s, options);
  plan.metrics = ReadMetrics(s);
  plan.reported_metric = ReadReportedMetric(s, plan.metrics);
  const std::vector<FileCase> file_cases =
      ReadFileCases(s, base, !plan.reported_metric.empty());
  const std::vector<SweepAxis> axes = ReadGrid(s);
  CheckSweepSize(s, file_cases.size(), axes, plan.seeds.size(), base.steps());
  ExpandCases(s, file_cases, axes, &out);
  plan.figures = ReadSweepFigureSettings(s, plan.column_names, plan.metrics);
  if (s.Has("table_statistic")) {
    plan.table_statistic = s.Choice("table_statistic", kTableStatisticNames);
  }
  if (s.Has("baseline")) {
    plan.baseline = s.String("baseline");
    if (plan.BaselineIndex() == plan.cases.size()) {
      std::string names;
      for (std::size_t c = 0; c < plan.cases.size() && c < 5; ++c) {
        names += (c > 0 ? ", " : "") + plan.cases[c].name;
      }
      s.Fail("baseline", "no case is named \"" + plan.baseline +
                             "\" (the cases: " + names +
                             (plan.cases.size() > 5 ? ", ..." : "") + ")");
    }
  }
  return out;
}

ExpandedSweep LoadSweep(const std::string& path,
                        const SweepLoadOptions& options) {
  return ParseSweep(ReadFile(path, std::size_t{1} << 24), path,
                    std::filesystem::path(path).parent_path().string(),
                    options);
}

std::uint64_t PlanHash(const SweepPlan& plan) {
  const std::string text = PlanContentJson(plan).dump();
  return Fnv1a64(text.data(), text.size());
}

std::string SeedsText(const std::vector<std::uint64_t>& seeds) {
  if (seeds.empty()) return "none";
  bool consecutive = true;
  for (std::size_t i = 1; i < seeds.size(); ++i) {
    consecutive = consecutive && seeds[i] == seeds[i - 1] + 1;
  }
  if (consecutive && seeds.size() > 1) {
    return std::to_string(seeds.front()) + " ... " +
           std::to_string(seeds.back());
  }
  std::string out;
  for (std::size_t i = 0; i < seeds.size() && i < 4; ++i) {
    out += (i > 0 ? ", " : "") + std::to_string(seeds[i]);
  }
  if (seeds.size() > 4) {
    out += ", ... (" + std::to_string(seeds.size()) + " seeds)";
  }
  return out;
}

namespace {

std::string JoinedNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

}  // namespace

std::vector<std::string> KeptRunNames(const SweepPlan& plan) {
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    std::string name;
    for (const char ch : plan.cases[c].name) {
      const bool safe = std::isalnum(static_cast<unsigned char>(ch)) ||
                        ch == '.' || ch == '_' || ch == '=' || ch == '+' ||
                        ch == '-';
      name += safe ? ch : '_';
      if (name.size() == 80) break;
    }
    if (name.empty() || name[0] == '.' || name[0] == '-') name = "_" + name;
    if (!taken.insert(name).second) {
      name += "~" + std::to_string(c);
      taken.insert(name);
    }
    names.push_back(name);
  }
  return names;
}

std::vector<Scenario> PlanScenarios(const SweepPlan& plan) {
  std::vector<Scenario> scenarios;
  for (const SweepCase& c : plan.cases) {
    Scenario scenario = DefaultScenario();
    ApplyScenarioToml(c.scenario_toml, "plan.json case \"" + c.name + "\"", "",
                      &scenario);
    scenarios.push_back(std::move(scenario));
  }
  return scenarios;
}

std::vector<KeptRun> FindKeptRuns(const SweepPlan& plan,
                                  const std::string& folder) {
  std::map<std::string, std::size_t> case_of_name;
  const std::vector<std::string> names = KeptRunNames(plan);
  for (std::size_t c = 0; c < names.size(); ++c) case_of_name[names[c]] = c;
  std::map<std::uint64_t, std::size_t> seed_index;
  for (std::size_t i = 0; i < plan.seeds.size(); ++i) {
    seed_index.emplace(plan.seeds[i], i);
  }
  std::vector<std::pair<std::size_t, KeptRun>> found;  // by run
  std::error_code error;
  const std::filesystem::path runs = std::filesystem::path(folder) / "runs";
  if (!std::filesystem::is_directory(runs, error)) return {};
  for (const std::filesystem::directory_entry& entry :
       std::filesystem::directory_iterator(runs, error)) {
    if (!entry.is_directory(error) || entry.is_symlink(error)) continue;
    const std::string name = entry.path().filename().string();
    const std::size_t dash = name.rfind('-');
    if (dash == std::string::npos || dash + 1 >= name.size() ||
        name.find_first_not_of("0123456789", dash + 1) != std::string::npos ||
        name.size() - dash > 20) {
      continue;
    }
    const auto c = case_of_name.find(name.substr(0, dash));
    const auto seed = seed_index.find(std::stoull(name.substr(dash + 1)));
    if (c == case_of_name.end() || seed == seed_index.end()) continue;
    found.push_back({c->second * plan.seeds.size() + seed->second,
                     {c->second, seed->first, "runs/" + name}});
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<KeptRun> kept;
  for (auto& [run, entry] : found) kept.push_back(std::move(entry));
  return kept;
}

bool SameSweepButSeeds(const SweepPlan& a, const SweepPlan& b) {
  SweepPlan b_at_a_seeds = b;
  b_at_a_seeds.seeds = a.seeds;
  return FormatPlanJson(a, 0, 1) == FormatPlanJson(b_at_a_seeds, 0, 1);
}

std::string PlanDifference(const SweepPlan& there, const SweepPlan& here) {
  if (there.name != here.name) {
    return "the sweep's name differs (\"" + there.name + "\" there, \"" +
           here.name + "\" here)";
  }
  if (there.measure_time != here.measure_time) {
    return std::string("timing differs (") +
           (there.measure_time ? "on" : "off") + " there, " +
           (here.measure_time ? "on" : "off") + " here: --no-timing)";
  }
  if (there.metrics != here.metrics) {
    return "the summarized metrics differ (" + JoinedNames(there.metrics) +
           " there, " + JoinedNames(here.metrics) + " here)";
  }
  if (there.cases.size() != here.cases.size()) {
    return "the number of cases differs (" +
           std::to_string(there.cases.size()) + " there, " +
           std::to_string(here.cases.size()) + " here)";
  }
  for (std::size_t c = 0; c < there.cases.size(); ++c) {
    const SweepCase& a = there.cases[c];
    const SweepCase& b = here.cases[c];
    if (a.name != b.name) {
      return "case " + std::to_string(c + 1) + " is \"" + a.name +
             "\" there, \"" + b.name + "\" here";
    }
    if (a.scenario_toml != b.scenario_toml) {
      // The first line of the resolved scenarios that differs, with the
      // section it is in.
      std::istringstream left(a.scenario_toml), right(b.scenario_toml);
      std::string l, r, section;
      int line = 0;
      while (true) {
        const bool more_left = static_cast<bool>(std::getline(left, l));
        const bool more_right = static_cast<bool>(std::getline(right, r));
        ++line;
        if (!more_left && !more_right) break;
        if (more_left && l.rfind("[", 0) == 0 && l == r) section = l + " ";
        if (!more_left || !more_right || l != r) {
          return "case \"" + a.name + "\" differs in its scenario at line " +
                 std::to_string(line) + " (" + section + "`" +
                 (more_left ? l : "") + "` there, `" + (more_right ? r : "") +
                 "` here)";
        }
      }
    }
    if (a.columns != b.columns ||
        !(a.reported == b.reported ||
          (std::isnan(a.reported) && std::isnan(b.reported)))) {
      return "case \"" + a.name + "\" differs in its columns or reported value";
    }
  }
  if (there.reported_metric != here.reported_metric) {
    return "the reported metric differs";
  }
  if (there.column_names != here.column_names) {
    return "the columns differ (" + JoinedNames(there.column_names) +
           " there, " + JoinedNames(here.column_names) + " here)";
  }
  if (there.baseline != here.baseline) return "the baseline differs";
  if (there.notes != here.notes) return "the notes differ";
  // Last: plans that differ only in their seeds are one sweep, which grows
  // and merges.
  if (there.seeds != here.seeds) {
    return "the seeds differ (" + SeedsText(there.seeds) + " there, " +
           SeedsText(here.seeds) + " here)";
  }
  return "";
}

std::string HashText(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx",
                static_cast<unsigned long long>(hash));
  return text;
}

std::string FormatPlanJson(const SweepPlan& plan, int shard_index,
                           int shard_count) {
  Json json = PlanContentJson(plan);
  json["hash"] = HashText(PlanHash(plan));
  // After the hash's content: how the figures are drawn is no reason to
  // refuse a plan's records.
  if (!plan.figures.empty()) {
    json["figures"] = Json::parse(FormatSweepFigureSettingsJson(plan.figures));
  }
  if (plan.table_statistic != TableStatistic::kMean) {
    json["table_statistic"] =
        std::string(NameOf(kTableStatisticNames, plan.table_statistic));
  }
  json["shard"] = {{"index", shard_index}, {"count", shard_count}};
  return json.dump(2) + "\n";
}

PlanFile ParsePlanJson(const std::string& text, const std::string& source) {
  PlanFile out;
  try {
    const Json json = Json::parse(text);
    if (json.at("format") != "safetrack-sweep-plan" ||
        json.at("version") != 1) {
      throw InputError(source + ": not a safetrack sweep plan (version 1)");
    }
    SweepPlan& plan = out.plan;
    plan.name = json.at("name").get<std::string>();
    plan.notes = json.at("notes").get<std::string>();
    plan.measure_time = json.at("measure_time").get<bool>();
    // Each seed must be an unsigned integer as written: nlohmann would
    // convert a float such as 2e106 without a check (undefined behaviour).
    const Json& seeds = json.at("seeds");
    if (!seeds.is_array())
      throw InputError(source + ": seeds: expected a list");
    for (const Json& seed : seeds) {
      if (!seed.is_number_unsigned()) {
        throw InputError(source + ": seeds: expected integers >= 0");
      }
      plan.seeds.push_back(seed.get<std::uint64_t>());
    }
    plan.metrics = json.at("metrics").get<std::vector<std::string>>();
    plan.reported_metric = json.at("reported_metric").get<std::string>();
    if (json.contains("columns")) {
      plan.column_names = json.at("columns").get<std::vector<std::string>>();
    }
    if (json.contains("baseline")) {
      plan.baseline = json.at("baseline").get<std::string>();
    }
    for (const Json& entry : json.at("cases")) {
      SweepCase c;
      c.name = entry.at("name").get<std::string>();
      c.reported = entry.at("reported").is_null()
                       ? NAN
                       : entry.at("reported").get<double>();
      c.scenario_toml = entry.at("scenario").get<std::string>();
      if (!plan.column_names.empty()) {
        c.columns = entry.at("columns").get<std::vector<std::string>>();
        if (c.columns.size() != plan.column_names.size()) {
          throw InputError(
              source + ": case \"" + c.name + "\" has " +
              std::to_string(c.columns.size()) + " column values for " +
              std::to_string(plan.column_names.size()) + " columns");
        }
      }
      plan.cases.push_back(std::move(c));
    }
    if (json.contains("figures")) {
      plan.figures = ParseSweepFigureSettingsJson(
          json.at("figures").dump(), plan.column_names, plan.metrics, source);
    }
    if (json.contains("table_statistic")) {
      const Json& name = json.at("table_statistic");
      const std::optional<TableStatistic> statistic =
          name.is_string()
              ? ValueOf(kTableStatisticNames, name.get<std::string>())
              : std::nullopt;
      if (!statistic) {
        throw InputError(source +
                         ": table_statistic: expected \"mean\" or \"median\"");
      }
      plan.table_statistic = *statistic;
    }
    for (auto [key, value] : {std::pair{"index", &out.shard_index},
                              std::pair{"count", &out.shard_count}}) {
      const Json& number = json.at("shard").at(key);
      if (!number.is_number_unsigned() ||
          number.get<std::uint64_t>() > std::uint64_t{1} << 30) {
        throw InputError(source + ": shard." + key +
                         ": expected an integer from 0 to 2^30");
      }
      *value = static_cast<int>(number.get<std::uint64_t>());
    }
    out.hash = PlanHash(plan);
    if (json.at("hash").get<std::string>() != HashText(out.hash)) {
      throw InputError(source +
                       ": the plan does not match its hash (the "
                       "file was changed or damaged)");
    }
    // Checked before anything is sized by the runs: a forged plan (its hash
    // is easy to recompute) must not make a merge allocate for billions.
    if (plan.cases.size() > kMaxCases ||
        plan.seeds.size() > static_cast<std::size_t>(kMaxSeedCount) ||
        plan.run_count() > kMaxSweepRunsCeiling) {
      throw InputError(source + ": " + std::to_string(plan.cases.size()) +
                       " cases x " + std::to_string(plan.seeds.size()) +
                       " seeds, more than a sweep may have (" +
                       std::to_string(kMaxCases) + " cases, " +
                       std::to_string(kMaxSweepRunsCeiling) + " runs)");
    }
    if (plan.seeds.empty() || plan.cases.empty() || out.shard_count < 1 ||
        static_cast<std::size_t>(out.shard_count) > plan.run_count() ||
        out.shard_index < 0 || out.shard_index >= out.shard_count) {
      throw InputError(source + ": invalid plan");
    }
  } catch (const nlohmann::json::exception& error) {
    throw InputError(source + ": not a valid sweep plan: " + error.what());
  }
  return out;
}

PlanFile ReadPlanJson(const std::string& path) {
  return ParsePlanJson(ReadFile(path, kMaxPlanFileBytes), path);
}

}  // namespace safetrack
