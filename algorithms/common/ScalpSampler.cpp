#include "algorithms/common/ScalpSampler.h"

#include "algorithms/common/Random.h"
#include "model/Error.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <numeric>

namespace hairdig {

namespace {

std::uint32_t spreadBits(std::uint32_t v) {
  v &= 0x3ff;
  v = (v | (v << 16)) & 0x030000FF;
  v = (v | (v << 8)) & 0x0300F00F;
  v = (v | (v << 4)) & 0x030C30C3;
  v = (v | (v << 2)) & 0x09249249;
  return v;
}

struct ScalpFaces {
  std::vector<int> faces;       // Morton-ordered scalp faces
  std::vector<double> cumArea;  // inclusive prefix sums of world areas
};

ScalpFaces collectScalpFaces(const HeadModel& head) {
  ScalpFaces out;
  if (!head.hasScalp()) return out;
  const float s2 = head.transform.scale * head.transform.scale;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const auto& v : head.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3f ext = (hi - lo).cwiseMax(Eigen::Vector3f::Constant(1e-6f));
  std::vector<std::pair<std::uint32_t, int>> keyed;
  for (int f = 0; f < int(head.mesh.faces.size()); ++f) {
    if (!head.isScalpFace(f)) continue;
    const auto& F = head.mesh.faces[f];
    const Eigen::Vector3f c =
        (head.mesh.vertices[F[0]] + head.mesh.vertices[F[1]] + head.mesh.vertices[F[2]]) / 3.f;
    const Eigen::Vector3f q = ((c - lo).cwiseQuotient(ext) * 1023.f).cwiseMax(0.f).cwiseMin(1023.f);
    const std::uint32_t key = spreadBits(std::uint32_t(q.x())) | (spreadBits(std::uint32_t(q.y())) << 1) |
                              (spreadBits(std::uint32_t(q.z())) << 2);
    keyed.emplace_back(key, f);
  }
  std::sort(keyed.begin(), keyed.end());
  double acc = 0;
  for (const auto& [key, f] : keyed) {
    const auto& F = head.mesh.faces[f];
    const Eigen::Vector3f& a = head.mesh.vertices[F[0]];
    const double area = 0.5 * double((head.mesh.vertices[F[1]] - a).cross(head.mesh.vertices[F[2]] - a).norm()) * s2;
    if (area <= 0) continue;
    acc += area;
    out.faces.push_back(f);
    out.cumArea.push_back(acc);
  }
  return out;
}

}  // namespace

double scalpArea(const HeadModel& head) {
  const ScalpFaces sf = collectScalpFaces(head);
  return sf.cumArea.empty() ? 0.0 : sf.cumArea.back();
}

std::vector<ScalpSample> sampleScalp(const HeadModel& head, std::size_t n, std::uint64_t seed) {
  head.checkInvariants();
  const ScalpFaces sf = collectScalpFaces(head);
  if (sf.faces.empty()) throwInputError(head.name, "the head has no scalp (no face with scalp weight >= 0.5)");
  std::vector<ScalpSample> out(n);
  if (n == 0) return out;
  const double total = sf.cumArea.back();
  const bool haveNormals = head.mesh.normals.size() == head.mesh.vertices.size();
  for (std::size_t j = 0; j < n; ++j) {
    Rng rng = itemRng(seed, j);
    const double u = (double(j) + double(uniform01(rng))) / double(n) * total;
    std::size_t k = std::size_t(std::lower_bound(sf.cumArea.begin(), sf.cumArea.end(), u) - sf.cumArea.begin());
    k = std::min(k, sf.faces.size() - 1);
    const int f = sf.faces[k];
    const auto& F = head.mesh.faces[f];
    const float r1 = std::sqrt(uniform01(rng)), r2 = uniform01(rng);
    const float wa = 1.f - r1, wb = r1 * (1.f - r2), wc = r1 * r2;
    const Eigen::Vector3f& a = head.mesh.vertices[F[0]];
    const Eigen::Vector3f& b = head.mesh.vertices[F[1]];
    const Eigen::Vector3f& c = head.mesh.vertices[F[2]];
    const Eigen::Vector3f local = wa * a + wb * b + wc * c;
    Eigen::Vector3f nrm = (b - a).cross(c - a);
    if (haveNormals) {
      const Eigen::Vector3f blend =
          wa * head.mesh.normals[F[0]] + wb * head.mesh.normals[F[1]] + wc * head.mesh.normals[F[2]];
      if (blend.squaredNorm() > 1e-12f) nrm = blend;
    }
    nrm.normalize();
    out[j].position = head.transform.apply(local);
    out[j].normal = head.transform.applyToDirection(nrm).normalized();
    out[j].face = f;
  }
  // Deterministic Fisher-Yates shuffle so that prefixes are spread over the whole scalp.
  Rng rng = itemRng(seed ^ 0x5CA1Bull, n);
  for (std::size_t i = n - 1; i > 0; --i) {
    const std::size_t r = std::uniform_int_distribution<std::size_t>(0, i)(rng);
    std::swap(out[i], out[r]);
  }
  return out;
}

}  // namespace hairdig
