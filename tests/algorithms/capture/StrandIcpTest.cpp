#include "algorithms/capture/StrandIcp.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

TEST(StrandIcp, RecoversAKnownRigidTransformOfAStrandPiece) {
  ExampleSet set;
  std::vector<Vec3f> ex;
  for (int i = 0; i < 100; ++i) ex.emplace_back(20.f * std::sin(0.05f * i), -3.f * i, 8.f * std::cos(0.11f * i));
  set.strands.addStrand(ex);
  set.database.push_back(0);
  set.sourceStrand.push_back(0);
  set.canonical.push_back(1);
  const ExampleIndex index(set);
  RigidTransform truth;
  truth.R = Eigen::AngleAxisf(0.15f, Vec3f(0.3f, 1.f, 0.2f).normalized()).toRotationMatrix();
  truth.u = Vec3f(4.f, -3.f, 2.f);
  std::vector<Vec3f> cover;
  for (int i = 20; i < 60; i += 3) cover.push_back(truth.apply(ex[i]));
  const IcpResult r = alignExample(index, 0, cover, nullptr, RigidTransform{}, 30);
  EXPECT_LT(r.meanDistance, 0.3f);
  EXPECT_LT((r.T.R - truth.R).norm(), 0.02f);
  EXPECT_LT((r.T.u - truth.u).norm(), 1.0f);
  EXPECT_GE(r.firstMatched, 18);
  EXPECT_LE(r.lastMatched, 62);
  // matchingError with the true transform is ~0 and with identity large.
  EXPECT_LT(matchingError(index, 0, cover, truth).meanDistance, 1e-3f);
  EXPECT_GT(matchingError(index, 0, cover, RigidTransform{}).meanDistance, 2.f);
}

TEST(StrandIcp, FittingSamplesFollowTheSpacing) {
  std::vector<Vec3f> s;
  for (int i = 0; i <= 100; ++i) s.emplace_back(0.f, float(i), 0.f);  // 100 mm
  EXPECT_EQ(fittingSamples(s, 5.f, 3, 64).size(), 21u);
  EXPECT_EQ(fittingSamples(s, 5.f, 3, 16).size(), 16u);
  EXPECT_EQ(fittingSamples(s, 500.f, 3, 16).size(), 3u);
}
