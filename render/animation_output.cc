// The renderer's side of src/animation_output.h.
#include "animation_output.h"

#include <algorithm>
#include <string_view>

#include "animation.h"
#include "frame_scene.h"
#include "frame_sink.h"
#include "input_error.h"
#include "png_io.h"

namespace safetrack {
namespace {

Color FromRgba(std::uint32_t rgba) {
  return {static_cast<std::uint8_t>(rgba >> 24),
          static_cast<std::uint8_t>(rgba >> 16),
          static_cast<std::uint8_t>(rgba >> 8),
          static_cast<std::uint8_t>(rgba)};
}

Color* StyleColor(FrameStyle* style, std::string_view name) {
  if (name == "background") return &style->background;
  if (name == "grid") return &style->grid;
  if (name == "wall") return &style->wall;
  if (name == "tick_text") return &style->tick_text;
  if (name == "obstacle") return &style->obstacle;
  if (name == "margin") return &style->margin;
  if (name == "reference_path") return &style->reference_path;
  if (name == "reference_pose") return &style->reference_pose;
  if (name == "robot") return &style->robot;
  if (name == "trail") return &style->trail;
  if (name == "plan") return &style->plan;
  if (name == "hud_text") return &style->hud_text;
  if (name == "collision") return &style->collision;
  return nullptr;
}

FrameStyle MakeStyle(const AnimationRequest& request) {
  const RenderSettings& settings = request.settings;
  FrameStyle style;
  style.width_px = settings.width_px;
  style.height_px = settings.height_px;
  style.show_grid = settings.show_grid;
  style.show_reference_path = settings.show_reference_path;
  style.show_trail = settings.show_trail;
  style.show_plan = settings.show_plan;
  style.show_hud = settings.show_hud;
  style.margin_m = request.margin_m;
  // Sizes scale with the image so small GIFs stay legible.
  const double scale = std::min(style.width_px, style.height_px) / 800.0;
  style.font_size_px = std::max(9.0, 14.0 * scale);
  style.line_width_px = std::max(1.0, 2.0 * scale);
  for (const auto& [name, rgba] : settings.colors) {
    if (Color* color = StyleColor(&style, name)) *color = FromRgba(rgba);
  }
  return style;
}

void CheckRecord(const AnimationRequest& request) {
  if (request.record == nullptr || request.record->samples.empty()) {
    throw InputError("the trajectory has no rows to draw");
  }
}

}  // namespace

void WriteAnimation(const AnimationRequest& request, const std::string& path) {
  CheckRecord(request);
  AnimationOptions options;
  options.stride = request.settings.stride;
  options.fps = request.settings.fps;
  options.loop_count = request.settings.loop;
  options.threads = request.threads;
  options.progress = request.progress;
  const std::unique_ptr<FrameSink> sink = MakeFrameSink(path);
  RenderAnimation(*request.world, *request.record, MakeStyle(request), options,
                  sink.get());
}

void WriteFrame(const AnimationRequest& request, int step,
                const std::string& png_path) {
  CheckRecord(request);
  const int last = static_cast<int>(request.record->samples.size()) - 1;
  if (step < 0 || step > last) {
    throw InputError("--step: expected a step from 0 to " +
                     std::to_string(last) + ", found " + std::to_string(step));
  }
  WritePng(png_path, RenderFrame(*request.world, *request.record, step,
                                 MakeStyle(request)));
}

}  // namespace safetrack
