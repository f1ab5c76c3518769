#include "render/gl/gl_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/plot/plot.h"
#include "src/base/angles.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

constexpr double kFootprint = 4.0;
constexpr int kBaseGridLines = 10;
constexpr double kFloor = -0.3;  // the base grid's height, per value range

struct Range {
  double low = 0.0, high = 1.0;
};

Range ValueRange(const SurfaceGrid& grid) {
  Range range{std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity()};
  for (double v : grid.values) {
    if (!std::isfinite(v)) continue;
    range.low = std::min(range.low, v);
    range.high = std::max(range.high, v);
  }
  return range;
}

// The value as a height fraction in [0, 1]; non-finite values at the top.
double Fraction(double v, const Range& range, bool log_scale) {
  if (!std::isfinite(v)) return 1.0;
  double span = range.high - range.low;
  double offset = v - range.low;
  if (log_scale) {
    span = std::log1p(span);
    offset = std::log1p(offset);
  }
  return span > 0 ? offset / span : 0.0;
}

double Scale(const SurfaceGrid& grid) {
  const double width = grid.x.back() - grid.x.front();
  const double depth = grid.y.back() - grid.y.front();
  const double side = std::max(width, depth);
  return side > 0 ? kFootprint / side : 1.0;
}

Point Center(const SurfaceGrid& grid) {
  return {(grid.x.front() + grid.x.back()) / 2,
          (grid.y.front() + grid.y.back()) / 2};
}

void CheckGrid(const SurfaceGrid& grid) {
  if (grid.x.size() < 2 || grid.y.size() < 2 ||
      grid.values.size() != grid.x.size() * grid.y.size()) {
    throw InputError("a surface needs at least 2 x 2 values");
  }
  const Range range = ValueRange(grid);
  if (!(range.low <= range.high)) {
    throw InputError("a surface needs at least one finite value");
  }
}

}  // namespace

Vec3 SurfacePoint(const SurfaceGrid& grid, const SurfaceOptions& options,
                  int column, int row) {
  const double scale = Scale(grid);
  const Point center = Center(grid);
  return {(grid.x[column] - center.x) * scale, (grid.y[row] - center.y) * scale,
          options.height * Fraction(grid.At(column, row), ValueRange(grid),
                                    options.log_scale)};
}

void BuildSurfaceMeshes(const SurfaceGrid& grid, const SurfaceOptions& options,
                        MeshLayers* layers) {
  CheckGrid(grid);
  layers->Clear();
  const int columns = static_cast<int>(grid.x.size());
  const int rows = static_cast<int>(grid.y.size());
  const Range range = ValueRange(grid);
  const double scale = Scale(grid);
  const Point center = Center(grid);
  std::vector<Vec3> points(columns * rows);
  std::vector<Color> colors(columns * rows);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const double f = Fraction(grid.At(c, r), range, options.log_scale);
      points[r * columns + c] = {(grid.x[c] - center.x) * scale,
                                 (grid.y[r] - center.y) * scale,
                                 options.height * f};
      // The 2D figures' viridis, so a value has one colour in both.
      colors[r * columns + c] =
          ColormapColor(Colormap::kViridis, std::isfinite(f) ? f : 1.0);
    }
  }
  // Smooth shading: a vertex normal from central differences.
  auto normal = [&](int c, int r) {
    const Vec3& left = points[r * columns + std::max(c - 1, 0)];
    const Vec3& right = points[r * columns + std::min(c + 1, columns - 1)];
    const Vec3& down = points[std::max(r - 1, 0) * columns + c];
    const Vec3& up = points[std::min(r + 1, rows - 1) * columns + c];
    return Normalized(Cross(right - left, up - down));
  };
  std::vector<MeshVertex>& out = layers->opaque.vertices;
  out.reserve(6u * (columns - 1) * (rows - 1));
  auto corner = [&](int c, int r) {
    return MakeVertex(points[r * columns + c], normal(c, r),
                  colors[r * columns + c]);
  };
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < columns; ++c) {
      const MeshVertex a = corner(c, r), b = corner(c + 1, r),
                       d = corner(c + 1, r + 1), e = corner(c, r + 1);
      out.insert(out.end(), {a, b, d, a, d, e});
    }
  }
  // The base grid, on a floor below the lowest value.
  const double z = kFloor * options.height;
  const Vec3 low = points.front(), high = points.back();
  const double half = 0.006;
  for (int i = 0; i <= kBaseGridLines; ++i) {
    const double x = low.x + (high.x - low.x) * i / kBaseGridLines;
    const double y = low.y + (high.y - low.y) * i / kBaseGridLines;
    layers->opaque.AddQuad({x - half, low.y, z}, {x + half, low.y, z},
                           {x + half, high.y, z}, {x - half, high.y, z}, {},
                           options.grid);
    layers->opaque.AddQuad({low.x, y - half, z}, {high.x, y - half, z},
                           {high.x, y + half, z}, {low.x, y + half, z}, {},
                           options.grid);
  }
}

CameraView SurfaceCamera(const SurfaceGrid& grid,
                         const SurfaceOptions& options) {
  const Vec3 low = SurfacePoint(grid, options, 0, 0);
  const Vec3 high =
      SurfacePoint(grid, options, grid.x.size() - 1, grid.y.size() - 1);
  const double radius =
      std::sqrt((high.x - low.x) * (high.x - low.x) +
                (high.y - low.y) * (high.y - low.y) +
                (1 - kFloor) * (1 - kFloor) * options.height * options.height) /
      2;
  const double distance =
      radius / std::sin(options.fov_y_degrees * kPi / 360.0) * 1.02;
  const double azimuth = options.azimuth_degrees * kPi / 180.0;
  const double elevation = options.elevation_degrees * kPi / 180.0;
  CameraView view;
  view.fov_y_degrees = options.fov_y_degrees;
  const double middle = (1 + kFloor) / 2 * options.height;
  view.target = {0.0, 0.0, middle};
  view.eye = {distance * std::cos(elevation) * std::sin(azimuth),
              -distance * std::cos(elevation) * std::cos(azimuth),
              middle + distance * std::sin(elevation)};
  return view;
}

ImageRgba RenderSurface(const SurfaceGrid& grid,
                        const SurfaceOptions& options) {
  // A 4096 x 4096 array made a 4 GB mesh and crashed the GL library; more
  // nodes than pixels show nothing more.
  const SurfaceGrid drawn = ThinSurfaceGrid(grid, kMaxDrawnSurfaceSide);
  MeshLayers layers;
  BuildSurfaceMeshes(drawn, options, &layers);
  GlRenderer renderer(options.renderer);
  renderer.SetStaticLayer(layers);
  ImageRgba image;
  renderer.Render(SurfaceCamera(drawn, options), options.background,
                  MeshLayers{}, &image);
  return image;
}

}  // namespace safetrack
