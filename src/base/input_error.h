// Errors in what a user gave safetrack (files, flags, values). The CLI turns
// them into one message and exit code 2; anything else that escapes is an
// internal failure (exit code 1).
#ifndef SAFETRACK_SRC_BASE_INPUT_ERROR_H_
#define SAFETRACK_SRC_BASE_INPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace safetrack {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message)
      : std::runtime_error(message) {}
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_INPUT_ERROR_H_
