// A surface over a grid of nodes (a GPI value-function slice, a cost map,
// any 2-D array), the data of the surface figures: read from a CSV array or
// sliced from a GPI table. Drawing it is the 3D view's (view3d.h); the 2-D
// heatmaps of the report resample it too.
#ifndef SAFETRACK_RENDER_CANVAS_SURFACE_GRID_H_
#define SAFETRACK_RENDER_CANVAS_SURFACE_GRID_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace safetrack {

struct SurfaceGrid {
  std::vector<double> x;       // column coordinates, increasing
  std::vector<double> y;       // row coordinates, increasing
  std::vector<double> values;  // row-major: values[r * x.size() + c]
  double At(int column, int row) const {
    return values[row * x.size() + column];
  }
};

// The most values a surface CSV may hold (4096 x 4096, 128 MiB as doubles),
// and the largest such file read.
inline constexpr std::size_t kMaxSurfaceValues = std::size_t{1} << 24;
inline constexpr std::size_t kMaxSurfaceCsvBytes = std::size_t{512} << 20;
// The most nodes a side of a drawn surface has: more than an image of a few
// thousand pixels shows apart, and a mesh (six vertices a cell) of 60 MB.
inline constexpr int kMaxDrawnSurfaceSide = 512;

// A CSV of numbers, one row of the array per line (commas or whitespace
// between values, lines starting with # skipped); nodes at their indices.
// More than kMaxSurfaceValues values are refused as soon as they are read.
SurfaceGrid ParseSurfaceCsv(const std::string& text, const std::string& source);

// The grid with at most `max_side` nodes a side: every k-th column and row
// (k the smallest that fits) and the last, so the corners stay; the grid
// itself when it fits.
SurfaceGrid ThinSurfaceGrid(const SurfaceGrid& grid, int max_side);

// The slice at one layer and heading node of a per-state GPI table (value or
// policy) over the position-error nodes, states ordered as
// GpiProblem::StateIndex orders them (layer, x, y, heading fastest); `at`
// reads the table's entry of a state index.
SurfaceGrid SliceGpiTable(std::vector<double> x_nodes,
                          std::vector<double> y_nodes, int heading_points,
                          int layer, int heading,
                          const std::function<double(std::uint64_t)>& at);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CANVAS_SURFACE_GRID_H_
