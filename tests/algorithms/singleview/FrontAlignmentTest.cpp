// The front alignment (beyond the thesis, SingleViewOptions::alignFront): frontStrands flags the
// strands that show in the view (also those rooted behind the head), and Eq. 5.6 with those flags
// aligns them to the map; the filtered orientation score of SingleViewEvaluation.
#include "SingleViewFixture.h"

#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/StrandDeformation2D.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Vec3f> line(Vec3f from, Vec3f step, int n) {
  std::vector<Vec3f> p;
  for (int i = 0; i < n; ++i) p.push_back(from + float(i) * step);
  return p;
}

}  // namespace

TEST(FrontAlignment, FlagsStrandsInViewWhateverTheirRoot) {
  const Camera cam = viewCamera("front", 400, 400);
  const HeadDepthMap hd = renderHeadDepth(defaultHead(), cam);
  Hairstyle h;
  h.addStrand(line({-30.f, 20.f, 130.f}, {0.f, -3.f, 0.f}, 40));   // 0: in front of the face
  {
    // 1: strand 0 pushed 20 mm back along the view rays (the same projection, covered by it).
    std::vector<Vec3f> behind = line({-30.f, 20.f, 130.f}, {0.f, -3.f, 0.f}, 40);
    const Vec3f eye = cam.center().cast<float>();
    for (auto& p : behind) p += 20.f * (p - eye).normalized();
    h.addStrand(behind);
  }
  h.addStrand(line({30.f, 20.f, 110.f}, {0.f, -3.f, 0.f}, 40));    // 2: in view beside it
  h.addStrand(line({0.f, 20.f, -140.f}, {0.f, -1.f, 0.f}, 40));    // 3: behind the head
  // 4: rooted on the back of the head, reaching sideways beyond it (to x = 105 mm), then hanging
  // down into view with 4 mm waves.
  std::vector<Vec3f> hanging = line({0.f, 60.f, -95.f}, {7.f, -1.f, 0.f}, 16);
  for (int i = 1; i <= 40; ++i) hanging.push_back(hanging[15] + Vec3f(4.f * std::sin(0.5f * i), -3.f * i, 0.f));
  h.addStrand(hanging);
  const auto roots = visibleRoots(h, cam, &hd);
  ASSERT_EQ(roots[4], 0) << "the test strand's root must be hidden by the head";
  const auto front = frontStrands(h, cam, &hd);
  ASSERT_EQ(front.size(), 5u);
  EXPECT_EQ(front[0], 1);
  EXPECT_EQ(front[1], 0) << "covered by strand 0 everywhere";
  EXPECT_EQ(front[2], 1);
  EXPECT_EQ(front[3], 0) << "behind the head";
  EXPECT_EQ(front[4], 1) << "hidden root, but it hangs into view";
  // Without the head depth map, strand 3 shows (nothing else covers it).
  EXPECT_EQ(frontStrands(h, cam, nullptr)[3], 1);

  // Aligned with those flags to a map that says "vertical", the hanging part's waves straighten.
  OrientationMap map(400, 400);
  for (std::size_t i = 0; i < map.angle.size(); ++i) map.angle[i] = float(kPi / 2), map.confidence[i] = 1.f;
  auto hangingPart = [](const Hairstyle& hair) {
    Hairstyle part;
    const auto p = hair.strand(4);
    part.addStrand(std::vector<Vec3f>(p.begin() + 16, p.end()));
    return part;
  };
  const double before = meanProjectedOrientationError(hangingPart(h), cam, map, {});
  EXPECT_GT(before, 20.0);
  Hairstyle d = h;
  NullProgress np;
  SingleViewOptions so;
  EXPECT_EQ(deformStrandsToOrientationMap(d, cam, map, front, so.frontAlignment, np), 3u);
  EXPECT_LT(meanProjectedOrientationError(hangingPart(d), cam, map, {}), 0.5 * before);
  EXPECT_LT((d.root(4) - h.root(4)).norm(), 1e-3f);
  for (std::size_t i = 0; i < d.pointCount(); ++i)
    EXPECT_NEAR(cam.toCamera(d.points()[i].cast<double>()).z(), cam.toCamera(h.points()[i].cast<double>()).z(), 1e-2);
  EXPECT_EQ(d.strand(1)[39], h.strand(1)[39]) << "a covered strand is not moved";
}

TEST(FilteredOrientation, SmoothingACrosshatchGivesItsMeanFlow) {
  // Rows alternate 70 and 110 deg (vertical +-20 deg): per pixel every estimate of the flow is
  // 20 deg off, smoothed at the filter scale the flow is vertical with coherence cos 40 deg.
  OrientationMap m(64, 64);
  Photo mask = Photo::blank(64, 64, 1, 0);
  for (int y = 0; y < 64; ++y)
    for (int x = 8; x < 56; ++x) {
      m.angle[m.index(x, y)] = float((x % 2 ? 70 : 110) * kPi / 180);
      mask.row(y)[x] = 255;
    }
  const OrientationMap s = smoothOrientation(m, mask, orientationFilterSigmaPx);
  for (int y = 8; y < 56; y += 7)
    for (int x = 12; x < 52; x += 5) {
      EXPECT_NEAR(s.angle[s.index(x, y)], kPi / 2, 0.02);
      EXPECT_NEAR(s.confidence[s.index(x, y)], std::cos(40 * kPi / 180), 0.05);
    }
  EXPECT_EQ(s.confidence[s.index(2, 30)], 0.f) << "outside the mask";
}

TEST(FilteredOrientation, HalfTheTruthIsFarCloserAtTheFilterScaleThanPerPixel) {
  // Every second truth strand, scored against the whole truth: the front-most strand changes at
  // many pixels (per-pixel error), the flow does not (filtered error).
  const Hairstyle truth = test::tinyStyle("wavy", 7, 3000);
  Hairstyle half;
  for (std::size_t s = 0; s < truth.strandCount(); s += 2) half.addStrand(truth.strand(s));
  NullProgress np;
  const Camera cam = viewCamera("back", 256, 256);
  const SingleViewScores same = scoreSingleView(truth, truth, cam, defaultHead(), np);
  EXPECT_LT(same.orientationErrorDeg, 1e-3);
  EXPECT_LT(same.orientationErrorFilteredDeg, 1e-3);
  const SingleViewScores s = scoreSingleView(half, truth, cam, defaultHead(), np);
  EXPECT_GT(s.orientationErrorDeg, 3.0);
  EXPECT_LT(s.orientationErrorFilteredDeg, 0.6 * s.orientationErrorDeg);
  std::printf("half the truth: per pixel %.1f deg, filtered %.1f deg\n", s.orientationErrorDeg,
              s.orientationErrorFilteredDeg);
}
