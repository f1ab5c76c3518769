#include "src/scenario/gpi_options_toml.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "src/base/number_format.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

// [a, b] of whole numbers, clamped to int's ends (IsValid checks ranges).
std::array<int, 2> IntegerPair(const TomlSection& s, std::string_view key) {
  const std::vector<double> values = s.Numbers(key, 2);
  std::array<int, 2> pair{};
  for (int i = 0; i < 2; ++i) {
    if (std::floor(values[i]) != values[i]) {
      s.Fail(key,
             "expected two whole numbers, found " + FormatDouble(values[i]));
    }
    pair[i] = static_cast<int>(
        std::clamp<double>(values[i], std::numeric_limits<int>::min(),
                           std::numeric_limits<int>::max()));
  }
  return pair;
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
  // Types here; ranges once, in GpiOptions::IsValid, below.
  auto integer = [&s](const char* key, int* value) {
    if (s.Has(key)) *value = s.IntegerClamped(key);
  };
  auto number = [&s](const char* key, double* value) {
    if (s.Has(key)) *value = s.Number(key);
  };
  if (s.Has("layers")) {
    g->layers = s.Choice("layers", {"phase", "heading"}) == "phase"
                    ? GpiLayerKind::kPhase
                    : GpiLayerKind::kHeading;
  }
  integer("heading_layers", &g->heading_layers);
  if (s.Has("error_extent")) {
    const std::vector<double> extent = s.Numbers("error_extent", 2);
    g->error_extent_m = {extent[0], extent[1]};
  }
  if (s.Has("error_points")) g->error_points = IntegerPair(s, "error_points");
  number("error_power", &g->error_power);
  integer("heading_points", &g->heading_points);
  number("heading_power", &g->heading_power);
  integer("v_points", &g->v_points);
  integer("w_points", &g->w_points);
  number("gamma", &g->gamma);
  if (s.Has("Q")) g->Q = s.Weight("Q", true);
  number("q", &g->q);
  if (s.Has("R")) g->R = s.Weight("R", true);
  number("collision_cost", &g->collision_cost);
  number("collision_margin", &g->collision_margin_m);
  number("threshold", &g->threshold);
  integer("evaluation_sweeps", &g->evaluation_sweeps);
  integer("max_iterations", &g->max_iterations);
  if (s.Has("lookup")) {
    g->lookup = s.Choice("lookup", {"lookahead", "nearest"}) == "nearest"
                    ? GpiLookup::kNearest
                    : GpiLookup::kLookahead;
  }
  integer("lookahead_v_points", &g->lookahead_v_points);
  integer("lookahead_w_points", &g->lookahead_w_points);
  if (s.Has("policy")) {
    std::filesystem::path path(s.String("policy"));
    if (!path.empty() && path.is_relative() && !base_folder.empty()) {
      path = std::filesystem::path(base_folder) / path;
    }
    g->policy_path = path.empty() ? "" : path.lexically_normal().string();
  }
  std::string error;
  if (!g->IsValid(&error)) s.FailValidation(error);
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
