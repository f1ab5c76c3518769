// The names of an enum's values, spelled in one table per enum: files,
// flags, messages and reports all read and print them through it.
//
//   enum class Color { kRed, kBlue };
//   inline constexpr NameTable<Color, 2> kColorNames{{
//       {Color::kRed, "red"}, {Color::kBlue, "blue"}}};
//   NameOf(kColorNames, Color::kBlue) == "blue"
//   ValueOf(kColorNames, "red") == Color::kRed
#ifndef SAFETRACK_SRC_BASE_NAME_TABLE_H_
#define SAFETRACK_SRC_BASE_NAME_TABLE_H_

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace safetrack {

template <typename Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

template <typename Enum, std::size_t N>
using NameTable = std::array<EnumName<Enum>, N>;

// The name of `value`; "?" for a value the table lacks (a programming
// error: every table lists every value, which the tests check).
template <typename Enum, std::size_t N>
constexpr std::string_view NameOf(const NameTable<Enum, N>& table, Enum value) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

// The value named `name`, if any.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> ValueOf(const NameTable<Enum, N>& table,
                                      std::string_view name) {
  for (const EnumName<Enum>& entry : table) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

// The names in table order, for choices in messages and flags.
template <typename Enum, std::size_t N>
std::vector<std::string> NamesOf(const NameTable<Enum, N>& table) {
  std::vector<std::string> names;
  for (const EnumName<Enum>& entry : table) names.emplace_back(entry.name);
  return names;
}

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_NAME_TABLE_H_
