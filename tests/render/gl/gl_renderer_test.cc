// The OpenGL renderer through each context backend (OSMesa, EGL
// surfaceless): what it reports, where things land in the image compared
// with the camera's projection, a golden frame, and value surfaces. A
// backend this build or machine lacks is skipped, saying why, and fails
// under SAFETRACK_REQUIRE_ALL (CI: both must work there).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "render/animation/frame_scene.h"
#include "render/codec/png_io.h"
#include "render/gl/gl_animation.h"
#include "render/gl/gl_mesh.h"
#include "render/gl/gl_scene.h"
#include "render/gl/gl_surface.h"
#include "src/base/input_error.h"
#include "tests/support/golden_frames.h"
#include "tests/support/require.h"

namespace safetrack {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Backend {
  GlBackend backend;
  const char* name;
};

class GlTest : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    bool compiled = false;
    for (GlBackend b : CompiledGlBackends()) compiled |= b == backend();
    if (!compiled) {
      SAFETRACK_SKIP_OR_FAIL(std::string(GetParam().name) +
                             ": this build has no such backend (its library "
                             "was not found by CMake)");
    }
    try {
      CreateGlContext(backend());
    } catch (const InputError& error) {
      SAFETRACK_SKIP_OR_FAIL(std::string(GetParam().name) +
                             " unavailable here: " + error.what());
    }
  }
  GlBackend backend() const { return GetParam().backend; }

  View3dOptions FixedTopDown() const {
    View3dOptions view;
    view.renderer.backend = backend();
    view.camera.mode = CameraMode::kFixed;
    view.camera.eye = {0.0, 0.0, 12.0};
    view.camera.target = {0.0, 0.0, 0.0};
    return view;
  }
};

std::string Name(const ::testing::TestParamInfo<Backend>& info) {
  return info.param.name;
}

TrajectoryRecord OneSample(double x, double y, double theta) {
  TrajectoryRecord record;
  TrajectorySample& s = record.samples.emplace_back();
  s.pose = {x, y, theta};
  s.reference = {x, y, theta};
  return record;
}

FrameStyle Style(int width, int height, double margin) {
  FrameStyle style;
  style.width_px = width;
  style.height_px = height;
  style.margin_m = margin;
  return style;
}

bool IsGrey(Color c) {
  return std::abs(c.r - c.g) < 8 && std::abs(c.g - c.b) < 8;
}

TEST_P(GlTest, ReportsRendererAndVersion) {
  GlRendererOptions options;
  options.backend = backend();
  options.width_px = 16;
  options.height_px = 16;
  GlRenderer renderer(options);
  const GlInfo& info = renderer.info();
  std::cout << "  " << info.Describe() << "\n";
  EXPECT_EQ(info.backend, backend());
  EXPECT_FALSE(info.renderer.empty());
  int major = 0, minor = 0;
  ASSERT_EQ(std::sscanf(info.version.c_str(), "%d.%d", &major, &minor), 2)
      << info.version;
  EXPECT_GE(major * 10 + minor, 33) << info.version;
  EXPECT_EQ(info.samples, std::min(4, info.max_samples));
}

TEST_P(GlTest, ObstacleAppearsWhereTheProjectionSays) {
  World world;
  world.obstacles.push_back({1.0, 0.5, 0.6});
  const TrajectoryRecord record = OneSample(-2.0, -2.0, 0.0);
  const FrameStyle style = Style(240, 240, 0.2);
  const View3dOptions view = FixedTopDown();
  const ImageRgba image = RenderFrame3d(world, record, 0, style, view);
  const CameraView camera = CameraPath(world, record, view.camera).At(0);
  auto pixel = [&](double x, double y, double z) {
    const Point p = camera.ToPixel({x, y, z}, image.width, image.height);
    return image.At(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  const Color centre = pixel(1.0, 0.5, kObstacleHeightM);
  EXPECT_TRUE(IsGrey(centre));
  EXPECT_NEAR(centre.r, style.obstacle.r, 20);
  // Outside the rim, past the margin ring: the bright ground.
  for (double angle = 0; angle < 2 * kPi; angle += kPi / 4) {
    const double r = 0.6 + 0.2 + 0.1;
    const Color ground =
        pixel(1.0 + r * std::cos(angle), 0.5 + r * std::sin(angle), 0.0);
    EXPECT_GT(ground.r, 200) << "angle " << angle;
    // Inside the ring (the translucent margin): darker than the ground,
    // lighter than the obstacle.
    const double m = 0.6 + 0.1;
    const Color ring =
        pixel(1.0 + m * std::cos(angle), 0.5 + m * std::sin(angle), 0.0);
    EXPECT_LT(ring.r, ground.r - 5) << "angle " << angle;
    EXPECT_GT(ring.r, centre.r + 20) << "angle " << angle;
  }
}

TEST_P(GlTest, WedgePointsAlongTheta) {
  World world;
  const FrameStyle style = Style(200, 200, 0.0);
  for (double theta : {0.0, 2.0, -2.6}) {
    const TrajectoryRecord record = OneSample(0.5, -0.5, theta);
    const View3dOptions view = FixedTopDown();
    const ImageRgba image = RenderFrame3d(world, record, 0, style, view);
    const CameraView camera = CameraPath(world, record, view.camera).At(0);
    auto pixel = [&](double along) {
      const Point p =
          camera.ToPixel({0.5 + along * std::cos(theta),
                          -0.5 + along * std::sin(theta), kRobotHeightM},
                         image.width, image.height);
      return image.At(static_cast<int>(p.x), static_cast<int>(p.y));
    };
    const Color ahead = pixel(0.3);
    const Color behind = pixel(-0.3);
    EXPECT_GT(ahead.r, 150) << "theta " << theta;
    EXPECT_LT(ahead.g, 80) << "theta " << theta;
    EXPECT_TRUE(IsGrey(behind)) << "theta " << theta;
  }
}

// The orbiting camera circles the arena once over the run at a constant
// distance, always looking at its centre: the centre projects to the middle
// of every frame, the eye turns by 2 pi k / N by step k, and an obstacle's
// top is drawn where the camera's projection puts it.
TEST_P(GlTest, OrbitCameraCirclesTheArenaAndDrawsWhereItProjects) {
  World world;
  world.obstacles.push_back({1.0, 0.5, 0.6});
  TrajectoryRecord record;
  for (int k = 0; k < 40; ++k) {
    TrajectorySample& s = record.samples.emplace_back();
    s.step = k;
    s.pose = s.reference = {-2.0, -2.0, 0.0};
  }
  View3dOptions view;
  view.renderer.backend = backend();
  view.camera.mode = CameraMode::kOrbit;
  const FrameStyle style = Style(200, 200, 0.0);
  const CameraPath path(world, record, view.camera);
  const Vec3 first = path.At(0).eye;
  const double radius = std::hypot(first.x, first.y);
  ASSERT_GT(radius, 1.0);
  for (int k : {0, 10, 25}) {
    const CameraView camera = path.At(k);
    EXPECT_NEAR(std::hypot(camera.eye.x, camera.eye.y), radius, 1e-9) << k;
    EXPECT_NEAR(camera.eye.z, first.z, 1e-9) << k;
    const double turned =
        std::atan2(camera.eye.y, camera.eye.x) - std::atan2(first.y, first.x);
    EXPECT_NEAR(std::remainder(turned - 2 * kPi * k / 40, 2 * kPi), 0.0, 1e-9)
        << k;
    const Point centre = camera.ToPixel({0.0, 0.0, 0.0}, 200, 200);
    EXPECT_NEAR(centre.x, 100.0, 1e-6) << k;
    EXPECT_NEAR(centre.y, 100.0, 1e-6) << k;
    const ImageRgba image = RenderFrame3d(world, record, k, style, view);
    const Point top = camera.ToPixel({1.0, 0.5, kObstacleHeightM}, 200, 200);
    const Color c = image.At(static_cast<int>(top.x), static_cast<int>(top.y));
    EXPECT_TRUE(IsGrey(c)) << k;
    EXPECT_NEAR(c.r, style.obstacle.r, 25) << k;
  }
}

// The chase camera sits behind and above the robot: once it has caught up
// with a robot driving straight along +x, the robot is in front of it, on
// the image's vertical centre line below the middle, drawn in its colour.
TEST_P(GlTest, ChaseCameraFollowsFromBehind) {
  World world;
  TrajectoryRecord record;
  for (int k = 0; k < 60; ++k) {
    TrajectorySample& s = record.samples.emplace_back();
    s.step = k;
    s.pose = {-2.5 + 0.05 * k, 0.3, 0.0};
    s.reference = s.pose;
  }
  View3dOptions view;
  view.renderer.backend = backend();
  view.camera.mode = CameraMode::kChase;
  const FrameStyle style = Style(200, 200, 0.0);
  const CameraView camera = CameraPath(world, record, view.camera).At(59);
  const Pose& robot = record.samples[59].pose;
  EXPECT_LT(camera.eye.x, robot.x - 1.0);  // behind
  EXPECT_NEAR(camera.eye.y, robot.y, 1e-6);
  EXPECT_GT(camera.eye.z, 0.5);  // above
  double depth = 0.0;
  const Point p =
      camera.ToPixel({robot.x, robot.y, kRobotHeightM}, 200, 200, &depth);
  EXPECT_GT(depth, 0.0);
  EXPECT_NEAR(p.x, 100.0, 1.0);
  EXPECT_GT(p.y, 100.0);
  const ImageRgba image = RenderFrame3d(world, record, 59, style, view);
  const Color c = image.At(static_cast<int>(p.x), static_cast<int>(p.y));
  EXPECT_GT(c.r, 150);
  EXPECT_LT(c.g, 80);
}

// A deterministic little run: a circle with a plan ahead.
TrajectoryRecord CircleRun() {
  TrajectoryRecord record;
  for (int k = 0; k < 60; ++k) {
    TrajectorySample& s = record.samples.emplace_back();
    s.step = k;
    const double a = 2 * kPi * k / 80;
    s.reference = {2.0 * std::cos(a), 2.0 * std::sin(a), a + kPi / 2};
    s.pose = {1.9 * std::cos(a - 0.05), 1.9 * std::sin(a - 0.05),
              a + kPi / 2 - 0.1};
    for (int i = 1; i <= 8; ++i) {
      const double b = a + 0.05 * i;
      s.plan_poses.push_back({1.9 * std::cos(b), 1.9 * std::sin(b), b});
    }
  }
  return record;
}

World TwoObstacles() {
  World world;
  world.obstacles.push_back({-1.0, 0.8, 0.5});
  world.obstacles.push_back({1.2, -1.0, 0.4});
  return world;
}

TEST_P(GlTest, FrameIsNotBackgroundOrBlack) {
  const World world = TwoObstacles();
  const TrajectoryRecord record = CircleRun();
  View3dOptions view;
  view.renderer.backend = backend();
  const FrameStyle style = Style(160, 120, 0.15);
  for (CameraMode mode :
       {CameraMode::kOrbit, CameraMode::kChase, CameraMode::kFixed}) {
    view.camera.mode = mode;
    const ImageRgba image = RenderFrame3d(world, record, 40, style, view);
    int background = 0, black = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const Color c = image.At(x, y);
        background += c == style.background;
        black += c.r < 10 && c.g < 10 && c.b < 10;
      }
    }
    const int total = image.width * image.height;
    EXPECT_LT(background, total * 0.9);
    EXPECT_LT(black, total * 0.2);
  }
}

// Compares with tests/golden/NAME within a tolerance (llvmpipe's output can
// vary slightly across versions); on failure writes the frame and a diff
// image (differing pixels red over a faded frame) and names them.
// tests/update_goldens.sh regenerates the golden files from what the test
// offers it (test_support::OfferGoldenCandidate).
void ExpectMatchesGolden(const ImageRgba& image, const std::string& name) {
  const std::string golden =
      std::string(SAFETRACK_SOURCE_DIR) + "/tests/golden/" + name;
  test_support::OfferGoldenCandidate(image, name);
  const ImageRgba expected = ReadPng(golden);
  ASSERT_EQ(expected.width, image.width);
  ASSERT_EQ(expected.height, image.height);
  ImageRgba diff(image.width, image.height);
  int differing = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(image.pixels[i + c] - expected.pixels[i + c]);
      worst = std::max(worst, d);
      sum += d;
    }
    const bool differs = worst > 32;
    differing += differs;
    for (int c = 0; c < 3; ++c) {
      diff.pixels[i + c] =
          differs ? (c == 0 ? 255 : 0) : 192 + image.pixels[i + c] / 4;
    }
    diff.pixels[i + 3] = 255;
  }
  const double fraction = differing / (image.pixels.size() / 4.0);
  const double mean = sum / (image.pixels.size() / 4.0 * 3);
  const bool ok = fraction <= 0.005 && mean <= 1.5;
  EXPECT_TRUE(ok) << name << ": " << differing << " pixels differ by more "
                  << "than 32 (" << fraction * 100 << "%), mean difference "
                  << mean;
  if (!ok) {
    const auto folder = std::filesystem::temp_directory_path();
    WritePng((folder / ("actual_" + name)).string(), image);
    WritePng((folder / ("diff_" + name)).string(), diff);
    ADD_FAILURE() << "wrote " << (folder / ("actual_" + name)).string()
                  << " and " << (folder / ("diff_" + name)).string();
  }
}

TEST_P(GlTest, HeadsUpTextIsLaidOverTheTopStripOnly) {
  View3dOptions view = FixedTopDown();
  FrameStyle style = Style(320, 240, 0.15);
  const ImageRgba with_text =
      RenderFrame3d(TwoObstacles(), CircleRun(), 45, style, view);
  style.show_hud = false;
  const ImageRgba without =
      RenderFrame3d(TwoObstacles(), CircleRun(), 45, style, view);
  const int strip = static_cast<int>(std::ceil(HudHeightPx(style)));
  int changed_in_strip = 0, changed_below = 0, dark_in_strip = 0;
  for (int y = 0; y < with_text.height; ++y) {
    for (int x = 0; x < with_text.width; ++x) {
      const bool changed = with_text.At(x, y) != without.At(x, y);
      (y < strip ? changed_in_strip : changed_below) += changed;
      const Color c = with_text.At(x, y);
      dark_in_strip += y < strip && c.r < 90 && c.g < 90 && c.b < 90;
    }
  }
  EXPECT_GT(dark_in_strip, 100);  // the text's ink
  EXPECT_GT(changed_in_strip, 0);
  EXPECT_EQ(changed_below, 0);
}

TEST_P(GlTest, GoldenView) {
  View3dOptions view;
  view.renderer.backend = backend();
  view.camera.mode = CameraMode::kFixed;
  view.camera.eye = {1.5, -6.0, 5.0};
  ExpectMatchesGolden(RenderFrame3d(TwoObstacles(), CircleRun(), 45,
                                    Style(320, 240, 0.15), view),
                      "gl_view_320.png");
}

SurfaceGrid Peak(int columns, int rows, int peak_column, int peak_row) {
  SurfaceGrid grid;
  for (int c = 0; c < columns; ++c) grid.x.push_back(-1.0 + 0.1 * c);
  for (int r = 0; r < rows; ++r) grid.y.push_back(0.5 + 0.1 * r);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const double dx = c - peak_column, dy = r - peak_row;
      grid.values.push_back(3.0 * std::exp(-(dx * dx + dy * dy) / 18.0) +
                            0.01 * c);
    }
  }
  return grid;
}

TEST(GlSurfaceTest, HighestVertexIsTheArrayMaximum) {
  const SurfaceGrid grid = Peak(21, 15, 14, 4);
  SurfaceOptions options;
  MeshLayers layers;
  BuildSurfaceMeshes(grid, options, &layers);
  const MeshVertex* top = &layers.opaque.vertices.front();
  for (const MeshVertex& v : layers.opaque.vertices) {
    if (v.position[2] > top->position[2]) top = &v;
  }
  const Vec3 peak = SurfacePoint(grid, options, 14, 4);
  EXPECT_FLOAT_EQ(top->position[0], static_cast<float>(peak.x));
  EXPECT_FLOAT_EQ(top->position[1], static_cast<float>(peak.y));
  EXPECT_FLOAT_EQ(top->position[2], static_cast<float>(options.height));
}

TEST_P(GlTest, SurfacePeakIsDrawnWhereTheMaximumIs) {
  const SurfaceGrid grid = Peak(21, 15, 14, 4);
  SurfaceOptions options;
  options.renderer.backend = backend();
  options.renderer.width_px = 240;
  options.renderer.height_px = 180;
  ExpectMatchesGolden(RenderSurface(grid, options), "gl_surface_240.png");
  // From straight above, the peak is inside the picture, not on an outline.
  options.elevation_degrees = 89.0;
  const ImageRgba image = RenderSurface(grid, options);
  const Point p = SurfaceCamera(grid, options)
                      .ToPixel(SurfacePoint(grid, options, 14, 4), 240, 180);
  const Color top = image.At(static_cast<int>(p.x), static_cast<int>(p.y));
  // The top of viridis, yellow, shaded.
  EXPECT_GT(top.r, 170);
  EXPECT_GT(top.g, 150);
  EXPECT_LT(top.b, 90);
  // Elsewhere is darker (lower on the colour map).
  const Point corner =
      SurfaceCamera(grid, options)
          .ToPixel(SurfacePoint(grid, options, 1, 13), 240, 180);
  EXPECT_LT(image.At(static_cast<int>(corner.x), static_cast<int>(corner.y)).g,
            top.g - 40);
}

TEST_P(GlTest, SupersamplingFallbackDraws) {
  View3dOptions view = FixedTopDown();
  view.renderer.supersample = true;
  World world;
  world.obstacles.push_back({0.0, 0.0, 1.0});
  const ImageRgba image =
      RenderFrame3d(world, OneSample(2, 2, 0), 0, Style(64, 64, 0.0), view);
  EXPECT_TRUE(IsGrey(image.At(32, 32)));
  EXPECT_LT(image.At(32, 32).r, 160);
  GlRendererOptions options = view.renderer;
  options.width_px = options.height_px = 8;
  EXPECT_EQ(GlRenderer(options).info().supersampling, 2);
}

INSTANTIATE_TEST_SUITE_P(Backends, GlTest,
                         ::testing::Values(Backend{GlBackend::kOsMesa,
                                                   "OSMesa"},
                                           Backend{GlBackend::kEgl, "EGL"}),
                         Name);

TEST(GlCameraTest, ToPixelAgreesWithTheMatrix) {
  CameraView camera;
  camera.eye = {1.0, -5.0, 4.0};
  camera.target = {0.5, 0.2, 0.0};
  const Mat4 m = camera.ViewProjection(4.0 / 3.0);
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{1, 2, 0.3}, Vec3{-2, 1, 1}}) {
    double clip[4];
    for (int row = 0; row < 4; ++row) {
      clip[row] =
          m[row] * p.x + m[4 + row] * p.y + m[8 + row] * p.z + m[12 + row];
    }
    const Point pixel = camera.ToPixel(p, 400, 300);
    EXPECT_NEAR(pixel.x, (clip[0] / clip[3] + 1) / 2 * 400, 1e-3);
    EXPECT_NEAR(pixel.y, (1 - clip[1] / clip[3]) / 2 * 300, 1e-3);
  }
}

TEST(GlCameraTest, ParsesNames) {
  EXPECT_EQ(ValueOf(kCameraModeNames, "chase"), CameraMode::kChase);
  EXPECT_EQ(ValueOf(kCameraModeNames, "side"), std::nullopt);
  EXPECT_EQ(ValueOf(kGlBackendNames, "egl"), GlBackend::kEgl);
  EXPECT_EQ(ValueOf(kGlBackendNames, "glx"), std::nullopt);
  EXPECT_EQ(ToString(GlBackend::kOsMesa), "osmesa");
}

TEST(GlSurfaceTest, ParsesCsvArrays) {
  const SurfaceGrid grid = ParseSurfaceCsv("# cost\n1, 2, 3\n4 5 6\n", "t");
  ASSERT_EQ(grid.x.size(), 3u);
  ASSERT_EQ(grid.y.size(), 2u);
  EXPECT_EQ(grid.At(2, 1), 6.0);
  EXPECT_THROW(ParseSurfaceCsv("1,2\n3\n", "t"), InputError);
  EXPECT_THROW(ParseSurfaceCsv("1,x\n3,4\n", "t"), InputError);
}

// Ear clipping covers a simple polygon exactly: n - 2 counter-clockwise
// triangles whose areas sum to the polygon's, convex or not, either way
// round.
TEST(TriangulateSimplePolygonTest, CoversThePolygonExactly) {
  const std::vector<Point> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  std::vector<Point> clockwise(l.rbegin(), l.rend());
  const std::vector<Point> comb = {{0, 0}, {5, 0}, {5, 3}, {4, 3},
                                   {4, 1}, {3, 1}, {3, 3}, {2, 3},
                                   {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  for (const auto& [polygon, area] :
       {std::pair{l, 3.0}, std::pair{clockwise, 3.0}, std::pair{comb, 11.0}}) {
    const std::vector<std::array<int, 3>> triangles =
        TriangulateSimplePolygon(polygon);
    ASSERT_EQ(triangles.size(), polygon.size() - 2);
    double sum = 0.0;
    for (const auto& t : triangles) {
      const Point& a = polygon[t[0]];
      const Point& b = polygon[t[1]];
      const Point& c = polygon[t[2]];
      const double twice =
          (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      EXPECT_GT(twice, 0.0);
      sum += twice / 2;
    }
    EXPECT_DOUBLE_EQ(sum, area);
  }
}

}  // namespace
}  // namespace safetrack
