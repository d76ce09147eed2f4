#include "algorithms/capture/HairSegmentation.h"

#include "algorithms/common/KdTree.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace hairdig {

namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

enum : std::uint8_t { kNone = 0, kBody, kFar, kCandidate };

// 1. Per point, from its signed distance to the head (nearest world vertex, along its
// area-weighted normal): kNone (non-finite), kBody, kFar or kCandidate.
std::vector<std::uint8_t> headDistanceStages(const PointCloud& cloud, const HeadModel& head,
                                             const HairSegmentationOptions& options) {
  const std::size_t n = cloud.size();
  const TriangleMesh m = head.worldMesh();
  std::vector<Eigen::Vector3f> vn(m.vertices.size(), Eigen::Vector3f::Zero());
  for (const auto& f : m.faces) {
    const Eigen::Vector3f a = m.vertices[static_cast<std::size_t>(f[0])], b = m.vertices[static_cast<std::size_t>(f[1])],
                          c = m.vertices[static_cast<std::size_t>(f[2])];
    const Eigen::Vector3f fn = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k) vn[static_cast<std::size_t>(f[k])] += fn;
  }
  for (auto& x : vn) x = x.norm() > 0 ? Eigen::Vector3f(x.normalized()) : Eigen::Vector3f::UnitY();
  std::vector<std::uint8_t> stage(n, kNone);
  if (m.vertices.empty()) {
    for (std::size_t i = 0; i < n; ++i)
      if (cloud.positions[i].allFinite()) stage[i] = kCandidate;
    return stage;
  }
  const KdTree3 headTree(m.vertices, 16);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const Eigen::Vector3f& p = cloud.positions[i];
      if (!p.allFinite()) continue;
      const int v = headTree.nearest(p);
      const float sd = (p - headTree.point(v)).dot(vn[static_cast<std::size_t>(v)]);
      stage[i] = sd < options.minHeadDistanceMm ? kBody : sd > options.maxHeadDistanceMm ? kFar : kCandidate;
    }
  });
  return stage;
}

// Radii for the cloud's point spacing: the spacingQuantile of the candidates' nearest-neighbour
// distances (at most 20000 probed) over nominalSpacingMm scales the neighbour, link and coherence
// radii of o (never down).
void scaleRadiiToSpacing(const PointCloud& cloud, const std::vector<std::uint8_t>& stage, const KdTree3& tree,
                         HairSegmentationOptions& o, HairSegmentationResult& res) {
  std::vector<std::size_t> probe;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (stage[i] == kCandidate) probe.push_back(i);
  const std::size_t stride = std::max<std::size_t>(1, probe.size() / 20000);
  std::vector<float> nn((probe.size() + stride - 1) / stride, std::numeric_limits<float>::infinity());
  tbb::parallel_for(std::size_t(0), nn.size(), [&](std::size_t k) {
    const Eigen::Vector3f& p = cloud.positions[probe[k * stride]];
    std::vector<int> idx;
    std::vector<float> d;
    tree.knn(p, 2, idx, d);
    for (std::size_t j = 0; j < idx.size(); ++j)
      if (d[j] > 0.f) nn[k] = std::min(nn[k], d[j]);
  });
  nn.erase(std::remove_if(nn.begin(), nn.end(), [](float d) { return !std::isfinite(d); }), nn.end());
  if (nn.empty()) return;
  const std::size_t q = std::min(nn.size() - 1, static_cast<std::size_t>(o.spacingQuantile * static_cast<float>(nn.size())));
  std::nth_element(nn.begin(), nn.begin() + static_cast<std::ptrdiff_t>(q), nn.end());
  res.spacingMm = nn[q];
  res.radiusScale = std::max(1.f, res.spacingMm / std::max(o.nominalSpacingMm, 1e-3f));
  o.neighbourRadiusMm *= res.radiusScale;
  o.linkRadiusMm *= res.radiusScale;
  o.coherenceRadiusMm *= res.radiusScale;
}

// 2. Density over the whole cloud (outliers count as neighbours: a uniform outlier is sparse
// whatever its neighbours are): the candidates with at least minNeighbours within
// neighbourRadiusMm; the others count as sparse.
std::vector<std::size_t> denseCandidates(const PointCloud& cloud, const std::vector<std::uint8_t>& stage,
                                         const KdTree3& tree, const HairSegmentationOptions& o,
                                         HairSegmentationResult& res) {
  const std::size_t n = cloud.size();
  const float r2 = o.neighbourRadiusMm * o.neighbourRadiusMm;
  std::vector<std::uint8_t> dense(n, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      if (stage[i] != kCandidate) continue;
      int count = -1;  // the point itself
      tree.visitRadius(cloud.positions[i], o.neighbourRadiusMm, [&](int, float d2) {
        if (d2 <= r2) ++count;
        return count >= o.minNeighbours ? -1.f : r2;
      });
      dense[i] = count >= o.minNeighbours;
    }
  });
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < n; ++i) {
    if (stage[i] != kCandidate) continue;
    if (dense[i]) cand.push_back(i);
    else ++res.sparse;
  }
  return cand;
}

// True when more than half the candidates have a usable orientation.
bool candidatesHaveOrientations(const PointCloud& cloud, const std::vector<std::size_t>& cand) {
  std::size_t usable = 0;
  for (std::size_t i : cand) {
    const float s = cloud.orientations[i].squaredNorm();
    usable += std::isfinite(s) && s > 0.25f;
  }
  return usable * 2 > cand.size();
}

// 4. Orientation coherence among the candidates: a candidate is kept when its neighbours within
// coherenceRadiusMm agree with its orientation on average, or those along it (axialConeDeg) do.
std::vector<std::uint8_t> coherentCandidates(const PointCloud& cloud, const std::vector<std::size_t>& cand,
                                             const std::vector<Eigen::Vector3f>& cpos, const HairSegmentationOptions& o) {
  std::vector<std::uint8_t> keep(cand.size(), 1);
  const KdTree3 ctree(cpos, 32);
  const float c2 = o.coherenceRadiusMm * o.coherenceRadiusMm;
  const float cosAxial = std::cos(o.axialConeDeg * 3.14159265f / 180.f);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cand.size(), 512), [&](const auto& r) {
    for (std::size_t k = r.begin(); k < r.end(); ++k) {
      const Eigen::Vector3f d = cloud.orientations[cand[k]];
      const float dn = d.norm();
      if (!(dn > 0.5f) || !std::isfinite(dn)) continue;  // no orientation: not judged
      double sum = 0, axialSum = 0;
      int cnt = 0, axial = 0;
      ctree.visitRadius(cpos[k], o.coherenceRadiusMm, [&](int j, float d2) {
        if (j != static_cast<int>(k) && d2 <= c2) {
          const Eigen::Vector3f e = cloud.orientations[cand[static_cast<std::size_t>(j)]];
          const float en = e.norm();
          if (en > 0.5f && std::isfinite(en)) {
            const float c = std::abs(d.dot(e)) / (dn * en);
            sum += c, ++cnt;
            const Eigen::Vector3f v = cpos[static_cast<std::size_t>(j)] - cpos[k];
            const float vn = v.norm();
            if (vn > 1e-6f && std::abs(v.dot(d)) >= cosAxial * vn * dn) axialSum += c, ++axial;
          }
        }
        return c2;
      });
      const bool coherent = cnt == 0 || sum / cnt >= o.minCoherence ||
                            (axial >= o.minAxialNeighbours && axialSum / axial >= o.minAxialCoherence);
      if (!coherent) keep[k] = 0;
    }
  });
  return keep;
}

// 3. Connected components (links within linkRadiusMm, union-find in index order) of the points
// lpos: true for the points of components with at least minComponentPoints.
std::vector<std::uint8_t> inLargeComponents(const std::vector<Eigen::Vector3f>& lpos, const HairSegmentationOptions& o) {
  const KdTree3 ltree(lpos, 32);
  std::vector<std::vector<int>> links(lpos.size());
  const float l2 = o.linkRadiusMm * o.linkRadiusMm;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lpos.size(), 1024), [&](const auto& r) {
    for (std::size_t k = r.begin(); k < r.end(); ++k)
      ltree.visitRadius(lpos[k], o.linkRadiusMm, [&](int j, float d2) {
        if (j > static_cast<int>(k) && d2 <= l2) links[k].push_back(j);
        return l2;
      });
  });
  std::vector<int> parent(lpos.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t k = 0; k < lpos.size(); ++k)
    for (int j : links[k]) {
      const int a = findRoot(parent, static_cast<int>(k)), b = findRoot(parent, j);
      if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  std::vector<std::size_t> size(lpos.size(), 0);
  for (std::size_t k = 0; k < lpos.size(); ++k) ++size[static_cast<std::size_t>(findRoot(parent, static_cast<int>(k)))];
  std::vector<std::uint8_t> large(lpos.size(), 0);
  for (std::size_t k = 0; k < lpos.size(); ++k)
    large[k] = size[static_cast<std::size_t>(findRoot(parent, static_cast<int>(k)))] >= o.minComponentPoints;
  return large;
}

}  // namespace

HairSegmentationResult segmentHair(const PointCloud& cloud, const HeadModel& head,
                                   const HairSegmentationOptions& options, Progress& progress) {
  HairSegmentationResult res;
  const std::size_t n = cloud.size();
  res.isHair.assign(n, 0);
  if (n == 0) return res;
  progress.report(0.0, "hair segmentation: head distance");
  const std::vector<std::uint8_t> stage = headDistanceStages(cloud, head, options);
  for (auto s : stage) res.body += s == kBody, res.far += s == kFar;
  progress.checkCancelled();

  HairSegmentationOptions o = options;
  std::vector<Eigen::Vector3f> finite;
  for (std::size_t i = 0; i < n; ++i)
    if (cloud.positions[i].allFinite()) finite.push_back(cloud.positions[i]);
  const KdTree3 tree(finite, 32);
  if (o.scaleToSpacing && !finite.empty()) scaleRadiiToSpacing(cloud, stage, tree, o, res);

  progress.report(0.25, "hair segmentation: density");
  const std::vector<std::size_t> cand = denseCandidates(cloud, stage, tree, o, res);
  progress.checkCancelled();

  // 4 (before 3, so incoherent points do not bridge components).
  std::vector<Eigen::Vector3f> cpos(cand.size());
  for (std::size_t k = 0; k < cand.size(); ++k) cpos[k] = cloud.positions[cand[k]];
  std::vector<std::uint8_t> keep(cand.size(), 1);
  const bool haveOrient = o.useOrientationCoherence && cloud.hasOrientations() && candidatesHaveOrientations(cloud, cand);
  if (haveOrient && !cand.empty()) {
    progress.report(0.5, "hair segmentation: orientation coherence");
    keep = coherentCandidates(cloud, cand, cpos, o);
    for (auto k : keep) res.incoherent += k == 0;
  }
  progress.checkCancelled();

  progress.report(0.75, "hair segmentation: components");
  std::vector<std::size_t> live;
  for (std::size_t k = 0; k < cand.size(); ++k)
    if (keep[k]) live.push_back(k);
  std::vector<Eigen::Vector3f> lpos(live.size());
  for (std::size_t k = 0; k < live.size(); ++k) lpos[k] = cpos[live[k]];
  if (!lpos.empty()) {
    const std::vector<std::uint8_t> large = inLargeComponents(lpos, o);
    for (std::size_t k = 0; k < lpos.size(); ++k) {
      if (large[k]) {
        res.isHair[cand[live[k]]] = 1;
        ++res.hair;
      } else {
        ++res.detached;
      }
    }
  }
  progress.report(1.0, "hair segmentation done");
  return res;
}

}  // namespace hairdig
