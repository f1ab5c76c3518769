// TextMetrics against what the Cairo renderers measure when they place
// text: layout code sizes margins with it, so the two must agree.
#include "render/text/text_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "render/cairo/cairo_canvas.h"

namespace safetrack {
namespace {

const std::vector<std::string> kTexts = {
    "0123456789",
    "−0.25",                // U+2212 MINUS SIGN, then digits
    "θ\u0303 error [rad]",  // theta with a combining tilde
    "Position error [m]",
    "a<b & \"c\" 'd'",
    "WAVE fiTT",  // no kerning, no ligatures
};
const std::vector<double> kSizes = {6.0, 9.5, 10.0, 12.0, 13.3, 16.0, 23.7};

// A canvas on a scratch surface, measuring as CairoCanvas::DrawText does.
class CairoMeasure {
 public:
  explicit CairoMeasure(double scale)
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 4, 4)) {
    canvas_.Begin(surface_.get(), scale);
  }
  cairo_t* cr() { return canvas_.context(); }
  double Advance(const std::string& text, double size) {
    cairo_set_font_size(cr(), size);
    cairo_text_extents_t extents;
    cairo_text_extents(cr(), text.c_str(), &extents);
    return extents.x_advance;
  }
  cairo_font_extents_t Font(double size) {
    cairo_set_font_size(cr(), size);
    cairo_font_extents_t font;
    cairo_font_extents(cr(), &font);
    return font;
  }

 private:
  CairoSurfacePtr surface_;
  CairoCanvas canvas_;
};

TEST(TextMetricsTest, WidthsEqualCairoAdvances) {
  const TextMetrics metrics;
  CairoMeasure cairo(1.0);
  for (const std::string& text : kTexts) {
    for (const double size : kSizes) {
      EXPECT_NEAR(metrics.WidthPx(text, size), cairo.Advance(text, size), 1e-6)
          << "'" << text << "' at " << size;
    }
  }
  ASSERT_EQ(cairo_status(cairo.cr()), CAIRO_STATUS_SUCCESS);
}

TEST(TextMetricsTest, AscentAndDescentEqualCairoFontExtents) {
  const TextMetrics metrics;
  CairoMeasure cairo(1.0);
  for (const double size : kSizes) {
    const cairo_font_extents_t font = cairo.Font(size);
    EXPECT_NEAR(metrics.AscentPx(size), font.ascent, 1e-6) << size;
    EXPECT_NEAR(metrics.DescentPx(size), font.descent, 1e-6) << size;
    EXPECT_GT(metrics.AscentPx(size), 0.7 * size);
    EXPECT_GT(metrics.DescentPx(size), 0.1 * size);
  }
}

// A PNG at another DPI draws the same layout scaled; without hint metrics
// the advances do not depend on the device scale.
TEST(TextMetricsTest, WidthsHoldAtRasterScales) {
  const TextMetrics metrics;
  for (const double scale : {150.0 / 72.0, 300.0 / 72.0}) {
    CairoMeasure cairo(scale);
    for (const std::string& text : kTexts) {
      EXPECT_NEAR(metrics.WidthPx(text, 10.0), cairo.Advance(text, 10.0), 1e-6)
          << "'" << text << "' at scale " << scale;
    }
  }
}

TEST(TextMetricsTest, CombiningMarksAndEmptyTextAddNoWidth) {
  const TextMetrics metrics;
  EXPECT_EQ(metrics.WidthPx("", 12.0), 0.0);
  EXPECT_NEAR(metrics.WidthPx("θ\u0303", 12.0), metrics.WidthPx("θ", 12.0),
              1e-9);
  // Widths scale with the size exactly: nothing snaps to pixels.
  EXPECT_NEAR(metrics.WidthPx("0.5", 20.0), 2 * metrics.WidthPx("0.5", 10.0),
              1e-9);
}

TEST(TextMetricsTest, RejectsInvalidUtf8AndSizes) {
  const TextMetrics metrics;
  for (const std::string bad :
       {"\xFF", "\xC3", "\xC0\xAF", "\xED\xA0\x80", "a\xE2\x88"}) {
    EXPECT_THROW(metrics.WidthPx(bad, 12.0), std::invalid_argument) << bad;
  }
  EXPECT_THROW(metrics.WidthPx("x", 0.0), std::invalid_argument);
  EXPECT_THROW(metrics.WidthPx("x", -3.0), std::invalid_argument);
  EXPECT_THROW(metrics.AscentPx(std::nan("")), std::invalid_argument);
}

// Each instance has its own FreeType face, so threads measuring at once
// get exactly what one thread gets.
TEST(TextMetricsTest, InstancesInThreadsAgree) {
  const TextMetrics reference;
  std::vector<double> expected;
  for (const std::string& text : kTexts) {
    expected.push_back(reference.WidthPx(text, 11.0));
  }
  std::vector<std::vector<double>> measured(4);
  std::vector<std::thread> threads;
  for (auto& out : measured) {
    threads.emplace_back([&out] {
      const TextMetrics metrics;
      for (int repeat = 0; repeat < 50; ++repeat) {
        out.clear();
        for (const std::string& text : kTexts) {
          out.push_back(metrics.WidthPx(text, 11.0));
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const auto& out : measured) EXPECT_EQ(out, expected);
}

}  // namespace
}  // namespace safetrack
