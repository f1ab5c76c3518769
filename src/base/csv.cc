#include "src/base/csv.h"

#include <charconv>

namespace safetrack {

std::vector<std::string_view> SplitCsvFields(std::string_view line,
                                             char separator) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(separator, start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool ParseCsvNumber(std::string_view field, double* value) {
  const char* end = field.data() + field.size();
  const auto [ptr, error] = std::from_chars(field.data(), end, *value);
  return !field.empty() && error == std::errc() && ptr == end;
}

}  // namespace safetrack
