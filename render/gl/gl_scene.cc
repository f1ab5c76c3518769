#include "render/gl/gl_scene.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/canvas/arena_grid.h"

namespace safetrack {
namespace {

// Heights of the flat items above the ground, apart enough for the depth
// buffer at any camera distance the cameras use.
constexpr double kGridZ = 0.002;
constexpr double kMarginZ = 0.004;
constexpr double kReferenceZ = 0.008;
constexpr double kTrailZ = 0.011;
constexpr double kPlanZ = 0.014;
constexpr double kPoseZ = 0.017;
constexpr double kCollisionZ = 0.02;
constexpr double kWallThicknessM = 0.05;
constexpr int kCircleSegments = 64;

// The line width of the 2D view at 800 px over a 6 m arena, in metres.
double LineWidthM(const FrameStyle& style) {
  return 0.012 * style.line_width_px / 2.0;
}

void AddGround(const World& world, const FrameStyle& style, Mesh* mesh) {
  const Interval& xs = world.x_limits;
  const Interval& ys = world.y_limits;
  mesh->AddQuad({xs.lower, ys.lower, 0.0}, {xs.upper, ys.lower, 0.0},
                {xs.upper, ys.upper, 0.0}, {xs.lower, ys.upper, 0.0}, kUp,
                style.background);
  if (style.show_grid) {
    // Grid lines are lit like the ground, so they shade with it.
    const double half = 0.008;
    const double step_m = ArenaGridStep(world);
    for (const double x : GridLines(xs, step_m)) {
      mesh->AddQuad({x - half, ys.lower, kGridZ}, {x + half, ys.lower, kGridZ},
                    {x + half, ys.upper, kGridZ}, {x - half, ys.upper, kGridZ},
                    kUp, style.grid);
    }
    for (const double y : GridLines(ys, step_m)) {
      mesh->AddQuad({xs.lower, y - half, kGridZ}, {xs.upper, y - half, kGridZ},
                    {xs.upper, y + half, kGridZ}, {xs.lower, y + half, kGridZ},
                    kUp, style.grid);
    }
  }
  const double t = kWallThicknessM;
  const double h = kWallHeightM;
  AddBox({xs.lower - t, ys.lower - t, 0}, {xs.upper + t, ys.lower, h},
         style.wall, mesh);
  AddBox({xs.lower - t, ys.upper, 0}, {xs.upper + t, ys.upper + t, h},
         style.wall, mesh);
  AddBox({xs.lower - t, ys.lower, 0}, {xs.lower, ys.upper, h}, style.wall,
         mesh);
  AddBox({xs.upper, ys.lower, 0}, {xs.upper + t, ys.upper, h}, style.wall,
         mesh);
}

std::vector<Point> Positions(const TrajectoryRecord& record, int last,
                             bool reference) {
  std::vector<Point> points;
  for (int i = 0; i <= last; ++i) {
    const Pose& pose =
        reference ? record.samples[i].reference : record.samples[i].pose;
    if (!IsFinite(pose)) continue;
    points.push_back({pose.x, pose.y});
  }
  return points;
}

// Every other segment of the polyline, as the 2D view's dashes.
void AddDashedRibbon(const std::vector<Point>& points, double width, double z,
                     Color color, Mesh* mesh) {
  for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
    AddRibbon({points[i], points[i + 1]}, width, z, false, color, mesh);
  }
}

Mesh* LayerFor(Color color, MeshLayers* layers) {
  return color.a == 255 ? &layers->opaque : &layers->translucent;
}

}  // namespace

void BuildStaticMeshes(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style, MeshLayers* layers) {
  layers->Clear();
  AddGround(world, style, &layers->opaque);
  for (const CircleObstacle& o : world.obstacles) {
    const Point center{o.center_x, o.center_y};
    if (style.margin_m > 0) {
      AddRing(center, o.radius, o.radius + style.margin_m, kMarginZ,
              kCircleSegments, style.margin, LayerFor(style.margin, layers));
    }
    AddCylinder(center, o.radius, 0.0, kObstacleHeightM, kCircleSegments,
                style.obstacle, LayerFor(style.obstacle, layers));
  }
  for (const PolygonObstacle& polygon : world.polygons) {
    std::vector<Point> points;
    for (const PlanarPoint& v : polygon.vertices) points.push_back({v.x, v.y});
    AddSimplePrism(points, 0.0, kObstacleHeightM, style.obstacle,
                   LayerFor(style.obstacle, layers));
  }
  if (style.show_reference_path && !record.samples.empty()) {
    const int last = static_cast<int>(record.samples.size()) - 1;
    AddRibbon(Positions(record, last, /*reference=*/true),
              1.5 * LineWidthM(style), kReferenceZ, false, style.reference_path,
              LayerFor(style.reference_path, layers));
  }
}

void BuildDynamicMeshes(const World& world, const TrajectoryRecord& record,
                        int step, const FrameStyle& style, MeshLayers* layers) {
  layers->Clear();
  if (record.samples.empty()) return;
  step = std::min<int>(std::max(step, 0), record.samples.size() - 1);
  const TrajectorySample& sample = record.samples[step];
  const double width = LineWidthM(style);
  if (style.show_trail && step > 0) {
    AddRibbon(Positions(record, step, /*reference=*/false), 1.5 * width,
              kTrailZ, false, style.trail, LayerFor(style.trail, layers));
  }
  if (style.show_plan && !sample.plan_poses.empty() && IsFinite(sample.pose)) {
    std::vector<Point> plan{{sample.pose.x, sample.pose.y}};
    for (const Pose& pose : sample.plan_poses) {
      if (IsFinite(pose)) plan.push_back({pose.x, pose.y});
    }
    AddDashedRibbon(plan, 1.5 * width, kPlanZ, style.plan,
                    LayerFor(style.plan, layers));
  }
  if (IsFinite(sample.reference)) {
    AddFlatPolygon(PoseTriangle(sample.reference.x, sample.reference.y,
                                sample.reference.theta_radians,
                                style.robot_length_m, style.robot_width_m),
                   kPoseZ, style.reference_pose,
                   LayerFor(style.reference_pose, layers));
  }
  if (IsFinite(sample.pose)) {
    AddPrism(
        PoseTriangle(sample.pose.x, sample.pose.y, sample.pose.theta_radians,
                     style.robot_length_m, style.robot_width_m),
        0.0, kRobotHeightM, style.robot, LayerFor(style.robot, layers));
    if (world.InCollision(sample.pose.x, sample.pose.y)) {
      AddRing({sample.pose.x, sample.pose.y}, 0.9 * style.robot_length_m,
              0.9 * style.robot_length_m + 2 * width, kCollisionZ,
              kCircleSegments, style.collision,
              LayerFor(style.collision, layers));
    }
  }
}

}  // namespace safetrack
