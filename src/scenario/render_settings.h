// How a run is drawn: the [render] section of a scenario. Plain data, read
// by the renderer (render/); the core only validates and stores it.
//
//   [render]
//   width = 800            # px
//   height = 800
//   fps = 15.0             # GIF frames per second
//   stride = 1             # draw every n-th step
//   loop = 0               # plays this many times; 0 forever
//   show_grid = true       # also show_reference_path, show_trail,
//                          # show_plan, show_hud
//   dither = false         # ordered (Bayer) dithering in GIFs
//   view = "top"           # "top" (Cairo, 2D) or "3d" (OpenGL)
//   camera = "orbit"       # 3d: "orbit", "chase" or "fixed"
//   fov = 45.0             # 3d: vertical field of view, degrees
//   camera_eye = [0.0, -6.5, 6.0]    # 3d fixed camera: where it is (m)
//   camera_target = [0.0, 0.0, 0.0]  # and what it looks at
//   gl = "auto"            # 3d: "auto", "osmesa" or "egl"
//   msaa = 4               # 3d: samples per pixel (1: no antialiasing)
//   max_pixels = 4e9       # the most pixels one animation may draw
//   robot_length = 0.5     # m, the robot triangle's length (default: 0.5,
//                          # or in no world at most an eighth of the data's
//                          # extent); never under 8 px on screen
//   [render.colors]
//   robot = "#d62728"      # "#rrggbb" or "#rrggbbaa"; see kRenderColorNames
#ifndef SAFETRACK_SRC_SCENARIO_RENDER_SETTINGS_H_
#define SAFETRACK_SRC_SCENARIO_RENDER_SETTINGS_H_

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "src/base/name_table.h"

namespace safetrack {

inline constexpr std::array<std::string_view, 14> kRenderColorNames = {
    "background", "grid",           "wall",           "tick_text", "obstacle",
    "margin",     "reference_path", "reference_pose", "robot",     "trail",
    "plan",       "hud_text",       "collision",      "safety"};

// Image sides in pixels, for [render] width and height and every --size.
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 8192;

// How a run is drawn: the top view (Cairo) or the 3D view (OpenGL).
enum class RenderView { kTop, k3d };
inline constexpr NameTable<RenderView, 2> kRenderViewNames{{
    {RenderView::kTop, "top"},
    {RenderView::k3d, "3d"},
}};
inline std::string_view ToString(RenderView view) {
  return NameOf(kRenderViewNames, view);
}

// The 3D view's camera: circling the arena, behind the robot, or fixed.
enum class CameraMode { kOrbit, kChase, kFixed };
inline constexpr NameTable<CameraMode, 3> kCameraModeNames{{
    {CameraMode::kOrbit, "orbit"},
    {CameraMode::kChase, "chase"},
    {CameraMode::kFixed, "fixed"},
}};
inline std::string_view ToString(CameraMode mode) {
  return NameOf(kCameraModeNames, mode);
}

// The OpenGL context: OSMesa, EGL, or the first of them that works.
enum class GlBackend { kAuto, kOsMesa, kEgl };
inline constexpr NameTable<GlBackend, 3> kGlBackendNames{{
    {GlBackend::kAuto, "auto"},
    {GlBackend::kOsMesa, "osmesa"},
    {GlBackend::kEgl, "egl"},
}};
inline std::string_view ToString(GlBackend backend) {
  return NameOf(kGlBackendNames, backend);
}

struct RenderSettings {
  int width_px = 800;
  int height_px = 800;
  double fps = 15.0;
  int stride = 1;
  int loop = 0;
  bool show_grid = true;
  bool show_reference_path = true;
  bool show_trail = true;
  bool show_plan = true;
  bool show_hud = true;
  bool dither = false;  // ordered dithering in the GIF palette
  // The 3D view (render/gl/); written to TOML only when not the default.
  RenderView view = RenderView::kTop;
  CameraMode camera = CameraMode::kOrbit;
  double fov_degrees = 45.0;
  std::array<double, 3> camera_eye{0.0, -6.5, 6.0};
  std::array<double, 3> camera_target{0.0, 0.0, 0.0};
  GlBackend gl = GlBackend::kAuto;
  int msaa = 4;
  // The most pixels one animation (GIF or PNG frames) may draw, counted by
  // AnimationPixels and checked before anything is simulated: at the
  // measured 250 million a second on two cores, 4e9 is some 16 s.
  double max_pixels = 4e9;
  double robot_length_m = 0.0;  // 0: chosen from the world (see above)
  // Colour overrides by name, as 0xRRGGBBAA.
  std::map<std::string, std::uint32_t> colors;
};

// The frames of an animation of `sample_count` samples (steps + 1): every
// `stride`-th sample and the last, as render/animation draws them.
int AnimationFrameCount(int sample_count, int stride);
// Pixels an animation draws: width x height x frames, times the samples per
// pixel in the 3D view (each is drawn).
double AnimationPixels(const RenderSettings& settings, int sample_count);
// Throws InputError when the animation of `sample_count` samples would draw
// more than settings.max_pixels, saying what it would cost and how to draw
// less; `what` names the output ("animation.gif").
void CheckAnimationCost(const RenderSettings& settings, int sample_count,
                        const std::string& what);

class TomlSection;
void ApplyRenderSettings(const TomlSection& section, RenderSettings* out);
std::string FormatRenderSettingsToml(const RenderSettings& settings);

// Parses "#rrggbb" or "#rrggbbaa"; returns false if `text` is neither.
bool ParseHexColor(std::string_view text, std::uint32_t* rgba);
// Parses "WxH" (e.g. "600x600") within kMinImageSide ... kMaxImageSide.
bool ParseImageSize(std::string_view text, int* width_px, int* height_px);
// The same, throwing InputError "KEY: expected WxH with sides from 16 to
// 8192, found 'TEXT'" when `text` is not such a size.
void ParseImageSizeOrThrow(std::string_view text, const std::string& key,
                           int* width_px, int* height_px);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SCENARIO_RENDER_SETTINGS_H_
