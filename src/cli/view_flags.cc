// The 3D view's flags (--view, --camera, ...) of `run` and `render`.
#include <array>

#include "src/base/input_error.h"
#include "src/cli/commands.h"

namespace safetrack {

void ViewFlags::AddTo(CLI::App* command) {
  command
      ->add_option("--view", view,
                   "top (Cairo, the default) or 3d (OpenGL) (render.view)")
      ->check(CLI::IsMember(NamesOf(kRenderViewNames)));
  command
      ->add_option("--camera", camera,
                   "3d camera: orbit, chase or fixed (render.camera)")
      ->check(CLI::IsMember(NamesOf(kCameraModeNames)));
  command
      ->add_option("--fov", fov,
                   "3d vertical field of view in degrees (render.fov)")
      ->check(FiniteNumber())
      ->check(CLI::Range(1.0, 169.0));
  command
      ->add_option("--eye", eye,
                   "3d fixed camera position X Y Z in metres "
                   "(render.camera_eye)")
      ->expected(3)
      ->check(FiniteNumber());
  command
      ->add_option("--target", target,
                   "3d fixed camera target X Y Z (render.camera_target)")
      ->expected(3)
      ->check(FiniteNumber());
  command
      ->add_option("--gl", gl,
                   "3d OpenGL context: osmesa or egl (default: whichever "
                   "works) (render.gl)")
      ->check(CLI::IsMember(NamesOf(kGlBackendNames)));
  command
      ->add_option("--msaa", msaa,
                   "3d samples per pixel, 1 for none (render.msaa)")
      ->check(CLI::Range(1, 16));
  command->add_option("--background", background,
                      "Background colour #rrggbb "
                      "(render.colors.background)");
}

void ViewFlags::ApplyTo(RenderSettings* settings) const {
  // The values were checked against the tables when parsed.
  if (!view.empty()) settings->view = *ValueOf(kRenderViewNames, view);
  if (!camera.empty()) settings->camera = *ValueOf(kCameraModeNames, camera);
  if (fov > 0) settings->fov_degrees = fov;
  if (!eye.empty()) settings->camera_eye = {eye[0], eye[1], eye[2]};
  if (!target.empty())
    settings->camera_target = {target[0], target[1], target[2]};
  if (!gl.empty()) settings->gl = *ValueOf(kGlBackendNames, gl);
  if (msaa > 0) settings->msaa = msaa;
  if (!background.empty()) {
    std::uint32_t rgba = 0;
    if (!ParseHexColor(background, &rgba)) {
      throw InputError("--background: expected #rrggbb or #rrggbbaa, found '" +
                       background + "'");
    }
    settings->colors["background"] = rgba;
  }
}

}  // namespace safetrack
