// The lower-case extension of a path including the dot (".hair", "" when there is none); the
// readers and writers dispatch on it.
#pragma once

#include <string>

namespace hairdig {

std::string lowercaseExtension(const std::string& path);

}  // namespace hairdig
