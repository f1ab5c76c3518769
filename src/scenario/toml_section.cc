#include "src/scenario/toml_section.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "src/base/input_error.h"
#include "src/base/number_format.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] != b[j - 1]);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string Quote(std::string_view text) {
  return "\"" + std::string(text) + "\"";
}

}  // namespace

std::string ClosestMatch(std::string_view word,
                         const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = EditDistance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

void CheckTomlNesting(std::string_view text, const std::string& source,
                      bool report_lines) {
  int line = 1;
  // The closing bracket of each [ and { open outside strings and comments,
  // innermost last.
  std::string closers;
  int key_dots = 0;    // dots in the key being read: its parts - 1
  bool in_key = true;  // reading a key (or a header) rather than a value
  auto start_key = [&] {
    in_key = true;
    key_dots = 0;
  };
  auto fail = [&](const char* what) {
    const std::string where =
        report_lines ? source + ":" + std::to_string(line) : source;
    throw InputError(where + ": " + what + " nested more than " +
                     std::to_string(kMaxTomlNesting) + " levels deep");
  };
  std::size_t i = 0;
  auto skip_string = [&](char quote) {
    const bool multi = text.compare(i, 3, std::string(3, quote)) == 0;
    i += multi ? 3 : 1;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '\n') {
        if (!multi) return;  // the parser reports the unterminated string
        ++line;
      }
      if (c == '\\' && quote == '"') {
        i += 2;
        continue;
      }
      if (c == quote &&
          (!multi || text.compare(i, 3, std::string(3, quote)) == 0)) {
        i += multi ? 3 : 1;
        return;
      }
      ++i;
    }
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      skip_string(c);
      continue;
    }
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (c == '\n') {
      ++line;
      if (closers.empty()) start_key();
    } else if (c == '[' || c == '{') {
      closers += c == '[' ? ']' : '}';
      if (closers.size() > std::size_t{kMaxTomlNesting}) {
        fail("arrays or tables");
      }
      if (c == '{') start_key();
    } else if ((c == ']' || c == '}') && !closers.empty()) {
      closers.pop_back();
    } else if (c == ',' && !closers.empty() && closers.back() == '}') {
      start_key();
    } else if (c == '=') {
      in_key = false;
    } else if (c == '.' && in_key) {
      if (++key_dots >= kMaxTomlNesting) fail("keys");
    }
    ++i;
  }
}

toml::table ParseTomlDocument(std::string_view text,
                              const std::string& source) {
  CheckTomlNesting(text, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& error) {
    throw InputError(source + ":" + std::to_string(error.source().begin.line) +
                     ":" + std::to_string(error.source().begin.column) + ": " +
                     std::string(error.description()));
  }
}

std::string Describe(const toml::node& node) {
  if (node.is_table()) return "a table";
  if (node.is_array()) {
    const auto& array = *node.as_array();
    std::ostringstream out;
    out << "an array of " << array.size() << " element"
        << (array.size() == 1 ? "" : "s");
    return out.str();
  }
  if (auto value = node.value<std::string>())
    return "the string " + Quote(*value);
  if (node.is_boolean()) return *node.value<bool>() ? "true" : "false";
  if (node.is_integer()) return std::to_string(*node.value<std::int64_t>());
  if (node.is_floating_point()) return FormatDouble(*node.value<double>());
  return "a date or time";
}

TomlSection::TomlSection(const toml::table& table, std::string prefix,
                         std::string source, bool report_lines)
    : table_(table),
      prefix_(std::move(prefix)),
      source_(std::move(source)),
      report_lines_(report_lines) {}

void TomlSection::FailValidation(const std::string& error) const {
  const std::size_t colon = error.find(": ");
  const toml::node* node =
      colon == std::string::npos ? nullptr : table_.get(error.substr(0, colon));
  if (node == nullptr) throw InputError(Where() + FullKey(error));
  // A short array of numbers is shown as written: "found [41, 0]".
  std::string found = Describe(*node);
  const toml::array* array = node->as_array();
  if (array != nullptr && !array->empty() && array->size() <= 4 &&
      std::all_of(array->begin(), array->end(),
                  [](const toml::node& n) { return n.is_number(); })) {
    found = "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      found += (i > 0 ? ", " : "") + Describe(*array->get(i));
    }
    found += "]";
  }
  Fail(error.substr(0, colon), error.substr(colon + 2) + ", found " + found);
}

std::string TomlSection::FullKey(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TomlSection::Fail(std::string_view key, const std::string& what) const {
  if (const toml::node* node = table_.get(key)) FailAt(*node, key, what);
  throw InputError(Where() + FullKey(key) + ": " + what);
}

std::string TomlSection::Where() const {
  // A command-line flag names its key directly: "--set time.dt: ...".
  return source_ + (source_.rfind("--", 0) == 0 ? " " : ": ");
}

void TomlSection::FailAt(const toml::source_region& region,
                         std::string_view key, const std::string& what) const {
  if (!report_lines_ || region.begin.line <= 0) {
    throw InputError(Where() + FullKey(key) + ": " + what);
  }
  throw InputError(source_ + ":" + std::to_string(region.begin.line) + ":" +
                   std::to_string(region.begin.column) + ": " + FullKey(key) +
                   ": " + what);
}

void TomlSection::AllowOnly(
    std::initializer_list<std::string_view> allowed) const {
  for (const auto& [key, node] : table_) {
    (void)node;
    const std::string_view name = key.str();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) {
      continue;
    }
    std::vector<std::string> candidates;
    for (std::string_view candidate : allowed) {
      candidates.emplace_back(candidate);
    }
    std::string message = "unknown key";
    const std::string closest = ClosestMatch(name, candidates);
    if (!closest.empty())
      message += " (did you mean '" + FullKey(closest) + "'?)";
    FailAt(key.source(), name, message);
  }
}

const toml::node& TomlSection::Get(std::string_view key) const {
  const toml::node* node = table_.get(key);
  if (node == nullptr) Fail(key, "missing");
  return *node;
}

double TomlSection::Number(std::string_view key) const {
  const toml::node& node = Get(key);
  if (!node.is_number()) {
    FailAt(node, key, "expected a number, found " + Describe(node));
  }
  const double value = *node.value<double>();
  if (!std::isfinite(value)) {
    FailAt(node, key, "expected a finite number, found " + Describe(node));
  }
  return value;
}

double TomlSection::NumberAtLeast(std::string_view key, double minimum) const {
  const double value = Number(key);
  if (value < minimum) {
    Fail(key, "expected a number >= " + FormatDouble(minimum) + ", found " +
                  FormatDouble(value));
  }
  return value;
}

double TomlSection::PositiveNumber(std::string_view key) const {
  const double value = Number(key);
  if (!(value > 0)) {
    Fail(key, "expected a positive number, found " + FormatDouble(value));
  }
  return value;
}

int TomlSection::IntegerClamped(std::string_view key) const {
  const std::int64_t value =
      Integer(key, std::numeric_limits<std::int64_t>::min(),
              std::numeric_limits<std::int64_t>::max());
  return static_cast<int>(std::clamp<std::int64_t>(
      value, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

std::int64_t TomlSection::Integer(std::string_view key, std::int64_t minimum,
                                  std::int64_t maximum) const {
  const toml::node& node = Get(key);
  if (!node.is_integer()) {
    FailAt(node, key, "expected an integer, found " + Describe(node));
  }
  const std::int64_t value = *node.value<std::int64_t>();
  if (value < minimum || value > maximum) {
    FailAt(node, key,
           "expected an integer from " + std::to_string(minimum) + " to " +
               std::to_string(maximum) + ", found " + std::to_string(value));
  }
  return value;
}

bool TomlSection::Bool(std::string_view key) const {
  const toml::node& node = Get(key);
  if (!node.is_boolean()) {
    FailAt(node, key, "expected true or false, found " + Describe(node));
  }
  return *node.value<bool>();
}

std::string TomlSection::String(std::string_view key) const {
  const toml::node& node = Get(key);
  if (!node.is_string()) {
    FailAt(node, key, "expected a string, found " + Describe(node));
  }
  return *node.value<std::string>();
}

std::string TomlSection::Choice(std::string_view key,
                                const std::vector<std::string>& choices) const {
  const std::string value = String(key);
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) {
    return value;
  }
  std::string expected;
  for (std::string_view choice : choices) {
    if (!expected.empty()) expected += ", ";
    expected += Quote(choice);
  }
  Fail(key, "expected one of " + expected + ", found " + Quote(value));
}

std::vector<double> TomlSection::Numbers(std::string_view key,
                                         std::size_t count) const {
  const toml::node& node = Get(key);
  const toml::array* array = node.as_array();
  const std::string expected =
      "expected an array of " + std::to_string(count) + " numbers";
  if (array == nullptr || array->size() != count) {
    FailAt(node, key, expected + ", found " + Describe(node));
  }
  std::vector<double> values;
  for (const toml::node& element : *array) {
    if (!element.is_number()) {
      FailAt(element, key, expected + ", found " + Describe(element));
    }
    const double value = *element.value<double>();
    if (!std::isfinite(value)) {
      FailAt(element, key, expected + " (finite), found " + Describe(element));
    }
    values.push_back(value);
  }
  return values;
}

std::vector<std::array<double, 2>> TomlSection::Pairs(
    std::string_view key, std::size_t max_count) const {
  const toml::node& node = Get(key);
  const toml::array* array = node.as_array();
  const std::string expected = "expected an array of [x, y] points";
  if (array == nullptr)
    FailAt(node, key, expected + ", found " + Describe(node));
  if (array->size() > max_count) {
    FailAt(node, key,
           expected + " (at most " + std::to_string(max_count) + "), found " +
               std::to_string(array->size()));
  }
  std::vector<std::array<double, 2>> pairs;
  for (const toml::node& element : *array) {
    const toml::array* pair = element.as_array();
    if (pair == nullptr || pair->size() != 2) {
      FailAt(element, key, expected + ", found " + Describe(element));
    }
    std::array<double, 2> point{};
    for (std::size_t i = 0; i < 2; ++i) {
      const toml::node& number = *pair->get(i);
      if (!number.is_number() || !std::isfinite(*number.value<double>())) {
        FailAt(number, key,
               expected + " of finite numbers, found " + Describe(number));
      }
      point[i] = *number.value<double>();
    }
    pairs.push_back(point);
  }
  return pairs;
}

Interval TomlSection::Range(std::string_view key, bool strict) const {
  const std::vector<double> bounds = Numbers(key, 2);
  if (bounds[0] > bounds[1] || (strict && bounds[0] == bounds[1])) {
    Fail(key, "expected [lower, upper] with lower " +
                  std::string(strict ? "<" : "<=") + " upper, found [" +
                  FormatDouble(bounds[0]) + ", " + FormatDouble(bounds[1]) +
                  "]");
  }
  return {bounds[0], bounds[1]};
}

Eigen::Matrix2d TomlSection::Weight(std::string_view key, bool definite) const {
  const toml::node& node = Get(key);
  const std::string expected =
      std::string("expected a ") + (definite ? "positive" : "non-negative") +
      " number or a symmetric positive " + (definite ? "" : "semi-") +
      "definite 2x2 matrix [[a, b], [b, d]]";
  Eigen::Matrix2d weight;
  if (node.is_number()) {
    const double value = Number(key);
    if (definite ? !(value > 0) : value < 0) {
      FailAt(node, key, expected + ", found " + Describe(node));
    }
    return value * Eigen::Matrix2d::Identity();
  }
  const toml::array* rows = node.as_array();
  if (rows == nullptr || rows->size() != 2) {
    FailAt(node, key, expected + ", found " + Describe(node));
  }
  for (int i = 0; i < 2; ++i) {
    const toml::array* row = rows->get(i)->as_array();
    if (row == nullptr || row->size() != 2) {
      FailAt(node, key,
             expected + ", found row " + std::to_string(i + 1) + " as " +
                 Describe(*rows->get(i)));
    }
    for (int j = 0; j < 2; ++j) {
      const toml::node& element = *row->get(j);
      const std::optional<double> value = element.value<double>();
      if (!element.is_number() || !std::isfinite(*value)) {
        FailAt(element, key, expected + ", found " + Describe(element));
      }
      weight(i, j) = *value;
    }
  }
  if (weight(0, 1) != weight(1, 0)) {
    FailAt(node, key, expected + ", found an unsymmetric matrix");
  }
  const Eigen::Vector2d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(weight).eigenvalues();
  if (definite ? !(eigenvalues.minCoeff() > 0) : eigenvalues.minCoeff() < 0) {
    char eigenvalue[32];
    std::snprintf(eigenvalue, sizeof eigenvalue, "%.6g",
                  eigenvalues.minCoeff());
    FailAt(node, key,
           expected + ", found a matrix with eigenvalue " + eigenvalue);
  }
  return weight;
}

const toml::table& TomlSection::Table(std::string_view key) const {
  const toml::node& node = Get(key);
  if (!node.is_table()) {
    FailAt(node, key, "expected a table, found " + Describe(node));
  }
  return *node.as_table();
}

}  // namespace safetrack
