// Typed, validated reads from one table of a TOML document. Every failure
// throws InputError with one message naming the source, the line and column
// where the parser recorded them, the full key, what was expected and what
// was found. Unknown keys are refused with the closest valid key suggested.
#ifndef SAFETRACK_SRC_SCENARIO_TOML_SECTION_H_
#define SAFETRACK_SRC_SCENARIO_TOML_SECTION_H_

#include <toml++/toml.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/name_table.h"
#include "src/model/unicycle.h"

namespace safetrack {

// The closest candidate within a small edit distance, or "" if none is.
std::string ClosestMatch(std::string_view word,
                         const std::vector<std::string>& candidates);

class TomlSection {
 public:
  // `prefix` is the dotted path of the table ("" at the top level, "robot",
  // "obstacle[1]"); `source` names the document ("pr3.toml", "--set"). A
  // source that is a flag ("--set") is followed by the key itself in
  // messages: "--set time.dt: expected ...".
  // Line numbers are left out of messages when !report_lines (for
  // documents that are not files, such as --set assignments).
  TomlSection(const toml::table& table, std::string prefix, std::string source,
              bool report_lines = true);

  const toml::table& table() const { return table_; }
  // A section for a sub-table, with the same source.
  TomlSection Child(const toml::table& table, std::string prefix) const {
    return TomlSection(table, std::move(prefix), source_, report_lines_);
  }
  bool Has(std::string_view key) const { return table_.contains(key); }
  // Refuses any key of the table not in `allowed`.
  void AllowOnly(std::initializer_list<std::string_view> allowed) const;

  // A finite number (TOML integer or float).
  double Number(std::string_view key) const;
  double NumberAtLeast(std::string_view key, double minimum) const;
  double PositiveNumber(std::string_view key) const;
  // An integer, clamped to int's ends (which no option's range admits, so
  // the range check after it refuses the value as written).
  int IntegerClamped(std::string_view key) const;
  std::int64_t Integer(std::string_view key, std::int64_t minimum,
                       std::int64_t maximum) const;
  bool Bool(std::string_view key) const;
  std::string String(std::string_view key) const;
  // A string that must be one of `choices`.
  std::string Choice(std::string_view key,
                     const std::vector<std::string>& choices) const;
  // A string that must be one of the table's names, as its value.
  template <typename Enum, std::size_t N>
  Enum Choice(std::string_view key, const NameTable<Enum, N>& table) const {
    return *ValueOf(table, Choice(key, NamesOf(table)));
  }
  // An array of exactly `count` finite numbers.
  std::vector<double> Numbers(std::string_view key, std::size_t count) const;
  // An array of [x, y] pairs of finite numbers, at most `max_count`.
  std::vector<std::array<double, 2>> Pairs(std::string_view key,
                                           std::size_t max_count) const;
  // [lower, upper] with lower <= upper (lower < upper if strict).
  Interval Range(std::string_view key, bool strict) const;
  // A weight: a non-negative scalar s (meaning s I) or a 2x2 array of arrays,
  // symmetric and positive semidefinite (positive definite if `definite`).
  Eigen::Matrix2d Weight(std::string_view key, bool definite) const;
  // A sub-table, for sections and array-of-table entries.
  const toml::table& Table(std::string_view key) const;

  [[noreturn]] void Fail(std::string_view key, const std::string& what) const;
  [[noreturn]] void FailAt(const toml::node& node, std::string_view key,
                           const std::string& what) const {
    FailAt(node.source(), key, what);
  }
  [[noreturn]] void FailAt(const toml::source_region& region,
                           std::string_view key, const std::string& what) const;
  // An options struct's IsValid message, "key: expected ...", reported at
  // the key's line with the value as written ("..., found 0"); a message
  // naming a key the section does not have (a default that another key made
  // invalid) is reported as the section's.
  [[noreturn]] void FailValidation(const std::string& error) const;
  std::string FullKey(std::string_view key) const;

 private:
  const toml::node& Get(std::string_view key) const;
  // The source and its separator before a key in a message.
  std::string Where() const;

  const toml::table& table_;
  std::string prefix_;
  std::string source_;
  bool report_lines_;
};

// A short description of a node for "found ..." messages.
std::string Describe(const toml::node& node);

// toml++ reads nested tables and arrays by recursion, so a document deep
// enough ([a.a.a...] headers or dotted keys of thousands of parts, arrays in
// arrays) overflows the stack. Every TOML text is checked with this before
// it is parsed: more than kMaxTomlNesting levels of brackets, or key parts,
// throws InputError naming the source and (with report_lines) the line.
// Real files need a handful.
inline constexpr int kMaxTomlNesting = 64;
void CheckTomlNesting(std::string_view text, const std::string& source,
                      bool report_lines = true);

// A TOML document, checked with CheckTomlNesting first; a syntax error
// throws InputError "source:line:column: what".
toml::table ParseTomlDocument(std::string_view text, const std::string& source);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SCENARIO_TOML_SECTION_H_
