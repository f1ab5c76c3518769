#include "render/animation/frame_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/animation/animation.h"
#include "render/animation/grid_animation.h"
#include "render/canvas/arena_grid.h"
#include "render/canvas/recording_renderer.h"
#include "render/text/text_metrics.h"
#include "src/scenario/render_settings.h"

namespace safetrack {
namespace {

TrajectoryRecord TwoStepRecord(Pose start) {
  TrajectoryRecord record;
  for (int k = 0; k < 3; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.5 * k;
    s.pose = {start.x + 0.1 * k, start.y, start.theta_radians};
    s.reference = {start.x + 0.1 * k + 0.2, start.y, 0.0};
    s.has_control = k < 2;
    record.samples.push_back(s);
  }
  return record;
}

World DefaultWorld() {
  World world;
  world.obstacles = {{-2.0, -2.0, 0.5}, {1.0, 2.0, 0.5}};
  return world;
}

std::vector<RecordedCall> Calls(const Scene& scene) {
  RecordingRenderer renderer;
  RenderScene(scene, &renderer, /*clear=*/false);
  return renderer.calls();
}

TEST(PoseTriangleTest, TipAheadAndBaseCentredOnThePosition) {
  // The starter's triangle: tip 0.5 m ahead, base 0.25 m wide at the pose.
  const std::vector<Point> t = PoseTriangle(1.0, 2.0, M_PI / 2, 0.5, 0.25);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t[0].x, 1.0, 1e-12);
  EXPECT_NEAR(t[0].y, 2.5, 1e-12);
  EXPECT_NEAR(t[1].x, 0.875, 1e-12);
  EXPECT_NEAR(t[1].y, 2.0, 1e-12);
  EXPECT_NEAR(t[2].x, 1.125, 1e-12);
  EXPECT_NEAR(t[2].y, 2.0, 1e-12);
}

TEST(FrameSceneTest, RobotTriangleIsDrawnAtThePoseInPixels) {
  const World world = DefaultWorld();
  const TrajectoryRecord record = TwoStepRecord({0.0, 0.0, 0.0});
  FrameStyle style;
  const Scene scene = BuildDynamicScene(world, record, 1, style);
  const ViewTransform transform(scene.view, style.width_px, style.height_px);
  const Point tip = transform.ToPixel({0.1 + 0.5, 0.0});
  bool found = false;
  for (const RecordedCall& call : Calls(scene)) {
    if (call.kind != RecordedCall::Kind::kPath || !call.fill ||
        *call.fill != style.robot) {
      continue;
    }
    found = true;
    ASSERT_EQ(call.points.size(), 3u);
    EXPECT_NEAR(call.points[0].x, tip.x, 1e-9);
    EXPECT_NEAR(call.points[0].y, tip.y, 1e-9);
    EXPECT_TRUE(call.closed);
  }
  EXPECT_TRUE(found);
}

int DashedPaths(const std::vector<RecordedCall>& calls) {
  int count = 0;
  for (const RecordedCall& call : calls) {
    if (call.kind == RecordedCall::Kind::kPath && call.stroke &&
        !call.stroke->dash_px.empty()) {
      ++count;
    }
  }
  return count;
}

TEST(FrameSceneTest, PlanIsDashedAndOnlyDrawnWhenThereIsOne) {
  const World world = DefaultWorld();
  TrajectoryRecord record = TwoStepRecord({0.0, 0.0, 0.0});
  FrameStyle style;
  EXPECT_EQ(DashedPaths(Calls(BuildDynamicScene(world, record, 1, style))), 0);
  record.samples[1].plan_poses = {{0.3, 0.0, 0.0}, {0.5, 0.1, 0.2}};
  const std::vector<RecordedCall> calls =
      Calls(BuildDynamicScene(world, record, 1, style));
  ASSERT_EQ(DashedPaths(calls), 1);
  for (const RecordedCall& call : calls) {
    if (call.kind == RecordedCall::Kind::kPath && call.stroke &&
        !call.stroke->dash_px.empty()) {
      EXPECT_EQ(call.points.size(), 3u);  // the pose, then the plan
    }
  }
  style.show_plan = false;
  EXPECT_EQ(DashedPaths(Calls(BuildDynamicScene(world, record, 1, style))), 0);
}

TEST(FrameSceneTest, CollisionIsShownUnmistakably) {
  const World world = DefaultWorld();
  FrameStyle style;
  auto collision_items = [&](const TrajectoryRecord& record) {
    int count = 0;
    for (const RecordedCall& call :
         Calls(BuildDynamicScene(world, record, 0, style))) {
      if ((call.stroke && call.stroke->color == style.collision) ||
          call.text == "COLLISION") {
        ++count;
      }
    }
    return count;
  };
  EXPECT_EQ(collision_items(TwoStepRecord({0.0, 0.0, 0.0})), 0);
  // Inside the obstacle at (1, 2): ring, frame border and label.
  EXPECT_EQ(collision_items(TwoStepRecord({1.0, 2.1, 0.0})), 3);
}

TEST(FrameSceneTest, StaticLayerHasArenaObstaclesAndReferencePath) {
  const World world = DefaultWorld();
  const TrajectoryRecord record = TwoStepRecord({0.0, 0.0, 0.0});
  FrameStyle style;
  style.margin_m = 0.2;
  int obstacle_discs = 0, margin_rings = 0, reference_paths = 0;
  for (const RecordedCall& call :
       Calls(BuildStaticScene(world, record, style))) {
    if (call.kind == RecordedCall::Kind::kCircle &&
        call.fill == style.obstacle) {
      ++obstacle_discs;
    }
    if (call.kind == RecordedCall::Kind::kCircle && call.fill == style.margin) {
      ++margin_rings;
    }
    if (call.kind == RecordedCall::Kind::kPath && call.stroke &&
        call.stroke->color == style.reference_path) {
      ++reference_paths;
      EXPECT_EQ(call.points.size(), record.samples.size());
    }
  }
  EXPECT_EQ(obstacle_discs, 2);
  EXPECT_EQ(margin_rings, 2);
  EXPECT_EQ(reference_paths, 1);
}

// A grid line per metre on the default arena; on a vast one a coarser step,
// so that a frame's cost does not grow with the extent.
TEST(FrameSceneTest, GridStepGrowsWithTheArenaNotTheLineCount) {
  auto grid_lines = [](const World& world) {
    FrameStyle style;
    style.show_grid = true;
    int lines = 0;
    for (const RecordedCall& call : Calls(
             BuildStaticScene(world, TwoStepRecord({0.0, 0.0, 0.0}), style))) {
      if (call.kind == RecordedCall::Kind::kPath && call.stroke &&
          call.stroke->color == style.grid) {
        ++lines;
      }
    }
    return lines;
  };
  const World world = DefaultWorld();
  EXPECT_EQ(ArenaGridStep(world), 1.0);
  EXPECT_EQ(grid_lines(world), 14);  // -3 ... 3 on each axis
  World vast = DefaultWorld();
  vast.x_limits = {-1e7, 1e7};
  EXPECT_EQ(ArenaGridStep(vast), 2e6);
  EXPECT_EQ(GridLines(vast.x_limits, 2e6).size(), 11u);
  EXPECT_LE(grid_lines(vast), 2 * kMaxGridLines);
  EXPECT_EQ(GridLines({-3.0, 3.0}, 1.0),
            (std::vector<double>{-3, -2, -1, 0, 1, 2, 3}));
}

TEST(FrameSceneTest, ViewKeepsEqualAspectAndTheWholeTrajectory) {
  const World world = DefaultWorld();
  const TrajectoryRecord record = TwoStepRecord({-4.5, 0.0, 0.0});
  const Viewport view = FrameViewport(world, record, FrameStyle{});
  EXPECT_LT(view.x_min, -4.5);
  const ViewTransform transform(view, 800, 400);
  const Point a = transform.ToPixel({0.0, 0.0});
  const Point b = transform.ToPixel({1.0, 1.0});
  EXPECT_NEAR(b.x - a.x, a.y - b.y, 1e-9);  // one metre is as wide as high
  const Point back = transform.ToWorld(transform.ToPixel({0.3, -1.7}));
  EXPECT_NEAR(back.x, 0.3, 1e-12);
  EXPECT_NEAR(back.y, -1.7, 1e-12);
}

TEST(FrameSceneTest, HudShowsTheStepValues) {
  const World world = DefaultWorld();
  const TrajectoryRecord record = TwoStepRecord({0.0, 0.0, 0.0});
  FrameStyle style;
  std::vector<std::string> texts;
  for (const RecordedCall& call :
       Calls(BuildDynamicScene(world, record, 2, style))) {
    if (call.kind == RecordedCall::Kind::kText) texts.push_back(call.text);
  }
  EXPECT_NE(std::find(texts.begin(), texts.end(), "1.0"), texts.end());  // t
  EXPECT_NE(std::find(texts.begin(), texts.end(), "2"), texts.end());    // step
  EXPECT_NE(std::find(texts.begin(), texts.end(), "0.200"), texts.end());
  style.show_hud = false;
  for (const RecordedCall& call :
       Calls(BuildDynamicScene(world, record, 2, style))) {
    EXPECT_NE(call.kind, RecordedCall::Kind::kText);
  }
}

// A run compared with the main one: its robot in its colour where it was at
// the main run's time, its name in a legend row under the heads-up text.
TEST(FrameSceneTest, ComparedRunsAreDrawnAtTheMainRunsTimeWithALegend) {
  const World world = DefaultWorld();
  const TrajectoryRecord main = TwoStepRecord({0.0, 0.0, 0.0});
  // Sampled twice as often, from another start.
  TrajectoryRecord other;
  for (int k = 0; k < 5; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.25 * k;
    s.pose = {-1.0 + 0.1 * k, 1.0, 0.0};
    other.samples.push_back(s);
  }
  FrameStyle plain;
  FrameStyle style;
  style.label = "main";
  style.compared = {{&other, "other", kComparedRunColors[0]}};
  EXPECT_GT(HudHeightPx(style), HudHeightPx(plain));
  const Scene scene = BuildDynamicScene(world, main, 1, style);  // t = 0.5 s
  const ViewTransform transform(scene.view, style.width_px, style.height_px);
  const Point tip = transform.ToPixel({-1.0 + 0.2 + 0.5, 1.0});  // its k = 2
  int robots = 0;
  for (const RecordedCall& call : Calls(scene)) {
    if (call.kind == RecordedCall::Kind::kPath && call.fill &&
        *call.fill == kComparedRunColors[0]) {
      ++robots;
      EXPECT_NEAR(call.points[0].x, tip.x, 1e-9);
      EXPECT_NEAR(call.points[0].y, tip.y, 1e-9);
    }
  }
  EXPECT_EQ(robots, 1);
  // Past its last sample (1 s) the compared run's robot stays, greyed.
  TrajectoryRecord longer = main;
  longer.samples.back().t_seconds = 3.0;
  int greyed = 0;
  for (const RecordedCall& call :
       Calls(BuildDynamicScene(world, longer, 2, style))) {
    greyed += call.kind == RecordedCall::Kind::kPath && call.fill &&
              *call.fill == kEndedRunColor;
  }
  EXPECT_EQ(greyed, 1);
  // A compared run following the main run's reference shares it; one
  // following another gets its own, dashed in its colour.
  const auto dashed_references = [&](const FrameStyle& with) {
    int count = 0;
    for (const RecordedCall& call :
         Calls(BuildStaticScene(world, main, with))) {
      count += call.kind == RecordedCall::Kind::kPath && call.stroke &&
               !call.stroke->dash_px.empty() &&
               call.stroke->color == kComparedRunColors[0].WithAlpha(150);
    }
    return count;
  };
  TrajectoryRecord same = main;
  FrameStyle sharing = style;
  sharing.compared = {{&same, "same", kComparedRunColors[0]}};
  EXPECT_EQ(dashed_references(sharing), 0);
  TrajectoryRecord elsewhere = main;
  for (TrajectorySample& s : elsewhere.samples) s.reference.y += 1.0;
  FrameStyle apart = style;
  apart.compared = {{&elsewhere, "elsewhere", kComparedRunColors[0]}};
  EXPECT_EQ(dashed_references(apart), 1);
  std::vector<std::string> legend;
  for (const RecordedCall& call : Calls(BuildStaticScene(world, main, style))) {
    if (call.text == "main" || call.text == "other")
      legend.push_back(call.text);
  }
  EXPECT_EQ(legend, (std::vector<std::string>{"main", "other"}));
  for (const RecordedCall& call : Calls(BuildStaticScene(world, main, plain))) {
    EXPECT_NE(call.text, "main");
  }
  EXPECT_EQ(SampleAtTime(other, 0.5), 2);
  EXPECT_EQ(SampleAtTime(other, 0.6), 2);
  EXPECT_EQ(SampleAtTime(other, -1.0), 0);
  EXPECT_EQ(SampleAtTime(other, 99.0), 4);
}

// A trajectory from elsewhere, in no world: an ellipse 16 m wide round
// (10, 5), with neither reference nor controls.
TrajectoryRecord ForeignEllipse(double scale) {
  TrajectoryRecord record;
  for (int k = 0; k < 80; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.1 * k;
    const double a = 2 * 3.14159265358979 * k / 80;
    s.pose = {scale * (10 + 8 * std::cos(a)), scale * (5 + 3 * std::sin(a)),
              a + 1.5708};
    s.reference = {NAN, NAN, NAN};
    record.samples.push_back(s);
  }
  return record;
}

// Without a world nothing is drawn but the data: no arena, no obstacles, no
// collision, heads-up fields only for what the data has, and axes of nice
// ticks round the data whose labels lie wholly inside the image.
TEST(FrameSceneTest, NoWorldDrawsOnlyTheDataOnAxesThatFit) {
  const World none = World::None();
  EXPECT_FALSE(none.HasArena());
  EXPECT_FALSE(none.InCollision(1e9, -1e9));
  const TrajectoryRecord record = ForeignEllipse(1.0);
  RenderSettings settings;
  settings.width_px = settings.height_px = 400;
  FrameStyle style = MakeFrameStyle(settings, 0.0);
  FitFrameStyleToData(none, record, &style);
  EXPECT_FALSE(style.hud_controls);
  EXPECT_FALSE(style.hud_position_error);
  EXPECT_FALSE(style.hud_clearance);
  EXPECT_EQ(style.robot_length_m, 0.5);  // an eighth of 16 m is more
  const Scene scene = BuildFrameScene(none, record, 40, style);
  const ViewTransform transform(scene.view, 400, 400);
  const TextMetrics metrics;
  std::vector<std::string> texts;
  for (const RecordedCall& call : Calls(scene)) {
    if (call.kind == RecordedCall::Kind::kCircle) ADD_FAILURE() << "a circle";
    if (call.kind == RecordedCall::Kind::kPath && call.stroke &&
        call.stroke->color == style.wall) {
      ADD_FAILURE() << "an arena wall";
    }
    if (call.kind != RecordedCall::Kind::kText) continue;
    texts.push_back(call.text);
    const double width = metrics.WidthPx(call.text, call.size);
    const double x = call.points[0].x;
    const double left = call.anchor == TextAnchor::kCenterRight ? x - width
                        : call.anchor == TextAnchor::kTopCenter ? x - width / 2
                                                                : x;
    EXPECT_GE(left, 0.0) << call.text;
    EXPECT_LE(left + width, 400.0) << call.text;
    EXPECT_LE(call.points[0].y + call.size, 400.0) << call.text;
  }
  for (const char* tick : {"2", "10", "18", "4", "8"}) {
    EXPECT_NE(std::find(texts.begin(), texts.end(), tick), texts.end()) << tick;
  }
  for (const char* absent :
       {"COLLISION", "clearance", "v =", "position error"}) {
    EXPECT_EQ(std::find(texts.begin(), texts.end(), absent), texts.end())
        << absent;
  }
  // Every pose is inside the image, below the heads-up strip.
  for (const TrajectorySample& s : record.samples) {
    const Point p = transform.ToPixel({s.pose.x, s.pose.y});
    EXPECT_GT(p.x, 0.0);
    EXPECT_LT(p.x, 400.0);
    EXPECT_GT(p.y, HudHeightPx(style));
    EXPECT_LT(p.y, 400.0);
  }
  // Data a centimetre across: the robot an eighth of it, not half a metre;
  // kilometres across: never under 8 pixels.
  FrameStyle tiny = MakeFrameStyle(settings, 0.0);
  FitFrameStyleToData(none, ForeignEllipse(0.001), &tiny);
  EXPECT_NEAR(tiny.robot_length_m, 0.016 / 8, 1e-12);  // 16 mm across
  FrameStyle huge = MakeFrameStyle(settings, 0.0);
  const TrajectoryRecord far = ForeignEllipse(1000.0);
  FitFrameStyleToData(none, far, &huge);
  const double pixels = huge.robot_length_m *
                        ViewTransform(FrameViewport(none, far, huge), 400, 400)
                            .pixels_per_metre();
  EXPECT_NEAR(pixels, huge.robot_min_length_px, 1e-6);
}

// Keeps every frame (and counts the previews) in memory.
class KeepingSink final : public FrameSink {
 public:
  explicit KeepingSink(int previews) : previews_(previews) {}
  int PreviewFramesWanted() const override { return previews_; }
  void AddPreview(const ImageRgba& frame) override {
    previews.push_back(frame);
  }
  void Setup(const FrameSetup&) override {}
  void AddFrame(const ImageRgba& frame) override { frames.push_back(frame); }
  void Finish() override {}
  std::vector<std::string> WrittenFiles() const override { return {}; }
  std::vector<ImageRgba> previews;
  std::vector<ImageRgba> frames;

 private:
  int previews_;
};

// An animation extends each worker's trails frame by frame instead of
// drawing them whole; every frame must still be exactly the frame drawn
// alone, with previews first (whose steps run ahead and back) and compared
// runs, on one thread or three.
TEST(AnimationTest, FramesDrawnInTurnEqualFramesDrawnAlone) {
  const World world = DefaultWorld();
  TrajectoryRecord main, other;
  for (int k = 0; k <= 60; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.5 * k;
    const double a = 0.1 * k;
    s.pose = {2.0 * std::cos(a), 1.5 * std::sin(2 * a), a};
    s.reference = {2.0 * std::cos(a), 1.5 * std::sin(2 * a), a};
    if (k == 20 || k == 21) s.pose = main.samples.back().pose;  // stands
    main.samples.push_back(s);
    if (k <= 40) {  // shorter, sampled differently
      s.t_seconds = 0.7 * k;
      s.pose = {-1.0 + 0.05 * k, 1.0 - 0.04 * k, 0.0};
      other.samples.push_back(s);
    }
  }
  FrameStyle style;
  style.width_px = style.height_px = 200;
  style.label = "main";
  style.compared = {{&other, "other", kComparedRunColors[0]}};
  for (int threads : {1, 3}) {
    AnimationOptions options;
    options.threads = threads;
    options.stride = 3;
    KeepingSink sink(5);
    RenderAnimation(world, main, style, options, &sink);
    const std::vector<int> steps = AnimationSteps(61, 3);
    ASSERT_EQ(sink.frames.size(), steps.size());
    ASSERT_EQ(sink.previews.size(), 5u);
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const ImageRgba alone = RenderFrame(world, main, steps[i], style);
      int differ = 0, fx = -1, fy = -1;
      for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x)
          if (alone.At(x, y) != sink.frames[i].At(x, y)) {
            if (fx < 0) fx = x, fy = y;
            ++differ;
          }
      EXPECT_EQ(differ, 0) << "step " << steps[i] << " on " << threads
                           << " threads, first at " << fx << "," << fy;
    }
    EXPECT_EQ(sink.previews.back().pixels, sink.frames.back().pixels);
  }
}

// A compared run that lasts longer than the main one gets frames of its
// own: the animation goes on at its sample times to its end, the main run
// greyed where it stopped, and each run's heads-up row says what it is
// doing; frames drawn in turn still equal frames drawn alone.
TEST(AnimationTest, ALongerComparedRunIsDrawnToItsEnd) {
  const World world = DefaultWorld();
  TrajectoryRecord main, longer;
  for (int k = 0; k <= 20; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.5 * k;  // to 10 s
    s.pose = {-1.0 + 0.05 * k, 0.0, 0.0};
    s.reference = {-1.0 + 0.05 * k, 0.1, 0.0};
    s.has_control = k < 20;
    s.control = {0.1, 0.0};
    main.samples.push_back(s);
  }
  for (int k = 0; k <= 30; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.6 * k;  // to 18 s
    s.pose = {0.5, -1.0 + 0.05 * k, 1.5708};
    s.reference = {NAN, NAN, NAN};
    longer.samples.push_back(s);
  }
  FrameStyle style;
  style.label = "main";
  style.compared = {{&longer, "longer", kComparedRunColors[0]}};
  FitFrameStyleToData(world, main, &style);
  EXPECT_FALSE(style.compared[0].has_controls);
  EXPECT_FALSE(style.compared[0].has_reference);
  // The samples after 10 s: 10.2, 10.8, ... 18.0.
  ASSERT_EQ(style.later_frame_times.size(), 14u);
  EXPECT_DOUBLE_EQ(style.later_frame_times.front(), 0.6 * 17);
  EXPECT_EQ(FrameCount(main, style), 21 + 14);
  EXPECT_EQ(MainSampleOfFrame(main, 30), 20);
  EXPECT_DOUBLE_EQ(FrameTime(main, style, 30), 0.6 * 26);
  EXPECT_DOUBLE_EQ(FrameTime(main, style, 5), 2.5);

  const auto texts = [&](int frame) {
    std::vector<std::string> out;
    for (const RecordedCall& call :
         Calls(BuildFrameScene(world, main, frame, style))) {
      if (call.kind == RecordedCall::Kind::kText) out.push_back(call.text);
    }
    return out;
  };
  const auto has = [](const std::vector<std::string>& v, const char* text) {
    return std::find(v.begin(), v.end(), text) != v.end();
  };
  // While both run: a row each with its name; the main run's error, v and
  // ω; "ended" for neither.
  const std::vector<std::string> early = texts(4);
  EXPECT_TRUE(has(early, "main") && has(early, "longer"));
  EXPECT_TRUE(has(early, "2.0"));    // the time, 0.5 s x 4
  EXPECT_TRUE(has(early, "0.100"));  // the main run's error
  EXPECT_TRUE(has(early, "0.10"));   // its v
  EXPECT_FALSE(has(early, "ended"));
  // Past the main run's end: its robot greyed, its row "ended", the time
  // the longer run's.
  const std::vector<std::string> late = texts(30);
  EXPECT_TRUE(has(late, "ended"));
  EXPECT_TRUE(has(late, "15.6"));
  int greyed = 0;
  const Scene scene = BuildDynamicScene(world, main, 30, style);
  const ViewTransform transform(scene.view, style.width_px, style.height_px);
  const Point tip = transform.ToPixel({0.5, -1.0 + 0.05 * 26 + 0.5});
  bool longer_at_its_sample = false;
  for (const RecordedCall& call : Calls(scene)) {
    if (call.kind != RecordedCall::Kind::kPath || !call.fill) continue;
    greyed += *call.fill == kEndedRunColor;
    if (*call.fill == kComparedRunColors[0]) {
      // The tip is half a metre along the heading (1.5708 rad, not quite
      // pi / 2): within a thousandth of a pixel of the straight-up tip.
      longer_at_its_sample = std::abs(call.points[0].x - tip.x) < 1e-3 &&
                             std::abs(call.points[0].y - tip.y) < 1e-3;
    }
  }
  EXPECT_EQ(greyed, 1);
  EXPECT_TRUE(longer_at_its_sample);

  AnimationOptions options;
  options.threads = 2;
  options.stride = 4;
  KeepingSink sink(3);
  RenderAnimation(world, main, style, options, &sink);
  const std::vector<int> frames = AnimationSteps(35, 4);
  ASSERT_EQ(sink.frames.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(RenderFrame(world, main, frames[i], style).pixels,
              sink.frames[i].pixels)
        << "frame " << frames[i];
  }
}

// Runs compared take the figures' colour-blind-safe cycle, the main run
// its first colour, so a run has one colour in its GIF and its figures;
// colours the settings name stay.
TEST(FrameSceneTest, ComparedRunsTakeTheFiguresColours) {
  RenderSettings settings;
  FrameStyle style = MakeFrameStyle(settings, 0.0);
  UseRunColors(settings, &style);
  EXPECT_EQ(style.trail, kSeriesColors[0]);
  EXPECT_EQ(style.robot, kSeriesColors[0]);
  EXPECT_EQ(style.reference_pose, kReferenceColor);
  for (int i = 0; i < kMaxComparedRuns; ++i) {
    EXPECT_EQ(kComparedRunColors[i], kSeriesColors[i + 1]);
  }
  settings.colors["trail"] = 0x112233ff;
  FrameStyle chosen = MakeFrameStyle(settings, 0.0);
  UseRunColors(settings, &chosen);
  EXPECT_EQ(chosen.trail, (Color{0x11, 0x22, 0x33, 0xff}));
  EXPECT_EQ(chosen.robot, kSeriesColors[0]);
}

// Narrow images drop the v and ω columns of the runs' rows before their
// text gets too small to read.
TEST(FrameSceneTest, NarrowImagesKeepTheRunRowsLegible) {
  const World world = DefaultWorld();
  const TrajectoryRecord main = TwoStepRecord({0.0, 0.0, 0.0});
  const TrajectoryRecord other = TwoStepRecord({0.5, 0.5, 0.0});
  for (int width : {800, 300}) {
    FrameStyle style;
    style.width_px = style.height_px = width;
    style.font_size_px = std::min(14.0, width / 32.0);
    style.label = "a rather long name";
    style.compared = {{&other, "other", kComparedRunColors[0]}};
    FitFrameStyleToData(world, main, &style);
    EXPECT_EQ(style.run_row_controls, width == 800);
    // Every text of the rows ends inside the image.
    const TextMetrics metrics;
    for (const RecordedCall& call :
         Calls(BuildFrameScene(world, main, 1, style))) {
      if (call.kind != RecordedCall::Kind::kText ||
          call.anchor != TextAnchor::kTopLeft) {
        continue;
      }
      EXPECT_LE(call.points[0].x + metrics.WidthPx(call.text, call.size), width)
          << call.text << " at width " << width;
    }
  }
}

// A grid: a panel per run in ceil(sqrt(n)) columns, on the same axes and
// one clock, each panel exactly its run's frame alone; frames drawn in turn
// on several threads equal frames drawn alone.
TEST(GridAnimationTest, PanelsAreEachRunsFrameOnSharedAxes) {
  const World world = DefaultWorld();
  TrajectoryRecord a, b, c;
  for (int k = 0; k <= 30; ++k) {
    TrajectorySample s;
    s.step = k;
    s.t_seconds = 0.5 * k;
    s.pose = {-2.0 + 0.1 * k, 0.5, 0.0};
    s.reference = s.pose;
    a.samples.push_back(s);
    if (k <= 20) {  // ends at 10 s
      s.pose = {0.5, -2.0 + 0.1 * k, 1.5708};
      b.samples.push_back(s);
    }
    s.t_seconds = 0.8 * k;                  // to 24 s, beyond the others
    s.pose = {4.0 - 0.1 * k, 4.0, 3.1416};  // leaves the arena
    c.samples.push_back(s);
  }
  RenderSettings settings;
  settings.width_px = 400;
  settings.height_px = 300;
  const GridLayout layout(world,
                          {{&a, "a", Color{255, 127, 14, 255}},
                           {&b, "b", kComparedRunColors[0]},
                           {&c, "c", kComparedRunColors[1]}},
                          settings, 0.0);
  EXPECT_EQ(layout.columns(), 2);
  EXPECT_EQ(layout.rows(), 2);
  EXPECT_EQ(layout.panel_width_px(), 200);
  EXPECT_EQ(layout.panel_height_px(), 150);
  // The clock: a's 31 samples, then c's later ones (15.2 s ... 24 s).
  EXPECT_EQ(layout.frame_count(), 31 + 12);
  // Past its end b stays at its last sample, greyed.
  EXPECT_EQ(layout.PanelFrame(1, 10), 10);
  EXPECT_GT(layout.PanelFrame(1, 25), static_cast<int>(b.samples.size()) - 1);
  EXPECT_EQ(MainSampleOfFrame(b, layout.PanelFrame(1, 25)), 20);
  // c at a's time 2.5 s: its sample at 2.4 s.
  EXPECT_EQ(layout.PanelFrame(2, 5), 3);
  // The same axes in every panel, holding every run (c leaves the arena).
  const std::vector<const TrajectoryRecord*> records = {&a, &b, &c};
  const Viewport first = FrameViewport(world, a, layout.panel_style(0));
  EXPECT_GT(first.x_max, 4.0);
  for (int i = 1; i < 3; ++i) {
    const Viewport view =
        FrameViewport(world, *records[i], layout.panel_style(i));
    EXPECT_DOUBLE_EQ(view.x_min, first.x_min);
    EXPECT_DOUBLE_EQ(view.x_max, first.x_max);
    EXPECT_DOUBLE_EQ(view.y_max, first.y_max);
  }
  // Each panel is its run's frame alone (but for the separating lines).
  const int frame = 36;
  const ImageRgba grid = RenderGridFrame(world, layout, frame);
  ASSERT_EQ(grid.width, 400);
  for (int i = 0; i < 3; ++i) {
    const ImageRgba alone = RenderFrame(
        world, *records[i], layout.PanelFrame(i, frame), layout.panel_style(i));
    const int x0 = (i % 2) * 200, y0 = (i / 2) * 150;
    int differ = 0;
    for (int y = 0; y < 149; ++y) {
      for (int x = 0; x < 199; ++x) {
        differ += alone.At(x, y) != grid.At(x0 + x, y0 + y);
      }
    }
    EXPECT_EQ(differ, 0) << "panel " << i;
  }
  // The fourth cell is empty.
  EXPECT_EQ(grid.At(300, 220), layout.panel_style(0).background);
  for (int threads : {1, 2}) {
    AnimationOptions options;
    options.threads = threads;
    options.stride = 5;
    KeepingSink sink(2);
    RenderGridAnimation(world, layout, options, &sink);
    const std::vector<int> frames = AnimationSteps(layout.frame_count(), 5);
    ASSERT_EQ(sink.frames.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      EXPECT_EQ(RenderGridFrame(world, layout, frames[i]).pixels,
                sink.frames[i].pixels)
          << "frame " << frames[i] << " on " << threads << " threads";
    }
  }
}

TEST(AnimationStepsTest, TheCostCheckCountsTheFramesThatAreDrawn) {
  // CheckAnimationCost (the core, before a run) counts frames without the
  // renderer: the same count for every length and stride.
  for (int samples = 0; samples < 60; ++samples) {
    for (int stride = 1; stride < 12; ++stride) {
      EXPECT_EQ(AnimationFrameCount(samples, stride),
                static_cast<int>(AnimationSteps(samples, stride).size()))
          << samples << " samples, stride " << stride;
    }
  }
}

}  // namespace
}  // namespace safetrack
