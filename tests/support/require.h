// What a test needs from the machine (a tool, a device, an OpenGL backend).
// Locally a missing need is a skip that says why; with SAFETRACK_REQUIRE_ALL
// set (CI sets it) it is a failure, so that a package missing from dev.sh
// or a backend that broke cannot pass as "skipped".
#ifndef SAFETRACK_TESTS_SUPPORT_REQUIRE_H_
#define SAFETRACK_TESTS_SUPPORT_REQUIRE_H_

#include <cstdlib>
#include <string>

namespace safetrack::test_support {

inline bool RequireAll() {
  const char* value = std::getenv("SAFETRACK_REQUIRE_ALL");
  return value != nullptr && *value != '\0' && std::string(value) != "0";
}

}  // namespace safetrack::test_support

// Skips the test with `message`, or fails it under SAFETRACK_REQUIRE_ALL.
// For use in a test body or SetUp (it returns from the function).
#define SAFETRACK_SKIP_OR_FAIL(message)                             \
  do {                                                              \
    const std::string safetrack_skip_message = (message);           \
    if (::safetrack::test_support::RequireAll()) {                  \
      GTEST_FAIL() << safetrack_skip_message                        \
                   << " (a failure: SAFETRACK_REQUIRE_ALL is set)"; \
    } else {                                                        \
      GTEST_SKIP() << safetrack_skip_message;                       \
    }                                                               \
  } while (false)

#endif  // SAFETRACK_TESTS_SUPPORT_REQUIRE_H_
