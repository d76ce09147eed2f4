// StrokeCheck, VisibleSilhouette and ResultOverlay: a curtain of vertical strands in front of the
// standard head, seen by the front camera. A stroke along the strands is followed, one across them
// (90 deg off) or where there is no hair is not; the silhouette covers the curtain's projection and
// loses what the head hides.
#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/ResultOverlay.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/StrokeCheck.h"
#include "algorithms/singleview/VisibleSilhouette.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

namespace {

// Vertical strands x in [-40, 40] mm, y 120 -> 20 mm, at depth z.
Hairstyle curtain(float z) {
  Hairstyle h;
  for (float x = -40; x <= 40; x += 1.f) {
    std::vector<Vec3f> s;
    for (float y = 120; y >= 20; y -= 2.f) s.emplace_back(x, y, z);
    h.addStrand(s);
  }
  return h;
}

Stroke2D strokeThrough(const Camera& cam, const Vec3f& a, const Vec3f& b) {
  Stroke2D s;
  for (int i = 0; i <= 10; ++i) {
    Eigen::Vector2d p;
    cam.project((a + (b - a) * (i / 10.f)).cast<double>(), p);
    s.points.push_back(p.cast<float>());
  }
  return s;
}

}  // namespace

TEST(StrokeCheck, AlongTheStrandsIsFollowedAcrossOrBesideThemIsNot) {
  const Camera cam = viewCamera("front", 400, 400);
  const Hairstyle hair = curtain(120.f);
  const std::vector<Stroke2D> strokes = {strokeThrough(cam, {10, 110, 120}, {10, 30, 120}),     // along
                                         strokeThrough(cam, {-30, 70, 120}, {30, 70, 120}),     // across
                                         strokeThrough(cam, {90, 110, 120}, {90, 30, 120})};    // beside
  const std::vector<StrokeCheck> c = checkStrokes(hair, cam, nullptr, strokes);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_TRUE(c[0].followed) << describeStrokeCheck(0, c[0]);
  EXPECT_LT(c[0].angleDeg, 5);
  EXPECT_LT(c[0].distancePx, 2);
  EXPECT_DOUBLE_EQ(c[0].coverage, 1.0);
  EXPECT_FALSE(c[1].followed);
  EXPECT_GT(c[1].angleDeg, 80);
  EXPECT_FALSE(c[2].followed);
  EXPECT_LT(c[2].coverage, 0.1);
  EXPECT_NE(describeStrokeCheck(1, c[1]).find("stroke 2 is not followed"), std::string::npos);
}

TEST(StrokeCheck, HairBehindTheHeadDoesNotCount) {
  const Camera cam = viewCamera("front", 400, 400);
  const HeadDepthMap depth = renderHeadDepth(defaultHead(), cam);
  const Hairstyle behind = curtain(-160.f);
  const std::vector<Stroke2D> strokes = {strokeThrough(cam, {10, 110, -160}, {10, 30, -160})};
  EXPECT_TRUE(checkStrokes(behind, cam, nullptr, strokes)[0].followed);
  EXPECT_FALSE(checkStrokes(behind, cam, &depth, strokes)[0].followed);
}

TEST(VisibleSilhouette, CoversTheProjectionAndLosesWhatTheHeadHides) {
  const Camera cam = viewCamera("front", 400, 400);
  const HeadDepthMap depth = renderHeadDepth(defaultHead(), cam);
  const Hairstyle front = curtain(120.f);
  // The curtain's projected rectangle as the "mask".
  Photo rect = Photo::blank(400, 400, 1, 0);
  Eigen::Vector2d a, b;
  cam.project(Eigen::Vector3d(-40, 120, 120), a);
  cam.project(Eigen::Vector3d(40, 20, 120), b);
  for (int y = int(std::ceil(a.y())); y <= int(b.y()); ++y)
    for (int x = int(std::ceil(a.x())); x <= int(b.x()); ++x) rect.row(y)[x] = 255;
  EXPECT_GT(maskIoU(visibleSilhouette(front, cam, &depth), rect), 0.85);
  const Photo hidden = visibleSilhouette(curtain(-160.f), cam, &depth);
  EXPECT_LT(maskCoverage(hidden), 0.001);
  EXPECT_GT(maskCoverage(visibleSilhouette(curtain(-160.f), cam, nullptr)), 0.01);
}

TEST(ResultOverlay, MarksAStrokeTheResultDoesNotFollowInRed) {
  const Camera cam = viewCamera("front", 300, 300);
  const Hairstyle hair = curtain(120.f);
  Photo photo = Photo::blank(300, 300, 3, 128);
  const std::vector<Stroke2D> strokes = {strokeThrough(cam, {10, 110, 120}, {10, 30, 120}),
                                         strokeThrough(cam, {-30, 70, 120}, {30, 70, 120})};
  const std::vector<StrokeCheck> checks = checkStrokes(hair, cam, nullptr, strokes);
  const Photo o = renderResultOverlay(photo, hair, cam, nullptr, Photo{}, strokes, checks);
  ASSERT_EQ(o.width, 300);
  ASSERT_EQ(o.channels, 3);
  auto at = [&](const Eigen::Vector2f& p) { return o.row(int(std::lround(p.y()))) + 3 * int(std::lround(p.x())); };
  const std::uint8_t* green = at(strokes[0].points[2]);
  const std::uint8_t* red = at(strokes[1].points[2]);
  EXPECT_GT(green[1], green[0] + 60);
  EXPECT_GT(red[0], red[1] + 60);
}
