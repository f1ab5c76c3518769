#include "src/scenario/gpi_options_toml.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "src/base/number_format.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

int IntegerIn(const TomlSection& s, std::string_view key, int minimum,
              int maximum) {
  return static_cast<int>(s.Integer(key, minimum, maximum));
}

// [a, b] of whole numbers in [minimum, maximum].
std::array<int, 2> IntegerPair(const TomlSection& s, std::string_view key,
                               int minimum, int maximum) {
  const std::vector<double> values = s.Numbers(key, 2);
  std::array<int, 2> pair{};
  for (int i = 0; i < 2; ++i) {
    if (!(std::floor(values[i]) == values[i] && values[i] >= minimum &&
          values[i] <= maximum)) {
      s.Fail(key, "expected two whole numbers from " + std::to_string(minimum) +
                      " to " + std::to_string(maximum) + ", found " +
                      FormatDouble(values[i]));
    }
    pair[i] = static_cast<int>(values[i]);
  }
  return pair;
}

double NumberIn(const TomlSection& s, std::string_view key, double minimum,
                double maximum) {
  const double value = s.Number(key);
  if (!(value >= minimum && value <= maximum)) {
    s.Fail(key, "expected " + FormatDouble(minimum) + " to " +
                    FormatDouble(maximum) + ", found " + FormatDouble(value));
  }
  return value;
}

std::string Number(double value) {
  std::string text = FormatDouble(value);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string Weight(const Eigen::Matrix2d& w) {
  if (w(0, 1) == 0 && w(1, 0) == 0 && w(0, 0) == w(1, 1)) {
    return Number(w(0, 0));
  }
  return "[[" + Number(w(0, 0)) + ", " + Number(w(0, 1)) + "], [" +
         Number(w(1, 0)) + ", " + Number(w(1, 1)) + "]]";
}

std::string Quoted(const std::string& text) {
  std::ostringstream out;
  out << toml::value<std::string>(text);
  return out.str();
}

}  // namespace

void ApplyGpiToml(const TomlSection& s, const std::string& base_folder,
                  GpiOptions* g) {
  s.AllowOnly({"layers",
               "heading_layers",
               "error_extent",
               "error_points",
               "error_power",
               "heading_points",
               "heading_power",
               "v_points",
               "w_points",
               "gamma",
               "Q",
               "q",
               "R",
               "collision_cost",
               "collision_margin",
               "threshold",
               "evaluation_sweeps",
               "max_iterations",
               "lookup",
               "lookahead_v_points",
               "lookahead_w_points",
               "policy"});
  if (s.Has("layers")) {
    g->layers = s.Choice("layers", {"phase", "heading"}) == "phase"
                    ? GpiLayerKind::kPhase
                    : GpiLayerKind::kHeading;
  }
  if (s.Has("heading_layers")) {
    g->heading_layers = IntegerIn(s, "heading_layers", 1, 3600);
  }
  if (s.Has("error_extent")) {
    const std::vector<double> extent = s.Numbers("error_extent", 2);
    for (double e : extent) {
      if (!(e > 0)) {
        s.Fail("error_extent", "expected two positive half-widths (m), found " +
                                   FormatDouble(e));
      }
    }
    g->error_extent_m = {extent[0], extent[1]};
  }
  if (s.Has("error_points")) {
    g->error_points = IntegerPair(s, "error_points", 1, 2001);
  }
  if (s.Has("error_power")) {
    g->error_power = NumberIn(s, "error_power", 1.0, 10.0);
  }
  if (s.Has("heading_points")) {
    g->heading_points = IntegerIn(s, "heading_points", 1, 2001);
  }
  if (s.Has("heading_power")) {
    g->heading_power = NumberIn(s, "heading_power", 1.0, 10.0);
  }
  if (s.Has("v_points")) g->v_points = IntegerIn(s, "v_points", 1, 255);
  if (s.Has("w_points")) g->w_points = IntegerIn(s, "w_points", 1, 255);
  if (s.Has("gamma")) {
    const double gamma = s.Number("gamma");
    if (!(gamma > 0 && gamma < 1)) {
      s.Fail("gamma",
             "expected a discount in (0, 1) (the horizon is "
             "infinite), found " +
                 FormatDouble(gamma));
    }
    g->gamma = gamma;
  }
  if (s.Has("Q")) g->Q = s.Weight("Q", true);
  if (s.Has("q")) g->q = s.NumberAtLeast("q", 0.0);
  if (s.Has("R")) g->R = s.Weight("R", true);
  if (s.Has("collision_cost")) {
    g->collision_cost = s.NumberAtLeast("collision_cost", 0.0);
  }
  if (s.Has("collision_margin")) {
    g->collision_margin_m = s.NumberAtLeast("collision_margin", 0.0);
  }
  if (s.Has("threshold")) g->threshold = s.PositiveNumber("threshold");
  if (s.Has("evaluation_sweeps")) {
    g->evaluation_sweeps = IntegerIn(s, "evaluation_sweeps", 1, 100000);
  }
  if (s.Has("max_iterations")) {
    g->max_iterations = IntegerIn(s, "max_iterations", 1, 1000000);
  }
  if (s.Has("lookup")) {
    g->lookup = s.Choice("lookup", {"lookahead", "nearest"}) == "nearest"
                    ? GpiLookup::kNearest
                    : GpiLookup::kLookahead;
  }
  if (s.Has("lookahead_v_points")) {
    g->lookahead_v_points = IntegerIn(s, "lookahead_v_points", 1, 1001);
  }
  if (s.Has("lookahead_w_points")) {
    g->lookahead_w_points = IntegerIn(s, "lookahead_w_points", 1, 1001);
  }
  if (s.Has("policy")) {
    std::filesystem::path path(s.String("policy"));
    if (!path.empty() && path.is_relative() && !base_folder.empty()) {
      path = std::filesystem::path(base_folder) / path;
    }
    g->policy_path = path.empty() ? "" : path.lexically_normal().string();
  }
}

std::string FormatGpiToml(const GpiOptions& g) {
  std::ostringstream out;
  out << "[gpi]\nlayers = \"" << ToString(g.layers) << "\""
      << "\nheading_layers = " << g.heading_layers << "\nerror_extent = ["
      << Number(g.error_extent_m[0]) << ", " << Number(g.error_extent_m[1])
      << "]\nerror_points = [" << g.error_points[0] << ", " << g.error_points[1]
      << "]\nerror_power = " << Number(g.error_power)
      << "\nheading_points = " << g.heading_points
      << "\nheading_power = " << Number(g.heading_power)
      << "\nv_points = " << g.v_points << "\nw_points = " << g.w_points
      << "\ngamma = " << Number(g.gamma) << "\nQ = " << Weight(g.Q)
      << "\nq = " << Number(g.q) << "\nR = " << Weight(g.R)
      << "\ncollision_cost = " << Number(g.collision_cost)
      << "\ncollision_margin = " << Number(g.collision_margin_m)
      << "\nthreshold = " << Number(g.threshold)
      << "\nevaluation_sweeps = " << g.evaluation_sweeps
      << "\nmax_iterations = " << g.max_iterations << "\nlookup = \""
      << ToString(g.lookup)
      << "\"\nlookahead_v_points = " << g.lookahead_v_points
      << "\nlookahead_w_points = " << g.lookahead_w_points
      << "\npolicy = " << Quoted(g.policy_path) << "\n";
  return out.str();
}

}  // namespace safetrack
