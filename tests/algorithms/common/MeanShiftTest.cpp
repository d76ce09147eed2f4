#include "algorithms/common/MeanShift.h"
#include "algorithms/common/Random.h"

#include <gtest/gtest.h>

using namespace hairdig;

TEST(MeanShift, FindsTheCentresOfTwoBlobsAndForgetsRemovedPoints) {
  std::vector<float> pts;
  Rng rng = itemRng(3, 0);
  const float centres[2][2] = {{0.f, 0.f}, {20.f, 5.f}};
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < 200; ++i) {
      pts.push_back(centres[b][0] + gaussian(rng, 1.f));
      pts.push_back(centres[b][1] + gaussian(rng, 1.f));
    }
  MeanShift ms(2, pts, {}, {5.f, 100, 1e-4f});
  for (int b = 0; b < 2; ++b) {
    float x[2] = {centres[b][0] + 3.f, centres[b][1] - 2.f};
    const double rho = ms.seek(x);
    EXPECT_NEAR(x[0], centres[b][0], 0.4f);
    EXPECT_NEAR(x[1], centres[b][1], 0.4f);
    EXPECT_GT(rho, 100.0);  // ~200 points, Epanechnikov weights mostly > 0.8
  }
  // Density is Eq. 3.5 with K(u) = 1 - u^2: one point at distance 2.5 of sigma 5 counts 0.75.
  MeanShift one(2, {2.5f, 0.f}, {2.f});
  const float origin[2] = {0.f, 0.f};
  EXPECT_NEAR(one.density(origin), 2.0 * 0.75, 1e-6);
  // Removing the first blob's points leaves nothing there.
  for (int i = 0; i < 200; ++i) ms.setActive(i, false);
  float x[2] = {0.f, 0.f};
  EXPECT_EQ(ms.seek(x), 0.0);
  EXPECT_EQ(ms.activeCount(), 200);
}

TEST(MeanShift, WeightsPullTheMode) {
  // Two points 4 apart inside one kernel: the mode is their weighted mean.
  MeanShift ms(1, {0.f, 4.f}, {1.f, 3.f}, {5.f, 100, 1e-6f});
  float x[1] = {1.f};
  ms.seek(x);
  EXPECT_NEAR(x[0], 3.f, 1e-4f);
}
