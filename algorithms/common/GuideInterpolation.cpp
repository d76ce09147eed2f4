#include "algorithms/common/GuideInterpolation.h"

#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/ScalpSampler.h"
#include "model/Error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace hairdig {

namespace {

// The guides with >= 2 points, each resampled to `points` points.
Hairstyle resampledGuides(const Hairstyle& guides, std::size_t& points) {
  if (points == 0)
    for (std::size_t i = 0; i < guides.strandCount(); ++i) points = std::max(points, guides.strandSize(i));
  Hairstyle out;
  for (std::size_t i = 0; i < guides.strandCount(); ++i) {
    if (guides.strandSize(i) < 2) continue;
    const auto pts = resamplePolyline(guides.strand(i), points);
    out.addStrand(pts);
  }
  return out;
}

std::vector<Vec3f> rootsOf(const Hairstyle& h) {
  std::vector<Vec3f> roots(h.strandCount());
  for (std::size_t i = 0; i < roots.size(); ++i) roots[i] = h.root(i);
  return roots;
}

float medianNearestSpacing(const KdTree3& tree) {
  std::vector<float> spacing;
  std::vector<int> idx;
  std::vector<float> dist;
  for (const Vec3f& p : tree.points()) {
    tree.knn(p, 2, idx, dist);
    if (dist.size() == 2) spacing.push_back(dist[1]);
  }
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return spacing[spacing.size() / 2];
}

// Child roots on the scalp, within `reach` of a guide root (rejection from an oversampled,
// well-spread scalp sampling; its order is shuffled, so the kept prefix stays spread).
std::vector<Vec3f> scalpRoots(const HeadModel& head, const KdTree3& guideRoots, std::size_t n, float reach,
                              std::uint64_t seed) {
  std::vector<Vec3f> roots;
  for (std::size_t attempt = 0, want = n * 2; attempt < 4 && roots.size() < n; ++attempt, want *= 3) {
    roots.clear();
    for (const ScalpSample& s : sampleScalp(head, want, seed + attempt)) {
      float d = 0;
      guideRoots.nearest(s.position, &d);
      if (d <= reach) roots.push_back(s.position);
      if (roots.size() == n) break;
    }
  }
  return roots;
}

// Child roots between guide roots: a random point of the triangle a random guide root forms with
// its two nearest neighbours, kept when within `reach` of that guide root.
std::vector<Vec3f> rootsBetweenGuides(const KdTree3& guideRoots, std::size_t n, float reach, std::uint64_t seed) {
  std::vector<Vec3f> roots(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512), [&](const auto& range) {
    std::vector<int> idx;
    std::vector<float> dist;
    for (std::size_t c = range.begin(); c != range.end(); ++c) {
      Rng rng = itemRng(seed, c);
      const auto g = static_cast<int>(std::min<std::size_t>(guideRoots.size() - 1,
                                                            static_cast<std::size_t>(uniform01(rng) * guideRoots.size())));
      const Vec3f& a = guideRoots.point(g);
      guideRoots.knn(a, 3, idx, dist);
      const Vec3f& b = guideRoots.point(idx[std::min<std::size_t>(1, idx.size() - 1)]);
      const Vec3f& d = guideRoots.point(idx.back());
      float u = uniform01(rng), v = uniform01(rng);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      Vec3f p = a + u * (b - a) + v * (d - a);
      if ((p - a).norm() > reach) p = a + (p - a).normalized() * reach;
      roots[c] = p;
    }
  });
  return roots;
}

// c(s) = r + sum_i w_i (g_i(s) - g_i(0)) over the k nearest guides by root distance.
void blendChildren(const Hairstyle& guides, const KdTree3& guideRoots, const std::vector<Vec3f>& roots, int k,
                   float epsMm, std::size_t points, std::vector<Vec3f>& out) {
  out.assign(roots.size() * points, Vec3f::Zero());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, roots.size(), 256), [&](const auto& range) {
    std::vector<int> idx;
    std::vector<float> dist;
    std::vector<float> w;
    for (std::size_t c = range.begin(); c != range.end(); ++c) {
      guideRoots.knn(roots[c], k, idx, dist);
      w.resize(idx.size());
      float sum = 0;
      for (std::size_t i = 0; i < idx.size(); ++i) sum += (w[i] = 1.f / (dist[i] * dist[i] + epsMm * epsMm));
      Vec3f* child = out.data() + c * points;
      for (std::size_t i = 0; i < idx.size(); ++i) {
        const auto g = guides.strand(static_cast<std::size_t>(idx[i]));
        for (std::size_t j = 0; j < points; ++j) child[j] += (w[i] / sum) * (g[j] - g[0]);
      }
      for (std::size_t j = 0; j < points; ++j) child[j] += roots[c];
    }
  });
}

}  // namespace

GuideInterpolationResult interpolateGuides(const Hairstyle& guidesIn, const HeadModel* head,
                                           const GuideInterpolationOptions& options) {
  std::size_t points = options.points;
  GuideInterpolationResult result;
  Hairstyle guides = resampledGuides(guidesIn, points);
  if (guides.strandCount() < 2) throw InputError("guide interpolation needs at least 2 guide strands of 2 or more points");
  result.guides = guides.strandCount();
  const KdTree3 guideRoots(rootsOf(guides));
  result.medianGuideSpacingMm = medianNearestSpacing(guideRoots);
  const float reach = options.rootReachMm > 0 ? options.rootReachMm : std::max(2.f * result.medianGuideSpacingMm, 1.f);
  const std::size_t children = options.strands > result.guides ? options.strands - result.guides : 0;

  std::vector<Vec3f> roots;
  if (head && head->hasScalp() && children > 0) {
    roots = scalpRoots(*head, guideRoots, children, reach, options.seed);
    if (roots.size() < children / 2)
      throw InputError("guide interpolation: the head's scalp lies farther than " + std::to_string(reach) +
                       " mm from the guide roots (" + std::to_string(roots.size()) + " of " +
                       std::to_string(children) + " roots found): are the head and the guides in one frame?");
    result.rootsOnScalp = true;
  }
  if (roots.size() < children) {
    auto between = rootsBetweenGuides(guideRoots, children - roots.size(), reach, options.seed ^ 0x5bd1e995u);
    roots.insert(roots.end(), between.begin(), between.end());
  }
  std::vector<Vec3f> childPoints;
  // eps keeps the weights finite at a guide root (and for guides sharing one root).
  const float epsMm = std::max(0.25f * result.medianGuideSpacingMm, 0.01f);
  blendChildren(guides, guideRoots, roots, std::max(1, options.neighbours), epsMm, points, childPoints);

  result.strands = std::move(guides);
  result.strands.reserve(result.guides + roots.size(), (result.guides + roots.size()) * points);
  for (std::size_t c = 0; c < roots.size(); ++c)
    result.strands.addStrand(std::span<const Vec3f>(childPoints.data() + c * points, points));
  return result;
}

}  // namespace hairdig
