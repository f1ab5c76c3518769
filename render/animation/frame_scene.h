// Scene builders for the top-down animation frame: arena walls and a metre
// grid, obstacles (with the controller's safety margin as a faint ring), the
// reference path, the current reference pose (blue triangle) and the robot
// (red triangle, base 0.25 m centred on the position, tip 0.5 m ahead, as in
// the course starter's animation), the trail so far, the predicted plan
// (dashed) and a heads-up text. A collision is shown by a red ring round
// the robot, a red frame border and a red COLLISION label; a step whose
// control the safety filter changed by an amber ring round the robot and an
// amber SAFETY FILTER label.
//
// The frame splits into a static layer, the same on every step and drawn
// once, and a dynamic layer drawn over it per step.
#ifndef SAFETRACK_RENDER_ANIMATION_FRAME_SCENE_H_
#define SAFETRACK_RENDER_ANIMATION_FRAME_SCENE_H_

#include "render/canvas/image.h"
#include "render/canvas/scene.h"
#include "render/plot/plot.h"
#include "src/model/world.h"
#include "src/scenario/render_settings.h"
#include "src/sim/trajectory.h"

namespace safetrack {

// A run drawn in the frames of the main one, to compare: its trail and
// robot in `color`, each frame at its last sample no later in time than the
// main run's, named in a legend row under the heads-up text; its reference,
// when it is not the main run's, dashed in its colour.
struct ComparedRun {
  const TrajectoryRecord* record = nullptr;  // not owned
  std::string label;
  Color color;
  // What its heads-up row can show (FitFrameStyleToData).
  bool has_controls = true;
  bool has_reference = true;
};
inline constexpr int kMaxComparedRuns = 6;
// A compared run's robot once that run has ended (its trail keeps its
// colour).
inline constexpr Color kEndedRunColor{170, 170, 170, 255};
// The colours compared runs get, in order: the figures' colour-blind-safe
// cycle after its first colour, which the main run takes (UseRunColors).
inline constexpr Color kComparedRunColors[kMaxComparedRuns] = {
    kSeriesColors[1], kSeriesColors[2], kSeriesColors[3],
    kSeriesColors[4], kSeriesColors[5], kSeriesColors[6]};

struct FrameStyle {
  int width_px = 800;
  int height_px = 800;
  Color background{255, 255, 255, 255};
  Color grid{229, 229, 229, 255};
  Color wall{40, 40, 40, 255};
  Color tick_text{90, 90, 90, 255};
  Color obstacle{127, 127, 127, 255};
  Color margin{127, 127, 127, 60};
  Color reference_path{31, 119, 180, 110};
  Color reference_pose{31, 119, 180, 255};
  Color robot{214, 39, 40, 255};
  Color trail{255, 127, 14, 255};
  Color plan{44, 160, 44, 255};
  Color hud_text{30, 30, 30, 255};
  Color collision{230, 0, 0, 255};
  Color safety{230, 145, 0, 255};
  bool show_grid = true;
  bool show_reference_path = true;
  bool show_trail = true;
  bool show_plan = true;
  bool show_hud = true;
  double margin_m = 0.0;  // drawn as a ring round each obstacle when > 0
  double robot_length_m = 0.5;
  double robot_width_m = 0.25;
  // render.robot_length was given: FitFrameStyleToData keeps it.
  bool robot_length_set = false;
  // The robot is never drawn shorter than this on screen, however large
  // the view (FitFrameStyleToData).
  double robot_min_length_px = 8.0;
  // Heads-up fields that only some data can fill: the controls, the
  // position error (a reference) and the clearance (a world with walls or
  // obstacles); FitFrameStyleToData leaves out what the data lacks.
  bool hud_controls = true;
  bool hud_position_error = true;
  bool hud_clearance = true;
  double line_width_px = 2.0;
  double font_size_px = 14.0;
  // Runs to compare with the main one (none: the frame of one run) and the
  // main run's name in their legend.
  std::vector<ComparedRun> compared;
  std::string label;
  // The frames after the main run's last sample: the later sample times of
  // the compared run that ends last, when it ends after the main one, so
  // that every run is seen to its end (FitFrameStyleToData).
  std::vector<double> later_frame_times;
  // Records the view must hold besides the run's own, not drawn: the panels
  // of a grid share their axes.
  std::vector<const TrajectoryRecord*> framed;
  // A name above the heads-up text (a grid panel's run), empty for none.
  std::string title;
  // Runs compared have a heads-up row each: its font size (the rows fit
  // the image's width) and the width of the names' column in that font.
  double run_row_font_px = 14.0;
  double run_row_label_px = 0.0;
  bool run_row_controls = true;  // false: too narrow for the v, ω columns
};

// An animation's frames: one per sample of the main run, then one per
// later_frame_times entry. Frame k shows the main run at sample
// MainSampleOfFrame (its last once it has ended) and every run at time
// FrameTime.
int FrameCount(const TrajectoryRecord& record, const FrameStyle& style);
int MainSampleOfFrame(const TrajectoryRecord& record, int frame);
double FrameTime(const TrajectoryRecord& record, const FrameStyle& style,
                 int frame);

// The style a scenario's [render] section asks for; sizes scale with the
// image so small frames stay legible.
FrameStyle MakeFrameStyle(const RenderSettings& settings, double margin_m);

// With runs compared, each run takes the colour its figures give it
// (kSeriesColors): the main run the first, for its trail and robot, and the
// reference the figures' neutral grey, so that no run reads as another;
// colours the settings name keep their values.
void UseRunColors(const RenderSettings& settings, FrameStyle* style);

// What the data of a run asks of its style: the heads-up fields it can
// fill (and each compared run's), the frames past the main run's end that
// a longer compared run needs, the heads-up rows' font; in no world, a robot of
// at most an eighth of the data's extent (unless render.robot_length set it);
// and the robot grown to robot_min_length_px where the view is so large that it
// would be a speck.
void FitFrameStyleToData(const World& world, const TrajectoryRecord& record,
                         FrameStyle* style);

// The view every frame of a run uses: the arena (grown to hold the whole
// trajectory if the robot leaves it) with room for tick labels, and above it
// a strip of the image kept free for the heads-up text. In no world
// (World::None), the data's own extent with a margin, on axes of nice
// ticks whose labels fit in the image.
Viewport FrameViewport(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style);

// The triangle of a pose: tip, then the two base corners.
std::vector<Point> PoseTriangle(double x, double y, double theta_radians,
                                double length_m, double width_m);

Scene BuildStaticScene(const World& world, const TrajectoryRecord& record,
                       const FrameStyle& style);
// The items of frame `frame` (0 ... FrameCount - 1; the main run's step
// while it lasts) only, with no background: the trails to that frame
// (BuildTrailScene from the start), then what moves (BuildMovingScene).
Scene BuildDynamicScene(const World& world, const TrajectoryRecord& record,
                        int frame, const FrameStyle& style);

// How far the trails of a frame reach: the last sample of the main run's
// trail and of each compared run's (at the frame's time).
struct TrailReach {
  int main = 0;
  std::vector<int> compared;  // empty: none drawn yet
  // Whether this reach holds every segment `earlier` holds.
  bool Covers(const TrailReach& earlier) const;
};
TrailReach TrailReachAt(const TrajectoryRecord& record, int frame,
                        const FrameStyle& style);

// The trail segments from reach `from` to reach `to` (compared runs' first,
// then the main run's), one stroke a segment. A trail drawn so, segment by
// segment in order, is the same pixels whether drawn at once or extended
// frame by frame onto the frame before: so an animation draws each segment
// once (its cost linear in its length, not quadratic) and its frames do not
// depend on how frames are shared among threads. `view` is the run's
// FrameViewport, computed once for all frames.
Scene BuildTrailScene(const Viewport& view, const TrajectoryRecord& record,
                      const TrailReach& from, const TrailReach& to,
                      const FrameStyle& style);
// What moves in frame `frame`: compared robots, the plan, the reference
// pose, the robot (greyed once its run has ended) and its rings, the
// collision border and the heads-up text (a row per run when compared).
Scene BuildMovingScene(const Viewport& view, const World& world,
                       const TrajectoryRecord& record, int frame,
                       const FrameStyle& style);
// The sample of `record` shown at time t: the last no later than t (the
// first when all are later).
int SampleAtTime(const TrajectoryRecord& record, double t_seconds);
// The height of the strip at the top of the image the heads-up text takes
// (with runs compared: the time, then a row per run).
double HudHeightPx(const FrameStyle& style);
// The heads-up text of step `step` alone, labels and values over a light
// translucent backing, in a scene HudHeightPx tall with a transparent
// background: for views that draw everything else another way (3D).
Scene BuildHudScene(const World& world, const TrajectoryRecord& record,
                    int step, const FrameStyle& style);

// Both layers in one scene.
Scene BuildFrameScene(const World& world, const TrajectoryRecord& record,
                      int frame, const FrameStyle& style);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_ANIMATION_FRAME_SCENE_H_
