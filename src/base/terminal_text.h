// Error messages as a terminal shows them. Messages quote what the user
// gave (a key, a cell, a name), and a hostile or broken input must not
// reach the terminal raw: control characters (the ESC of escape sequences,
// carriage returns, bells; all below 0x20 but newline and tab, and DEL)
// are written as \xNN, and a message longer than kMaxMessageBytes is cut,
// saying how much was left out.
#ifndef SAFETRACK_SRC_BASE_TERMINAL_TEXT_H_
#define SAFETRACK_SRC_BASE_TERMINAL_TEXT_H_

#include <cstddef>
#include <string>
#include <string_view>

namespace safetrack {

inline constexpr std::size_t kMaxMessageBytes = 2000;

std::string ForTerminal(std::string_view message);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_TERMINAL_TEXT_H_
