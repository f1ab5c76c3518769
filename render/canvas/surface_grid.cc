#include "render/canvas/surface_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "src/base/input_error.h"
#include "src/base/interrupt.h"

namespace safetrack {

SurfaceGrid ParseSurfaceCsv(const std::string& text,
                            const std::string& source) {
  SurfaceGrid grid;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  std::size_t columns = 0;
  int rows = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    // A 500 MB file takes some seconds to read: Ctrl-C acts between rows.
    ThrowIfInterrupted();
    for (char& c : line) {
      if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    }
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream cells(line);
    std::string cell;
    std::size_t count = 0;
    while (cells >> cell) {
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != 0 || !std::isfinite(value)) {
        throw InputError(source + ":" + std::to_string(line_number) +
                         ": expected a finite number, found '" + cell + "'");
      }
      if (grid.values.size() == kMaxSurfaceValues) {
        throw InputError(source + ":" + std::to_string(line_number) +
                         ": more than " + std::to_string(kMaxSurfaceValues) +
                         " values (4096 x 4096), the most a surface may have");
      }
      grid.values.push_back(value);
      ++count;
    }
    if (rows > 0 && count != columns) {
      throw InputError(source + ":" + std::to_string(line_number) +
                       ": expected " + std::to_string(columns) +
                       " values as on the first row, found " +
                       std::to_string(count));
    }
    columns = count;
    ++rows;
  }
  if (rows < 2 || columns < 2) {
    throw InputError(source + ": a surface needs at least 2 rows of 2 values");
  }
  for (std::size_t c = 0; c < columns; ++c) grid.x.push_back(c);
  for (int r = 0; r < rows; ++r) grid.y.push_back(r);
  return grid;
}

namespace {

// Indices 0, k, 2k, ... and n - 1: at most max_side of them.
std::vector<std::size_t> ThinnedIndices(std::size_t n, int max_side) {
  std::vector<std::size_t> kept;
  const std::size_t limit = static_cast<std::size_t>(std::max(max_side, 2));
  if (n <= limit) {
    for (std::size_t i = 0; i < n; ++i) kept.push_back(i);
    return kept;
  }
  // Kept: floor((n - 2) / k) + 2 nodes, at most limit for this k and not
  // for k - 1.
  const std::size_t k = (n - 2) / (limit - 1) + 1;
  for (std::size_t i = 0; i + 1 < n; i += k) kept.push_back(i);
  kept.push_back(n - 1);
  return kept;
}

}  // namespace

SurfaceGrid ThinSurfaceGrid(const SurfaceGrid& grid, int max_side) {
  const std::vector<std::size_t> columns =
      ThinnedIndices(grid.x.size(), max_side);
  const std::vector<std::size_t> rows = ThinnedIndices(grid.y.size(), max_side);
  if (columns.size() == grid.x.size() && rows.size() == grid.y.size()) {
    return grid;
  }
  SurfaceGrid thin;
  for (std::size_t c : columns) thin.x.push_back(grid.x[c]);
  for (std::size_t r : rows) thin.y.push_back(grid.y[r]);
  thin.values.reserve(columns.size() * rows.size());
  for (std::size_t r : rows) {
    for (std::size_t c : columns) {
      thin.values.push_back(grid.values[r * grid.x.size() + c]);
    }
  }
  return thin;
}

SurfaceGrid SliceGpiTable(std::vector<double> x_nodes,
                          std::vector<double> y_nodes, int heading_points,
                          int layer, int heading,
                          const std::function<double(std::uint64_t)>& at) {
  SurfaceGrid grid;
  grid.x = std::move(x_nodes);
  grid.y = std::move(y_nodes);
  const std::uint64_t nx = grid.x.size();
  const std::uint64_t ny = grid.y.size();
  grid.values.resize(nx * ny);
  for (std::uint64_t i = 0; i < nx; ++i) {
    for (std::uint64_t j = 0; j < ny; ++j) {
      const std::uint64_t state =
          ((static_cast<std::uint64_t>(layer) * nx + i) * ny + j) *
              heading_points +
          heading;
      grid.values[j * nx + i] = at(state);
    }
  }
  return grid;
}

}  // namespace safetrack
