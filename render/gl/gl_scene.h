// Scene builders for the 3D view of a run, the counterpart of frame_scene.h
// in meshes: the arena as a ground plane with a metre grid and low walls,
// the obstacles as cylinders with the safety margin as a translucent ring,
// the reference path as a translucent ribbon slightly above the ground, and
// per step the current reference pose (a flat triangle), the trail, the
// predicted plan (a dashed ribbon), the robot as a solid wedge oriented by
// theta (the 2D view's triangle, raised) and a red ring on a collision.
// Colours are the FrameStyle's, so both views read the same.
#ifndef SAFETRACK_RENDER_GL_GL_SCENE_H_
#define SAFETRACK_RENDER_GL_GL_SCENE_H_

#include "render/animation/frame_scene.h"
#include "render/gl/gl_renderer.h"
#include "src/model/world.h"
#include "src/sim/trajectory.h"

namespace safetrack {

// Heights in metres.
inline constexpr double kObstacleHeightM = 0.4;
inline constexpr double kWallHeightM = 0.15;
inline constexpr double kRobotHeightM = 0.15;

// What stays the same on every step (walls, grid, obstacles, reference).
void BuildStaticMeshes(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style, MeshLayers* layers);
// What step `step` adds; `layers` is cleared first.
void BuildDynamicMeshes(const World& world, const TrajectoryRecord& record,
                        int step, const FrameStyle& style, MeshLayers* layers);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GL_GL_SCENE_H_
