#include "algorithms/capture/StrandIcp.h"

#include "algorithms/common/RigidFit.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace hairdig {

ExampleIndex::ExampleIndex(const ExampleSet& set) : set_(&set) {
  trees_.resize(set.size());
  for (std::size_t e = 0; e < set.size(); ++e) trees_[e] = std::make_unique<KdTree3>(set.strands.strand(e), 8);
}

namespace {

// The rigid fit of Eq. 3.3's ICP step (common/RigidFit), as a RigidTransform.
RigidTransform kabsch(const std::vector<Eigen::Vector3f>& P, const std::vector<Eigen::Vector3f>& Q,
                      const std::vector<float>& W) {
  const RigidFit fit = fitRigid(P, Q, W);
  RigidTransform T;
  if (fit.weight <= 0) return T;
  T.R = fit.R.cast<float>();
  T.u = fit.t.cast<float>();
  return T;
}

}  // namespace

IcpResult matchingError(const ExampleIndex& index, int example, std::span<const Eigen::Vector3f> cover,
                        const RigidTransform& T) {
  IcpResult r;
  r.T = T;
  const KdTree3& tree = index.tree(example);
  const int ns = static_cast<int>(tree.size());
  std::vector<std::uint8_t> hit(static_cast<std::size_t>(ns), 0);
  r.firstMatched = ns;
  r.lastMatched = -1;
  double e = 0, lin = 0;
  for (const auto& q : cover) {
    float d = 0;
    const int j = tree.nearest(T.applyInverse(q), &d);
    e += double(d) * d;
    lin += d;
    hit[static_cast<std::size_t>(j)] = 1;
    r.firstMatched = std::min(r.firstMatched, j);
    r.lastMatched = std::max(r.lastMatched, j);
  }
  r.error = static_cast<float>(e);
  r.samples = static_cast<int>(cover.size());
  r.meanDistance = cover.empty() ? 0.f : static_cast<float>(lin / double(cover.size()));
  for (auto h : hit) r.matchedExample += h;
  return r;
}

IcpResult alignExample(const ExampleIndex& index, int example, std::span<const Eigen::Vector3f> cover,
                       const Eigen::Vector3f* root, const RigidTransform& T0, int iterations) {
  const KdTree3& tree = index.tree(example);
  const std::size_t nc = cover.size();
  const std::size_t n = nc + (root ? 1 : 0);
  std::vector<Eigen::Vector3f> P(n), Q(n);
  std::vector<float> W(n, 1.f);
  std::vector<int> match(n, 0);
  for (std::size_t i = 0; i < nc; ++i) Q[i] = cover[i];
  if (root) Q[nc] = *root;
  RigidTransform T = T0;
  double prev = -1, err = 0;
  int it = 0;
  for (; it < std::max(1, iterations); ++it) {
    err = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const int j = tree.nearest(T.applyInverse(Q[i]));
      match[i] = j;
      P[i] = tree.point(j);
      err += (Q[i] - T.apply(P[i])).squaredNorm();
    }
    if (prev >= 0 && std::abs(prev - err) <= 1e-4 * std::max(prev, 1e-6)) break;
    prev = err;
    T = kabsch(P, Q, W);
  }
  IcpResult r;
  r.T = T;
  r.iterations = it;
  // Final correspondences and E under the final transform.
  const int ns = static_cast<int>(tree.size());
  std::vector<std::uint8_t> hit(static_cast<std::size_t>(ns), 0);
  r.firstMatched = ns;
  r.lastMatched = -1;
  err = 0;
  double lin = 0;
  for (std::size_t i = 0; i < n; ++i) {
    float d = 0;
    const int j = tree.nearest(T.applyInverse(Q[i]), &d);
    err += double(d) * d;
    lin += d;
    if (i < nc) {
      hit[static_cast<std::size_t>(j)] = 1;
      r.firstMatched = std::min(r.firstMatched, j);
      r.lastMatched = std::max(r.lastMatched, j);
    } else {
      r.rootMatch = j;
    }
  }
  r.error = static_cast<float>(err);
  r.samples = static_cast<int>(n);
  r.meanDistance = n ? static_cast<float>(lin / double(n)) : 0.f;
  for (auto h : hit) r.matchedExample += h;
  return r;
}

RigidTransform rotationAbout(const Eigen::Vector3f& pivot, const Eigen::Vector3f& up, float angle) {
  RigidTransform T;
  T.R = Eigen::AngleAxisf(angle, up.normalized()).toRotationMatrix();
  T.u = pivot - T.R * pivot;
  return T;
}

std::vector<Eigen::Vector3f> fittingSamples(std::span<const Eigen::Vector3f> strand, float spacingMm, int minSamples,
                                            int maxSamples) {
  if (strand.size() < 2) return {strand.begin(), strand.end()};
  float len = 0;
  for (std::size_t i = 1; i < strand.size(); ++i) len += (strand[i] - strand[i - 1]).norm();
  const int n = std::clamp(static_cast<int>(std::lround(len / std::max(spacingMm, 1e-3f))) + 1, std::max(2, minSamples),
                           std::max(2, maxSamples));
  return resamplePolyline(strand, static_cast<std::size_t>(n));
}

}  // namespace hairdig
