#include "src/scenario/render_settings.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "src/base/input_error.h"
#include "src/base/number_format.h"
#include "src/scenario/toml_section.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string FormatHexColor(std::uint32_t rgba) {
  char text[16];
  if ((rgba & 0xFF) == 0xFF) {
    std::snprintf(text, sizeof text, "#%06x", rgba >> 8);
  } else {
    std::snprintf(text, sizeof text, "#%08x", rgba);
  }
  return text;
}

}  // namespace

bool ParseHexColor(std::string_view text, std::uint32_t* rgba) {
  if ((text.size() != 7 && text.size() != 9) || text[0] != '#') return false;
  std::uint32_t value = 0;
  for (std::size_t i = 1; i < text.size(); ++i) {
    const int digit = HexDigit(text[i]);
    if (digit < 0) return false;
    value = (value << 4) | static_cast<std::uint32_t>(digit);
  }
  *rgba = text.size() == 7 ? (value << 8) | 0xFF : value;
  return true;
}

bool ParseImageSize(std::string_view text, int* width_px, int* height_px) {
  int width = 0, height = 0;
  char separator = 0, extra = 0;
  const std::string copy(text);
  if (std::sscanf(copy.c_str(), "%d%c%d%c", &width, &separator, &height,
                  &extra) != 3 ||
      (separator != 'x' && separator != 'X') || width < kMinImageSide ||
      height < kMinImageSide || width > kMaxImageSide ||
      height > kMaxImageSide) {
    return false;
  }
  *width_px = width;
  *height_px = height;
  return true;
}

void ParseImageSizeOrThrow(std::string_view text, const std::string& key,
                           int* width_px, int* height_px) {
  if (ParseImageSize(text, width_px, height_px)) return;
  throw InputError(key + ": expected WxH with sides from " +
                   std::to_string(kMinImageSide) + " to " +
                   std::to_string(kMaxImageSide) + ", found '" +
                   std::string(text) + "'");
}

int AnimationFrameCount(int sample_count, int stride) {
  if (sample_count <= 0) return 0;
  stride = std::max(stride, 1);
  const int every = (sample_count - 1) / stride + 1;
  return (sample_count - 1) % stride == 0 ? every : every + 1;
}

double AnimationPixels(const RenderSettings& settings, int sample_count) {
  const double samples = settings.view == RenderView::k3d ? settings.msaa : 1;
  return static_cast<double>(settings.width_px) * settings.height_px *
         AnimationFrameCount(sample_count, settings.stride) * samples;
}

void CheckAnimationCost(const RenderSettings& settings, int sample_count,
                        const std::string& what) {
  const double pixels = AnimationPixels(settings, sample_count);
  if (pixels <= settings.max_pixels) return;
  // The rate of `safetrack run` drawing and encoding the default GIF on the
  // two-core machine of docs/performance.md.
  constexpr double kPixelsPerSecond = 250e6;
  std::string drawn =
      std::to_string(AnimationFrameCount(sample_count, settings.stride)) +
      " frames of " + std::to_string(settings.width_px) + " x " +
      std::to_string(settings.height_px) + " px";
  if (settings.view == RenderView::k3d) {
    drawn += " at " + std::to_string(settings.msaa) + " samples a pixel";
  }
  throw InputError(what + ": " + drawn + " are " +
                   FormatSignificant(pixels, 3) + " pixels (about " +
                   FormatDuration(pixels / kPixelsPerSecond) +
                   " to draw), more than render.max_pixels = " +
                   FormatSignificant(settings.max_pixels, 3) +
                   "; draw every n-th step (render.stride), a smaller --size, "
                   "or raise render.max_pixels");
}

namespace {

// [render.colors]: colour overrides by name.
void ApplyRenderColors(const TomlSection& colors, RenderSettings* out) {
  for (const auto& [key, node] : colors.table()) {
    const std::string name(key.str());
    bool known = false;
    for (std::string_view candidate : kRenderColorNames) {
      known |= candidate == name;
    }
    if (!known) {
      std::vector<std::string> names(kRenderColorNames.begin(),
                                     kRenderColorNames.end());
      const std::string closest = ClosestMatch(name, names);
      colors.FailAt(
          key.source(), name,
          "unknown colour" +
              (closest.empty()
                   ? std::string()
                   : " (did you mean '" + colors.FullKey(closest) + "'?)"));
    }
    std::uint32_t rgba = 0;
    const std::string value = colors.String(name);
    if (!ParseHexColor(value, &rgba)) {
      colors.Fail(name, "expected \"#rrggbb\" or \"#rrggbbaa\", found \"" +
                            value + "\"");
    }
    out->colors[name] = rgba;
  }
}

}  // namespace

void ApplyRenderSettings(const TomlSection& s, RenderSettings* out) {
  s.AllowOnly({"width",
               "height",
               "fps",
               "stride",
               "loop",
               "show_grid",
               "show_reference_path",
               "show_trail",
               "show_plan",
               "show_hud",
               "colors",
               "view",
               "camera",
               "fov",
               "camera_eye",
               "camera_target",
               "gl",
               "msaa",
               "dither",
               "max_pixels",
               "robot_length"});
  if (s.Has("width")) {
    out->width_px =
        static_cast<int>(s.Integer("width", kMinImageSide, kMaxImageSide));
  }
  if (s.Has("height")) {
    out->height_px =
        static_cast<int>(s.Integer("height", kMinImageSide, kMaxImageSide));
  }
  if (s.Has("fps")) {
    const double fps = s.PositiveNumber("fps");
    if (fps > 100)
      s.Fail("fps", "expected at most 100 (GIF counts in 1/100 s)");
    out->fps = fps;
  }
  if (s.Has("stride")) {
    out->stride = static_cast<int>(s.Integer("stride", 1, 1000000));
  }
  if (s.Has("loop")) out->loop = static_cast<int>(s.Integer("loop", 0, 65536));
  if (s.Has("show_grid")) out->show_grid = s.Bool("show_grid");
  if (s.Has("show_reference_path")) {
    out->show_reference_path = s.Bool("show_reference_path");
  }
  if (s.Has("show_trail")) out->show_trail = s.Bool("show_trail");
  if (s.Has("show_plan")) out->show_plan = s.Bool("show_plan");
  if (s.Has("show_hud")) out->show_hud = s.Bool("show_hud");
  if (s.Has("dither")) out->dither = s.Bool("dither");
  if (s.Has("view")) out->view = s.Choice("view", kRenderViewNames);
  if (s.Has("camera")) out->camera = s.Choice("camera", kCameraModeNames);
  if (s.Has("fov")) {
    const double fov = s.PositiveNumber("fov");
    if (fov >= 170) s.Fail("fov", "expected less than 170 degrees");
    out->fov_degrees = fov;
  }
  for (auto [key, point] : {std::pair{"camera_eye", &out->camera_eye},
                            std::pair{"camera_target", &out->camera_target}}) {
    if (!s.Has(key)) continue;
    const std::vector<double> xyz = s.Numbers(key, 3);
    std::copy(xyz.begin(), xyz.end(), point->begin());
  }
  if (s.Has("gl")) out->gl = s.Choice("gl", kGlBackendNames);
  if (s.Has("msaa")) out->msaa = static_cast<int>(s.Integer("msaa", 1, 16));
  if (s.Has("max_pixels")) out->max_pixels = s.PositiveNumber("max_pixels");
  if (s.Has("robot_length")) {
    out->robot_length_m = s.PositiveNumber("robot_length");
  }
  if (s.Has("colors")) {
    ApplyRenderColors(s.Child(s.Table("colors"), s.FullKey("colors")), out);
  }
}

std::string FormatRenderSettingsToml(const RenderSettings& r) {
  std::ostringstream out;
  auto flag = [](bool value) { return value ? "true" : "false"; };
  // A TOML float: an integral value gets its ".0".
  auto float_text = [](double value) {
    std::string text = FormatDouble(value);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
  };
  out << "[render]\nwidth = " << r.width_px << "\nheight = " << r.height_px
      << "\nfps = " << float_text(r.fps) << "\nstride = " << r.stride
      << "\nloop = " << r.loop << "\nshow_grid = " << flag(r.show_grid)
      << "\nshow_reference_path = " << flag(r.show_reference_path)
      << "\nshow_trail = " << flag(r.show_trail)
      << "\nshow_plan = " << flag(r.show_plan)
      << "\nshow_hud = " << flag(r.show_hud) << "\ndither = " << flag(r.dither)
      << "\n";
  const RenderSettings defaults;
  auto point = [](const std::array<double, 3>& p) {
    return "[" + FormatDouble(p[0]) + ", " + FormatDouble(p[1]) + ", " +
           FormatDouble(p[2]) + "]";
  };
  if (r.view != defaults.view) out << "view = \"" << ToString(r.view) << "\"\n";
  if (r.camera != defaults.camera) {
    out << "camera = \"" << ToString(r.camera) << "\"\n";
  }
  if (r.fov_degrees != defaults.fov_degrees) {
    out << "fov = " << FormatDouble(r.fov_degrees) << "\n";
  }
  if (r.camera_eye != defaults.camera_eye) {
    out << "camera_eye = " << point(r.camera_eye) << "\n";
  }
  if (r.camera_target != defaults.camera_target) {
    out << "camera_target = " << point(r.camera_target) << "\n";
  }
  if (r.gl != defaults.gl) out << "gl = \"" << ToString(r.gl) << "\"\n";
  if (r.msaa != defaults.msaa) out << "msaa = " << r.msaa << "\n";
  if (r.max_pixels != defaults.max_pixels) {
    out << "max_pixels = " << float_text(r.max_pixels) << "\n";
  }
  if (r.robot_length_m != defaults.robot_length_m) {
    out << "robot_length = " << float_text(r.robot_length_m) << "\n";
  }
  if (!r.colors.empty()) {
    out << "\n[render.colors]\n";
    for (const auto& [name, rgba] : r.colors) {
      out << name << " = \"" << FormatHexColor(rgba) << "\"\n";
    }
  }
  return out.str();
}

}  // namespace safetrack
