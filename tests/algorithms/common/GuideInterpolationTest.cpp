// GuideInterpolation: children are blends of their nearest guides' root-relative shapes, rooted on
// the scalp near the guides (or between the guide roots without a head).
#include "algorithms/common/GuideInterpolation.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace hairdig;

namespace {

// A flat 200 x 200 mm scalp on z = 0 (cells of 10 mm), all of it scalp.
HeadModel planeHead() {
  HeadModel h;
  h.name = "plane";
  const int n = 20;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) h.mesh.vertices.emplace_back(-100.f + 10.f * i, -100.f + 10.f * j, 0.f);
  auto v = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      h.mesh.faces.emplace_back(v(i, j), v(i + 1, j), v(i + 1, j + 1));
      h.mesh.faces.emplace_back(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  h.mesh.normals.assign(h.mesh.vertices.size(), Vec3f(0, 0, 1));
  h.scalpWeight.assign(h.mesh.vertices.size(), 1.f);
  return h;
}

// Guides on a 10 mm grid over [-30, 30]^2, rising 20 mm then combed along +x by `comb(root)` mm.
template <class Comb>
Hairstyle guideGrid(Comb comb) {
  Hairstyle g;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) {
      const Vec3f r(10.f * i, 10.f * j, 0.f);
      std::vector<Vec3f> pts;
      for (int k = 0; k < 11; ++k) {
        const float t = k / 10.f;
        pts.push_back(r + Vec3f(comb(r) * t * t, 0.f, 20.f * t));
      }
      g.addStrand(pts);
    }
  return g;
}

}  // namespace

TEST(GuideInterpolation, EqualGuidesGiveChildrenOfTheSameShape) {
  const Hairstyle guides = guideGrid([](const Vec3f&) { return 40.f; });
  const HeadModel head = planeHead();
  GuideInterpolationOptions o;
  o.strands = 500;
  const GuideInterpolationResult r = interpolateGuides(guides, &head, o);
  ASSERT_EQ(r.strands.strandCount(), 500u);
  EXPECT_EQ(r.guides, 49u);
  EXPECT_TRUE(r.rootsOnScalp);
  EXPECT_NEAR(r.medianGuideSpacingMm, 10.f, 1e-4f);
  const auto shape = r.strands.strand(0);
  for (std::size_t s = r.guides; s < r.strands.strandCount(); ++s) {
    const auto c = r.strands.strand(s);
    ASSERT_EQ(c.size(), shape.size());
    EXPECT_NEAR(c[0].z(), 0.f, 1e-5f) << "child " << s << " roots off the scalp";
    // Within 2 x the spacing (20 mm) of a guide root: inside [-50, 50]^2.
    EXPECT_LE(c[0].head<2>().cwiseAbs().maxCoeff(), 50.f + 1e-3f);
    for (std::size_t k = 0; k < c.size(); ++k)
      EXPECT_LT(((c[k] - c[0]) - (shape[k] - shape[0])).norm(), 1e-4f) << "child " << s << " point " << k;
  }
}

TEST(GuideInterpolation, ChildrenBlendTheirNeighboursAndStayWithinThem) {
  // The comb length grows with x (0 mm at x = -30 to 60 mm at x = +30): a child's comb lies between
  // the combs of the guides around it, and grows with its root's x like the guides'.
  auto comb = [](const Vec3f& r) { return r.x() + 30.f; };
  const Hairstyle guides = guideGrid(comb);
  GuideInterpolationOptions o;
  o.strands = 2000;
  const GuideInterpolationResult r = interpolateGuides(guides, nullptr, o);   // roots between the guides
  EXPECT_FALSE(r.rootsOnScalp);
  ASSERT_EQ(r.strands.strandCount(), 2000u);
  double err = 0;
  for (std::size_t s = r.guides; s < r.strands.strandCount(); ++s) {
    const auto c = r.strands.strand(s);
    const float childComb = c.back().x() - c[0].x();
    EXPECT_GE(childComb, comb(c[0]) - 10.f - 1e-3f);   // neighbours lie within ~10 mm in x
    EXPECT_LE(childComb, comb(c[0]) + 10.f + 1e-3f);
    EXPECT_NEAR(c.back().z() - c[0].z(), 20.f, 1e-4f);
    err += std::abs(childComb - comb(c[0]));
  }
  // A blend (0.72 mm here), not the nearest guide's copy (about 2.5 mm: uniform within +-5 mm).
  EXPECT_LT(err / double(r.strands.strandCount() - r.guides), 1.5);
}

TEST(GuideInterpolation, IsDeterministic) {
  const Hairstyle guides = guideGrid([](const Vec3f& r) { return 10.f + r.y(); });
  const HeadModel head = planeHead();
  GuideInterpolationOptions o;
  o.strands = 3000;
  o.seed = 7;
  const auto a = interpolateGuides(guides, &head, o), b = interpolateGuides(guides, &head, o);
  EXPECT_EQ(a.strands.points(), b.strands.points());
  o.seed = 8;
  EXPECT_NE(interpolateGuides(guides, &head, o).strands.points(), a.strands.points());
}

TEST(GuideInterpolation, RefusesGuidesInAnotherFrameAndTooFewGuides) {
  Hairstyle far = guideGrid([](const Vec3f&) { return 5.f; });
  far.transform(1.f, Vec3f(0.f, 0.f, 1000.f));   // a metre above the head: metres read as mm, say
  const HeadModel head = planeHead();
  GuideInterpolationOptions o;
  o.strands = 100;
  EXPECT_THROW(interpolateGuides(far, &head, o), InputError);
  Hairstyle one;
  one.addStrand(std::vector<Vec3f>{Vec3f(0, 0, 0), Vec3f(0, 0, 10)});
  EXPECT_THROW(interpolateGuides(one, nullptr, o), InputError);
}

TEST(GuideInterpolation, GuidesSharingOneRootGiveFiniteChildren) {
  Hairstyle g;
  g.addStrand(std::vector<Vec3f>{Vec3f(0, 0, 0), Vec3f(0, 0, 10), Vec3f(5, 0, 20)});
  g.addStrand(std::vector<Vec3f>{Vec3f(0, 0, 0), Vec3f(0, 0, 10), Vec3f(-5, 0, 20)});
  GuideInterpolationOptions o;
  o.strands = 20;
  const GuideInterpolationResult r = interpolateGuides(g, nullptr, o);
  ASSERT_EQ(r.strands.strandCount(), 20u);
  for (const Vec3f& p : r.strands.points()) EXPECT_TRUE(p.allFinite());
  // Both guides at distance 0 weigh the same: the children run straight up between them.
  EXPECT_NEAR(r.strands.tip(10).x() - r.strands.root(10).x(), 0.f, 1e-4f);
}
