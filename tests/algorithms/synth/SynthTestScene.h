// Small generated inputs for the synth tests: an icosphere "head" and analytic strands around it.
#pragma once

#include "algorithms/common/Random.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"

#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace hairdig::test {

// A closed, outward-oriented icosphere of `radius` mm centred at `centre`; scalp = vertices with
// y > centre.y + 0.2 * radius.
inline HeadModel icosphereHead(float radius = 100.f, int subdivisions = 3,
                               const Eigen::Vector3f& centre = Eigen::Vector3f::Zero()) {
  const float t = (1.f + std::sqrt(5.f)) / 2.f;
  std::vector<Eigen::Vector3f> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> nf;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      nf.push_back({tri[0], a, c});
      nf.push_back({tri[1], b, a});
      nf.push_back({tri[2], c, b});
      nf.push_back({a, b, c});
    }
    f.swap(nf);
  }
  HeadModel head;
  head.name = "icosphere";
  for (const auto& p : v) head.mesh.vertices.push_back(centre + radius * p);
  head.mesh.faces = f;
  head.mesh.computeVertexNormals();
  for (const auto& p : v) head.scalpWeight.push_back(p.y() > 0.2f ? 1.f : 0.f);
  return head;
}

// `count` strands rooted on the upper cap of a sphere (radius headRadius, centre at the origin),
// leaving the face (+z, low polar angles) free, growing outward then falling with gravity and
// staying at least 2..10 mm outside the sphere. `points` vertices per strand, `lengthMm` long.
inline Hairstyle analyticHair(std::size_t count, float lengthMm = 160.f, int points = 60, float headRadius = 100.f,
                              std::uint64_t seed = 7, float wave = 0.f) {
  Hairstyle h;
  h.reserve(count, count * points);
  const float step = lengthMm / static_cast<float>(points - 1);
  std::size_t made = 0;
  for (std::uint64_t k = 0; made < count; ++k) {
    Rng rng = itemRng(seed, k);
    const float cosTheta = uniform(rng, 0.25f, 1.f);   // polar angle from +y up to ~75 deg
    const float phi = uniform(rng, 0.f, 6.2831853f);
    const float sinTheta = std::sqrt(1 - cosTheta * cosTheta);
    const Eigen::Vector3f n(sinTheta * std::sin(phi), cosTheta, sinTheta * std::cos(phi));
    if (n.z() > 0.55f && n.y() < 0.75f) continue;   // forehead / face stays bare
    const float layer = headRadius + uniform(rng, 2.f, 10.f);
    std::vector<Eigen::Vector3f> s;
    Eigen::Vector3f p = headRadius * n, d = n;
    const float wavePhase = uniform(rng, 0.f, 6.2831853f);
    for (int i = 0; i < points; ++i) {
      s.push_back(p);
      d = (d + 0.09f * Eigen::Vector3f(0, -1, 0)).normalized();
      Eigen::Vector3f q = p + step * d;
      if (wave > 0) {
        const Eigen::Vector3f side = d.cross(q.normalized()).normalized();
        q += wave * step * 0.25f * std::sin(0.35f * i + wavePhase) * side;
      }
      if (q.norm() < layer) q *= layer / q.norm();
      d = (q - p).normalized();
      p = q;
    }
    h.addStrand(s);
    ++made;
  }
  return h;
}

}  // namespace hairdig::test
