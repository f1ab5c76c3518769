// libFuzzer target for the surface CSV reader of `safetrack surface`:
// ParseSurfaceCsv, and the thinning a large surface is drawn with. Bad
// input may only throw InputError; any other exception, crash, leak,
// undefined behaviour or hang is a finding. What is accepted is a whole
// grid of finite values, and its thinned grid keeps the corners.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "render/canvas/surface_grid.h"
#include "src/base/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  safetrack::SurfaceGrid grid;
  try {
    grid = safetrack::ParseSurfaceCsv(text, "fuzz.csv");
  } catch (const safetrack::InputError&) {
    return 0;
  }
  if (grid.x.size() < 2 || grid.y.size() < 2 ||
      grid.values.size() != grid.x.size() * grid.y.size()) {
    std::abort();
  }
  for (double value : grid.values) {
    if (!std::isfinite(value)) std::abort();
  }
  const safetrack::SurfaceGrid thin = safetrack::ThinSurfaceGrid(grid, 3);
  if (thin.x.size() > 3 || thin.y.size() > 3 ||
      thin.values.size() != thin.x.size() * thin.y.size() ||
      thin.At(0, 0) != grid.At(0, 0) ||
      thin.At(thin.x.size() - 1, thin.y.size() - 1) !=
          grid.At(grid.x.size() - 1, grid.y.size() - 1)) {
    std::abort();
  }
  return 0;
}
