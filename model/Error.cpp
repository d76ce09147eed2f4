#include "model/Error.h"

namespace hairdig {

std::string formatInputError(const std::string& path, const std::string& reason, long long byteOffset,
                             long long line) {
  std::string s = path + ": " + reason;
  if (byteOffset >= 0) s += " (byte offset " + std::to_string(byteOffset) + ")";
  if (line >= 0) s += " (line " + std::to_string(line) + ")";
  return s;
}

}  // namespace hairdig
