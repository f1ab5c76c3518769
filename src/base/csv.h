// The small CSV dialect safetrack reads and writes: comma-separated, no
// quoting, one record per line (LF or CRLF), numbers in C locale.
#ifndef SAFETRACK_SRC_BASE_CSV_H_
#define SAFETRACK_SRC_BASE_CSV_H_

#include <string_view>
#include <vector>

namespace safetrack {

// The fields of one line (its line ending already removed), split at every
// `separator` (a tab for TSV).
std::vector<std::string_view> SplitCsvFields(std::string_view line,
                                             char separator = ',');

// Parses the whole field as a double (also "nan", "inf"); false otherwise.
bool ParseCsvNumber(std::string_view field, double* value);

// Calls `line_fn(line_number, line)` for each line of `text`, line ending
// removed, counting from 1. A UTF-8 byte order mark before the first line
// (as spreadsheet programs write) is not part of it.
template <typename LineFn>
void ForEachCsvLine(std::string_view text, LineFn&& line_fn) {
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.remove_prefix(kByteOrderMark.size());
  }
  std::size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    line_fn(++line_number, line);
  }
}

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_CSV_H_
