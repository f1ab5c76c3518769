// Numbers as text. FormatDouble for files that are read back (exact);
// FormatSignificant for what people read in reports, figure labels and
// messages: the shortest of fixed or exponent notation with a given count of
// significant digits (printf's %.Ng), so 0.1 stays "0.1" and 1e-05 is not
// 0.00001.
#ifndef SAFETRACK_SRC_BASE_NUMBER_FORMAT_H_
#define SAFETRACK_SRC_BASE_NUMBER_FORMAT_H_

#include <string>

namespace safetrack {

// Shortest decimal text that parses back to exactly `value` ("nan", "inf",
// "-inf" for non-finite values).
std::string FormatDouble(double value);

// `value` to `digits` significant digits (1 to 17), as printf's "%.*g".
std::string FormatSignificant(double value, int digits);

// A duration for messages, two significant digits in a fitting unit:
// "0.62 s", "43 min", "1.7 h".
std::string FormatDuration(double seconds);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_NUMBER_FORMAT_H_
