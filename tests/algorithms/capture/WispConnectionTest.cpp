#include "algorithms/capture/WispConnection.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

namespace {
std::vector<Vec3f> helix(int n) {
  std::vector<Vec3f> p;
  for (int i = 0; i < n; ++i) p.emplace_back(10.f * std::cos(0.3f * i), -3.f * i, 10.f * std::sin(0.3f * i));
  return p;
}
}  // namespace

TEST(WispConnection, RigidlyMovedFixedPartsReproduceAStraightExampleExactly) {
  // Eq. 3.7 has zero energy for a straight example translated as a whole (edge vectors kept, no
  // second differences): fixing parts translated by d must give the translated example in the gap
  // and at the free tip.
  std::vector<Vec3f> ex;
  for (int i = 0; i < 40; ++i) ex.emplace_back(0.5f * i, -3.f * i, 0.2f * i);
  const Vec3f d(5.f, -2.f, 1.f);
  std::vector<Vec3f> target(ex.size());
  std::vector<std::uint8_t> fixed(ex.size(), 0);
  for (int i = 0; i < 40; ++i) {
    target[i] = ex[i] + d;
    fixed[i] = (i < 10 || (i >= 20 && i < 30)) ? 1 : 0;
  }
  const auto out = connectWisp(ex, target, fixed, {5.f, 0.f});
  ASSERT_EQ(out.size(), ex.size());
  for (int i = 0; i < 40; ++i) EXPECT_LT((out[i] - (ex[i] + d)).norm(), 1e-3f) << i;
}

TEST(WispConnection, CurvedGapStaysCloseToTheMovedExample) {
  // With curvature the smoothness term flattens the gap a little; it must stay near the moved
  // example and join both fixed neighbours.
  const auto ex = helix(40);
  const Vec3f d(5.f, -2.f, 1.f);
  std::vector<Vec3f> target(ex.size());
  std::vector<std::uint8_t> fixed(ex.size(), 0);
  for (int i = 0; i < 40; ++i) {
    target[i] = ex[i] + d;
    fixed[i] = (i < 10 || i >= 20) ? 1 : 0;
  }
  const auto out = connectWisp(ex, target, fixed, {5.f, 0.f});
  for (int i = 10; i < 20; ++i) EXPECT_LT((out[i] - (ex[i] + d)).norm(), 6.f) << i;
  EXPECT_LT((out[10] - out[9]).norm(), 1.5f * (ex[10] - ex[9]).norm());
  EXPECT_LT((out[20] - out[19]).norm(), 1.5f * (ex[20] - ex[19]).norm());
}

TEST(WispConnection, GapBendsSmoothlyBetweenDisplacedRibbons) {
  // Straight example; the second ribbon is moved sideways by 10 mm: the gap must connect the two
  // ribbons continuously (ends meet their neighbours) and monotonically in x.
  std::vector<Vec3f> ex;
  for (int i = 0; i < 30; ++i) ex.emplace_back(0.f, -2.f * i, 0.f);
  std::vector<Vec3f> target = ex;
  std::vector<std::uint8_t> fixed(30, 0);
  for (int i = 0; i < 10; ++i) fixed[i] = 1;
  for (int i = 20; i < 30; ++i) {
    fixed[i] = 1;
    target[i].x() += 10.f;
  }
  const auto out = connectWisp(ex, target, fixed, {5.f, 0.f});
  for (int i = 10; i < 20; ++i) {
    EXPECT_GE(out[i].x(), out[i - 1].x() - 1e-3f);
    EXPECT_LE(out[i].x(), 10.f + 1e-3f);
  }
  EXPECT_LT((out[10] - out[9]).norm(), 4.f);
  EXPECT_LT((out[20] - out[19]).norm(), 4.f);
  // Fixed samples are untouched.
  EXPECT_EQ(out[25], target[25]);
}

TEST(WispConnection, PositionalTermSmoothsNoiseTowardsTheInput) {
  std::vector<Vec3f> ex;
  for (int i = 0; i < 50; ++i) ex.emplace_back((i % 2 ? 1.f : -1.f), -2.f * i, 0.f);  // zig-zag noise
  const std::vector<std::uint8_t> fixed(50, 0);
  const auto out = connectWisp(ex, ex, fixed, {5.f, 1.f});
  double rough = 0;
  for (int i = 1; i + 1 < 50; ++i) rough += (out[i - 1] - 2 * out[i] + out[i + 1]).norm();
  EXPECT_LT(rough / 48.0, 1.0);  // the input's second differences are 4
  for (int i = 0; i < 50; ++i) EXPECT_LT(std::abs(out[i].y() - ex[i].y()), 1.f);
}
