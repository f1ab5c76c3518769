// `safetrack surface`: a value-function (or any 2-D array) surface figure.
#include <filesystem>
#include <iostream>

#include "render/animation/view3d.h"
#include "render/canvas/surface_grid.h"
#include "render/codec/png_io.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/control/gpi/gpi_policy_file.h"

namespace safetrack {

namespace {

// The value function V(layer, x, y, heading) of a GPI policy file as a
// surface over the position errors at one layer and heading node; heading
// < 0 takes the node at zero heading error.
SurfaceGrid PolicyValueSurface(const std::string& path, int layer,
                               int heading) {
  const GpiPolicyContents contents = ReadGpiPolicyContents(path);
  const std::uint32_t layers = contents.layers;
  const std::uint32_t headings = contents.counts[2];
  if (layer < 0 || static_cast<std::uint32_t>(layer) >= layers) {
    throw InputError(path + ": --layer: expected 0 to " +
                     std::to_string(layers - 1) + ", found " +
                     std::to_string(layer));
  }
  if (heading < 0) heading = static_cast<int>(headings / 2);  // error 0
  if (static_cast<std::uint32_t>(heading) >= headings) {
    throw InputError(path + ": --heading: expected 0 to " +
                     std::to_string(headings - 1) + ", found " +
                     std::to_string(heading));
  }
  return SliceGpiTable(
      contents.x_axis.nodes(), contents.y_axis.nodes(),
      static_cast<int>(headings), layer, heading,
      [&](std::uint64_t state) { return contents.solution.value[state]; });
}

}  // namespace

int RunSurfaceCommand(const SurfaceFlags& flags) {
  const View3d* view3d = InstalledView3d();
  if (view3d == nullptr) throw InputError(kNoView3dMessage);
  SurfaceRequest request;
  request.log_scale = flags.log_scale;
  request.gl = *ValueOf(kGlBackendNames, flags.gl);
  request.msaa = flags.msaa;
  request.azimuth_degrees = flags.azimuth;
  request.elevation_degrees = flags.elevation;
  ParseImageSizeOrThrow(flags.size, "--size", &request.width_px,
                        &request.height_px);
  const std::string out = flags.out.empty() ? std::filesystem::path(flags.input)
                                                  .replace_extension(".png")
                                                  .string()
                                            : flags.out;
  const std::string& input = flags.input;
  const bool policy =
      input.size() > 7 && input.compare(input.size() - 7, 7, ".policy") == 0;
  const SurfaceGrid grid =
      policy ? PolicyValueSurface(input, flags.layer, flags.heading)
             : ParseSurfaceCsv(ReadFile(input, kMaxSurfaceCsvBytes), input);
  WriteFileAtomically(out, EncodePng(view3d->RenderSurface(grid, request)));
  if (!flags.quiet) std::cout << "safetrack surface: " << out << "\n";
  return 0;
}

}  // namespace safetrack
