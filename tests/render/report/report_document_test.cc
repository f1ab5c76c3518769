// The report page builders: text from input files is escaped for HTML and
// Markdown (a scenario name cannot inject script or break a table), runs
// are laid side by side, the HTML page embeds its images as data: URIs that
// decode back to the files' bytes, and every figure appears with its caption.
#include "render/report/report_document.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "src/base/markup_escape.h"

namespace safetrack {
namespace {

constexpr char kInjection[] = "<script>alert(1)</script>|x";

// A one-run document whose every piece of input text is `text`.
ReportDocument DocumentWithText(const std::string& text) {
  ReportDocument document;
  document.title = "Run report: " + text;
  ReportRun& run = document.runs.emplace_back();
  run.label = text;
  run.folder = text;
  run.parameters = {{"name", text, false}};
  run.metrics = {{text, "1.0000", true}};
  run.animation_path = text + "/animation.gif";
  run.animation_gif = "GIF89a";
  document.figures.push_back({"trajectory", text, text, "PNG"});
  return document;
}

// The bytes of every data: URI of the given type in the page.
std::vector<std::string> DataUris(const std::string& html,
                                  const std::string& type) {
  const std::regex uri("src=\"data:" + type + ";base64,([A-Za-z0-9+/=]*)\"");
  std::vector<std::string> decoded;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), uri);
       it != std::sregex_iterator(); ++it) {
    std::string bytes;
    EXPECT_TRUE(DecodeBase64((*it)[1].str(), &bytes));
    decoded.push_back(bytes);
  }
  return decoded;
}

TEST(EscapeTest, Html) {
  EXPECT_EQ(EscapeHtml("a & b < c > d \"e\" 'f'"),
            "a &amp; b &lt; c &gt; d &quot;e&quot; &apos;f&apos;");
  EXPECT_EQ(EscapeHtml("plain ünïcode"), "plain ünïcode");
}

TEST(EscapeTest, UrlPath) {
  EXPECT_EQ(EncodeUrlPath("../a b/animation.gif"), "../a%20b/animation.gif");
  EXPECT_EQ(EncodeUrlPath("x\"><script>"), "x%22%3E%3Cscript%3E");
}

TEST(ReportDocumentTest, HtmlInjectionIsEscaped) {
  const std::string html = FormatReportHtml(DocumentWithText(kInjection));
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("alert(1)</"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;|x"),
            std::string::npos);
  // Nothing may run and nothing may be fetched, whatever the page holds.
  EXPECT_NE(html.find("Content-Security-Policy\" content=\"default-src "
                      "'none'; img-src data:;"),
            std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  // The animation link is URL-encoded, so it cannot close its attribute.
  EXPECT_NE(html.find("href=\"%3Cscript%3Ealert%281%29%3C/script%3E%7Cx/"
                      "animation.gif\""),
            std::string::npos);
}

TEST(ReportDocumentTest, MarkdownInjectionIsEscaped) {
  const std::string markdown =
      FormatReportMarkdown(DocumentWithText(kInjection));
  const std::string escaped = "\\<script\\>alert(1)\\</script\\>\\|x";
  EXPECT_NE(markdown.find("# Run report: " + escaped + "\n"),
            std::string::npos);
  EXPECT_NE(markdown.find("| `name` | " + escaped + " |\n"), std::string::npos);
  // Row names are code spans, literal but for the '|' that would end a cell.
  EXPECT_NE(markdown.find("| `<script>alert(1)</script>\\|x` |  | 1.0000 |\n"),
            std::string::npos)
      << markdown;
  // Outside code spans no '<' is unescaped: no raw HTML reaches a Markdown
  // renderer.
  const std::string prose =
      std::regex_replace(markdown, std::regex("`[^`\n]*`"), "");
  for (std::size_t i = prose.find('<'); i != std::string::npos;
       i = prose.find('<', i + 1)) {
    EXPECT_EQ(prose[i - 1], '\\') << "unescaped '<' in " << prose;
  }
  // Every row of a table has as many unescaped '|' as its header: the
  // parameter table's 3 and the metric table's 4 (name, unit, one run).
  std::vector<int> header_bars;
  int bars_of_table = 0;
  std::size_t begin = 0;
  while (begin < markdown.size()) {
    const std::size_t end = markdown.find('\n', begin);
    const std::string line = markdown.substr(begin, end - begin);
    begin = end + 1;
    if (line.empty() || line[0] != '|') {
      bars_of_table = 0;
      continue;
    }
    int bars = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++bars;
    }
    if (bars_of_table == 0) {
      bars_of_table = bars;
      header_bars.push_back(bars);
    }
    EXPECT_EQ(bars, bars_of_table) << line;
  }
  EXPECT_EQ(header_bars, (std::vector<int>{3, 4}));
}

TEST(ReportDocumentTest, MetricsSideBySide) {
  ReportDocument document;
  document.title = "Comparison: p vs cec";
  ReportRun& p = document.runs.emplace_back();
  p.label = "pr3-p";
  p.metrics = {{"position_error_mean", "0.3000", true},
               {"collisions", "4", true},
               {"controller", "p", false}};
  ReportRun& cec = document.runs.emplace_back();
  cec.label = "pr3-cec";
  cec.metrics = {{"position_error_mean", "0.1019", true},
                 {"solve_us_median", "26.0100", true},
                 {"collisions", "0", true},
                 {"controller", "cec", false}};

  const std::string markdown = FormatReportMarkdown(document);
  EXPECT_NE(markdown.find("| metric | unit | pr3-p | pr3-cec |\n"
                          "|---|---|---:|---:|\n"
                          "| `position_error_mean` | m | 0.3000 | 0.1019 |\n"
                          "| `collisions` | steps | 4 | 0 |\n"
                          "| `controller` |  | p | cec |\n"
                          "| `solve_us_median` | µs | — | 26.0100 |\n"),
            std::string::npos)
      << markdown;

  const std::string html = FormatReportHtml(document);
  EXPECT_NE(html.find("<tr><td class=\"key\">position_error_mean</td>"
                      "<td class=\"unit\">m</td><td class=\"num\">0.3000</td>"
                      "<td class=\"num\">0.1019</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td class=\"key\">solve_us_median</td>"
                      "<td class=\"unit\">µs</td><td class=\"missing\">—</td>"
                      "<td class=\"num\">26.0100</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<th class=\"num\">pr3-p</th><th class=\"num\">pr3-cec"
                      "</th>"),
            std::string::npos);
}

TEST(ReportDocumentTest, DataUrisDecodeToTheImageBytes) {
  ReportDocument document;
  document.title = "t";
  std::string gif_a = "GIF89a";
  std::string gif_b = "GIF89a";
  std::string png = "\x89PNG\r\n\x1a\n";
  for (int i = 0; i < 256; ++i) {
    gif_a += static_cast<char>(i);
    gif_b += static_cast<char>(255 - i);
    png += static_cast<char>(i * 7);
  }
  gif_b += "xy";  // another length modulo 3
  document.runs.push_back({"a", "a", {}, {}, "../a/animation.gif", gif_a});
  document.runs.push_back({"b", "b", {}, {}, "../b/animation.gif", gif_b});
  document.runs.push_back({"c", "c", {}, {}, "", ""});  // no animation
  document.figures.push_back({"trajectory", "Trajectory", "Paths.", png});

  const std::string html = FormatReportHtml(document);
  EXPECT_EQ(DataUris(html, "image/gif"),
            (std::vector<std::string>{gif_a, gif_b}));
  EXPECT_EQ(DataUris(html, "image/png"), std::vector<std::string>{png});
  const std::string markdown = FormatReportMarkdown(document);
  EXPECT_NE(markdown.find("![Animation of a](../a/animation.gif)"),
            std::string::npos);
  EXPECT_EQ(markdown.find("data:"), std::string::npos);
}

TEST(ReportDocumentTest, EveryFigureWithItsCaption) {
  ReportDocument document = DocumentWithText("run");
  document.figures.clear();
  for (const char* name : {"trajectory", "tracking_error", "controls"}) {
    document.figures.push_back({name, std::string("Title of ") + name,
                                std::string("Caption of ") + name + ".",
                                "PNG"});
  }
  const std::string markdown = FormatReportMarkdown(document);
  const std::string html = FormatReportHtml(document);
  std::size_t md_at = 0, html_at = 0;
  for (const ReportFigure& f : document.figures) {
    const std::string stem = "figures/" + f.name;
    // In report order, each with its image, caption and vector files.
    const std::string title = EscapeMarkdown(f.title);
    md_at =
        markdown.find("### " + title + "\n\n![" + title + "](" + stem +
                          ".png)\n\n" + EscapeMarkdown(f.caption) + " ([SVG](" +
                          stem + ".svg), [PDF](" + stem + ".pdf))",
                      md_at);
    EXPECT_NE(md_at, std::string::npos) << f.name << "\n" << markdown;
    html_at = html.find("<figure id=\"fig-" + f.name + "\">\n<h3>" + f.title,
                        html_at);
    ASSERT_NE(html_at, std::string::npos) << f.name;
    const std::size_t end = html.find("</figure>", html_at);
    const std::string block = html.substr(html_at, end - html_at);
    EXPECT_NE(block.find("<figcaption>" + f.caption), std::string::npos);
    EXPECT_NE(block.find("href=\"" + stem + ".svg\""), std::string::npos);
    EXPECT_NE(block.find("href=\"" + stem + ".pdf\""), std::string::npos);
    EXPECT_NE(block.find("src=\"data:image/png;base64,"), std::string::npos);
  }
}

// A page of its own tables (a sweep's): no run sections, each table under
// its heading and in the navigation, its text escaped in both formats and
// its links URL-encoded.
TEST(ReportDocumentTest, OwnTablesWithoutRuns) {
  ReportDocument document;
  document.title = "Sweep s";
  document.intro = "Sweep s: 2 cases.";
  ReportTable& table = document.tables.emplace_back();
  table.id = "summary";
  table.title = "Summary";
  table.caption = "Each cell is a mean.";
  table.header = {"case", "runs"};
  table.numeric = {false, true};
  table.rows = {{{kInjection, ""}, {"3", ""}},
                {{"kept", "runs/a b-1/"}, {"4", ""}}};
  const std::string md = FormatReportMarkdown(document);
  EXPECT_EQ(md.find("## Scenario"), std::string::npos) << md;
  EXPECT_EQ(md.find("## Metrics"), std::string::npos) << md;
  EXPECT_NE(md.find("## Summary\n\nEach cell is a mean.\n\n| case | runs |\n"
                    "|---|---:|\n| " +
                    EscapeMarkdown(kInjection) + " | 3 |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| [kept](runs/a%20b-1/) | 4 |"), std::string::npos) << md;
  const std::string html = FormatReportHtml(document);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_EQ(html.find("id=\"scenario\""), std::string::npos);
  EXPECT_NE(html.find("<nav><a href=\"#summary\">Summary</a></nav>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<h2 id=\"summary\">Summary</h2>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">3</td>"), std::string::npos);
  EXPECT_NE(html.find("<td><a href=\"runs/a%20b-1/\">kept</a></td>"),
            std::string::npos)
      << html;
}

TEST(Base64Test, KnownVectors) {
  // RFC 4648, section 10.
  const std::pair<const char*, const char*> vectors[] = {
      {"", ""},
      {"f", "Zg=="},
      {"fo", "Zm8="},
      {"foo", "Zm9v"},
      {"foob", "Zm9vYg=="},
      {"fooba", "Zm9vYmE="},
      {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(EncodeBase64(plain), encoded);
    std::string decoded;
    EXPECT_TRUE(DecodeBase64(encoded, &decoded));
    EXPECT_EQ(decoded, plain);
  }
}

TEST(Base64Test, RoundTripsEveryByteAndRejectsBadText) {
  std::string bytes;
  for (int i = 0; i < 1000; ++i) bytes += static_cast<char>((i * 37) & 0xff);
  for (std::size_t n = 0; n < 8; ++n) {
    std::string decoded;
    const std::string part = bytes.substr(0, bytes.size() - n);
    EXPECT_TRUE(DecodeBase64(EncodeBase64(part), &decoded));
    EXPECT_EQ(decoded, part);
  }
  std::string decoded;
  for (const char* bad :
       {"Zg=", "Zg", "Z===", "Zm9v=Zm8", "Zh==", "Zm9!", "Zm=v", "Zg==Zg=="}) {
    EXPECT_FALSE(DecodeBase64(bad, &decoded)) << bad;
  }
}

}  // namespace
}  // namespace safetrack
