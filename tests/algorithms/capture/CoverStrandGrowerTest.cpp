#include "algorithms/capture/CoverStrandGrower.h"
#include "algorithms/capture/HelicalDetail.h"

#include "algorithms/common/Random.h"
#include "algorithms/scene/DefaultHead.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hairdig {
namespace {

// Hair points on a cylinder of radius 40 mm around the y axis far from the head, orientation
// along y (a hanging sheet): cover strands must run along y and stay on the cylinder.
TEST(CoverStrandGrower, GrowsAlongTheOrientationsOnTheSurface) {
  PointCloud c;
  Rng rng = itemRng(3, 0);
  for (int i = 0; i < 6000; ++i) {
    const float a = uniform(rng, 0.f, 3.14159f), y = uniform(rng, -500.f, -400.f);
    c.positions.emplace_back(300 + 40 * std::cos(a), y, 40 * std::sin(a));
    c.orientations.emplace_back(0.f, uniform01(rng) < 0.5f ? 1.f : -1.f, 0.f);
  }
  NullProgress np;
  CoverStrandInputs in;
  in.cloud = &c;
  in.head = &defaultHead();
  const Hairstyle h = growCoverStrands(in, CoverStrandOptions{}, np);
  ASSERT_GT(h.strandCount(), 20u);
  for (std::size_t s = 0; s < h.strandCount(); ++s) {
    const auto pts = h.strand(s);
    const Eigen::Vector3f d = (pts.back() - pts.front()).normalized();
    EXPECT_GT(std::abs(d.y()), 0.97f);
    for (const auto& p : pts) EXPECT_NEAR(Eigen::Vector2f(p.x() - 300, p.z()).norm(), 40.f, 3.f);
  }
  // Deterministic.
  const Hairstyle h2 = growCoverStrands(in, CoverStrandOptions{}, np);
  ASSERT_EQ(h2.strandCount(), h.strandCount());
  EXPECT_EQ(h2.strand(0)[0], h.strand(0)[0]);
  // Masked out / no orientations: nothing.
  std::vector<std::uint8_t> none(c.size(), 0);
  in.isHair = &none;
  EXPECT_TRUE(growCoverStrands(in, CoverStrandOptions{}, np).empty());
}

// Points on the head's surface with orientations pointing into it: strands never enter the head.
TEST(CoverStrandGrower, StaysOutsideTheHead) {
  PointCloud c;
  Rng rng = itemRng(8, 0);
  for (int i = 0; i < 4000; ++i) {
    Eigen::Vector3f p(uniform(rng, -50, 50), 200, uniform(rng, -50, 50));
    for (int it = 0; it < 60; ++it) p.y() -= defaultHeadSdf(p) - 3.f;
    c.positions.push_back(p);
    c.orientations.emplace_back(Eigen::Vector3f(1.f, -0.6f, 0.f).normalized());
  }
  NullProgress np;
  CoverStrandInputs in;
  in.cloud = &c;
  in.head = &defaultHead();
  const Hairstyle h = growCoverStrands(in, CoverStrandOptions{}, np);
  ASSERT_GT(h.strandCount(), 5u);
  for (std::size_t s = 0; s < h.strandCount(); ++s)
    for (const auto& p : h.strand(s)) EXPECT_GT(defaultHeadSdf(p), -0.5f);
}

// A tight curl seen from all sides (radius 5 mm, 20 mm per turn along y, far from the head): a wisp of
// 20 strands within ~1 mm of the helix, 10 degree orientation noise. Both fields follow the turning
// tangents and the covers keep the curl's period: the stretched covers of the curly scans (period
// 35 mm on a 26 mm truth) come from the scan seeing only short pieces of each curl, not from the
// field's 2.5 mm cells.
TEST(CoverStrandGrower, FollowsAFullyVisibleTightCurl) {
  const float r = 5.f, pitch = 20.f, k = 2 * 3.14159265f / pitch;
  PointCloud c;
  Rng rng = itemRng(5, 0);
  for (int s = 0; s < 20; ++s) {
    const Eigen::Vector3f off(uniform(rng, -0.7f, 0.7f), 0.f, uniform(rng, -0.7f, 0.7f));
    for (float y = 0; y < 80; y += 0.25f) {
      const Eigen::Vector3f p(300 + r * std::cos(k * y), -400 - y, r * std::sin(k * y));
      Eigen::Vector3f t(-r * k * std::sin(k * y), -1.f, r * k * std::cos(k * y));
      t.normalize();
      const Eigen::Vector3f n(gaussian(rng, 0.1f), gaussian(rng, 0.1f), gaussian(rng, 0.1f));
      c.positions.push_back(p + off);
      c.orientations.push_back((t + n).normalized());
    }
  }
  NullProgress np;
  CoverStrandInputs in;
  in.cloud = &c;
  in.head = &defaultHead();
  // Mean angle (degrees) between the covers' tangents and the helix tangent at their height.
  auto check = [&](const CoverStrandOptions& o) {
    const Hairstyle h = growCoverStrands(in, o, np);
    ASSERT_GT(h.strandCount(), 5u);
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t s = 0; s < h.strandCount(); ++s) {
      const auto pts = h.strand(s);
      for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
        const float y = -400 - pts[i].y();
        const Eigen::Vector3f t = Eigen::Vector3f(-r * k * std::sin(k * y), -1.f, r * k * std::cos(k * y)).normalized();
        const Eigen::Vector3f d = (pts[i + 1] - pts[i - 1]).normalized();
        sum += std::acos(std::min(1.f, std::abs(d.dot(t)))) * 180 / 3.14159265;
        ++n;
      }
    }
    EXPECT_LT(sum / double(n), 8.0) << "mean tangent error (deg), point field cell " << o.pointFieldVoxelMm;
    HelicalDetailOptions ho;
    ho.minCurlRadiusMm = 2.f;
    const HelixShape shape = estimateHelixShape(h, ho);
    EXPECT_TRUE(shape.curly);
    EXPECT_NEAR(shape.periodMm, pitch, 0.1f * pitch);
    EXPECT_NEAR(shape.radiusMm, r, 0.2f * r);
  };
  CoverStrandOptions point;
  point.pointFieldVoxelMm = 1.f;
  check(CoverStrandOptions{});
  check(point);
}

}  // namespace
}  // namespace hairdig
