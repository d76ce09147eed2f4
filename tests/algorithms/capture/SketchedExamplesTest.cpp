#include "algorithms/capture/SketchedExamples.h"

#include <gtest/gtest.h>

using namespace hairdig;

TEST(SketchedExamples, StrokesAreLiftedOntoTheCloudSurface) {
  // Cloud: the plane z = 50 (x, y in [-60, 60]); the camera looks at it from z = 600 along -z.
  PointCloud cloud;
  for (float x = -60; x <= 60; x += 1.f)
    for (float y = -60; y <= 60; y += 1.f) cloud.positions.emplace_back(x, y, 50.f);
  const Camera cam = Camera::lookAt({0, 0, 600}, {0, 0, 0}, {0, 1, 0}, 30.0, 512, 512);
  // A vertical stroke through the image centre, drawn top to bottom, from the projections of
  // (0, 40, 50) and (0, -40, 50).
  Eigen::Vector2d a, b;
  ASSERT_TRUE(cam.project({0, 40, 50}, a));
  ASSERT_TRUE(cam.project({0, -40, 50}, b));
  Stroke2D s;
  s.kind = StrokeKind::Example;
  s.points = {a.cast<float>(), b.cast<float>()};
  Stroke2D guide = s;
  guide.kind = StrokeKind::Guide;
  const Hairstyle h = sketchedExampleStrands({s, guide}, {cam}, cloud, {}, {});
  ASSERT_EQ(h.strandCount(), 1u);  // guide strokes are not examples
  ASSERT_EQ(h.strandSize(0), 100u);
  for (const auto& p : h.strand(0)) {
    EXPECT_NEAR(p.z(), 50.f, 1.0f);
    EXPECT_NEAR(p.x(), 0.f, 1.0f);
  }
  EXPECT_NEAR(h.root(0).y(), 40.f, 2.f);  // root -> tip order kept
  EXPECT_NEAR(h.tip(0).y(), -40.f, 2.f);
  // A stroke on a photo without camera is an input error.
  Stroke2D other = s;
  other.photoIndex = 1;
  EXPECT_THROW(sketchedExampleStrands({other}, {cam}, cloud, {}, {}), std::exception);
}
