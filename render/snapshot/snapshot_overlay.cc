#include "render/snapshot/snapshot_overlay.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/figures/world_shapes.h"

namespace safetrack {
namespace {

constexpr Color kGolden = kSeriesColors[0];
constexpr Color kFresh = kSeriesColors[1];

LineSeries Path(const TrajectoryRecord& record, bool reference) {
  LineSeries line;
  for (const TrajectorySample& s : record.samples) {
    const Pose& pose = reference ? s.reference : s.pose;
    // A record without references (a foreign trajectory) holds NaN there.
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y)) continue;
    line.x.push_back(pose.x);
    line.y.push_back(pose.y);
  }
  return line;
}

const TrajectorySample* SampleAtStep(const TrajectoryRecord& record,
                                     long long step) {
  for (const TrajectorySample& s : record.samples) {
    if (s.step == step) return &s;
  }
  return nullptr;
}

void AddWorld(const World& world, Axes* axes) {
  if (world.HasArena()) {
    LineSeries wall = WallOutline(world);
    wall.label = "arena";
    axes->lines.push_back(std::move(wall));
  }
  AddObstacleShapes(world, "obstacle", axes);
}

// Open rings round both poses at the first diverging step.
void AddDivergence(const TrajectoryRecord& golden,
                   const TrajectoryRecord& fresh, long long step, Axes* axes) {
  ScatterSeries rings{
      {},   {},   kWallColor, "first divergence", MarkerShape::kCircle,
      11.0, false};
  for (const TrajectoryRecord* record : {&golden, &fresh}) {
    const TrajectorySample* sample = SampleAtStep(*record, step);
    if (sample == nullptr) continue;
    rings.x.push_back(sample->pose.x);
    rings.y.push_back(sample->pose.y);
  }
  if (!rings.x.empty()) axes->scatters.push_back(std::move(rings));
}

}  // namespace

Figure TrajectoryOverlayFigure(const TrajectoryRecord& golden,
                               const TrajectoryRecord& fresh,
                               const World* world,
                               long long first_diverging_step) {
  Figure figure;
  figure.title = first_diverging_step < 0
                     ? "Trajectory: golden and new (no divergence beyond "
                       "tolerance)"
                     : "Trajectory: golden and new, first divergence at "
                       "step " +
                           std::to_string(first_diverging_step);
  figure.height_pt = 380.0;
  Axes& axes = figure.AddAxes();
  axes.x_label = "x (m)";
  axes.y_label = "y (m)";
  axes.equal_aspect = true;
  axes.legend = LegendPlace::kOutsideRight;
  if (world != nullptr) AddWorld(*world, &axes);
  LineSeries reference = Path(golden, true);
  reference.color = kReferenceColor.WithAlpha(110);
  reference.label = "reference";
  reference.width_pt = 1.0;
  if (!reference.x.empty()) axes.lines.push_back(std::move(reference));
  LineSeries golden_path = Path(golden, false);
  golden_path.color = kGolden;
  golden_path.label = "golden";
  golden_path.width_pt = 1.75;
  axes.lines.push_back(std::move(golden_path));
  LineSeries fresh_path = Path(fresh, false);
  fresh_path.color = kFresh;
  fresh_path.label = "new";
  fresh_path.dash_pt = {5.0, 3.0};
  axes.lines.push_back(std::move(fresh_path));
  if (first_diverging_step >= 0) {
    AddDivergence(golden, fresh, first_diverging_step, &axes);
  }
  return figure;
}

}  // namespace safetrack
