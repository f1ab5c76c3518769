#include "src/base/markup_escape.h"

#include <gtest/gtest.h>

#include <string>

namespace safetrack {
namespace {

TEST(MarkupEscapeTest, Markdown) {
  EXPECT_EQ(EscapeMarkdown("a|b"), "a\\|b");
  EXPECT_EQ(EscapeMarkdown("*x* _y_ `z` [l](u) <b> &amp; ~s~ #h !"),
            "\\*x\\* \\_y\\_ \\`z\\` \\[l\\](u) \\<b\\> \\&amp; \\~s\\~ \\#h "
            "\\!");
  EXPECT_EQ(EscapeMarkdown("back\\slash"), "back\\\\slash");
  EXPECT_EQ(EscapeMarkdown("two\nlines\r\tx"), "two lines  x");
  EXPECT_EQ(EscapeMarkdown("pr3-cec 0.5"), "pr3-cec 0.5");
}

TEST(MarkupEscapeTest, MarkdownHoldsNoRawHtml) {
  const std::string escaped =
      EscapeMarkdown("<script>alert(1)</script><img src=x onerror=alert(1)>");
  EXPECT_EQ(
      escaped,
      "\\<script\\>alert(1)\\</script\\>\\<img src=x onerror=alert(1)\\>");
}

}  // namespace
}  // namespace safetrack
