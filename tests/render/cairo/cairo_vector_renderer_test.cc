// The Cairo backends as figures use them: rotated text, clipping and
// images through the shared drawing code (checked on the raster backend,
// where ink can be measured), and the SVG and PDF documents the vector
// backend writes: metadata, extractable text, accessibility and
// byte-for-byte reproducibility.
#include "render/cairo/cairo_vector_renderer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "render/cairo/cairo_renderer.h"
#include "render/canvas/recording_renderer.h"
#include "render/canvas/scene.h"
#include "tests/support/require.h"

namespace safetrack {
namespace {

constexpr Color kWhite{255, 255, 255, 255};
constexpr Color kBlack{0, 0, 0, 255};

struct Box {
  int min_x = 1 << 30, min_y = 1 << 30, max_x = -1, max_y = -1;
  bool empty() const { return max_x < 0; }
  int width() const { return max_x - min_x + 1; }
  int height() const { return max_y - min_y + 1; }
  double center_x() const { return (min_x + max_x + 1) / 2.0; }
  double center_y() const { return (min_y + max_y + 1) / 2.0; }
};

// The bounding box of dark pixels (ink on white).
Box InkBox(const ImageRgba& image) {
  Box box;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.At(x, y).r >= 128) continue;
      box.min_x = std::min(box.min_x, x);
      box.min_y = std::min(box.min_y, y);
      box.max_x = std::max(box.max_x, x);
      box.max_y = std::max(box.max_y, y);
    }
  }
  return box;
}

ImageRgba DrawLabel(TextAnchor anchor, double rotation_degrees) {
  CairoRenderer renderer;
  renderer.Clear(160, 160, kWhite);
  renderer.DrawText({80, 80}, "Position error", 14, kBlack, anchor,
                    rotation_degrees);
  return renderer.TakeImage();
}

TEST(RotatedTextTest, UnrotatedBottomCenterSitsAboveTheAnchor) {
  const Box box = InkBox(DrawLabel(TextAnchor::kBottomCenter, 0));
  ASSERT_FALSE(box.empty());
  EXPECT_GT(box.width(), 3 * box.height());
  EXPECT_LE(box.max_y, 80);
  EXPECT_NEAR(box.center_x(), 80, 2);
}

// A y-axis label: turned a quarter counter-clockwise, it reads upwards, its
// bottom edge on the anchor, so it lies left of the anchor, centred on it.
TEST(RotatedTextTest, QuarterTurnBottomCenterLiesLeftOfTheAnchor) {
  const Box box = InkBox(DrawLabel(TextAnchor::kBottomCenter, 90));
  ASSERT_FALSE(box.empty());
  EXPECT_GT(box.height(), 3 * box.width());
  EXPECT_LE(box.max_x, 80);
  EXPECT_GE(box.min_x, 80 - 14);
  EXPECT_NEAR(box.center_y(), 80, 2);
}

// A quarter turn clockwise reads downwards; the top-left corner of the
// text is the anchor, so the ink is below it and, the text's top facing
// right, left of it.
TEST(RotatedTextTest, ClockwiseTopLeftHangsBelowAndLeftOfTheAnchor) {
  const Box box = InkBox(DrawLabel(TextAnchor::kTopLeft, -90));
  ASSERT_FALSE(box.empty());
  EXPECT_GT(box.height(), 3 * box.width());
  EXPECT_GE(box.min_y, 80);
  EXPECT_LE(box.max_x, 80);
}

TEST(ClipTest, ClipRemovesInkOutsideTheRectUntilCleared) {
  Scene scene;
  scene.width_px = 60;
  scene.height_px = 60;
  PathItem everything;
  everything.points = {{0, 0}, {60, 0}, {60, 60}, {0, 60}};
  everything.closed = true;
  everything.fill = kBlack;
  everything.space = Space::kScreen;
  CircleItem dot;
  dot.center = {50, 50};
  dot.radius = 4;
  dot.fill = kBlack;
  dot.space = Space::kScreen;
  scene.items = {ClipItem{Rect{10, 10, 20, 15}}, everything, ClipItem{}, dot};
  CairoRenderer renderer;
  RenderScene(scene, &renderer);
  const ImageRgba image = renderer.TakeImage();
  EXPECT_EQ(image.At(15, 15), kBlack);
  EXPECT_EQ(image.At(29, 24), kBlack);
  EXPECT_EQ(image.At(5, 5), kWhite);
  EXPECT_EQ(image.At(31, 15), kWhite);
  EXPECT_EQ(image.At(15, 26), kWhite);
  EXPECT_EQ(image.At(50, 50), kBlack);  // drawn after the clip was removed
  const Box box = InkBox(image);
  EXPECT_EQ(box.min_x, 10);
  EXPECT_EQ(box.min_y, 10);

  // A new frame starts without the clip.
  renderer.SetClip(Rect{0, 0, 5, 5});
  renderer.Clear(60, 60, kWhite);
  renderer.DrawPath(everything.points, true, kBlack, std::nullopt);
  EXPECT_EQ(renderer.TakeImage().At(40, 40), kBlack);
}

std::shared_ptr<ImageRgba> Checkerboard() {
  auto image = std::make_shared<ImageRgba>(3, 2);
  const Color cells[6] = {{230, 25, 75, 255},  {60, 180, 75, 255},
                          {0, 130, 200, 255},  {245, 130, 48, 255},
                          {145, 30, 180, 255}, {255, 0, 0, 128}};
  for (int i = 0; i < 6; ++i) {
    std::uint8_t* p = &image->pixels[4 * i];
    p[0] = cells[i].r, p[1] = cells[i].g, p[2] = cells[i].b, p[3] = cells[i].a;
  }
  return image;
}

// The colour a cell shows over white: translucent cells blend.
Color OverWhite(Color c) {
  auto blend = [&c](int v) {
    return (v * c.a + 255 * (255 - c.a) + 127) / 255;
  };
  return Color{static_cast<std::uint8_t>(blend(c.r)),
               static_cast<std::uint8_t>(blend(c.g)),
               static_cast<std::uint8_t>(blend(c.b)), 255};
}

void ExpectSharpCells(const ImageRgba& drawn, const ImageRgba& cells) {
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 12; ++x) {
      const Color want = OverWhite(cells.At(x / 4, y / 4));
      const Color got = drawn.At(x, y);
      EXPECT_LE(std::abs(got.r - want.r), 1) << x << "," << y;
      EXPECT_LE(std::abs(got.g - want.g), 1) << x << "," << y;
      EXPECT_LE(std::abs(got.b - want.b), 1) << x << "," << y;
    }
  }
}

TEST(ImageTest, NearestNeighbourCellsAreSharpBlocks) {
  const auto cells = Checkerboard();
  CairoRenderer stretched;
  stretched.Clear(12, 8, kWhite);
  stretched.DrawImage(Rect{0, 0, 12, 8}, *cells, false);
  ExpectSharpCells(stretched.TakeImage(), *cells);
  // The same at a pixel scale of 4 (a figure at 288 dpi).
  CairoRenderer scaled;
  scaled.set_scale(4.0);
  scaled.Clear(3, 2, kWhite);
  scaled.DrawImage(Rect{0, 0, 3, 2}, *cells, false);
  const ImageRgba image = scaled.TakeImage();
  ASSERT_EQ(image.width, 12);
  ExpectSharpCells(image, *cells);
}

TEST(ImageTest, SmoothImagesBlendNeighbouringCells) {
  const auto cells = Checkerboard();
  CairoRenderer renderer;
  renderer.Clear(12, 8, kWhite);
  renderer.DrawImage(Rect{0, 0, 12, 8}, *cells, true);
  const ImageRgba image = renderer.TakeImage();
  // Between the first two cells the colour is neither cell's.
  const Color between = image.At(4, 1);
  EXPECT_NE(between, OverWhite(cells->At(0, 0)));
  EXPECT_NE(between, OverWhite(cells->At(1, 0)));
  // The border pads outwards instead of fading into the background.
  EXPECT_LE(std::abs(image.At(0, 0).g - cells->At(0, 0).g), 2);
}

TEST(ScaleTest, ScaledFramesHaveScaledSizesAndValidScales) {
  CairoRenderer renderer;
  EXPECT_THROW(renderer.set_scale(0.0), std::invalid_argument);
  EXPECT_THROW(renderer.set_scale(-1.0), std::invalid_argument);
  renderer.set_scale(2.5);
  renderer.Clear(10, 7, kWhite);  // 25 x 17.5, rounded
  const ImageRgba image = renderer.TakeImage();
  EXPECT_EQ(image.width, 25);
  EXPECT_EQ(image.height, 18);
  // Layers are whole device-pixel surfaces.
  renderer.DrawCircle({5, 3.5}, 2, kBlack, std::nullopt);
  const std::vector<unsigned char> layer = renderer.SaveLayer();
  EXPECT_GE(layer.size(), 4u * 25 * 18);
  renderer.Clear(10, 7, kWhite);
  renderer.RestoreLayer(layer);
  EXPECT_EQ(renderer.TakeImage().At(12, 9), kBlack);
}

TEST(RenderSceneTest, DispatchesEveryItemKind) {
  Scene scene;
  TextItem label{{5, 6}, "y", 9.0, kBlack, TextAnchor::kBottomCenter};
  label.rotation_degrees = 90;
  scene.items = {PathItem{},
                 CircleItem{},
                 label,
                 ClipItem{Rect{1, 2, 3, 4}},
                 ImageItem{Rect{0, 0, 30, 20}, Checkerboard(), true},
                 ImageItem{Rect{0, 0, 30, 20}, nullptr},
                 ClipItem{}};
  RecordingRenderer renderer;
  RenderScene(scene, &renderer);
  const auto& calls = renderer.calls();
  using Kind = RecordedCall::Kind;
  ASSERT_EQ(calls.size(), 7u);  // the empty image is skipped
  EXPECT_EQ(calls[3].kind, Kind::kText);
  EXPECT_EQ(calls[3].rotation_degrees, 90);
  EXPECT_EQ(calls[3].anchor, TextAnchor::kBottomCenter);
  EXPECT_EQ(calls[4].kind, Kind::kClip);
  EXPECT_EQ(calls[4].rect->height, 4);
  EXPECT_EQ(calls[5].kind, Kind::kImage);
  EXPECT_EQ(calls[5].image_width, 3);
  EXPECT_EQ(calls[5].rect->width, 30);
  EXPECT_TRUE(calls[5].smooth);
  EXPECT_EQ(calls[6].kind, Kind::kClip);
  EXPECT_FALSE(calls[6].rect.has_value());
}

// A small figure: labels with characters that need escaping or ToUnicode
// maps, a rotated label, a clip, and the same heatmap drawn twice (once
// nearest, once smooth).
Scene FigureScene() {
  Scene scene;
  scene.width_px = 240;
  scene.height_px = 160;
  const auto cells = Checkerboard();
  scene.items.push_back(ImageItem{Rect{20, 20, 60, 40}, cells, false});
  scene.items.push_back(ImageItem{Rect{100, 20, 60, 40}, cells, true});
  scene.items.push_back(ClipItem{Rect{20, 80, 100, 50}});
  PathItem line{{{0, 70}, {240, 150}},
                false,
                std::nullopt,
                Stroke{Color{31, 119, 180, 255}, 1.5, {4, 2}}};
  line.space = Space::kScreen;
  scene.items.push_back(line);
  scene.items.push_back(ClipItem{});
  scene.items.push_back(TextItem{
      {120, 150}, "a<b & \"c\" it's", 10, kBlack, TextAnchor::kBottomCenter});
  TextItem y_label;
  y_label.position = {12, 80};
  y_label.text = "θ\u0303 error −0.5 rad";
  y_label.size_px = 10;
  y_label.anchor = TextAnchor::kBottomCenter;
  y_label.rotation_degrees = 90;
  scene.items.push_back(y_label);
  return scene;
}

std::string RenderVector(const Scene& scene, VectorFormat format) {
  CairoVectorRenderer renderer(format, "Tracking <error> & more");
  RenderScene(scene, &renderer);
  return renderer.Finish();
}

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() &&
         text.compare(text.size() - end.size(), end.size(), end) == 0;
}

TEST(PdfTest, IsACompleteDocumentWithFixedMetadata) {
  unsetenv("SOURCE_DATE_EPOCH");
  const std::string pdf = RenderVector(FigureScene(), VectorFormat::kPdf);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_TRUE(EndsWith(pdf, "%%EOF\n") || EndsWith(pdf, "%%EOF"));
  EXPECT_NE(pdf.find("/Title (Tracking <error> & more)"), std::string::npos);
  EXPECT_NE(pdf.find("/Creator (safetrack)"), std::string::npos);
  EXPECT_NE(pdf.find("/CreationDate (20000101000000Z)"), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 240 160 ]"), std::string::npos);
  // The nearest heatmap stays sharp in viewers, the smooth one does not.
  EXPECT_NE(pdf.find("/Interpolate false"), std::string::npos);
  EXPECT_NE(pdf.find("/Interpolate true"), std::string::npos);
}

TEST(PdfTest, CreationDateFollowsSourceDateEpoch) {
  setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  const std::string pdf = RenderVector(FigureScene(), VectorFormat::kPdf);
  unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_NE(pdf.find("/CreationDate (20231114221320Z)"), std::string::npos);
}

TEST(PdfTest, CreationDateParsesOnlyValidEpochs) {
  EXPECT_EQ(PdfCreationDate(nullptr), "2000-01-01T00:00:00Z");
  EXPECT_EQ(PdfCreationDate(""), "2000-01-01T00:00:00Z");
  EXPECT_EQ(PdfCreationDate("0"), "1970-01-01T00:00:00Z");
  EXPECT_EQ(PdfCreationDate("1700000000"), "2023-11-14T22:13:20Z");
  EXPECT_EQ(PdfCreationDate("253402300799"), "9999-12-31T23:59:59Z");
  for (const char* bad : {"-1", "12abc", " 5", "1e9", "253402300800",
                          "99999999999999999999999"}) {
    EXPECT_EQ(PdfCreationDate(bad), "2000-01-01T00:00:00Z") << bad;
  }
}

TEST(PdfTest, TextIsExtractableAsTheSameUtf8) {
  if (std::system("command -v pdftotext > /dev/null 2>&1") != 0) {
    SAFETRACK_SKIP_OR_FAIL("pdftotext (poppler-utils) is not installed");
  }
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("safetrack_pdf_text_" + std::to_string(::getpid()) + ".pdf");
  std::ofstream(path, std::ios::binary)
      << RenderVector(FigureScene(), VectorFormat::kPdf);
  const std::string command = "pdftotext -enc UTF-8 '" + path.string() + "' -";
  std::string text;
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    text.append(buffer, n);
  }
  EXPECT_EQ(pclose(pipe), 0);
  std::filesystem::remove(path);
  EXPECT_NE(text.find("a<b & \"c\" it's"), std::string::npos) << text;
  EXPECT_NE(text.find("θ\u0303 error −0.5 rad"), std::string::npos) << text;
}

// The output of a shell command, and whether it exited 0.
bool CommandOutput(const std::string& command, std::string* out) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return false;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    out->append(buffer, n);
  }
  return pclose(pipe) == 0;
}

// PDF text is text in a real font face: pdffonts lists it embedded (as a
// subset, with a ToUnicode map).
TEST(PdfTest, TheFontIsEmbedded) {
  if (std::system("command -v pdffonts > /dev/null 2>&1") != 0) {
    SAFETRACK_SKIP_OR_FAIL("pdffonts (poppler-utils) is not installed");
  }
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("safetrack_pdf_fonts_" + std::to_string(::getpid()) + ".pdf");
  std::ofstream(path, std::ios::binary)
      << RenderVector(FigureScene(), VectorFormat::kPdf);
  std::string fonts;
  EXPECT_TRUE(CommandOutput("pdffonts '" + path.string() + "'", &fonts));
  std::filesystem::remove(path);
  // name type encoding emb sub uni: "XXXXXX+DejaVuSans TrueType ... yes yes
  // yes".
  const std::size_t row = fonts.find("+DejaVuSans");
  ASSERT_NE(row, std::string::npos) << fonts;
  const std::string line = fonts.substr(row, fonts.find('\n', row) - row);
  EXPECT_NE(line.find("yes yes yes"), std::string::npos) << line;
}

std::string RenderSvgText(const Scene& scene) {
  CairoVectorRenderer renderer(VectorFormat::kSvg, "Text", true);
  RenderScene(scene, &renderer);
  return renderer.Finish();
}

// Text as text: every text is a <text> element in its drawing order, in
// the embedded font, placed at its anchor (the text-anchor aligns the
// advance as the canvas does), and no glyph outlines are left.
TEST(SvgTest, TextAsTextWritesTextElementsWithTheFontEmbedded) {
  Scene scene = FigureScene();
  // Drawn after the label at (120, 150): it must follow its <text>.
  PathItem after{{{0, 0}, {10, 0}, {10, 10}}, true, Color{1, 2, 3, 255}, {}};
  after.space = Space::kScreen;
  scene.items.push_back(after);
  // Clipped away entirely: drawn nowhere.
  scene.items.push_back(ClipItem{Rect{0, 0, 5, 5}});
  scene.items.push_back(
      TextItem{{200, 100}, "hidden", 10, kBlack, TextAnchor::kTopLeft});
  scene.items.push_back(ClipItem{});
  const std::string svg = RenderSvgText(scene);
  EXPECT_EQ(svg.find("<symbol"), std::string::npos);  // no glyph outlines
  EXPECT_EQ(svg.find("fill-opacity:0.0039"), std::string::npos);
  EXPECT_NE(svg.find("@font-face"), std::string::npos);
  EXPECT_NE(svg.find("data:font/ttf;base64,AAEAAA"), std::string::npos);
  const std::size_t label =
      svg.find(">a&lt;b &amp; &quot;c&quot; it&apos;s</text>");
  ASSERT_NE(label, std::string::npos) << svg.substr(0, 2000);
  const std::size_t open = svg.rfind("<text", label);
  const std::string element = svg.substr(open, label - open);
  EXPECT_NE(element.find("x=\"120\""), std::string::npos) << element;
  EXPECT_NE(element.find("text-anchor=\"middle\""), std::string::npos)
      << element;
  EXPECT_NE(element.find("font-size:10px"), std::string::npos) << element;
  // The rotated label turns about its anchor.
  EXPECT_NE(svg.find("transform=\"translate(12,80) rotate(-90)\""),
            std::string::npos);
  EXPECT_NE(svg.find("error −0.5 rad</text>"), std::string::npos);
  EXPECT_GT(svg.find("fill:rgb(0.392157%,0.784314%,1.176471%)"), label);
  EXPECT_EQ(svg.find(">hidden<"), std::string::npos);
  // The <desc> still lists every text, and the bytes are reproducible.
  EXPECT_NE(svg.find("<desc>"), std::string::npos);
  EXPECT_EQ(svg, RenderSvgText(scene));
}

TEST(SvgTest, HasTitleAndEscapedTextsAfterTheRootTag) {
  const std::string svg = RenderVector(FigureScene(), VectorFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  const std::size_t root_end = svg.find('>', svg.find("<svg"));
  ASSERT_NE(root_end, std::string::npos);
  const std::string expected_head =
      "\n<title>Tracking &lt;error&gt; &amp; more</title>"
      "\n<desc>a&lt;b &amp; &quot;c&quot; it&apos;s\n"
      "θ\u0303 error −0.5 rad</desc>";
  EXPECT_EQ(svg.compare(root_end + 1, expected_head.size(), expected_head), 0)
      << svg.substr(0, root_end + 200);
  EXPECT_NE(svg.find("width=\"240pt\" height=\"160pt\""), std::string::npos);
}

TEST(SvgTest, NearestImagesKeepTheirPixelsSharp) {
  const std::string svg = RenderVector(FigureScene(), VectorFormat::kSvg);
  EXPECT_EQ(svg.find("safetrack-image:"), std::string::npos);
  const std::size_t first = svg.find("<image id=\"image0\"");
  const std::size_t second = svg.find("<image id=\"image1\"");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  const std::string nearest = svg.substr(first, svg.find('>', first) - first);
  const std::string smooth = svg.substr(second, svg.find('>', second) - second);
  EXPECT_NE(nearest.find("image-rendering=\"optimizeSpeed\""),
            std::string::npos);
  EXPECT_NE(nearest.find("image-rendering:pixelated"), std::string::npos);
  EXPECT_NE(nearest.find("xlink:href=\"data:image/png;base64,iVBORw0KGgo"),
            std::string::npos);
  EXPECT_EQ(smooth.find("image-rendering"), std::string::npos);
}

// Cairo numbers images and surfaces from process-wide counters; rendering
// something else in between moves them, and must not change the bytes.
TEST(VectorDeterminismTest, SameSceneGivesTheSameBytes) {
  for (const VectorFormat format : {VectorFormat::kSvg, VectorFormat::kPdf}) {
    const std::string first = RenderVector(FigureScene(), format);
    CairoRenderer unrelated;
    unrelated.Clear(8, 8, kWhite);
    unrelated.DrawImage(Rect{0, 0, 8, 8}, *Checkerboard(), false);
    RenderVector(FigureScene(), format == VectorFormat::kSvg
                                    ? VectorFormat::kPdf
                                    : VectorFormat::kSvg);
    EXPECT_EQ(RenderVector(FigureScene(), format), first);
  }
}

TEST(CairoVectorRendererTest, ReportsMisuseAndCairoErrors) {
  CairoVectorRenderer unstarted(VectorFormat::kPdf, "");
  EXPECT_THROW(unstarted.Finish(), std::logic_error);

  CairoVectorRenderer resized(VectorFormat::kSvg, "");
  resized.Clear(100, 100, kWhite);
  EXPECT_THROW(resized.Clear(200, 100, kWhite), std::logic_error);
  resized.Clear(100, 100, kWhite);  // the same size repaints
  EXPECT_FALSE(resized.Finish().empty());
  EXPECT_THROW(resized.Finish(), std::logic_error);

  // Cairo refuses invalid UTF-8; the sticky error surfaces on Finish.
  CairoVectorRenderer broken(VectorFormat::kPdf, "");
  broken.Clear(100, 100, kWhite);
  broken.DrawText({10, 10}, "bad \xFF text", 10, kBlack, TextAnchor::kTopLeft,
                  0);
  EXPECT_THROW(broken.Finish(), std::runtime_error);
}

}  // namespace
}  // namespace safetrack
