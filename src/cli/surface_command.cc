// `safetrack surface`: a value-function (or any 2-D array) surface figure.
#include <filesystem>
#include <iostream>

#include "render/gl/surface_output.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"

namespace safetrack {

CLI::App* AddSurfaceCommand(CLI::App* app, SurfaceFlags* flags) {
  CLI::App* surface = app->add_subcommand(
      "surface",
      "Draw a GPI value function (a .policy file from `safetrack gpi`) or "
      "any 2-D array (a CSV, one row a line) as a shaded 3D height surface "
      "(PNG, OpenGL)");
  surface->add_option("input", flags->input, "FILE.policy or FILE.csv")
      ->required();
  surface->add_option("--out", flags->out,
                      "PNG to write (default: the input with .png)");
  surface
      ->add_option("--layer", flags->layer,
                   "Policy files: the layer (reference phase)")
      ->check(CLI::NonNegativeNumber);
  surface
      ->add_option("--heading", flags->heading,
                   "Policy files: the heading-error node (default: the "
                   "one at zero)")
      ->check(CLI::NonNegativeNumber);
  surface->add_flag("--log", flags->log_scale,
                    "Height by log(1 + value - minimum)");
  surface->add_option("--size", flags->size, "Image size WxH (800x600)");
  surface->add_option("--gl", flags->gl, "OpenGL context: osmesa or egl")
      ->check(CLI::IsMember(NamesOf(kGlBackendNames)));
  surface->add_option("--msaa", flags->msaa, "Samples per pixel (4)")
      ->check(CLI::Range(1, 16));
  surface->add_option("--azimuth", flags->azimuth,
                      "Camera azimuth in degrees (-60)");
  surface
      ->add_option("--elevation", flags->elevation,
                   "Camera elevation in degrees (35)")
      ->check(CLI::Range(-89.0, 89.0));
  surface->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return surface;
}

int RunSurfaceCommand(const SurfaceFlags& flags) {
  SurfaceRequest request;
  request.input = flags.input;
  request.layer = flags.layer;
  request.heading = flags.heading;
  request.log_scale = flags.log_scale;
  request.gl = *ValueOf(kGlBackendNames, flags.gl);
  request.msaa = flags.msaa;
  request.azimuth_degrees = flags.azimuth;
  request.elevation_degrees = flags.elevation;
  if (!ParseImageSize(flags.size, &request.width_px, &request.height_px)) {
    throw InputError("--size: expected WxH with sides from 1 to " +
                     std::to_string(kMaxImageSide) + ", found '" + flags.size +
                     "'");
  }
  const std::string out = flags.out.empty() ? std::filesystem::path(flags.input)
                                                  .replace_extension(".png")
                                                  .string()
                                            : flags.out;
  WriteSurfaceFigure(request, out);
  if (!flags.quiet) std::cout << "safetrack surface: " << out << "\n";
  return 0;
}

}  // namespace safetrack
