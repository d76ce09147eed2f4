// TipExtension: a curtain of vertical strands ending 60 mm above a hair mask's lower edge grows on
// to that edge along a vertical orientation map, stays as it is when the mask ends at its tips,
// and does not turn through a map that runs across it.
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/TipExtension.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

namespace {

Hairstyle curtain(float yTip) {
  Hairstyle h;
  for (float x = -40; x <= 40; x += 4.f) {
    std::vector<Vec3f> s;
    for (float y = 120; y >= yTip - 1e-3f; y -= 2.f) s.emplace_back(x, y, 130.f);
    h.addStrand(s);
  }
  return h;
}

// The mask of the world rectangle x in [-44, 44], y in [yLow, 124] at z = 130.
Photo rectangleMask(const Camera& cam, float yLow) {
  Photo m = Photo::blank(cam.width, cam.height, 1, 0);
  Eigen::Vector2d a, b;
  cam.project(Eigen::Vector3d(-44, 124, 130), a);
  cam.project(Eigen::Vector3d(44, yLow, 130), b);
  for (int y = std::max(0, int(a.y())); y <= std::min(cam.height - 1, int(b.y())); ++y)
    for (int x = std::max(0, int(a.x())); x <= std::min(cam.width - 1, int(b.x())); ++x) m.row(y)[x] = 255;
  return m;
}

OrientationMap uniformMap(const Camera& cam, float angle) {
  OrientationMap o(cam.width, cam.height);
  std::fill(o.angle.begin(), o.angle.end(), angle);
  std::fill(o.confidence.begin(), o.confidence.end(), 1.f);
  return o;
}

double lowestTip(const Hairstyle& h) {
  double y = 1e9;
  for (std::size_t s = 0; s < h.strandCount(); ++s) y = std::min(y, double(h.strand(s).back().y()));
  return y;
}

}  // namespace

TEST(TipExtension, StrandsGrowOnAlongTheMapToTheMasksOutline) {
  const Camera cam = viewCamera("front", 400, 400);
  const Hairstyle hair = curtain(60.f);
  const HeadDepthMap depth = renderHeadDepth(defaultHead(), cam);
  TipExtensionStats st;
  const Hairstyle grown = extendTipsToMask(hair, rectangleMask(cam, 0.f), uniformMap(cam, float(M_PI / 2)), cam, defaultHead(),
                                           &depth, TipExtensionOptions{}, &st);
  ASSERT_EQ(grown.strandCount(), hair.strandCount());
  EXPECT_EQ(st.strandsExtended, hair.strandCount());
  EXPECT_LT(lowestTip(grown), 8.0);     // reached the outline (y = 0) within a few steps
  EXPECT_GT(lowestTip(grown), -4.0);    // and stopped there
  for (std::size_t s = 0; s < grown.strandCount(); ++s)
    EXPECT_NEAR(grown.strand(s).back().x(), hair.strand(s).back().x(), 1.0);   // straight down, as the map says
  // The mask ends at the tips: nothing to grow.
  const Hairstyle same = extendTipsToMask(hair, rectangleMask(cam, 60.f), uniformMap(cam, float(M_PI / 2)), cam, defaultHead(),
                                          &depth, TipExtensionOptions{}, &st);
  EXPECT_EQ(st.strandsExtended, 0u);
  EXPECT_EQ(same.points(), hair.points());
  // A map across the strands: no sharp turn into it.
  extendTipsToMask(hair, rectangleMask(cam, 0.f), uniformMap(cam, 0.f), cam, defaultHead(), &depth, TipExtensionOptions{}, &st);
  EXPECT_EQ(st.strandsExtended, 0u);
}
