// Small multiples: several runs side by side, one panel per run, on one
// clock and the same axes (`render --layout grid`). Each panel is the frame
// of its run alone, titled with its name and drawn in its colour; the
// clock is the overlay's (the first run's samples, then a longer run's
// later ones), and a run that has ended stays, greyed, where it stopped.
#ifndef SAFETRACK_RENDER_ANIMATION_GRID_ANIMATION_H_
#define SAFETRACK_RENDER_ANIMATION_GRID_ANIMATION_H_

#include <string>
#include <vector>

#include "render/animation/animation.h"
#include "render/animation/frame_scene.h"
#include "render/canvas/image.h"
#include "src/model/world.h"
#include "src/scenario/render_settings.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct GridRun {
  const TrajectoryRecord* record = nullptr;  // not owned, not empty
  std::string label;
  Color color;  // its trail and title
};

// The panels' arrangement and each panel's frame at each frame of the
// shared clock; built once for an animation.
class GridLayout {
 public:
  // `settings` gives the whole image's size and the style; the panels split
  // it into ceil(sqrt(n)) columns.
  GridLayout(const World& world, std::vector<GridRun> runs,
             const RenderSettings& settings, double margin_m);

  int frame_count() const { return frame_count_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  int panel_width_px() const { return panel_width_px_; }
  int panel_height_px() const { return panel_height_px_; }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  const std::vector<GridRun>& runs() const { return runs_; }
  const FrameStyle& panel_style(int panel) const { return styles_[panel]; }
  // The frame of panel `panel`'s own run shown at frame `frame`.
  int PanelFrame(int panel, int frame) const {
    return panel_frames_[panel][frame];
  }
  // The clock: each frame's time.
  const std::vector<double>& frame_times() const { return times_; }
  // Every colour the panels are drawn with.
  std::vector<Color> KeyColors() const;

 private:
  std::vector<GridRun> runs_;
  std::vector<FrameStyle> styles_;
  std::vector<std::vector<int>> panel_frames_;
  std::vector<double> times_;
  int frame_count_ = 0;
  int columns_ = 1;
  int rows_ = 1;
  int panel_width_px_ = 0;
  int panel_height_px_ = 0;
  int width_px_ = 0;
  int height_px_ = 0;
};

// One frame of the grid; the animation of every frame (stride as the
// overlay's) into `sink`. The layout's records must outlive the calls.
ImageRgba RenderGridFrame(const World& world, const GridLayout& layout,
                          int frame);
void RenderGridAnimation(const World& world, const GridLayout& layout,
                         const AnimationOptions& options, FrameSink* sink);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_ANIMATION_GRID_ANIMATION_H_
