#include "io/FileExtension.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace hairdig {

std::string lowercaseExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

}  // namespace hairdig
