#include "algorithms/capture/HairSegmentation.h"

#include "algorithms/common/Random.h"
#include "algorithms/scene/DefaultHead.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hairdig {
namespace {

// A dense hair sheet 8 mm over the top of the default head (strands along x), skin points on the
// face, uniform outliers and one small floater blob; labels 0 hair, 1 skin, 2 outlier.
PointCloud syntheticCloud() {
  PointCloud c;
  for (float z = -60; z <= 60; z += 1.5f)
    for (float x = -60; x <= 60; x += 1.5f) {
      Eigen::Vector3f p(x, 200, z);
      // Project down onto the head's top and lift by 8 mm.
      for (int it = 0; it < 60; ++it) p.y() -= defaultHeadSdf(p) - 8.f;
      c.positions.push_back(p);
      c.orientations.push_back(Eigen::Vector3f::UnitX());
      c.labels.push_back(0);
    }
  for (float y = -60; y <= 20; y += 1.5f)
    for (float x = -30; x <= 30; x += 1.5f) {
      Eigen::Vector3f p(x, y, 200);
      for (int it = 0; it < 60; ++it) p.z() -= defaultHeadSdf(p);
      c.positions.push_back(p);
      c.orientations.push_back(Eigen::Vector3f::UnitY());
      c.labels.push_back(1);
    }
  Rng rng = itemRng(5, 0);
  for (int i = 0; i < 1500; ++i) {
    c.positions.emplace_back(uniform(rng, -200, 200), uniform(rng, -300, 250), uniform(rng, -200, 200));
    c.orientations.emplace_back(uniform(rng, -1, 1), uniform(rng, -1, 1), 0.5f);
    c.orientations.back().normalize();
    c.labels.push_back(2);
  }
  for (int i = 0; i < 30; ++i) {
    c.positions.emplace_back(130 + gaussian(rng, 2.5f), 60 + gaussian(rng, 2.5f), gaussian(rng, 2.5f));
    c.orientations.push_back(Eigen::Vector3f::UnitZ());
    c.labels.push_back(2);
  }
  return c;
}

TEST(HairSegmentation, SeparatesHairFromSkinAndOutliers) {
  const PointCloud c = syntheticCloud();
  NullProgress np;
  const HairSegmentationResult r = segmentHair(c, defaultHead(), HairSegmentationOptions{}, np);
  ASSERT_EQ(r.isHair.size(), c.size());
  std::size_t tp = 0, fp = 0, fn = 0, skinAsHair = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool hair = c.labels[i] == 0;
    tp += r.isHair[i] && hair;
    fp += r.isHair[i] && !hair;
    fn += !r.isHair[i] && hair;
    skinAsHair += r.isHair[i] && c.labels[i] == 1;
  }
  const double precision = double(tp) / double(tp + fp), recall = double(tp) / double(tp + fn);
  EXPECT_GT(precision, 0.98) << fp << " false positives";
  EXPECT_GT(recall, 0.95) << fn << " missed";
  EXPECT_EQ(skinAsHair, 0u);
  EXPECT_GT(r.body, 1000u);    // the face points
  EXPECT_GT(r.sparse, 1000u);  // the uniform outliers
  EXPECT_EQ(r.hair, tp + fp);
}

TEST(HairSegmentation, CoherenceRejectsRandomOrientationsAndIsDeterministic) {
  PointCloud c = syntheticCloud();
  // Randomise the orientations of a patch of the hair sheet: it loses the coherence test.
  Rng rng = itemRng(9, 0);
  std::size_t patch = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.labels[i] == 0 && c.positions[i].x() > 20 && c.positions[i].z() > 20) {
      c.orientations[i] = Eigen::Vector3f(gaussian(rng), gaussian(rng), gaussian(rng)).normalized();
      ++patch;
    }
  NullProgress np;
  const HairSegmentationResult a = segmentHair(c, defaultHead(), HairSegmentationOptions{}, np);
  EXPECT_GT(a.incoherent, patch / 2);
  HairSegmentationOptions off;
  off.useOrientationCoherence = false;
  const HairSegmentationResult b = segmentHair(c, defaultHead(), off, np);
  EXPECT_EQ(b.incoherent, 0u);
  EXPECT_GT(b.hair, a.hair);
  EXPECT_EQ(segmentHair(c, defaultHead(), HairSegmentationOptions{}, np).isHair, a.isHair);
}

}  // namespace
}  // namespace hairdig
