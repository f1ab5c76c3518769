// The inputs of value surfaces: a CSV array and the value function of a GPI
// policy file, read from its documented layout
// (src/control/gpi/gpi_policy_file.h) without the controller.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "render/gl/gl_surface.h"
#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

constexpr char kPolicyMagic[8] = {'S', 'T', 'G', 'P', 'I', 'P', 'O', 'L'};
constexpr std::uint32_t kPolicyVersion = 1;
constexpr std::size_t kPolicyHeaderBytes = 288;

template <typename T>
T ReadLittle(const std::string& bytes, std::size_t offset) {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    bits |= static_cast<std::uint64_t>(
                static_cast<unsigned char>(bytes[offset + i]))
            << (8 * i);
  }
  T value;
  if constexpr (sizeof(T) == 4) {
    const auto narrow = static_cast<std::uint32_t>(bits);
    std::memcpy(&value, &narrow, sizeof value);
  } else {
    std::memcpy(&value, &bits, sizeof value);
  }
  return value;
}

std::uint64_t Fnv1a64(const char* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

// The error axis of src/control/gpi/gpi_grid.h: extent sign(s) |s|^power, s
// uniform.
std::vector<double> ErrorAxis(double extent, int points, double power) {
  std::vector<double> nodes(points, 0.0);
  for (int i = 0; i < points && points > 1; ++i) {
    const double s = -1.0 + 2.0 * i / (points - 1);
    nodes[i] = std::copysign(extent * std::pow(std::abs(s), power), s);
  }
  return nodes;
}

}  // namespace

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
      if (end == cell.c_str() || *end != 0) {
        throw InputError(source + ":" + std::to_string(line_number) +
                         ": expected a number, found '" + cell + "'");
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

SurfaceGrid ReadGpiValueSurface(const std::string& path, int layer,
                                int heading) {
  const std::string bytes = ReadFile(path);
  auto fail = [&](const std::string& what) -> void {
    throw InputError(path + ": " + what);
  };
  if (bytes.size() < kPolicyHeaderBytes ||
      std::memcmp(bytes.data(), kPolicyMagic, sizeof kPolicyMagic) != 0) {
    fail("not a GPI policy file (no STGPIPOL header)");
  }
  if (ReadLittle<std::uint32_t>(bytes, 8) != kPolicyVersion ||
      ReadLittle<std::uint32_t>(bytes, 12) != kPolicyHeaderBytes) {
    fail("a GPI policy file of another format version");
  }
  if (Fnv1a64(bytes.data() + kPolicyHeaderBytes,
              bytes.size() - kPolicyHeaderBytes) !=
      ReadLittle<std::uint64_t>(bytes, 24)) {
    fail("the payload checksum does not match (damaged file)");
  }
  const auto layers = ReadLittle<std::uint32_t>(bytes, 36);
  const auto nx = ReadLittle<std::uint32_t>(bytes, 40);
  const auto ny = ReadLittle<std::uint32_t>(bytes, 44);
  const auto nh = ReadLittle<std::uint32_t>(bytes, 48);
  const std::uint64_t states = std::uint64_t{layers} * nx * ny * nh;
  if (states == 0 || bytes.size() < kPolicyHeaderBytes + 8 * states) {
    fail("the payload is shorter than its grid");
  }
  if (layer < 0 || static_cast<std::uint32_t>(layer) >= layers) {
    fail("--layer: expected 0 to " + std::to_string(layers - 1) + ", found " +
         std::to_string(layer));
  }
  if (heading < 0) heading = static_cast<int>(nh / 2);  // theta error 0
  if (static_cast<std::uint32_t>(heading) >= nh) {
    fail("--heading: expected 0 to " + std::to_string(nh - 1) + ", found " +
         std::to_string(heading));
  }
  // Parameters (f64 from offset 80): 18, 19 the error extents, 20 the power.
  const auto parameter = [&](int i) {
    return ReadLittle<double>(bytes, 80 + 8 * i);
  };
  return SliceGpiTable(
      ErrorAxis(parameter(18), static_cast<int>(nx), parameter(20)),
      ErrorAxis(parameter(19), static_cast<int>(ny), parameter(20)),
      static_cast<int>(nh), layer, heading, [&](std::uint64_t state) {
        return ReadLittle<double>(bytes, kPolicyHeaderBytes + 8 * state);
      });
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
