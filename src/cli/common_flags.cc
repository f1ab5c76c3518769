#include <cmath>
#include <filesystem>
#include <string>

#include "src/base/input_error.h"
#include "src/cli/commands.h"

namespace safetrack {

const CLI::Validator& FiniteNumber() {
  static const CLI::Validator finite(
      [](std::string& text) {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value)) {
          return "expected a finite number, found " + text;
        }
        return std::string();
      },
      "FINITE");
  return finite;
}

void RenderFlags::AddTo(CLI::App* command) {
  command->add_option("--fps", fps, "GIF frames per second (render.fps)")
      ->check(FiniteNumber())
      ->check(CLI::Range(0.01, 100.0));
  command
      ->add_option("--stride", stride, "Draw every n-th step (render.stride)")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--loop", loop,
                   "Times the GIF plays; 0 forever (render.loop)")
      ->check(CLI::Range(0, 65536));
  command->add_option("--size", size,
                      "Image size WxH in pixels, e.g. 600x600 "
                      "(render.width, render.height)");
}

void RenderFlags::ApplyTo(RenderSettings* settings) const {
  if (fps > 0) settings->fps = fps;
  if (stride > 0) settings->stride = stride;
  if (loop >= 0) settings->loop = loop;
  if (!size.empty() &&
      !ParseImageSize(size, &settings->width_px, &settings->height_px)) {
    throw InputError("--size: expected WxH with sides from " +
                     std::to_string(kMinImageSide) + " to " +
                     std::to_string(kMaxImageSide) + ", found '" + size + "'");
  }
}

void ScenarioFlags::AddTo(CLI::App* command) {
  command->add_option("--scenario", path,
                      "Scenario TOML file (default: the embedded pr3 "
                      "scenario)");
  command->add_option("--set", overrides,
                      "Override a scenario key: --set section.key=value "
                      "(repeatable)");
}

Scenario ScenarioFlags::Resolve(const std::string& fallback_path) const {
  std::string file = path;
  if (file.empty() && !fallback_path.empty() &&
      std::filesystem::is_regular_file(fallback_path)) {
    file = fallback_path;
  }
  Scenario scenario = file.empty() ? DefaultScenario() : LoadScenario(file);
  for (const std::string& assignment : overrides) {
    ApplyOverride(assignment, &scenario);
  }
  return scenario;
}

}  // namespace safetrack
