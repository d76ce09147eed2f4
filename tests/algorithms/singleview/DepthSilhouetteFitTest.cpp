// DepthSilhouetteFit: a long wavy style whose hair in front of the shoulders and chest has been
// pushed behind the body along the view rays (same projection, now hidden), fitted to the mask of
// the original style. Asserts: the rendered silhouette's IoU with the mask rises a lot and the moved
// strands come back close to their original places; every point keeps its projection (moves are
// along view rays), roots stay, counts are kept, no point enters the head; the original style
// fitted to its own mask hardly changes; the result does not depend on the thread count; a mask of
// the wrong size is an InputError. With the photo cropped at the chest (the pushed hair runs on
// below the frame, where the depth map knows nothing of the body), the hair still comes back in
// front, and its parts below the frame stay out of the body. With the photo's orientation map, hair
// comes forward only where it runs along the photo's strands; strands of a region that stays
// mostly bare are dropped.
#include "SingleViewFixture.h"
#include "algorithms/singleview/DepthSilhouetteFit.h"
#include "algorithms/singleview/HairMask.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "model/Error.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace hairdig;

namespace {

using test::silhouette;

struct Case {
  Camera camera;
  HeadDepthMap depth;
  Hairstyle truth, behind;
  Photo mask;
  std::size_t pushed = 0;   // points pushed behind the body
};

const Case& behindCase() {
  static const Case c = [] {
    Case k;
    k.camera = viewCamera("front", 256, 256);
    k.depth = renderHeadDepth(defaultHead(), k.camera);
    HairstyleSynthOptions s;
    s.preset = "wavy";
    s.strands = 800;
    s.samplesPerStrand = 48;
    s.seed = 31;
    NullProgress np;
    k.truth = synthesizeHairstyle(defaultHead(), s, np);
    k.mask = silhouette(k.truth, k.camera);
    // Every visible point below the chin (world y < -150 mm) is pushed back along its view ray until
    // the body hides it (and it lies outside the body).
    k.behind = k.truth;
    const Eigen::Vector3d C = k.camera.center();
    for (Vec3f& p : k.behind.points()) {
      if (p.y() > -150.f || k.depth.occluded(k.camera, p, 2.f)) continue;
      const Eigen::Vector3d d = (p.cast<double>() - C).normalized();
      for (double push = 20; push <= 300; push += 10) {
        const Vec3f q = (p.cast<double>() + push * d).cast<float>();
        if (k.depth.occluded(k.camera, q, 4.f) && defaultHeadSdf(q) > 3.f) {
          p = q;
          ++k.pushed;
          break;
        }
      }
    }
    return k;
  }();
  return c;
}

}  // namespace

TEST(DepthSilhouetteFit, HairPushedBehindTheBodyComesBackInFront) {
  const Case& c = behindCase();
  ASSERT_GT(c.pushed, 1000u);
  DepthSilhouetteFitStats st;
  const Hairstyle fit = fitDepthToSilhouette(c.behind, c.mask, c.camera, defaultHead(), c.depth, {}, &st);
  const double before = maskIoU(silhouette(c.behind, c.camera), c.mask);
  const double after = maskIoU(silhouette(fit, c.camera), c.mask);
  // How far the pushed points are from their original places, before and after.
  double distBefore = 0, distAfter = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < fit.pointCount(); ++i) {
    if (c.behind.points()[i] == c.truth.points()[i] || fit.points()[i] == c.behind.points()[i]) continue;
    distBefore += (c.behind.points()[i] - c.truth.points()[i]).norm();
    distAfter += (fit.points()[i] - c.truth.points()[i]).norm();
    ++n;
  }
  std::printf("rendered IoU %.3f -> %.3f; uncovered %zu px, covered %zu, %zu candidates, %zu strands moved (mean "
              "%.1f mm); moved pushed points %zu: mean distance to the truth %.1f -> %.1f mm\n",
              before, after, st.uncoveredPixels, st.coveredPixels, st.candidates, st.strandsMoved,
              double(st.meanMoveMm), n, n ? distBefore / double(n) : 0.0, n ? distAfter / double(n) : 0.0);
  EXPECT_GT(after, before + 0.04);
  EXPECT_GT(st.strandsMoved, 10u);
  ASSERT_GT(n, 100u);
  EXPECT_LT(distAfter, 0.5 * distBefore);

  ASSERT_EQ(fit.offsets(), c.behind.offsets());
  std::size_t entered = 0;
  for (std::size_t i = 0; i < fit.pointCount(); ++i) {
    const Vec3f &a = c.behind.points()[i], &b = fit.points()[i];
    entered += defaultHeadSdf(a) >= 0.f && defaultHeadSdf(b) < -DepthSilhouetteFitOptions{}.clearanceMm;
    Eigen::Vector2d pa, pb;
    ASSERT_TRUE(c.camera.project(a.cast<double>(), pa));
    ASSERT_TRUE(c.camera.project(b.cast<double>(), pb));
    ASSERT_LT((pa - pb).norm(), 0.02) << "point " << i;
    double za = 0, zb = 0;
    c.camera.project(a.cast<double>(), pa, &za);
    c.camera.project(b.cast<double>(), pb, &zb);
    ASSERT_LE(zb, za + 1e-3) << "point " << i << " moved away from the camera";
  }
  EXPECT_EQ(entered, 0u);
  for (std::size_t s = 0; s < fit.strandCount(); ++s) ASSERT_EQ(fit.root(s), c.behind.root(s)) << s;
}

TEST(DepthSilhouetteFit, HairRunningOnBelowTheFrameComesBackInFrontAndStaysOutOfTheBody) {
  const Case& c = behindCase();
  // The same camera with the image cut at the median row of the pushed points.
  std::vector<double> rows;
  for (std::size_t i = 0; i < c.behind.pointCount(); ++i) {
    if (c.behind.points()[i] == c.truth.points()[i]) continue;
    Eigen::Vector2d px;
    if (c.camera.project(c.behind.points()[i].cast<double>(), px)) rows.push_back(px.y());
  }
  ASSERT_GT(rows.size(), 1000u);
  std::nth_element(rows.begin(), rows.begin() + std::ptrdiff_t(rows.size() / 2), rows.end());
  Camera cropped = c.camera;
  cropped.height = int(rows[rows.size() / 2]);
  ASSERT_LT(cropped.height, c.camera.height - 20);
  const HeadDepthMap depth = renderHeadDepth(defaultHead(), cropped);
  const Photo mask = silhouette(c.truth, cropped);
  DepthSilhouetteFitStats st;
  const Hairstyle fit = fitDepthToSilhouette(c.behind, mask, cropped, defaultHead(), depth, {}, &st);
  const double before = maskIoU(silhouette(c.behind, cropped), mask);
  const double after = maskIoU(silhouette(fit, cropped), mask);
  std::size_t below = 0, entered = 0;
  for (std::size_t i = 0; i < fit.pointCount(); ++i) {
    const Vec3f &a = c.behind.points()[i], &b = fit.points()[i];
    Eigen::Vector2d px;
    if (a == b || !cropped.project(b.cast<double>(), px) || px.y() < cropped.height) continue;
    ++below;
    entered += defaultHeadSdf(a) >= 0.f && defaultHeadSdf(b) < -DepthSilhouetteFitOptions{}.clearanceMm;
  }
  std::printf("cropped at row %d: rendered IoU %.3f -> %.3f; %zu strands moved; %zu moved points below the frame, "
              "%zu of them in the body\n",
              cropped.height, before, after, st.strandsMoved, below, entered);
  EXPECT_GT(after, before + 0.06);
  EXPECT_GT(below, 100u);
  EXPECT_EQ(entered, 0u);
}

// With the photo's orientation map: the true map (the truth style's rendered tangents) lets the
// pushed hair come back as before; a map whose strands run across the truth's everywhere stops
// every re-routing. The region rule keeps the hair over the chest (its region is covered well):
// without it (minRegionCover 0) the same strands move.
TEST(DepthSilhouetteFit, HiddenHairComesForwardOnlyAlongThePhotosStrands) {
  const Case& c = behindCase();
  PhotoRenderOptions ro;
  ro.camera = c.camera;
  ro.supersample = 1;
  NullProgress np;
  const OrientationMap truthMap = renderPhoto(c.truth, defaultHead(), ro, np).orientation;
  OrientationMap across = truthMap;
  for (float& a : across.angle) a = std::fmod(a + 1.5707963f, 3.1415927f);
  DepthSilhouetteFitStats plain, alongTruth, acrossTruth, noRegionRule;
  fitDepthToSilhouette(c.behind, c.mask, c.camera, defaultHead(), c.depth, {}, &plain);
  fitDepthToSilhouette(c.behind, c.mask, c.camera, defaultHead(), c.depth, {}, &alongTruth, &truthMap);
  fitDepthToSilhouette(c.behind, c.mask, c.camera, defaultHead(), c.depth, {}, &acrossTruth, &across);
  DepthSilhouetteFitOptions o;
  o.minRegionCover = 0.f;
  fitDepthToSilhouette(c.behind, c.mask, c.camera, defaultHead(), c.depth, o, &noRegionRule);
  std::printf("strands moved: no map %zu, true map %zu (%zu rejected), crossing map %zu (%zu rejected); "
              "without the region rule %zu (%zu dropped with it)\n",
              plain.strandsMoved, alongTruth.strandsMoved, alongTruth.rejectedByOrientation, acrossTruth.strandsMoved,
              acrossTruth.rejectedByOrientation, noRegionRule.strandsMoved, plain.strandsInSparseRegions);
  ASSERT_GT(plain.strandsMoved, 10u);
  EXPECT_GE(double(alongTruth.strandsMoved), 0.8 * double(plain.strandsMoved));
  EXPECT_EQ(acrossTruth.strandsMoved, 0u);
  EXPECT_GT(acrossTruth.rejectedByOrientation, plain.strandsMoved);
  EXPECT_GE(double(plain.strandsMoved), 0.9 * double(noRegionRule.strandsMoved));
  EXPECT_EQ(noRegionRule.strandsInSparseRegions, 0u);

  // A region rule asking for more than the greedy cover reaches (it leaves a few pixels bare):
  // every accepted strand is dropped, none moves.
  DepthSilhouetteFitOptions strict;
  strict.minRegionCover = 1.f;
  DepthSilhouetteFitStats st;
  const Hairstyle unchanged = fitDepthToSilhouette(c.behind, c.mask, c.camera, defaultHead(), c.depth, strict, &st);
  EXPECT_EQ(st.strandsMoved, 0u);
  EXPECT_EQ(st.strandsInSparseRegions, plain.strandsMoved);
  EXPECT_EQ(unchanged.points(), c.behind.points());
}

TEST(DepthSilhouetteFit, StyleFittedToItsOwnMaskHardlyMoves) {
  const Case& c = behindCase();
  DepthSilhouetteFitStats st;
  const Hairstyle fit = fitDepthToSilhouette(c.truth, c.mask, c.camera, defaultHead(), c.depth, {}, &st);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < fit.pointCount(); ++i) moved += (fit.points()[i] - c.truth.points()[i]).norm() > 0.1f;
  std::printf("own mask: uncovered %zu px, %zu strands moved, %zu points\n", st.uncoveredPixels, st.strandsMoved, moved);
  EXPECT_LT(double(moved), 0.02 * double(fit.pointCount()));
}

TEST(DepthSilhouetteFit, DeterministicAndBadInput) {
  const Case& c = behindCase();
  Hairstyle a;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = fitDepthToSilhouette(c.behind, c.mask, c.camera, defaultHead(), c.depth, {});
  }
  const Hairstyle b = fitDepthToSilhouette(c.behind, c.mask, c.camera, defaultHead(), c.depth, {});
  EXPECT_EQ(a.points(), b.points());
  EXPECT_TRUE(fitDepthToSilhouette(Hairstyle{}, c.mask, c.camera, defaultHead(), c.depth, {}).empty());
  EXPECT_THROW(fitDepthToSilhouette(c.behind, Photo::blank(100, 100, 1, 255), c.camera, defaultHead(), c.depth, {}),
               InputError);
  EXPECT_THROW(fitDepthToSilhouette(c.behind, Photo::blank(256, 256, 1, 0), c.camera, defaultHead(), c.depth, {}),
               InputError);
}
