#include "src/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "src/base/csv.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/number_format.h"
#include "src/scenario/gpi_options_toml.h"
#include "src/scenario/toml_section.h"
#include "src/sim/trajectory.h"

namespace safetrack {

const char* EmbeddedDefaultScenarioToml();  // generated from pr3.toml

namespace {

ReferenceConfig DefaultReferenceConfig(ReferenceKind kind) {
  ReferenceConfig config;
  config.kind = kind;
  if (kind == ReferenceKind::kFigure8) {
    config.amplitude_x = 2.5;
    config.amplitude_y = 1.5;
    config.frequency_ratio = 2.0;
    config.phase_radians = 0.0;
  } else if (kind == ReferenceKind::kCircle) {
    config.phase_radians = 0.0;
  }
  return config;
}

std::vector<Pose> ReadWaypoints(const std::string& path) {
  // A waypoint file is CSV with a header naming x, y and theta.
  const std::string text = ReadFile(path, std::size_t{1} << 28);
  int columns[3] = {-1, -1, -1};
  std::size_t field_count = 0;
  std::vector<Pose> poses;
  ForEachCsvLine(text, [&](int line_number, std::string_view line) {
    if (line.empty()) return;
    const std::vector<std::string_view> fields = SplitCsvFields(line);
    const std::string where = path + ":" + std::to_string(line_number);
    if (field_count == 0) {
      field_count = fields.size();
      const char* names[3] = {"x", "y", "theta"};
      for (int c = 0; c < 3; ++c) {
        for (std::size_t f = 0; f < fields.size(); ++f) {
          if (fields[f] == names[c]) columns[c] = static_cast<int>(f);
        }
        if (columns[c] < 0) {
          throw InputError(where + ": missing column '" + names[c] +
                           "' (a waypoint CSV needs a header with x,y,theta)");
        }
      }
      return;
    }
    if (fields.size() != field_count) {
      throw InputError(where + ": expected " + std::to_string(field_count) +
                       " fields as in the header, found " +
                       std::to_string(fields.size()));
    }
    double values[3];
    for (int c = 0; c < 3; ++c) {
      const std::string_view field = fields[columns[c]];
      if (!ParseCsvNumber(field, &values[c]) || !std::isfinite(values[c])) {
        throw InputError(where + ": column " + std::to_string(columns[c] + 1) +
                         ": expected a finite number, found '" +
                         std::string(field) + "'");
      }
    }
    poses.push_back({values[0], values[1], values[2]});
  });
  if (poses.empty()) throw InputError(path + ": no waypoints");
  return poses;
}

void ApplyTime(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"dt", "duration"});
  if (s.Has("dt")) out->dt_seconds = s.PositiveNumber("dt");
  if (s.Has("duration")) out->duration_seconds = s.PositiveNumber("duration");
}

void ApplyRobot(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"start", "v_limits", "w_limits"});
  if (s.Has("start")) {
    const std::vector<double> start = s.Numbers("start", 3);
    out->start = {start[0], start[1], start[2]};
  }
  if (s.Has("v_limits")) out->limits.v = s.Range("v_limits", false);
  if (s.Has("w_limits")) out->limits.w = s.Range("w_limits", false);
}

void ApplyNoise(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"stream", "sigma", "seed"});
  if (s.Has("stream")) {
    out->noise = s.Choice("stream", kNoiseKindNames);
  }
  if (s.Has("sigma")) {
    const std::vector<double> sigma = s.Numbers("sigma", 3);
    for (double value : sigma) {
      if (value < 0) {
        s.Fail("sigma", "expected standard deviations >= 0, found " +
                            FormatDouble(value));
      }
    }
    out->sigma = {sigma[0], sigma[1], sigma[2]};
  }
  if (s.Has("seed")) {
    out->seed = static_cast<std::uint64_t>(
        s.Integer("seed", 0, std::numeric_limits<std::int64_t>::max()));
  }
  if (out->noise == NoiseKind::kNumpyLegacy &&
      out->seed > kMaxNumpyLegacySeed) {
    s.Fail(s.Has("seed") ? "seed" : "stream",
           "the numpy-legacy stream takes seeds from 0 to 4294967295 (as "
           "numpy.random.seed), found seed " +
               std::to_string(out->seed));
  }
}

void ApplyArena(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"x_limits", "y_limits"});
  if (s.Has("x_limits")) out->world.x_limits = s.Range("x_limits", true);
  if (s.Has("y_limits")) out->world.y_limits = s.Range("y_limits", true);
}

void ApplyObstacles(const TomlSection& top, Scenario* out) {
  const toml::node& node = *top.table().get("obstacle");
  const toml::array* array = node.as_array();
  if (array == nullptr) {
    top.FailAt(node, "obstacle",
               "expected an array of tables ([[obstacle]] entries), found " +
                   Describe(node));
  }
  out->world.obstacles.clear();
  out->world.polygons.clear();
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table* table = array->get(i)->as_table();
    const std::string name = "obstacle[" + std::to_string(i + 1) + "]";
    if (table == nullptr) {
      top.FailAt(*array->get(i), name,
                 "expected a table with center and radius, or polygon, "
                 "found " +
                     Describe(*array->get(i)));
    }
    const TomlSection s = top.Child(*table, name);
    if (s.Has("polygon")) {
      for (const char* key : {"center", "radius"}) {
        if (s.Has(key)) {
          s.Fail(key, "a polygon obstacle takes no center or radius");
        }
      }
      s.AllowOnly({"polygon"});
      PolygonObstacle polygon;
      for (const auto& [x, y] : s.Pairs("polygon", kMaxPolygonVertices)) {
        polygon.vertices.push_back({x, y});
      }
      const std::string problem = polygon.Problem();
      if (!problem.empty()) s.Fail("polygon", problem);
      out->world.polygons.push_back(std::move(polygon));
      continue;
    }
    s.AllowOnly({"center", "radius", "polygon"});
    CircleObstacle obstacle;
    const std::vector<double> center = s.Numbers("center", 2);
    obstacle.center_x = center[0];
    obstacle.center_y = center[1];
    obstacle.radius = s.PositiveNumber("radius");
    out->world.obstacles.push_back(obstacle);
  }
}

void ApplyReference(const TomlSection& s, const std::string& base_folder,
                    Scenario* out) {
  ReferenceConfig& config = out->reference;
  if (s.Has("kind")) {
    const ReferenceKind kind = s.Choice("kind", kReferenceKindNames);
    if (kind != config.kind) config = DefaultReferenceConfig(kind);
  }
  switch (config.kind) {
    case ReferenceKind::kLissajous:
      s.AllowOnly({"kind", "center", "amplitude", "period_s", "frequency_ratio",
                   "phase"});
      break;
    case ReferenceKind::kFigure8:
      s.AllowOnly({"kind", "center", "amplitude", "period_s"});
      break;
    case ReferenceKind::kCircle:
      s.AllowOnly(
          {"kind", "center", "radius", "period_s", "phase", "direction"});
      break;
    case ReferenceKind::kCsv:
      s.AllowOnly({"kind", "path", "loop"});
      break;
  }
  if (s.Has("center")) {
    const std::vector<double> center = s.Numbers("center", 2);
    config.center_x = center[0];
    config.center_y = center[1];
  }
  if (s.Has("amplitude")) {
    const std::vector<double> amplitude = s.Numbers("amplitude", 2);
    config.amplitude_x = amplitude[0];
    config.amplitude_y = amplitude[1];
  }
  if (s.Has("period_s")) config.period_s = s.PositiveNumber("period_s");
  if (s.Has("frequency_ratio")) {
    config.frequency_ratio = s.PositiveNumber("frequency_ratio");
  }
  if (s.Has("phase")) config.phase_radians = s.Number("phase");
  if (s.Has("radius")) config.radius = s.PositiveNumber("radius");
  if (s.Has("direction")) {
    const std::int64_t direction = s.Integer("direction", -1, 1);
    if (direction == 0) s.Fail("direction", "expected 1 or -1, found 0");
    config.direction = static_cast<int>(direction);
  }
  if (s.Has("loop")) config.loop = s.Bool("loop");
  if (s.Has("path")) {
    std::filesystem::path path(s.String("path"));
    if (path.is_relative() && !base_folder.empty()) {
      path = std::filesystem::path(base_folder) / path;
    }
    config.csv_path = path.lexically_normal().string();
    try {
      config.waypoints = ReadWaypoints(config.csv_path);
    } catch (const InputError& error) {
      s.Fail("path", error.what());
    }
  }
  if (config.kind == ReferenceKind::kCsv && config.waypoints.empty()) {
    s.Fail("kind", "a csv reference needs reference.path");
  }
}

void ApplyController(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"kind"});
  if (s.Has("kind")) out->controller = s.Choice("kind", kControllerKindNames);
}

void ApplyP(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"k_v", "k_w"});
  if (s.Has("k_v")) out->p.k_v = s.NumberAtLeast("k_v", 0.0);
  if (s.Has("k_w")) out->p.k_w = s.NumberAtLeast("k_w", 0.0);
}

void ApplyCec(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"solver",
               "horizon",
               "gamma",
               "Q",
               "q",
               "R",
               "terminal_weight",
               "obstacle_weight",
               "wall_weight",
               "margin",
               "margin_sigma_multiple",
               "margin_growth_steps",
               "penalty_smoothing",
               "obstacle_lookahead",
               "limit_weight",
               "limit_margin",
               "max_iterations",
               "function_tolerance",
               "time_budget_us",
               "detour_trigger",
               "penalty_distance",
               "recovery_margin",
               "max_step_seconds"});
  CecOptions& cec = out->cec;
  // Types here; ranges once, in CecOptions::IsValid, below.
  auto integer = [&s](const char* key, int* value) {
    if (s.Has(key)) *value = s.IntegerClamped(key);
    return s.Has(key);
  };
  auto number = [&s](const char* key, double* value) {
    if (s.Has(key)) *value = s.Number(key);
    return s.Has(key);
  };
  if (s.Has("solver")) cec.solver = s.Choice("solver", kCecSolverNames);
  StepScaledCecDefaults& given = out->cec_step_defaults;
  if (integer("horizon", &cec.horizon)) given.horizon_given = true;
  number("gamma", &cec.gamma);
  if (s.Has("Q")) cec.Q = s.Weight("Q", true);
  number("q", &cec.q);
  if (s.Has("R")) cec.R = s.Weight("R", true);
  number("terminal_weight", &cec.terminal_weight);
  number("obstacle_weight", &cec.obstacle_weight);
  number("wall_weight", &cec.wall_weight);
  number("margin", &cec.margin_m);
  number("margin_sigma_multiple", &cec.margin_sigma_multiple);
  if (integer("margin_growth_steps", &cec.margin_growth_steps)) {
    given.margin_growth_steps_given = true;
  }
  number("penalty_smoothing", &cec.penalty_smoothing_m);
  if (number("obstacle_lookahead", &cec.obstacle_lookahead_m)) {
    given.obstacle_lookahead_given = true;
  }
  number("limit_weight", &cec.limit_weight);
  number("limit_margin", &cec.limit_margin);
  integer("max_iterations", &cec.max_iterations);
  number("function_tolerance", &cec.function_tolerance);
  number("time_budget_us", &cec.time_budget_us);
  number("detour_trigger", &cec.detour_trigger);
  number("penalty_distance", &cec.penalty_distance_m);
  number("recovery_margin", &cec.recovery_margin_m);
  number("max_step_seconds", &cec.max_step_seconds);
  std::string error;
  if (!cec.IsValid(&error)) s.FailValidation(error);
}

void ApplySafety(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"mode", "margin", "margin_sigma_multiple", "decay"});
  SafetyOptions& safety = out->safety;
  if (s.Has("mode")) {
    ParseSafetyMode(s.Choice("mode", {"auto", "on", "off"}), &safety.mode);
  }
  if (s.Has("margin")) safety.margin_m = s.Number("margin");
  if (s.Has("margin_sigma_multiple")) {
    safety.margin_sigma_multiple = s.Number("margin_sigma_multiple");
  }
  if (s.Has("decay")) safety.decay = s.Number("decay");
  std::string error;
  if (!safety.IsValid(&error)) s.FailValidation(error);
}

void ApplyCost(const TomlSection& s, Scenario* out) {
  s.AllowOnly({"Q", "q", "R", "gamma"});
  if (s.Has("Q")) out->cost.Q = s.Weight("Q", true);
  if (s.Has("q")) out->cost.q = s.NumberAtLeast("q", 0.0);
  if (s.Has("R")) out->cost.R = s.Weight("R", true);
  if (s.Has("gamma")) {
    const double gamma = s.Number("gamma");
    if (!(gamma > 0 && gamma <= 1)) {
      s.Fail("gamma",
             "expected a discount in (0, 1], found " + FormatDouble(gamma));
    }
    out->cost.gamma = gamma;
  }
}

// See StepScaledCecDefaults. At the default's own step the factor is
// exactly 1 and the values are the default's to the bit.
void ScaleCecDefaultsToStep(Scenario* out) {
  const StepScaledCecDefaults& d = out->cec_step_defaults;
  if (!(d.dt_seconds > 0 && out->dt_seconds > 0)) return;
  const double factor = d.dt_seconds / out->dt_seconds;
  auto steps = [factor](int at_default) {
    const double scaled = std::round(at_default * factor);
    return static_cast<int>(std::clamp(scaled, 1.0, 500.0));
  };
  if (!d.horizon_given) out->cec.horizon = steps(d.horizon);
  if (!d.margin_growth_steps_given) {
    out->cec.margin_growth_steps = steps(d.margin_growth_steps);
  }
  if (!d.obstacle_lookahead_given) {
    out->cec.obstacle_lookahead_m = d.obstacle_lookahead_m * factor;
  }
}

void ApplyTable(const toml::table& root, const std::string& source,
                bool report_lines, const std::string& base_folder,
                Scenario* out) {
  const TomlSection top(root, "", source, report_lines);
  top.AllowOnly({"name", "time", "robot", "noise", "arena", "obstacle",
                 "reference", "controller", "p", "cec", "gpi", "safety", "cost",
                 "render"});
  if (top.Has("name")) {
    const std::string name = top.String("name");
    const bool valid = !name.empty() && name.size() <= 64 &&
                       name.find_first_not_of(
                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRS"
                           "TUVWXYZ0123456789_.-") == std::string::npos &&
                       name[0] != '.';
    if (!valid) {
      top.Fail("name",
               "expected 1 to 64 letters, digits, '_', '-' or '.' "
               "(it names the output folder), found \"" +
                   name + "\"");
    }
    out->name = name;
  }
  auto section = [&](const char* key) {
    return top.Child(top.Table(key), key);
  };
  if (top.Has("time")) ApplyTime(section("time"), out);
  if (top.Has("robot")) ApplyRobot(section("robot"), out);
  if (top.Has("noise")) ApplyNoise(section("noise"), out);
  if (top.Has("arena")) ApplyArena(section("arena"), out);
  if (top.Has("obstacle")) ApplyObstacles(top, out);
  if (top.Has("reference")) {
    ApplyReference(section("reference"), base_folder, out);
  }
  if (top.Has("controller")) ApplyController(section("controller"), out);
  if (top.Has("p")) ApplyP(section("p"), out);
  if (top.Has("cec")) ApplyCec(section("cec"), out);
  if (top.Has("gpi")) ApplyGpiToml(section("gpi"), base_folder, &out->gpi);
  if (top.Has("safety")) ApplySafety(section("safety"), out);
  if (top.Has("cost")) ApplyCost(section("cost"), out);
  if (top.Has("render")) ApplyRenderSettings(section("render"), &out->render);
  ScaleCecDefaultsToStep(out);

  const double steps = out->duration_seconds / out->dt_seconds;
  if (!(steps <= kMaxSteps)) {
    throw InputError(
        source + ": time.duration / time.dt = " + FormatDouble(steps) +
        " steps, more than the limit of " + std::to_string(kMaxSteps));
  }
}

std::string TomlDouble(double value) {
  std::string text = FormatDouble(value);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string TomlArray(std::initializer_list<double> values) {
  std::string text = "[";
  for (double value : values) {
    if (text.size() > 1) text += ", ";
    text += TomlDouble(value);
  }
  return text + "]";
}

std::string TomlWeight(const Eigen::Matrix2d& weight) {
  if (weight(0, 1) == 0 && weight(1, 0) == 0 && weight(0, 0) == weight(1, 1)) {
    return TomlDouble(weight(0, 0));
  }
  return "[" + TomlArray({weight(0, 0), weight(0, 1)}) + ", " +
         TomlArray({weight(1, 0), weight(1, 1)}) + "]";
}

std::string TomlString(const std::string& text) {
  std::ostringstream out;
  out << toml::value<std::string>(text);
  return out.str();
}

// The [cec] section of FormatScenarioToml.
std::string FormatCecToml(const CecOptions& c) {
  std::ostringstream out;
  out << "[cec]\nsolver = " << TomlString(std::string(ToString(c.solver)))
      << "\nhorizon = " << c.horizon << "\ngamma = " << TomlDouble(c.gamma)
      << "\nQ = " << TomlWeight(c.Q) << "\nq = " << TomlDouble(c.q)
      << "\nR = " << TomlWeight(c.R)
      << "\nterminal_weight = " << TomlDouble(c.terminal_weight)
      << "\nobstacle_weight = " << TomlDouble(c.obstacle_weight)
      << "\nwall_weight = " << TomlDouble(c.wall_weight)
      << "\nmargin = " << TomlDouble(c.margin_m)
      << "\nmargin_sigma_multiple = " << TomlDouble(c.margin_sigma_multiple)
      << "\nmargin_growth_steps = " << c.margin_growth_steps
      << "\npenalty_smoothing = " << TomlDouble(c.penalty_smoothing_m)
      << "\nobstacle_lookahead = " << TomlDouble(c.obstacle_lookahead_m)
      << "\nlimit_weight = " << TomlDouble(c.limit_weight)
      << "\nlimit_margin = " << TomlDouble(c.limit_margin)
      << "\nmax_iterations = " << c.max_iterations
      << "\nfunction_tolerance = " << TomlDouble(c.function_tolerance)
      << "\ntime_budget_us = " << TomlDouble(c.time_budget_us)
      << "\ndetour_trigger = " << TomlDouble(c.detour_trigger)
      << "\npenalty_distance = " << TomlDouble(c.penalty_distance_m)
      << "\nrecovery_margin = " << TomlDouble(c.recovery_margin_m) << "\n";
  // Written only when changed, so the files of runs that leave it keep
  // their bytes.
  if (c.max_step_seconds != CecOptions{}.max_step_seconds) {
    out << "max_step_seconds = " << TomlDouble(c.max_step_seconds) << "\n";
  }
  out << "\n";
  return out.str();
}

}  // namespace

int Scenario::steps() const {
  int steps = static_cast<int>(std::ceil(duration_seconds / dt_seconds));
  while (steps > 0 && (steps - 1) * dt_seconds >= duration_seconds) --steps;
  while (steps * dt_seconds < duration_seconds) ++steps;
  return steps;
}

const std::string& DefaultScenarioText() {
  static const std::string* text =
      new std::string(EmbeddedDefaultScenarioToml());
  return *text;
}

Scenario DefaultScenario() {
  Scenario scenario;
  ApplyScenarioToml(DefaultScenarioText(), "<embedded default scenario>", "",
                    &scenario);
  StepScaledCecDefaults& defaults = scenario.cec_step_defaults;
  defaults = StepScaledCecDefaults{};
  defaults.dt_seconds = scenario.dt_seconds;
  defaults.horizon = scenario.cec.horizon;
  defaults.margin_growth_steps = scenario.cec.margin_growth_steps;
  defaults.obstacle_lookahead_m = scenario.cec.obstacle_lookahead_m;
  return scenario;
}

void ApplyScenarioToml(const std::string& text, const std::string& source,
                       const std::string& base_folder, Scenario* scenario) {
  const toml::table root = ParseTomlDocument(text, source);
  ApplyTable(root, source, true, base_folder, scenario);
}

World LoadWorld(const std::string& path) {
  const toml::table root =
      ParseTomlDocument(ReadFile(path, std::size_t{1} << 24), path);
  const TomlSection top(root, "", path);
  top.AllowOnly({"arena", "obstacle"});
  // An [arena] table's keys left out keep World's own (-3, 3).
  Scenario scenario;
  scenario.world = top.Has("arena") ? World() : World::None();
  if (top.Has("arena")) {
    ApplyArena(top.Child(top.Table("arena"), "arena"), &scenario);
  }
  if (top.Has("obstacle")) ApplyObstacles(top, &scenario);
  return scenario.world;
}

Scenario LoadScenario(const std::string& path) {
  Scenario scenario = DefaultScenario();
  const std::string folder = std::filesystem::path(path).parent_path().string();
  ApplyScenarioToml(ReadFile(path, std::size_t{1} << 24), path, folder,
                    &scenario);
  return scenario;
}

namespace {

// One `--set section.key=value` as a TOML table holding just that key.
toml::table ParseAssignment(const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  const std::string key = assignment.substr(0, equals);
  if (equals == std::string::npos || key.empty()) {
    throw InputError("--set " + assignment +
                     ": expected section.key=value, for example "
                     "--set robot.start=[2,0,0]");
  }
  const std::string value = assignment.substr(equals + 1);
  const std::size_t dot = key.find('.');
  const std::string section =
      dot == std::string::npos ? "" : key.substr(0, dot);
  const std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
  if (name.empty() || name.find('.') != std::string::npos ||
      name.find_first_of(" \t\"'[]") != std::string::npos ||
      section.find_first_of(" \t\"'[]") != std::string::npos) {
    throw InputError("--set " + assignment +
                     ": expected section.key=value with a plain key");
  }
  if (value.find_first_of("\r\n") != std::string::npos) {
    throw InputError("--set " + key + ": the value must be on one line");
  }
  // Values are TOML; a bare word that is not TOML is taken as a string.
  const std::string header = section.empty() ? "" : "[" + section + "]\n";
  CheckTomlNesting(name + " = " + value, "--set " + key, false);
  try {
    return toml::parse(header + name + " = " + value, std::string("--set"));
  } catch (const toml::parse_error&) {
    try {
      return toml::parse(header + name + " = " + TomlString(value),
                         std::string("--set"));
    } catch (const toml::parse_error& error) {
      throw InputError("--set " + assignment + ": " +
                       std::string(error.description()));
    }
  }
}

}  // namespace

void ApplyOverrides(const std::vector<std::string>& assignments,
                    Scenario* scenario) {
  // All the assignments make one table, read once as a scenario file is:
  // keys that depend on each other (reference.kind and reference.path)
  // may come in any order, and a later assignment of a key wins.
  toml::table merged;
  for (const std::string& assignment : assignments) {
    const toml::table one = ParseAssignment(assignment);
    for (const auto& [key, node] : one) {
      const toml::table* section = node.as_table();
      toml::table* into = merged[key].as_table();
      if (section != nullptr && into != nullptr) {
        for (const auto& [name, value] : *section) {
          into->insert_or_assign(name, value);
        }
      } else {
        merged.insert_or_assign(key, node);
      }
    }
  }
  if (merged.empty()) return;
  // Relative paths (reference.path) are relative to the working directory.
  ApplyTable(merged, "--set", false, "", scenario);
}

void ApplyOverride(const std::string& assignment, Scenario* scenario) {
  ApplyOverrides({assignment}, scenario);
}

void SetSteps(int steps, Scenario* scenario) {
  if (steps < 1 || steps > kMaxSteps) {
    throw InputError("--steps: expected 1 to " + std::to_string(kMaxSteps) +
                     ", found " + std::to_string(steps));
  }
  scenario->duration_seconds = steps * scenario->dt_seconds;
}

std::string FormatWaypointsCsv(const std::vector<Pose>& waypoints) {
  std::string out = "x,y,theta\n";
  for (const Pose& pose : waypoints) {
    out += FormatDouble(pose.x) + "," + FormatDouble(pose.y) + "," +
           FormatDouble(pose.theta_radians) + "\n";
  }
  return out;
}

std::vector<ScenarioFile> RunScenarioFiles(const Scenario& scenario) {
  if (scenario.reference.kind != ReferenceKind::kCsv) {
    return {{"scenario.toml", FormatScenarioToml(scenario)}};
  }
  Scenario portable = scenario;
  portable.reference.csv_path = "reference.csv";
  return {{"scenario.toml", FormatScenarioToml(portable)},
          {"reference.csv", FormatWaypointsCsv(scenario.reference.waypoints)}};
}

std::string FormatScenarioToml(const Scenario& s) {
  std::ostringstream out;
  out << "name = " << TomlString(s.name) << "\n\n";
  // A top-level key: after the first [table] header it would belong to it.
  if (s.world.obstacles.empty() && s.world.polygons.empty()) {
    out << "obstacle = []\n\n";
  }
  out << "[time]\ndt = " << TomlDouble(s.dt_seconds)
      << "\nduration = " << TomlDouble(s.duration_seconds) << "\n\n";
  out << "[robot]\nstart = "
      << TomlArray({s.start.x, s.start.y, s.start.theta_radians})
      << "\nv_limits = " << TomlArray({s.limits.v.lower, s.limits.v.upper})
      << "\nw_limits = " << TomlArray({s.limits.w.lower, s.limits.w.upper})
      << "\n\n";
  out << "[noise]\nstream = \"" << ToString(s.noise)
      << "\"\nsigma = " << TomlArray({s.sigma[0], s.sigma[1], s.sigma[2]})
      << "\nseed = " << s.seed << "\n\n";
  out << "[arena]\nx_limits = "
      << TomlArray({s.world.x_limits.lower, s.world.x_limits.upper})
      << "\ny_limits = "
      << TomlArray({s.world.y_limits.lower, s.world.y_limits.upper}) << "\n\n";
  for (const CircleObstacle& o : s.world.obstacles) {
    out << "[[obstacle]]\ncenter = " << TomlArray({o.center_x, o.center_y})
        << "\nradius = " << TomlDouble(o.radius) << "\n\n";
  }
  for (const PolygonObstacle& polygon : s.world.polygons) {
    out << "[[obstacle]]\npolygon = [";
    for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
      out << (i > 0 ? ", " : "")
          << TomlArray({polygon.vertices[i].x, polygon.vertices[i].y});
    }
    out << "]\n\n";
  }
  const ReferenceConfig& r = s.reference;
  out << "[reference]\nkind = \"" << ToString(r.kind) << "\"\n";
  switch (r.kind) {
    case ReferenceKind::kLissajous:
    case ReferenceKind::kFigure8:
      out << "center = " << TomlArray({r.center_x, r.center_y})
          << "\namplitude = " << TomlArray({r.amplitude_x, r.amplitude_y})
          << "\nperiod_s = " << TomlDouble(r.period_s) << "\n";
      if (r.kind == ReferenceKind::kLissajous) {
        out << "frequency_ratio = " << TomlDouble(r.frequency_ratio)
            << "\nphase = " << TomlDouble(r.phase_radians) << "\n";
      }
      break;
    case ReferenceKind::kCircle:
      out << "center = " << TomlArray({r.center_x, r.center_y})
          << "\nradius = " << TomlDouble(r.radius)
          << "\nperiod_s = " << TomlDouble(r.period_s)
          << "\nphase = " << TomlDouble(r.phase_radians)
          << "\ndirection = " << r.direction << "\n";
      break;
    case ReferenceKind::kCsv:
      out << "path = " << TomlString(r.csv_path)
          << "\nloop = " << (r.loop ? "true" : "false") << "\n";
      break;
  }
  out << "\n[controller]\nkind = "
      << TomlString(std::string(ToString(s.controller))) << "\n\n";
  out << "[p]\nk_v = " << TomlDouble(s.p.k_v)
      << "\nk_w = " << TomlDouble(s.p.k_w) << "\n\n";
  out << FormatCecToml(s.cec);
  out << FormatGpiToml(s.gpi) << "\n";
  out << "[safety]\nmode = \"" << ToString(s.safety.mode)
      << "\"\nmargin = " << TomlDouble(s.safety.margin_m)
      << "\nmargin_sigma_multiple = "
      << TomlDouble(s.safety.margin_sigma_multiple)
      << "\ndecay = " << TomlDouble(s.safety.decay) << "\n\n";
  out << "[cost]\nQ = " << TomlWeight(s.cost.Q)
      << "\nq = " << TomlDouble(s.cost.q) << "\nR = " << TomlWeight(s.cost.R)
      << "\ngamma = " << TomlDouble(s.cost.gamma) << "\n";
  out << "\n" << FormatRenderSettingsToml(s.render);
  return out.str();
}

GpiProblem MakeScenarioGpiProblem(const Scenario& scenario) {
  std::string error;
  if (!scenario.gpi.IsValid(&error)) throw InputError("gpi." + error);
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  const std::array<double, 3> sigma = scenario.noise == NoiseKind::kOff
                                          ? std::array<double, 3>{}
                                          : scenario.sigma;
  return MakeGpiProblem(scenario.gpi, *reference, scenario.world,
                        scenario.limits, scenario.dt_seconds, sigma);
}

SimulationOptions MakeSimulationOptions(const Scenario& scenario) {
  SimulationOptions options;
  options.dt_seconds = scenario.dt_seconds;
  options.steps = scenario.steps();
  options.start = scenario.start;
  options.limits = scenario.limits;
  options.noise = scenario.noise;
  options.sigma = scenario.sigma;
  options.seed = scenario.seed;
  std::string error;
  if (!scenario.safety.IsValid(&error)) throw InputError("safety." + error);
  if (SafetyFilterOn(scenario) && !scenario.world.polygons.empty()) {
    throw InputError(
        "obstacle: the safety filter keeps clear of circles only, and the "
        "world has " +
        std::to_string(scenario.world.polygons.size()) +
        " polygon obstacle(s); use circles, or set safety.mode = \"off\" "
        "(the p controller's default)");
  }
  if (SafetyFilterOn(scenario)) {
    options.safety_filter.emplace(scenario.safety, scenario.world,
                                  scenario.limits, scenario.dt_seconds,
                                  PositionSigma(scenario));
  }
  return options;
}

bool SafetyFilterOn(const Scenario& scenario) {
  switch (scenario.safety.mode) {
    case SafetyMode::kOn:
      return true;
    case SafetyMode::kOff:
      return false;
    case SafetyMode::kAuto:
      break;
  }
  return scenario.controller == ControllerKind::kCec ||
         scenario.controller == ControllerKind::kGpi;
}

double PositionSigma(const Scenario& scenario) {
  return scenario.noise == NoiseKind::kOff
             ? 0.0
             : std::max(scenario.sigma[0], scenario.sigma[1]);
}

double DrawnMargin(const Scenario& scenario) {
  if (scenario.controller != ControllerKind::kCec) return 0.0;
  return scenario.cec.margin_m +
         scenario.cec.margin_sigma_multiple * PositionSigma(scenario);
}

}  // namespace safetrack
