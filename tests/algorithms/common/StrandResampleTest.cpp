// StrandResample: N points per strand at equal arc-length steps, root and tip bit for bit, lengths
// kept within a tolerance that shrinks with N, attributes interpolated, short strands untouched.
#include "algorithms/common/StrandResample.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace hairdig;

namespace {

// A helix-like strand of m points (unevenly spaced), with thickness and colour.
void addCurl(Hairstyle& h, std::size_t m, float phase) {
  std::vector<Vec3f> p;
  std::vector<float> t;
  std::vector<Vec3f> c;
  for (std::size_t k = 0; k < m; ++k) {
    const float s = std::pow(float(k) / float(m - 1), 1.5f) * 6.f;
    p.emplace_back(10.f * std::cos(s + phase), -20.f * s, 10.f * std::sin(s + phase));
    t.push_back(0.1f - 0.01f * s);
    c.emplace_back(s / 6.f, 0.5f, 1.f - s / 6.f);
  }
  h.addStrand(p, t, c);
}

}  // namespace

TEST(StrandResample, RootTipLengthSpacingAndAttributes) {
  Hairstyle h;
  for (int i = 0; i < 5; ++i) addCurl(h, 40 + 17 * std::size_t(i), 0.3f * float(i));
  h.addStrand(std::vector<Vec3f>{Vec3f(1, 2, 3)}, std::vector<float>{0.05f}, std::vector<Vec3f>{Vec3f(1, 1, 1)});
  for (std::size_t n : {2u, 7u, 100u, 1000u}) {
    const Hairstyle r = resampleStrands(h, n);
    ASSERT_EQ(r.strandCount(), h.strandCount());
    ASSERT_TRUE(r.hasThickness() && r.hasColors());
    for (std::size_t i = 0; i + 1 < h.strandCount(); ++i) {
      ASSERT_EQ(r.strandSize(i), n);
      EXPECT_EQ(r.root(i), h.root(i));  // bitwise
      EXPECT_EQ(r.tip(i), h.tip(i));
      EXPECT_EQ(r.thickness()[r.strandBegin(i)], h.thickness()[h.strandBegin(i)]);
      EXPECT_EQ(r.thickness()[r.strandEnd(i) - 1], h.thickness()[h.strandEnd(i) - 1]);
      // Chords of the input polyline: never longer, and close once N is dense.
      EXPECT_LE(r.strandLength(i), h.strandLength(i) * (1 + 1e-5f));
      if (n >= 100) EXPECT_NEAR(r.strandLength(i), h.strandLength(i), 0.005f * h.strandLength(i)) << n;
      // Equal arc-length steps along the input: consecutive chords of a dense resampling agree.
      if (n == 1000) {
        const auto s = r.strand(i);
        const float step = h.strandLength(i) / float(n - 1);
        for (std::size_t k = 1; k < n; ++k) ASSERT_NEAR((s[k] - s[k - 1]).norm(), step, 0.02f * step);
      }
    }
    EXPECT_EQ(r.strandSize(h.strandCount() - 1), 1u);  // a 1-point strand stays as it is
    EXPECT_EQ(r.points().back(), Vec3f(1, 2, 3));
  }
  // The thickness falls monotonically along each input strand, so it does along the resampled one.
  const Hairstyle r = resampleStrands(h, 50);
  for (std::size_t k = r.strandBegin(0) + 1; k < r.strandEnd(0); ++k) EXPECT_LE(r.thickness()[k], r.thickness()[k - 1]);
  EXPECT_THROW(resampleStrands(h, 1), std::invalid_argument);
}

TEST(StrandResample, StraightStrandIsEvenlySpacedExactly) {
  Hairstyle h;
  h.addStrand(std::vector<Vec3f>{Vec3f(0, 0, 0), Vec3f(0, 1, 0), Vec3f(0, 9, 0), Vec3f(0, 10, 0)});
  const Hairstyle r = resampleStrands(h, 11);
  for (std::size_t k = 0; k < 11; ++k) EXPECT_FLOAT_EQ(r.points()[k].y(), float(k));
  EXPECT_FALSE(r.hasThickness());
}
