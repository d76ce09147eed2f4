#include "algorithms/common/MeshDistance.h"
#include "algorithms/scene/DefaultHead.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include <atomic>
#include <chrono>
#include <map>
#include <random>

using namespace hairdig;
using V3 = Eigen::Vector3f;

namespace {

// Max |coordinate c| over the vertices accepted by pred.
template <class Pred>
float extent(const TriangleMesh& m, int c, bool maxSide, Pred pred) {
  float best = maxSide ? -1e9f : 1e9f;
  for (const auto& v : m.vertices)
    if (pred(v)) best = maxSide ? std::max(best, v[c]) : std::min(best, v[c]);
  return best;
}

}  // namespace

// Every edge shared by exactly two faces using it in opposite directions, Euler characteristic 2,
// no zero-area face, positive volume.
static void expectClosedGenusZero(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  int degenerate = 0;
  for (const auto& f : m.faces) {
    degenerate += !((m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm() > 0.f);
    for (int e = 0; e < 3; ++e) directed[{f[e], f[(e + 1) % 3]}]++;
  }
  EXPECT_EQ(degenerate, 0);
  int bad = 0;
  for (const auto& [edge, count] : directed) bad += count != 1 || directed.count({edge.second, edge.first}) != 1;
  EXPECT_EQ(bad, 0);
  const long euler = long(m.vertices.size()) - long(directed.size() / 2) + long(m.faces.size());
  EXPECT_EQ(euler, 2);
  EXPECT_GT(m.volume(), 5e6f);  // positive (outward) and roughly a bust: ~10 litres
  EXPECT_LT(m.volume(), 2e7f);
}

TEST(DefaultHead, ClosedOrientedGenusZeroMesh) {
  const HeadModel& head = defaultHead();
  const TriangleMesh& m = head.mesh;
  ASSERT_NO_THROW(head.checkInvariants());
  EXPECT_GE(m.faces.size(), 20000u);
  EXPECT_LE(m.faces.size(), 60000u);
  expectClosedGenusZero(m);
  EXPECT_EQ(m.normals.size(), m.vertices.size());
}

TEST(DefaultHead, AdultProportions) {
  const TriangleMesh& m = defaultHead().mesh;
  const float crown = extent(m, 1, true, [](const V3&) { return true; });
  EXPECT_NEAR(crown, 110.f, 8.f);
  // Chin: the lowest point of the face in front of the neck.
  const float chin = extent(m, 1, false, [](const V3& v) { return v.z() > 55.f && std::abs(v.x()) < 25.f && v.y() > -200.f; });
  EXPECT_NEAR(crown - chin, 230.f, 15.f);
  // Cranium width above the ears and depth from the brow to the back of the head.
  const auto aboveEars = [](const V3& v) { return v.y() > 35.f && v.y() < 55.f; };
  const float width = extent(m, 0, true, aboveEars) - extent(m, 0, false, aboveEars);
  EXPECT_NEAR(width, 150.f, 12.f);
  const auto midline = [](const V3& v) { return std::abs(v.x()) < 10.f && v.y() > 5.f && v.y() < 35.f; };
  EXPECT_NEAR(extent(m, 2, true, midline) - extent(m, 2, false, midline), 195.f, 15.f);
  // The nose tip is the most frontal point, on the midline below the eyes.
  const V3 tip = *std::max_element(m.vertices.begin(), m.vertices.end(), [](const V3& a, const V3& b) { return a.z() < b.z(); });
  EXPECT_LT(std::abs(tip.x()), 4.f);
  EXPECT_GT(tip.y(), -55.f);
  EXPECT_LT(tip.y(), -25.f);
  // Ears stick out beyond the cranium at ear height.
  const auto earBand = [](const V3& v) { return v.y() > -25.f && v.y() < 5.f && std::abs(v.z()) < 25.f && v.y() > -100.f; };
  EXPECT_GT(extent(m, 0, true, earBand), 80.f);
  // Shoulders: wide below y = -230, the torso cut flat at y = -470 (long hair lies on it).
  const auto shoulders = [](const V3& v) { return v.y() < -230.f; };
  EXPECT_GT(extent(m, 0, true, shoulders) - extent(m, 0, false, shoulders), 360.f);
  EXPECT_NEAR(extent(m, 1, false, [](const V3&) { return true; }), -470.f, 3.f);
  // Neck narrower than the head and the shoulders.
  const auto neck = [](const V3& v) { return v.y() > -175.f && v.y() < -165.f; };
  const float neckWidth = extent(m, 0, true, neck) - extent(m, 0, false, neck);
  EXPECT_GT(neckWidth, 90.f);
  EXPECT_LT(neckWidth, 135.f);
}

TEST(DefaultHead, ScalpWeightFollowsAHairline) {
  const HeadModel& head = defaultHead();
  const TriangleMesh& m = head.mesh;
  ASSERT_EQ(head.scalpWeight.size(), m.vertices.size());
  float frontHairline = 1e9f;  // lowest scalp vertex on the forehead midline
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const V3& v = m.vertices[i];
    const float w = head.scalpWeight[i];
    EXPECT_GE(w, 0.f);
    EXPECT_LE(w, 1.f);
    if (v.y() > 95.f) {
      EXPECT_GT(w, 0.99f) << "crown";
    }
    if (v.y() < -130.f) {
      EXPECT_EQ(w, 0.f) << "neck and body";
    }
    if (v.z() > 60.f && v.y() < 50.f) {
      EXPECT_LT(w, 0.01f) << "face";
    }
    if (std::abs(v.x()) > 80.f && v.y() > -40.f && v.y() < 15.f) {
      EXPECT_LT(w, 0.5f) << "ear";
    }
    if (v.z() < -60.f && v.y() > -60.f && std::abs(v.x()) < 30.f) {
      EXPECT_GT(w, 0.5f) << "back of the head";
    }
    if (std::abs(v.x()) < 8.f && v.z() > 40.f && w >= 0.5f) frontHairline = std::min(frontHairline, v.y());
  }
  // Brow line at y ~ 14; the forehead hairline 65-75 mm above it.
  EXPECT_GT(frontHairline - 14.f, 60.f);
  EXPECT_LT(frontHairline - 14.f, 80.f);
  // The transition is smooth: some vertices have intermediate weights.
  int partial = 0;
  for (float w : head.scalpWeight) partial += w > 0.1f && w < 0.9f;
  EXPECT_GT(partial, 50);
}

TEST(DefaultHead, SdfMatchesMesh) {
  const HeadModel& head = defaultHead();
  for (std::size_t i = 0; i < head.mesh.vertices.size(); i += 7)
    // Decimation keeps every vertex within 1 mm of the implicit surface (the largest deviations
    // sit on the rounded rim of the torso cut).
    EXPECT_LT(std::abs(defaultHeadSdf(head.mesh.vertices[i])), 1.0f) << head.mesh.vertices[i].transpose();
  EXPECT_LT(defaultHeadSdf(V3::Zero()), -50.f);
  EXPECT_LT(defaultHeadSdf(V3(0, -290, 0)), -30.f);
  EXPECT_GT(defaultHeadSdf(V3(0, 200, 0)), 50.f);
  const V3 n = defaultHeadSdfNormal(V3(0, 111, -10));
  EXPECT_GT(n.y(), 0.95f);
  // inside() of the mesh agrees with the SDF sign away from the surface.
  const MeshDistance md(head.mesh);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> ux(-240, 240), uy(-345, 125), uz(-135, 135);
  int compared = 0, disagree = 0;
  for (int i = 0; i < 4000; ++i) {
    const V3 p(ux(rng), uy(rng), uz(rng));
    const float s = defaultHeadSdf(p);
    if (std::abs(s) < 1.f) continue;
    ++compared;
    disagree += md.inside(p) != (s < 0.f);
  }
  EXPECT_GT(compared, 3500);
  EXPECT_EQ(disagree, 0);
}

TEST(DefaultHead, CachedOnceThreadSafelyAndBuildsQuickly) {
  std::atomic<const HeadModel*> first{nullptr};
  std::atomic<int> mismatches{0};
  tbb::parallel_for(0, 64, [&](int) {
    const HeadModel* h = &defaultHead();
    const HeadModel* expected = nullptr;
    if (!first.compare_exchange_strong(expected, h) && expected != h) ++mismatches;
  });
  EXPECT_EQ(mismatches.load(), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const HeadModel coarse = buildDefaultHead({.gridSpacing = 6.f, .targetFaces = 0});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("default head at 6 mm without decimation: %zu faces in %.3f s\n", coarse.mesh.faces.size(), s);
  // At 6 mm surface nets meet ambiguous cells; the marching-tetrahedra fallback must be closed too.
  expectClosedGenusZero(coarse.mesh);
  EXPECT_LT(s, 5.0);
}
