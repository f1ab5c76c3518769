#include "src/snapshot/snapshot_check.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "render/animation/animation.h"
#include "render/animation/frame_scene.h"
#include "render/animation/frame_sink.h"
#include "render/cairo/cairo_renderer.h"
#include "render/codec/gif_reader.h"
#include "render/codec/png_io.h"
#include "render/report/report_document.h"
#include "render/snapshot/snapshot_diff.h"
#include "render/snapshot/snapshot_image_files.h"
#include "render/snapshot/snapshot_overlay.h"
#include "render/snapshot/snapshot_page.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/markup_escape.h"
#include "src/run/run_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/trajectory.h"
#include "src/snapshot/snapshot_report.h"

namespace safetrack {
namespace {
namespace fs = std::filesystem;

const SnapshotImages& Images() {
  static const SnapshotImageFiles images;
  return images;
}

class SnapshotCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("snapshot_check_test." + std::to_string(::getpid()) + "." +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    scenario_ = DefaultScenario();
    scenario_.controller = ControllerKind::kP;
    SetSteps(40, &scenario_);
    run_ = RunScenario(scenario_, false);
    settings_.width_px = 240;
    settings_.height_px = 240;
  }
  void TearDown() override { fs::remove_all(root_); }

  ImageRgba Frame(const TrajectoryRecord& record) const {
    return RenderFrame(scenario_.world, record, 20,
                       MakeFrameStyle(settings_, 0.0));
  }
  // The animation of every tenth step, as a GIF.
  void WriteGif(const fs::path& path, const TrajectoryRecord& record) const {
    const AnimationOptions options{10, 15.0, 0, 1, false};
    const auto sink = MakeFrameSink(path.string());
    RenderAnimation(scenario_.world, record, MakeFrameStyle(settings_, 0.0),
                    options, sink.get());
  }
  // A run folder with the trajectory, metrics and the frame of step 20.
  std::string WriteRun(const std::string& name, const TrajectoryRecord& record,
                       const Metrics& metrics) const {
    const fs::path folder = root_ / name;
    WriteFileAtomically((folder / "trajectory.csv").string(),
                        FormatTrajectoryCsv(record));
    WriteFileAtomically((folder / "metrics.json").string(),
                        FormatMetricsJson(metrics));
    WritePng((folder / "frame_0020.png").string(), Frame(record));
    return folder.string();
  }

  fs::path root_;
  Scenario scenario_;
  RunOutcome run_;
  RenderSettings settings_;
};

TEST_F(SnapshotCheckTest, IdenticalFoldersMatch) {
  const std::string golden = WriteRun("golden", run_.record, run_.metrics);
  const std::string fresh = WriteRun("new", run_.record, run_.metrics);
  const SnapshotCheckResult result =
      CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images());
  EXPECT_EQ(result.status(), SnapshotStatus::kMatch);
  ASSERT_EQ(result.files.size(), 3u);
  EXPECT_EQ(result.files[0].name, "frame_0020.png");
  EXPECT_TRUE(result.diff_folder.empty());
  EXPECT_FALSE(fs::exists(fresh + ".snapshot-diff"));
}

TEST_F(SnapshotCheckTest, MovedRobotFailsAndWritesTheDiffFigures) {
  TrajectoryRecord moved = run_.record;
  moved.samples[20].pose.x += 0.05;  // 5 cm: under two pixels at 240 px
  const ImageDifference d =
      MeasureImageDifference(Frame(run_.record), Frame(moved), 48);
  EXPECT_GT(d.differing_fraction, ImageTolerance().max_differing_fraction);

  const std::string golden = WriteRun("golden", run_.record, run_.metrics);
  const std::string fresh = WriteRun("new", moved, run_.metrics);
  const SnapshotCheckResult result =
      CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images());
  EXPECT_EQ(result.status(), SnapshotStatus::kDiffer);
  EXPECT_EQ(result.diff_folder, fresh + ".snapshot-diff");
  for (const char* file :
       {"frame_0020.png.diff.png", "frame_0020.png.side_by_side.png",
        "trajectory.csv.overlay.png"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(result.diff_folder) / file))
        << file;
  }
  const ImageRgba side =
      ReadPng((fs::path(result.diff_folder) / "frame_0020.png.side_by_side.png")
                  .string());
  EXPECT_GT(side.width, 3 * 240);
  EXPECT_EQ(result.files[2].name, "trajectory.csv");
  EXPECT_NE(result.files[2].summary.find("step 20 in x"), std::string::npos)
      << result.files[2].summary;
}

// Records the world the overlay is drawn in; compares no image.
class WorldRecordingImages final : public SnapshotImages {
 public:
  ImageFileComparison CompareImageFiles(const std::string&, const std::string&,
                                        const ImageTolerance&,
                                        bool) const override {
    return {};
  }
  std::string TrajectoryOverlayPng(const TrajectoryRecord&,
                                   const TrajectoryRecord&, const World* world,
                                   long long) const override {
    calls++;
    drawn = world != nullptr ? std::optional<World>(*world) : std::nullopt;
    return "png";
  }
  mutable int calls = 0;
  mutable std::optional<World> drawn;
};

// The overlay shows the world of the run's own scenario.toml (the new
// run's, else the golden's) and, when neither folder has one, no world at
// all: never the default course's arena and obstacles.
TEST_F(SnapshotCheckTest, TheOverlayDrawsTheRunsOwnWorldOrNone) {
  TrajectoryRecord moved = run_.record;
  moved.samples[20].pose.x += 0.05;
  for (const char* name : {"golden", "new"}) {
    WriteFileAtomically(
        (root_ / name / "trajectory.csv").string(),
        FormatTrajectoryCsv(name == std::string("golden") ? run_.record
                                                          : moved));
  }
  const std::string golden = (root_ / "golden").string();
  const std::string fresh = (root_ / "new").string();
  WorldRecordingImages images;
  CheckSnapshot(golden, fresh, SnapshotCheckOptions(), images);
  ASSERT_EQ(images.calls, 1);
  EXPECT_FALSE(images.drawn.has_value());

  Scenario elsewhere = scenario_;
  elsewhere.world.obstacles = {{10.0, 5.0, 0.7}};
  WriteFileAtomically((root_ / "golden" / "scenario.toml").string(),
                      FormatScenarioToml(elsewhere));
  CheckSnapshot(golden, fresh, SnapshotCheckOptions(), images);
  ASSERT_TRUE(images.drawn.has_value());
  ASSERT_EQ(images.drawn->obstacles.size(), 1u);
  EXPECT_EQ(images.drawn->obstacles[0].center_x, 10.0);

  // The figure itself: with a world, its arena and obstacles; without,
  // neither, and axes that fit the paths rather than an arena.
  const Figure with =
      TrajectoryOverlayFigure(run_.record, moved, &elsewhere.world, 20);
  const Figure without =
      TrajectoryOverlayFigure(run_.record, moved, nullptr, 20);
  const auto labels = [](const Figure& figure) {
    std::vector<std::string> out;
    for (const LineSeries& line : figure.axes[0].lines)
      out.push_back(line.label);
    return out;
  };
  EXPECT_EQ(labels(with),
            (std::vector<std::string>{"arena", "reference", "golden", "new"}));
  EXPECT_EQ(with.axes[0].circles.size(), 1u);
  EXPECT_EQ(labels(without),
            (std::vector<std::string>{"reference", "golden", "new"}));
  EXPECT_TRUE(without.axes[0].circles.empty());
  EXPECT_EQ(without.axes[0].x_label, "x (m)");
  ASSERT_EQ(without.axes[0].scatters.size(), 1u);  // the divergence rings
  EXPECT_EQ(without.axes[0].scatters[0].x[0], run_.record.samples[20].pose.x);
  EXPECT_EQ(without.axes[0].scatters[0].x[1], moved.samples[20].pose.x);
}

// A later check that matches removes the diff figures an earlier mismatch
// left (they would say the run still differs), and keeps anything else.
TEST_F(SnapshotCheckTest, AMatchRemovesStaleDiffFigures) {
  TrajectoryRecord moved = run_.record;
  moved.samples[20].pose.x += 0.05;
  const std::string golden = WriteRun("golden", run_.record, run_.metrics);
  const std::string fresh = WriteRun("new", moved, run_.metrics);
  const std::string diffs = fresh + ".snapshot-diff";
  ASSERT_EQ(
      CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images()).status(),
      SnapshotStatus::kDiffer);
  WriteFileAtomically(diffs + "/report.txt", "the earlier report\n");
  ASSERT_TRUE(fs::is_regular_file(diffs + "/frame_0020.png.diff.png"));
  // The run is fixed: a match clears the folder and says so.
  WriteRun("new", run_.record, run_.metrics);
  const SnapshotCheckResult fixed =
      CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images());
  EXPECT_EQ(fixed.status(), SnapshotStatus::kMatch);
  EXPECT_EQ(fixed.removed_diff_folder, diffs);
  EXPECT_FALSE(fs::exists(diffs));
  EXPECT_NE(FormatSnapshotReport(fixed, false).find("removed the stale diff"),
            std::string::npos);
  // A file of the user's own in the folder stays, and so does the folder.
  WriteRun("new", moved, run_.metrics);
  CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images());
  WriteFileAtomically(diffs + "/notes.txt", "mine\n");
  WriteRun("new", run_.record, run_.metrics);
  CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images());
  EXPECT_EQ(ReadFile(diffs + "/notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(diffs + "/frame_0020.png.diff.png"));
  // Without diffs asked for, nothing is touched.
  WriteRun("new", moved, run_.metrics);
  CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images());
  WriteRun("new", run_.record, run_.metrics);
  SnapshotCheckOptions quiet;
  quiet.write_diffs = false;
  EXPECT_TRUE(CheckSnapshot(golden, fresh, quiet, Images())
                  .removed_diff_folder.empty());
  EXPECT_TRUE(fs::exists(diffs + "/frame_0020.png.diff.png"));
}

TEST_F(SnapshotCheckTest, AntialiasingJitterPasses) {
  // Every world edge of the frame moved by an eighth of a pixel changes the
  // coverage of every antialiased pixel by up to 32 levels, more than
  // another Cairo or pixman build does (their sampling grids differ by a
  // few levels); and random noise of up to 20 levels on every edge pixel.
  const ImageRgba golden = Frame(run_.record);
  FrameStyle style = MakeFrameStyle(settings_, 0.0);
  Scene scene = BuildFrameScene(scenario_.world, run_.record, 20, style);
  const double metres_per_pixel =
      1.0 / ViewTransform(scene.view, scene.width_px, scene.height_px)
                .pixels_per_metre();
  scene.view.x_min -= 0.125 * metres_per_pixel;
  scene.view.x_max -= 0.125 * metres_per_pixel;
  CairoRenderer renderer;
  RenderScene(scene, &renderer);  // text stays: it is in screen space
  const ImageRgba shifted = renderer.TakeImage();
  const ImageDifference shift =
      MeasureImageDifference(golden, shifted, ImageTolerance().pixel_threshold);
  EXPECT_LE(shift.differing_fraction, ImageTolerance().max_differing_fraction)
      << "largest " << shift.largest;
  EXPECT_GT(shift.largest, 0);

  ImageRgba noisy = golden;
  std::mt19937 random(3);
  std::uniform_int_distribution<int> level(-20, 20);
  for (int y = 1; y + 1 < golden.height; ++y) {
    for (int x = 1; x + 1 < golden.width; ++x) {
      if (golden.At(x, y) == golden.At(x + 1, y) &&
          golden.At(x, y) == golden.At(x, y + 1)) {
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        std::uint8_t& v = noisy.pixels[4u * (y * golden.width + x) + c];
        v = static_cast<std::uint8_t>(std::clamp(v + level(random), 0, 255));
      }
    }
  }
  const ImageDifference noise =
      MeasureImageDifference(golden, noisy, ImageTolerance().pixel_threshold);
  EXPECT_EQ(noise.differing_pixels, 0);
  EXPECT_GT(noise.largest, 0);
}

TEST_F(SnapshotCheckTest, MissingFileCannotBeCompared) {
  const std::string golden = WriteRun("golden", run_.record, run_.metrics);
  const std::string fresh = WriteRun("new", run_.record, run_.metrics);
  fs::remove(fs::path(fresh) / "metrics.json");
  const SnapshotCheckResult result =
      CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images());
  EXPECT_EQ(result.status(), SnapshotStatus::kError);
  EXPECT_NE(result.files[1].summary.find("missing file"), std::string::npos);
  EXPECT_THROW(CheckSnapshot((root_ / "nothing").string(), fresh,
                             SnapshotCheckOptions(), Images()),
               InputError);
}

TEST_F(SnapshotCheckTest, GifFramesAreCompared) {
  const fs::path golden = root_ / "golden.gif";
  const fs::path fresh = root_ / "new.gif";
  TrajectoryRecord moved = run_.record;
  for (int k = 30; k <= 40; ++k) moved.samples[k].pose.y += 0.3;
  WriteGif(golden, run_.record);
  WriteGif(fresh, moved);
  const ImageFileComparison same = Images().CompareImageFiles(
      golden.string(), golden.string(), ImageTolerance(), true);
  EXPECT_TRUE(same.matches);
  EXPECT_EQ(same.golden_frames, 5);
  EXPECT_TRUE(same.diff_png.empty());
  const ImageFileComparison c = Images().CompareImageFiles(
      golden.string(), fresh.string(), ImageTolerance(), true);
  EXPECT_FALSE(c.matches);
  EXPECT_GE(c.worst_frame, 3);
  for (const std::string* png :
       {&c.golden_png, &c.fresh_png, &c.diff_png, &c.side_by_side_png}) {
    EXPECT_EQ(png->substr(1, 3), "PNG");
  }
  EXPECT_TRUE(Images()
                  .CompareImageFiles(golden.string(), fresh.string(),
                                     ImageTolerance(), false)
                  .diff_png.empty());
}

// The comparison streams the GIFs, comparing again only what changed in
// each frame; decoding every frame of both and comparing each whole must
// give the same verdict, worst frame, fractions and largest difference,
// and the diff figures must show that worst frame.
TEST_F(SnapshotCheckTest, StreamedGifComparisonEqualsWholeFrames) {
  const fs::path golden = root_ / "golden.gif";
  const fs::path fresh = root_ / "new.gif";
  TrajectoryRecord moved = run_.record;
  for (int k = 12; k <= 40; ++k) moved.samples[k].pose.x += 0.01 * (k - 11);
  WriteGif(golden, run_.record);
  WriteGif(fresh, moved);
  const DecodedGif a = ReadGif(golden.string());
  const DecodedGif b = ReadGif(fresh.string());
  ASSERT_EQ(a.frames.size(), b.frames.size());
  ImageTolerance tolerance;
  tolerance.pixel_threshold = 10;
  long long worst_pixels = -1;
  int worst_frame = 0, largest = 0, largest_frame = 0;
  ImageDifference worst, at_largest;
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    const ImageDifference d =
        MeasureImageDifference(a.frames[f], b.frames[f], 10);
    if (d.differing_pixels > worst_pixels) {
      worst_pixels = d.differing_pixels;
      worst_frame = static_cast<int>(f);
      worst = d;
    }
    if (d.largest > largest) {
      largest = d.largest;
      largest_frame = static_cast<int>(f);
      at_largest = d;
    }
  }
  ASSERT_GT(worst_pixels, 0);
  const ImageFileComparison c = Images().CompareImageFiles(
      golden.string(), fresh.string(), tolerance, true);
  EXPECT_FALSE(c.matches);
  EXPECT_EQ(c.worst_frame, worst_frame);
  EXPECT_EQ(c.worst_fraction, worst.differing_fraction);
  EXPECT_EQ(c.largest_difference, largest);
  EXPECT_EQ(c.largest_frame, largest_frame);
  EXPECT_EQ(c.largest_x, at_largest.largest_x);
  EXPECT_EQ(c.largest_y, at_largest.largest_y);
  EXPECT_EQ(
      DecodePng(c.diff_png, "diff").pixels,
      MakeDiffImage(a.frames[worst_frame], b.frames[worst_frame], 10).pixels);
  EXPECT_EQ(DecodePng(c.golden_png, "golden").pixels,
            a.frames[worst_frame].pixels);
  EXPECT_EQ(DecodePng(c.fresh_png, "new").pixels, b.frames[worst_frame].pixels);
  // A copy (same bytes, another file) matches without its pixels decoded;
  // its sizes and frames are still read.
  const fs::path copy = root_ / "copy.gif";
  fs::copy_file(golden, copy);
  const ImageFileComparison same = Images().CompareImageFiles(
      golden.string(), copy.string(), tolerance, true);
  EXPECT_TRUE(same.matches);
  EXPECT_EQ(same.fresh_frames, static_cast<int>(a.frames.size()));
  EXPECT_EQ(same.fresh_width, 240);
  EXPECT_EQ(same.largest_difference, 0);
}

TEST_F(SnapshotCheckTest, UpdateThenCheckPasses) {
  TrajectoryRecord timed = run_.record;
  for (TrajectorySample& s : timed.samples) s.solve_us = 3.0;
  Metrics metrics = run_.metrics;
  metrics.wall_s = 0.5;
  TrajectoryRecord moved = run_.record;
  moved.samples[5].pose.x += 0.2;
  const std::string golden = WriteRun("golden", moved, run_.metrics);
  WriteFileAtomically((fs::path(golden) / "snapshot.toml").string(),
                      "[image]\npixel_threshold = 40\n");
  const std::string fresh = WriteRun("new", timed, metrics);
  EXPECT_EQ(
      CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images()).status(),
      SnapshotStatus::kDiffer);
  const std::vector<std::string> written =
      UpdateSnapshot(golden, fresh, LoadSnapshotOptions(golden));
  EXPECT_EQ(written.size(), 3u);
  EXPECT_EQ(
      CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images()).status(),
      SnapshotStatus::kMatch);
  EXPECT_TRUE(fs::is_regular_file(fs::path(golden) / "snapshot.toml"));
  const std::string csv =
      ReadFile((fs::path(golden) / "trajectory.csv").string());
  EXPECT_EQ(csv, FormatTrajectoryCsv(run_.record));  // no timing
  EXPECT_EQ(ReadFile((fs::path(golden) / "metrics.json").string()),
            FormatMetricsJson(run_.metrics));
  for (const auto& entry : fs::directory_iterator(root_)) {
    EXPECT_EQ(entry.path().filename().string().find(".golden.update"),
              std::string::npos);
  }
}

// Two runs of the same command differ in their manifest (run.json: the
// command line and the hashes of timing-dependent files) and in the
// solve-time figure: neither is compared or stored by default, and
// IncludeTiming brings the figure (and the timing columns) back.
TEST_F(SnapshotCheckTest, TheManifestAndTimingFiguresAreLeftOutByDefault) {
  const std::string golden = WriteRun("golden", run_.record, run_.metrics);
  const std::string fresh = WriteRun("new", run_.record, run_.metrics);
  WriteFileAtomically((fs::path(golden) / "run.json").string(),
                      "{\"command\": \"run --out golden\"}\n");
  WriteFileAtomically((fs::path(fresh) / "run.json").string(),
                      "{\"command\": \"run --out new\"}\n");
  TrajectoryRecord moved = run_.record;
  moved.samples[5].pose.x += 0.3;
  WritePng((fs::path(golden) / "figures/solve_time.png").string(),
           Frame(run_.record));
  WritePng((fs::path(fresh) / "figures/solve_time.png").string(), Frame(moved));
  const SnapshotCheckResult result =
      CheckSnapshot(golden, fresh, SnapshotCheckOptions(), Images());
  EXPECT_EQ(result.status(), SnapshotStatus::kMatch);
  EXPECT_EQ(result.files.size(), 3u);  // trajectory, metrics, frame
  EXPECT_TRUE(result.not_in_golden.empty());

  SnapshotCheckOptions with_timing;
  with_timing.write_diffs = false;
  with_timing.tolerances.IncludeTiming();
  EXPECT_FALSE(with_timing.tolerances.StripsTiming());
  EXPECT_EQ(CheckSnapshot(golden, fresh, with_timing, Images()).status(),
            SnapshotStatus::kDiffer);

  // snapshot update stores neither by default; with timing, the figure.
  const std::string stored = (root_ / "stored").string();
  const std::vector<std::string> names =
      UpdateSnapshot(stored, fresh, SnapshotOptions{});
  EXPECT_EQ(names.size(), 3u);
  EXPECT_FALSE(fs::exists(fs::path(stored) / "run.json"));
  EXPECT_FALSE(fs::exists(fs::path(stored) / "figures/solve_time.png"));
  UpdateSnapshot(stored, fresh, with_timing.tolerances);
  EXPECT_TRUE(fs::exists(fs::path(stored) / "figures/solve_time.png"));
  EXPECT_FALSE(fs::exists(fs::path(stored) / "run.json"));

  // snapshot.toml's [files] ignore replaces the list: the manifest compared.
  WriteFileAtomically((fs::path(golden) / "snapshot.toml").string(),
                      "[files]\nignore = [\"figures/*\"]\n");
  SnapshotCheckOptions from_file;
  from_file.write_diffs = false;
  from_file.tolerances = LoadSnapshotOptions(golden);
  const SnapshotCheckResult manifest =
      CheckSnapshot(golden, fresh, from_file, Images());
  EXPECT_EQ(manifest.status(), SnapshotStatus::kDiffer);
  EXPECT_EQ(manifest.files.size(), 4u);
}

TEST(SnapshotReportTest, JunitCountsAndEscapes) {
  SnapshotCheckResult result;
  result.golden = "g";
  result.fresh = "n";
  SnapshotFileResult ok;
  ok.name = "a.csv";
  SnapshotFileResult differs;
  differs.name = "b<&>.png";
  differs.kind = SnapshotKind::kImage;
  differs.status = SnapshotStatus::kDiffer;
  differs.summary = "0.5% \"differ\"";
  SnapshotFileResult error;
  error.name = "c.json";
  error.status = SnapshotStatus::kError;
  error.summary = "missing file: n/c.json";
  result.files = {ok, differs, error};
  const std::string xml = FormatJunitXml(result, "snapshot g");
  EXPECT_NE(xml.find("tests=\"3\" failures=\"1\" errors=\"1\""),
            std::string::npos);
  EXPECT_NE(xml.find("name=\"b&lt;&amp;&gt;.png\""), std::string::npos);
  EXPECT_NE(xml.find("message=\"0.5% &quot;differ&quot;\""), std::string::npos);
  EXPECT_EQ(xml.find("b<&>"), std::string::npos);
  EXPECT_EQ(EscapeXml(std::string("a\x01'b")), "a?&apos;b");
  EXPECT_EQ(xml.find("review page"), std::string::npos);
  // With the review page, each failing case links its own section.
  const std::string linked =
      FormatJunitXml(result, "snapshot g", "out/review/index.html");
  EXPECT_NE(linked.find("review page: out/review/index.html#file-2\n"),
            std::string::npos);
  EXPECT_NE(linked.find("review page: out/review/index.html#file-3\n"),
            std::string::npos);
  EXPECT_EQ(linked.find("#file-1"), std::string::npos);  // a match
  EXPECT_NE(linked.find("<system-out>[[ATTACHMENT|out/review/index.html]]"
                        "</system-out>"),
            std::string::npos);
  // The page escapes what the files say, and puts the failing files first.
  const std::string page = FormatSnapshotPage(result);
  EXPECT_EQ(page.find("b<&>"), std::string::npos);
  EXPECT_NE(page.find("b&lt;&amp;&gt;.png"), std::string::npos);
  EXPECT_LT(page.find("<section id=\"file-3\""),
            page.find("<section id=\"file-2\""));
  EXPECT_LT(page.find("<section id=\"file-2\""),
            page.find("<section id=\"file-1\""));
}

// The review page of a real mismatch: the failing files first, each with
// its table and images, every image a PNG embedded in the page, nothing
// fetched from elsewhere and no script.
TEST_F(SnapshotCheckTest, TheReviewPageShowsEachMismatch) {
  TrajectoryRecord moved = run_.record;
  for (int k = 15; k <= 40; ++k) moved.samples[k].pose.x += 0.05;
  const std::string golden = WriteRun("golden", run_.record, run_.metrics);
  const std::string fresh = WriteRun("new", moved, run_.metrics);
  SnapshotCheckOptions options;
  options.write_diffs = false;
  options.keep_figures = true;
  const SnapshotCheckResult result =
      CheckSnapshot(golden, fresh, options, Images());
  ASSERT_EQ(result.files.size(), 3u);  // frame_0020.png, metrics, trajectory
  EXPECT_FALSE(fs::exists(fresh + ".snapshot-diff"));
  const SnapshotFileResult& frame = result.files[0];
  ASSERT_EQ(frame.status, SnapshotStatus::kDiffer);
  std::vector<std::string> roles;
  for (const SnapshotFigure& figure : frame.figures)
    roles.push_back(figure.role);
  EXPECT_EQ(roles, (std::vector<std::string>{"golden", "new", "diff"}));
  const SnapshotFileResult& trajectory = result.files[2];
  ASSERT_EQ(trajectory.status, SnapshotStatus::kDiffer);
  ASSERT_EQ(trajectory.figures.size(), 1u);
  EXPECT_EQ(trajectory.figures[0].role, "overlay");
  ASSERT_GE(trajectory.table.size(), 2u);
  EXPECT_EQ(trajectory.table[0][0], "column");
  EXPECT_EQ(trajectory.table[1][0], "x");
  EXPECT_EQ(trajectory.table[1][7], "15");  // the first step out

  const std::string page = FormatSnapshotPage(result);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("://"), std::string::npos);  // no outside resource
  // metrics.json matches: its section comes after both failing files.
  EXPECT_LT(page.find("<section id=\"file-3\""),
            page.find("<section id=\"file-2\""));
  EXPECT_LT(page.find("<section id=\"file-1\""),
            page.find("<section id=\"file-2\""));
  int images = 0;
  for (std::size_t at = page.find("<img "); at != std::string::npos;
       at = page.find("<img ", at + 1)) {
    const std::string prefix = "src=\"data:image/png;base64,";
    const std::size_t src = page.find(prefix, at);
    ASSERT_NE(src, std::string::npos);
    const std::size_t end = page.find('"', src + prefix.size());
    std::string bytes;
    ASSERT_TRUE(DecodeBase64(
        page.substr(src + prefix.size(), end - src - prefix.size()), &bytes));
    EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n");
    ++images;
  }
  EXPECT_EQ(images, 4);  // golden, new, diff of the frame; the overlay
  EXPECT_NE(page.find("<th>largest |Δ|</th>"), std::string::npos);
}

}  // namespace
}  // namespace safetrack
