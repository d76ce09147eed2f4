#include "algorithms/singleview/StrandCutter.h"

#include "algorithms/common/Random.h"
#include "model/Error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace hairdig {

bool insideMaskOrHidden(const Vec3f& p, const Photo& mask, const Camera& camera, const HeadDepthMap* headDepth,
                        float margin) {
  Eigen::Vector2d px;
  double z = 0;
  if (!camera.project(p.cast<double>(), px, &z)) return false;
  const int x = int(std::lround(px.x())), y = int(std::lround(px.y()));
  if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) return false;
  if (mask.row(y)[x * mask.channels] != 0) return true;
  return headDepth && headDepth->occluded(camera, p, margin);
}

Hairstyle cutStrands(const Hairstyle& hair, const Photo& mask, const Camera& camera, const HeadDepthMap* headDepth,
                     const StrandCutterOptions& o, CutStats* stats) {
  const std::string name = mask.path.empty() ? std::string("hair mask") : mask.path;
  if (mask.empty()) throwInputError(name, "the hair mask is empty");
  if (mask.width != camera.width || mask.height != camera.height)
    throwInputError(name, "the mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                              " but the photo/camera is " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
  const std::size_t n = hair.strandCount();
  std::vector<std::size_t> keepCount(n, 0);
  std::vector<std::uint8_t> wasCut(n, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t s = r.begin(); s < r.end(); ++s) {
      const auto pts = hair.strand(s);
      std::size_t k = 0;
      while (k < pts.size() && insideMaskOrHidden(pts[k], mask, camera, headDepth, o.occlusionMarginMm)) ++k;
      if (k < pts.size() && k > 0) {
        wasCut[s] = 1;
        Rng rng = itemRng(o.seed, s);
        const float frac = 1.f - uniform01(rng) * o.lengthVariation;
        float inside = 0;
        for (std::size_t i = 1; i < k; ++i) inside += (pts[i] - pts[i - 1]).norm();
        const float target = inside * frac;
        float acc = 0;
        std::size_t m = 1;
        while (m < k && acc + (pts[m] - pts[m - 1]).norm() <= target) acc += (pts[m] - pts[m - 1]).norm(), ++m;
        k = m;
      }
      float len = 0;
      for (std::size_t i = 1; i < k; ++i) len += (pts[i] - pts[i - 1]).norm();
      keepCount[s] = (k >= 2 && len >= o.minLengthMm) ? k : 0;
    }
  });
  Hairstyle out;
  CutStats st;
  st.strandsIn = n;
  for (std::size_t s = 0; s < n; ++s) {
    if (keepCount[s] == 0) {
      ++st.strandsRemoved;
      continue;
    }
    st.strandsCut += wasCut[s];
    out.addStrand(hair.strand(s).subspan(0, keepCount[s]));
  }
  st.strandsOut = out.strandCount();
  if (stats) *stats = st;
  return out;
}

}  // namespace hairdig
