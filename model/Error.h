// Error types shared by every layer. InputError means the user's data is wrong (CLI exit 2);
// anything else escaping a command is an internal failure (CLI exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace hairdig {

// "file: what is wrong (byte offset N)" or "(line N)"; the message is complete and user-facing.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// Builds "path: reason" and appends " (byte offset N)" / " (line N)" when given (>= 0).
std::string formatInputError(const std::string& path, const std::string& reason,
                             long long byteOffset = -1, long long line = -1);

[[noreturn]] inline void throwInputError(const std::string& path, const std::string& reason,
                                         long long byteOffset = -1, long long line = -1) {
  throw InputError(formatInputError(path, reason, byteOffset, line));
}

}  // namespace hairdig
