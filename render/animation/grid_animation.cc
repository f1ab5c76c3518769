#include "render/animation/grid_animation.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "render/animation/frame_pipeline.h"

namespace safetrack {
namespace {

// A thin line between panels, in the grid's colour.
void DrawSeparators(const GridLayout& layout, Color color, ImageRgba* image) {
  const auto put = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= image->width || y >= image->height) return;
    unsigned char* p = &image->pixels[4u * (y * image->width + x)];
    p[0] = color.r, p[1] = color.g, p[2] = color.b, p[3] = 255;
  };
  for (int c = 1; c < layout.columns(); ++c) {
    for (int y = 0; y < image->height; ++y) {
      put(c * layout.panel_width_px() - 1, y);
    }
  }
  for (int r = 1; r < layout.rows(); ++r) {
    for (int x = 0; x < image->width; ++x) {
      put(x, r * layout.panel_height_px() - 1);
    }
  }
}

// Copies `panel` into `image` with its top-left corner at (x0, y0).
void Blit(const ImageRgba& panel, int x0, int y0, ImageRgba* image) {
  for (int y = 0; y < panel.height; ++y) {
    std::copy_n(&panel.pixels[4u * y * panel.width], 4u * panel.width,
                &image->pixels[4u * ((y0 + y) * image->width + x0)]);
  }
}

// A drawer per panel, each keeping its own layers; a frame draws every
// panel at its own run's frame and puts them side by side.
class GridDrawer final : public StepDrawer {
 public:
  GridDrawer(const World& world, const GridLayout& layout) : layout_(layout) {
    const int panels = static_cast<int>(layout.runs().size());
    for (int i = 0; i < panels; ++i) {
      drawers_.push_back(MakeFrameDrawer(world, *layout.runs()[i].record,
                                         layout.panel_style(i)));
    }
    panel_ = ImageRgba(layout.panel_width_px(), layout.panel_height_px());
  }

  void Draw(int frame, ImageRgba* image) override {
    const FrameStyle& style = layout_.panel_style(0);
    *image = ImageRgba(layout_.width_px(), layout_.height_px());
    for (std::size_t i = 0; i < image->pixels.size(); i += 4) {
      image->pixels[i] = style.background.r;
      image->pixels[i + 1] = style.background.g;
      image->pixels[i + 2] = style.background.b;
      image->pixels[i + 3] = 255;
    }
    for (std::size_t i = 0; i < drawers_.size(); ++i) {
      const int panel = static_cast<int>(i);
      drawers_[i]->Draw(layout_.PanelFrame(panel, frame), &panel_);
      Blit(panel_, (panel % layout_.columns()) * layout_.panel_width_px(),
           (panel / layout_.columns()) * layout_.panel_height_px(), image);
    }
    DrawSeparators(layout_, style.wall.WithAlpha(255), image);
  }

 private:
  const GridLayout& layout_;
  std::vector<std::unique_ptr<StepDrawer>> drawers_;
  ImageRgba panel_;
};

}  // namespace

GridLayout::GridLayout(const World& world, std::vector<GridRun> runs,
                       const RenderSettings& settings, double margin_m)
    : runs_(std::move(runs)) {
  const int n = static_cast<int>(runs_.size());
  columns_ = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  rows_ = (n + columns_ - 1) / columns_;
  panel_width_px_ = settings.width_px / columns_;
  panel_height_px_ = settings.height_px / rows_;
  width_px_ = panel_width_px_ * columns_;
  height_px_ = panel_height_px_ * rows_;
  RenderSettings panel_settings = settings;
  panel_settings.width_px = panel_width_px_;
  panel_settings.height_px = panel_height_px_;

  // The shared clock: the overlay's, from the first run and the others.
  FrameStyle clock = MakeFrameStyle(panel_settings, margin_m);
  for (int i = 1; i < n; ++i) {
    clock.compared.push_back({runs_[i].record, runs_[i].label, runs_[i].color});
  }
  FitFrameStyleToData(world, *runs_[0].record, &clock);
  frame_count_ = FrameCount(*runs_[0].record, clock);
  std::vector<double>& times = times_;
  for (int frame = 0; frame < frame_count_; ++frame) {
    times.push_back(FrameTime(*runs_[0].record, clock, frame));
  }

  for (int i = 0; i < n; ++i) {
    const TrajectoryRecord& record = *runs_[i].record;
    FrameStyle style = MakeFrameStyle(panel_settings, margin_m);
    style.title = runs_[i].label;
    UseRunColors(panel_settings, &style);
    style.trail = runs_[i].color;
    if (settings.colors.count("robot") == 0) style.robot = runs_[i].color;
    for (int j = 0; j < n; ++j) {
      if (j != i) style.framed.push_back(runs_[j].record);
    }
    FitFrameStyleToData(world, record, &style);
    // Its own samples while it runs, then the clock's later times, at
    // which it stays where it stopped.
    const double end = record.samples.back().t_seconds;
    std::vector<int> frames;
    for (int frame = 0; frame < frame_count_; ++frame) {
      if (times[frame] <= end) {
        frames.push_back(SampleAtTime(record, times[frame]));
      } else {
        style.later_frame_times.push_back(times[frame]);
        frames.push_back(static_cast<int>(record.samples.size() +
                                          style.later_frame_times.size()) -
                         1);
      }
    }
    styles_.push_back(std::move(style));
    panel_frames_.push_back(std::move(frames));
  }
}

std::vector<Color> GridLayout::KeyColors() const {
  std::vector<Color> colors;
  for (const FrameStyle& style : styles_) {
    for (const Color& color : safetrack::KeyColors(style)) {
      if (std::find(colors.begin(), colors.end(), color) == colors.end()) {
        colors.push_back(color);
      }
    }
  }
  return colors;
}

ImageRgba RenderGridFrame(const World& world, const GridLayout& layout,
                          int frame) {
  GridDrawer drawer(world, layout);
  ImageRgba image;
  drawer.Draw(frame, &image);
  return image;
}

void RenderGridAnimation(const World& world, const GridLayout& layout,
                         const AnimationOptions& options, FrameSink* sink) {
  const std::vector<int> frames =
      AnimationSteps(layout.frame_count(), options.stride);
  FrameStyle size = layout.panel_style(0);
  size.width_px = layout.width_px();
  size.height_px = layout.height_px();
  FrameSetup setup =
      MakeFrameSetup(size, options, static_cast<int>(frames.size()));
  setup.key_colors = layout.KeyColors();
  setup.frame_ends_cs =
      FrameEndsCs(layout.frame_times(), frames, options.stride, options.fps);
  DrawIntoSink(
      frames, setup,
      [&]() -> std::unique_ptr<StepDrawer> {
        return std::make_unique<GridDrawer>(world, layout);
      },
      PipelineOptionsOf(options), sink);
}

}  // namespace safetrack
