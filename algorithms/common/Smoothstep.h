// The cubic smoothstep 3t^2 - 2t^3 of t clamped to [0, 1]: ramps that start and end with zero slope.
#pragma once

#include <algorithm>

namespace hairdig {

inline float smoothstep01(float t) {
  t = std::clamp(t, 0.f, 1.f);
  return t * t * (3.f - 2.f * t);
}

}  // namespace hairdig
