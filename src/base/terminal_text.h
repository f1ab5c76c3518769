// Text as a terminal shows it. Messages and summaries quote what the user
// gave (a key, a cell, a case or file name), and a hostile or broken input
// must not reach the terminal raw: control characters (the ESC of escape
// sequences, carriage returns, bells; all below 0x20 but newline and tab,
// and DEL) are written as \xNN. An error message longer than
// kMaxMessageBytes is also cut, saying how much was left out.
#ifndef SAFETRACK_SRC_BASE_TERMINAL_TEXT_H_
#define SAFETRACK_SRC_BASE_TERMINAL_TEXT_H_

#include <cstddef>
#include <streambuf>
#include <string>
#include <string_view>

namespace safetrack {

inline constexpr std::size_t kMaxMessageBytes = 2000;

std::string ForTerminal(std::string_view message);

// A stream buffer that passes everything to `target` with control
// characters escaped as ForTerminal escapes them, uncut: the command line
// puts it under std::cout, so what a command prints (a sweep's summary, the
// files verify or snapshot check name) cannot carry escape sequences.
class TerminalStreambuf final : public std::streambuf {
 public:
  explicit TerminalStreambuf(std::streambuf* target) : target_(target) {}

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* text, std::streamsize count) override;
  int sync() override { return target_->pubsync(); }

 private:
  std::streambuf* target_;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_TERMINAL_TEXT_H_
