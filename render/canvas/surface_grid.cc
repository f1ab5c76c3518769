#include "render/canvas/surface_grid.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "src/base/input_error.h"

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
