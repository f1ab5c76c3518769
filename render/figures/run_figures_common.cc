// The helpers the run figures and their captions share.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/figures/run_figures_internal.h"
#include "render/plot/plot.h"
#include "src/base/number_format.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"

namespace safetrack {
namespace run_figures_internal {

Color RunColor(std::size_t run) {
  return kSeriesColors[run % kSeriesColors.size()];
}

std::string FormatNumber(double value) { return FormatSignificant(value, 3); }

std::string FormatMicroseconds(double us) {
  char text[32];
  std::snprintf(text, sizeof text,
                us >= 10.0 ? "%.0f µs" : (us >= 1.0 ? "%.1f µs" : "%.2f µs"),
                us);
  return text;
}

std::string JoinedLabels(const std::vector<RunFigureInput>& runs) {
  std::string joined;
  for (const RunFigureInput& run : runs) {
    joined += (joined.empty() ? "" : ", ") + run.label;
  }
  return joined;
}

std::vector<DrawnMarginGroup> DrawnMargins(
    const std::vector<RunFigureInput>& runs) {
  std::vector<DrawnMarginGroup> groups;
  for (const RunFigureInput& run : runs) {
    if (!run.content.controller) continue;  // no controller of ours kept one
    const double margin_m = DrawnMargin(*run.scenario);
    if (!(margin_m > 0)) continue;
    auto group = std::find_if(groups.begin(), groups.end(),
                              [&](auto& g) { return g.margin_m == margin_m; });
    if (group == groups.end()) {
      groups.push_back({margin_m, {}});
      group = groups.end() - 1;
    }
    group->runs.push_back(run);
  }
  return groups;
}

std::vector<double> MeasuredSolveUs(const TrajectoryRecord& record) {
  std::vector<double> us;
  for (const TrajectorySample& sample : record.samples) {
    if (!std::isnan(sample.solve_us)) us.push_back(sample.solve_us);
  }
  std::sort(us.begin(), us.end());
  return us;
}

// A run has a few hundred steps, so a percentile above the 99th is just the
// slowest few, and bins up to it would squeeze the bulk into a couple.
std::vector<double> SolveTimeEdges(const std::vector<RunFigureInput>& runs) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const RunFigureInput& run : runs) {
    const std::vector<double> us = MeasuredSolveUs(*run.record);
    if (us.empty()) continue;
    lo = std::min(lo, us.front());
    const double p99 = Percentile(us, 99);
    hi = std::max(hi, std::min(us.back(), 2 * p99 - Percentile(us, 50)));
  }
  if (!(hi > lo)) hi = lo + 1.0;
  const double step = NiceTicks(lo, hi, 20).step;
  const double first = std::floor(lo / step) * step;
  const int bins =
      std::max(1, static_cast<int>(std::ceil((hi - first) / step)));
  std::vector<double> edges;
  for (int i = 0; i <= bins; ++i) edges.push_back(first + i * step);
  return edges;
}

double SolveTimeScaleTop(const std::vector<double>& edges) {
  return 1.2 * edges.back();
}

}  // namespace run_figures_internal
}  // namespace safetrack
