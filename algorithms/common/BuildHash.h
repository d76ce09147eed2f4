// Hashes of build parameters, the value a cache file records so that a reader can tell whether it
// holds the build it wants: splitmix64 chains over integers, float bit patterns and strings.
#pragma once

#include "algorithms/common/Random.h"

#include <cstdint>
#include <cstring>
#include <string>

namespace hairdig {

inline std::uint64_t hashMix(std::uint64_t h, std::uint64_t v) { return splitmix64(h ^ splitmix64(v)); }

inline std::uint64_t hashMixFloat(std::uint64_t h, float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  return hashMix(h, b);
}

inline std::uint64_t hashMixString(std::uint64_t h, const std::string& s) {
  for (unsigned char c : s) h = hashMix(h, c);
  return hashMix(h, s.size());
}

}  // namespace hairdig
