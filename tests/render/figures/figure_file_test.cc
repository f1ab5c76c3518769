// Figure files: the PNG's size follows the DPI, the vector files are what
// CairoVectorRenderer writes, WriteFigureFiles writes exactly the requested
// files (complete, no temporaries left), and bad settings are InputErrors
// that say what is wrong.
#include "render/figures/figure_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include "render/codec/png_io.h"
#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

constexpr Color kWhite{255, 255, 255, 255};
constexpr Color kRed{214, 39, 40, 255};

// 200 x 100 points with a red square at (10, 10) ... (30, 30) points.
Scene FigureScene() {
  Scene scene;
  scene.width_px = 200;
  scene.height_px = 100;
  PathItem square;
  square.points = {{10, 10}, {30, 10}, {30, 30}, {10, 30}};
  square.closed = true;
  square.fill = kRed;
  square.space = Space::kScreen;
  TextItem label;
  label.position = {100, 50};
  label.text = "Clearance [m]";
  label.size_px = 10;
  label.anchor = TextAnchor::kCenter;
  scene.items = {square, label};
  return scene;
}

FigureFileOptions Options(double dpi) {
  FigureFileOptions options;
  options.dpi = dpi;
  options.title = "Clearance";
  return options;
}

ImageRgba RenderPng(double dpi) {
  return DecodePng(
      RenderFigureBytes(FigureScene(), FigureFormat::kPng, Options(dpi)),
      "figure.png");
}

TEST(FigureFileTest, PngPixelsFollowTheDpi) {
  const ImageRgba at72 = RenderPng(72);
  EXPECT_EQ(at72.width, 200);
  EXPECT_EQ(at72.height, 100);
  const ImageRgba at144 = RenderPng(144);
  EXPECT_EQ(at144.width, 400);
  EXPECT_EQ(at144.height, 200);
  // The drawing scales with it: the square covers 20 ... 60 pixels.
  EXPECT_EQ(at144.At(21, 21), kRed);
  EXPECT_EQ(at144.At(58, 58), kRed);
  EXPECT_EQ(at144.At(62, 40), kWhite);
  EXPECT_EQ(at144.At(18, 40), kWhite);
  const ImageRgba at150 = RenderPng(150);  // 416.67 x 208.33, rounded
  EXPECT_EQ(at150.width, 417);
  EXPECT_EQ(at150.height, 208);
}

TEST(FigureFileTest, EveryFormatIsReproducible) {
  for (const FigureFormat format :
       {FigureFormat::kPng, FigureFormat::kSvg, FigureFormat::kPdf}) {
    EXPECT_EQ(RenderFigureBytes(FigureScene(), format, Options(150)),
              RenderFigureBytes(FigureScene(), format, Options(150)))
        << FigureFormatExtension(format);
  }
  const std::string svg =
      RenderFigureBytes(FigureScene(), FigureFormat::kSvg, Options(150));
  EXPECT_NE(svg.find("<title>Clearance</title>"), std::string::npos);
  EXPECT_NE(svg.find("<desc>Clearance [m]</desc>"), std::string::npos);
  const std::string pdf =
      RenderFigureBytes(FigureScene(), FigureFormat::kPdf, Options(150));
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 200 100 ]"), std::string::npos);
}

void ExpectInputError(double dpi, const std::string& says) {
  try {
    RenderFigureBytes(FigureScene(), FigureFormat::kPng, Options(dpi));
    ADD_FAILURE() << "no error for dpi " << dpi;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(FigureFileTest, BadDpiIsAnInputErrorSayingTheRange) {
  for (const double dpi :
       {0.0, 9.9, 1200.5, -72.0, std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity()}) {
    ExpectInputError(dpi, "figure dpi must be within 10 ... 1200");
  }
  // Vector files have no pixels, so the DPI does not matter to them.
  EXPECT_NO_THROW(
      RenderFigureBytes(FigureScene(), FigureFormat::kSvg, Options(0)));
}

TEST(FigureFileTest, TooManyPixelsIsAnInputErrorSayingTheLimit) {
  Scene wide = FigureScene();
  wide.width_px = 5000;  // 10417 pixels at 150 dpi
  try {
    RenderFigureBytes(wide, FigureFormat::kPng, Options(150));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("8192"), std::string::npos)
        << e.what();
  }
  Scene empty = FigureScene();
  empty.height_px = 0;
  EXPECT_THROW(RenderFigureBytes(empty, FigureFormat::kPdf, Options(150)),
               InputError);
}

class WriteFigureFilesTest : public testing::Test {
 protected:
  void SetUp() override {
    folder_ =
        fs::temp_directory_path() /
        ("safetrack_figure_file_test_" + std::to_string(::getpid()) + "_" +
         testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::set<std::string> Listing() const {
    std::set<std::string> names;
    if (!fs::exists(folder_)) return names;
    for (const auto& entry : fs::directory_iterator(folder_)) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }

  fs::path folder_;
};

TEST_F(WriteFigureFilesTest, WritesExactlyTheRequestedFiles) {
  const std::string stem = (folder_ / "clearance").string();
  const std::vector<std::string> paths =
      WriteFigureFiles(FigureScene(), stem, Options(144));
  EXPECT_EQ(paths, (std::vector<std::string>{stem + ".png", stem + ".svg",
                                             stem + ".pdf"}));
  EXPECT_EQ(Listing(), (std::set<std::string>{"clearance.png", "clearance.svg",
                                              "clearance.pdf"}));
  EXPECT_EQ(ReadFile(stem + ".pdf"),
            RenderFigureBytes(FigureScene(), FigureFormat::kPdf, Options(144)));
  EXPECT_EQ(ReadPng(stem + ".png").width, 400);

  FigureFileOptions svg_only = Options(144);
  svg_only.formats = {FigureFormat::kSvg, FigureFormat::kSvg};
  const std::string other = (folder_ / "other").string();
  EXPECT_EQ(WriteFigureFiles(FigureScene(), other, svg_only),
            (std::vector<std::string>{other + ".svg"}));
  EXPECT_EQ(Listing().count("other.svg"), 1u);
  EXPECT_EQ(Listing().size(), 4u);
}

TEST_F(WriteFigureFilesTest, BadDpiWritesNothing) {
  EXPECT_THROW(
      WriteFigureFiles(FigureScene(), (folder_ / "f").string(), Options(5000)),
      InputError);
  EXPECT_TRUE(Listing().empty());
}

TEST_F(WriteFigureFilesTest, UnwritablePathIsAnInputErrorNamingIt) {
  fs::create_directories(folder_);
  std::ofstream(folder_ / "file") << "not a folder";
  const std::string stem = (folder_ / "file" / "figure").string();
  try {
    WriteFigureFiles(FigureScene(), stem, Options(72));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(folder_.string()), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(Listing(), std::set<std::string>{"file"});
}

}  // namespace
}  // namespace safetrack
