// A closed UV sphere head for tests and benchmarks: outward CCW faces, scalp = the upper half
// (y > 0). Small, exact and cheap, unlike the default head.
#pragma once

#include "model/HeadModel.h"

#include <cmath>
#include <numbers>

namespace hairdig::test {

inline HeadModel sphereHead(float radius, int rings = 24, int segments = 48) {
  HeadModel head;
  auto& m = head.mesh;
  m.vertices.emplace_back(0, radius, 0);
  for (int r = 1; r < rings; ++r) {
    const float th = std::numbers::pi_v<float> * r / rings;
    for (int s = 0; s < segments; ++s) {
      const float ph = 2 * std::numbers::pi_v<float> * s / segments;
      m.vertices.emplace_back(radius * std::sin(th) * std::cos(ph), radius * std::cos(th),
                              radius * std::sin(th) * std::sin(ph));
    }
  }
  m.vertices.emplace_back(0, -radius, 0);
  const int bottom = int(m.vertices.size()) - 1;
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) m.faces.emplace_back(0, ring(1, s + 1), ring(1, s));
  for (int r = 1; r < rings - 1; ++r)
    for (int s = 0; s < segments; ++s) {
      m.faces.emplace_back(ring(r, s), ring(r, s + 1), ring(r + 1, s + 1));
      m.faces.emplace_back(ring(r, s), ring(r + 1, s + 1), ring(r + 1, s));
    }
  for (int s = 0; s < segments; ++s) m.faces.emplace_back(bottom, ring(rings - 1, s), ring(rings - 1, s + 1));
  for (const auto& v : m.vertices) head.scalpWeight.push_back(v.y() > 0 ? 1.f : 0.f);
  return head;
}

}  // namespace hairdig::test
