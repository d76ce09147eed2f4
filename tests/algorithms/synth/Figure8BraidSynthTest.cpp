// The second braid generator (Figure8BraidSynthesizer): truth geometry, fibres in their tubes, a
// one-sided scan (only the side facing the scanner), noise, outliers, scale lines on the scan.
#include "algorithms/braid/BraidScaleLines.h"
#include "algorithms/common/KdTree.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/Figure8BraidSynthesizer.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

namespace {

Figure8BraidOptions small() {
  Figure8BraidOptions o;
  o.lengthMm = 100.f;
  o.fibresPerStrand = 60;
  o.seed = 4;
  return o;
}

BraidSynthResult make(const Figure8BraidOptions& o) {
  NullProgress np;
  return synthesizeFigure8Braid(defaultHead(), o, np);
}

}  // namespace

TEST(Figure8BraidSynth, TruthFibresAndOneSidedScan) {
  const Figure8BraidOptions o = small();
  const BraidSynthResult r = make(o);
  ASSERT_EQ(r.truth.braids.size(), 1u);
  const BraidCurves& b = r.truth.braids[0];
  ASSERT_EQ(b.centerlines.size(), 3u);
  EXPECT_EQ(r.truth.type, "three-strand");
  for (const auto& c : b.centerlines) {
    // Arc length of a strand >= the axis length; it hangs down from behind the head.
    float len = 0;
    for (std::size_t k = 1; k < c.size(); ++k) len += (c[k] - c[k - 1]).norm();
    EXPECT_GT(len, o.lengthMm);
    EXPECT_LT(c.back().y(), c.front().y() - 0.5f * o.lengthMm);
    EXPECT_GT(defaultHeadSdf(c.front()), 0.f);
  }
  // The axis bends backwards: the end is farther behind (more -z) than the start.
  EXPECT_LT(b.centerlines[0].back().z(), b.centerlines[0].front().z() - 10.f);
  // Every fibre stays inside its tube (radius x taper, elliptical cross-section inside the circle).
  ASSERT_EQ(r.hair.strandCount(), std::size_t(3 * o.fibresPerStrand));
  for (std::size_t s = 0; s < r.hair.strandCount(); s += 7) {
    const int t = r.strandTube[s];
    ASSERT_GE(t, 0);
    const auto pts = r.hair.strand(s);
    for (std::size_t k = 0; k < pts.size(); k += 5) {
      float best = 1e9f;
      for (const auto& c : b.centerlines[std::size_t(t)]) best = std::min(best, (c - pts[k]).norm());
      EXPECT_LE(best, o.tubeRadiusMm + 0.6f);
    }
  }
  // One-sided: every fibre point faces the scanner behind (-z); 3 % outliers; points lie near fibres.
  const PointCloud& c = r.hairCloud;
  ASSERT_GT(c.size(), 2000u);
  std::size_t outliers = 0;
  const KdTree3 fibres(r.scan.visibleTruth.positions);
  double err2 = 0;
  std::size_t nf = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.labels[i] == 2) {
      ++outliers;
      continue;
    }
    EXPECT_LT(c.normals[i].z(), 0.f);
    float d = 0;
    fibres.nearest(c.positions[i], &d);
    err2 += double(d) * d;
    ++nf;
  }
  EXPECT_NEAR(double(outliers) / double(c.size()), o.outlierFraction, 0.005);
  // The noise: 0.4 mm per axis, about 0.6 mm in 3-D (less: the nearest fibre sample is closer).
  EXPECT_LT(std::sqrt(err2 / double(nf)), 0.8);
  EXPECT_GT(std::sqrt(err2 / double(nf)), 0.2);
  // The hidden side (toward the body, +z) is not scanned: hardly any fibre point lies deeper than
  // the figure-eight's depth amplitude behind the braid's axis (the mean of its three strands).
  std::size_t front = 0, back = 0;
  const Eigen::Vector3f p0 = (b.centerlines[0][30] + b.centerlines[1][30] + b.centerlines[2][30]) / 3.f;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.labels[i] == 2 || std::abs(c.positions[i].y() - p0.y()) > 10.f) continue;
    const float depth = c.positions[i].z() - p0.z();
    (depth > o.depthMm + 1.f ? back : front) += 1;
  }
  EXPECT_GT(front, 100u);
  EXPECT_LT(back, front / 20);
  // The scale lines validate against the scan and measure the braid.
  const KdTree3 tree(c.positions);
  const Eigen::Vector3f m = measureBraidScale(r.scaleLines, tree, "lines.json");
  EXPECT_NEAR(m.y(), o.periodMm, 1.f);
  EXPECT_GT(m.x(), 1.8f * (o.halfWidthMm + o.tubeRadiusMm));
  EXPECT_GT(m.z(), 1.8f * (o.depthMm + o.tubeRadiusMm));
}

TEST(Figure8BraidSynth, DeterministicOptionsAndErrors) {
  Figure8BraidOptions o = small();
  o.looseFibres = 20;
  o.occlusionMm = 20.f;
  const BraidSynthResult a = make(o), b = make(o);
  ASSERT_EQ(a.hairCloud.size(), b.hairCloud.size());
  for (std::size_t i = 0; i < a.hairCloud.size(); ++i) ASSERT_EQ(a.hairCloud.positions[i], b.hairCloud.positions[i]);
  EXPECT_EQ(a.hair.strandCount(), std::size_t(3 * o.fibresPerStrand + 20));
  EXPECT_EQ(a.strandTube.back(), -1);
  // The occluded band holds no fibre point.
  Figure8BraidOptions open = o;
  open.occlusionMm = 0.f;
  EXPECT_LT(a.hairCloud.size(), make(open).hairCloud.size());
  Figure8BraidOptions bad = o;
  bad.tubeRadiusMm = -1.f;
  EXPECT_THROW(make(bad), InputError);
  bad = o;
  bad.outlierFraction = 0.7f;
  EXPECT_THROW(make(bad), InputError);
}
