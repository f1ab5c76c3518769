#include "src/base/terminal_text.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace safetrack {
namespace {

TEST(TerminalTextTest, ControlCharactersAreEscaped) {
  EXPECT_EQ(ForTerminal("key \x1b[31mred\x1b[0m\r\a\x7f"),
            "key \\x1b[31mred\\x1b[0m\\x0d\\x07\\x7f");
  EXPECT_EQ(ForTerminal("line one\nline two\tand a tab"),
            "line one\nline two\tand a tab");
  EXPECT_EQ(ForTerminal("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 stays
}

TEST(TerminalTextTest, LongMessagesAreCutSayingHowMuch) {
  const std::string message = "found '" + std::string(10'000'000, 'a') + "'";
  const std::string shown = ForTerminal(message);
  EXPECT_LT(shown.size(), kMaxMessageBytes + 64);
  EXPECT_EQ(shown.substr(0, 8), "found 'a");
  EXPECT_NE(shown.find("(" + std::to_string(message.size() - kMaxMessageBytes) +
                       " more bytes not shown)"),
            std::string::npos);
  EXPECT_EQ(ForTerminal(std::string(kMaxMessageBytes, 'b')),
            std::string(kMaxMessageBytes, 'b'));
}

TEST(TerminalStreambufTest, EscapesWhatPassesThroughItUncut) {
  std::stringbuf target;
  TerminalStreambuf escaping(&target);
  std::ostream out(&escaping);
  const std::string long_name(5000, 'n');
  out << "case \x1b[31mred\x1b[0m: " << 0.25 << '\n'
      << long_name << '\r' << '\t' << "caf\xc3\xa9" << std::flush;
  EXPECT_EQ(target.str(), "case \\x1b[31mred\\x1b[0m: 0.25\n" + long_name +
                              "\\x0d\tcaf\xc3\xa9");
}

}  // namespace
}  // namespace safetrack
