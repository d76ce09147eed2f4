#include "algorithms/common/ScalpSampler.h"
#include "algorithms/scene/DefaultHead.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace hairdig;
using V3 = Eigen::Vector3f;

namespace {

// A 100 x 50 mm plane (z = 0): the left half x in [0,50] finely triangulated (cells of 2.5 mm),
// the right half [50,100] with only two triangles, plus a skin strip y in [50,60] (weight 0).
HeadModel planeHead() {
  HeadModel h;
  h.name = "plane";
  auto& m = h.mesh;
  const int n = 20;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.emplace_back(50.f * i / n, 50.f * j / n, 0.f);
  auto v = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.faces.emplace_back(v(i, j), v(i + 1, j), v(i + 1, j + 1));
      m.faces.emplace_back(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  const int a = int(m.vertices.size());
  m.vertices.emplace_back(50.f, 0.f, 0.f);
  m.vertices.emplace_back(100.f, 0.f, 0.f);
  m.vertices.emplace_back(100.f, 50.f, 0.f);
  m.vertices.emplace_back(50.f, 50.f, 0.f);
  m.faces.emplace_back(a, a + 1, a + 2);
  m.faces.emplace_back(a, a + 2, a + 3);
  h.scalpWeight.assign(m.vertices.size(), 1.f);
  const int s = int(m.vertices.size());
  m.vertices.emplace_back(0.f, 50.f, 0.f);
  m.vertices.emplace_back(100.f, 50.f, 0.f);
  m.vertices.emplace_back(100.f, 60.f, 0.f);
  m.vertices.emplace_back(0.f, 60.f, 0.f);
  m.faces.emplace_back(s, s + 1, s + 2);
  m.faces.emplace_back(s, s + 2, s + 3);
  h.scalpWeight.resize(m.vertices.size(), 0.f);
  m.computeVertexNormals();
  return h;
}

// Barycentric coordinates of p in triangle f, and its distance from the triangle's plane.
V3 barycentric(const TriangleMesh& m, int f, const V3& p, float& planeDist) {
  const V3 a = m.vertices[m.faces[f][0]], b = m.vertices[m.faces[f][1]], c = m.vertices[m.faces[f][2]];
  const V3 n = (b - a).cross(c - a).normalized();
  planeDist = std::abs((p - a).dot(n));
  const float area = (b - a).cross(c - a).dot(n);
  return V3((c - b).cross(p - b).dot(n) / area, (a - c).cross(p - c).dot(n) / area, (b - a).cross(p - a).dot(n) / area);
}

}  // namespace

TEST(ScalpSampler, UniformByAreaNotByTriangleCount) {
  const HeadModel h = planeHead();
  EXPECT_NEAR(scalpArea(h), 5000.0, 1e-3);
  const std::size_t n = 20000;
  const auto samples = sampleScalp(h, n, 5);
  ASSERT_EQ(samples.size(), n);
  int left = 0;
  int quadrant[4] = {0, 0, 0, 0};
  for (const auto& s : samples) {
    ASSERT_TRUE(h.isScalpFace(s.face));
    float planeDist;
    const V3 b = barycentric(h.mesh, s.face, s.position, planeDist);
    EXPECT_LT(planeDist, 1e-4f);
    EXPECT_GE(b.minCoeff(), -1e-4f);
    EXPECT_LE(s.position.y(), 50.f + 1e-4f);  // never on the skin strip
    EXPECT_NEAR(s.normal.z(), 1.f, 1e-5f);
    left += s.position.x() < 50.f;
    quadrant[(s.position.x() >= 50.f ? 1 : 0) + (s.position.y() >= 25.f ? 2 : 0)]++;
  }
  // Half of the area on each side although the left has 800 triangles and the right 2;
  // stratification makes the split much tighter than the binomial sigma (70).
  EXPECT_NEAR(left, int(n / 2), 100);
  for (int q : quadrant) EXPECT_NEAR(q, int(n / 4), 200);
}

TEST(ScalpSampler, DeterministicPerSeedAndPrefixSpread) {
  const HeadModel h = planeHead();
  const auto a = sampleScalp(h, 2000, 11), b = sampleScalp(h, 2000, 11), c = sampleScalp(h, 2000, 12);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].face, b[i].face);
    differs |= a[i].position != c[i].position;
  }
  EXPECT_TRUE(differs);
  // The order is shuffled: the first 200 samples already cover both halves evenly.
  int left = 0;
  for (int i = 0; i < 200; ++i) left += a[i].position.x() < 50.f;
  EXPECT_GT(left, 70);
  EXPECT_LT(left, 130);
  EXPECT_TRUE(sampleScalp(h, 0, 1).empty());
}

TEST(ScalpSampler, WorldCoordinatesFollowTheTransform) {
  HeadModel h = planeHead();
  const auto local = sampleScalp(h, 500, 3);
  h.transform.scale = 2.f;
  h.transform.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, V3(1, 2, 3).normalized()));
  h.transform.translation = V3(10, -20, 30);
  const auto world = sampleScalp(h, 500, 3);
  EXPECT_NEAR(scalpArea(h), 4.0 * 5000.0, 1e-2);
  for (std::size_t i = 0; i < local.size(); ++i) {
    EXPECT_EQ(local[i].face, world[i].face);
    EXPECT_LT((world[i].position - h.transform.apply(local[i].position)).norm(), 1e-3f);
    EXPECT_LT((world[i].normal - h.transform.applyToDirection(local[i].normal)).norm(), 1e-5f);
  }
}

TEST(ScalpSampler, NoScalpIsAnInputError) {
  HeadModel h = planeHead();
  std::fill(h.scalpWeight.begin(), h.scalpWeight.end(), 0.f);
  EXPECT_THROW(sampleScalp(h, 10, 1), InputError);
  h.scalpWeight.clear();
  EXPECT_THROW(sampleScalp(h, 10, 1), InputError);
}

TEST(ScalpSampler, DefaultHeadScalp) {
  const HeadModel& head = defaultHead();
  const double area = scalpArea(head);
  // An adult scalp is roughly 600-700 cm^2.
  EXPECT_GT(area, 40000.0);
  EXPECT_LT(area, 90000.0);
  const auto samples = sampleScalp(head, 5000, 1);
  int front = 0, back = 0;
  for (const auto& s : samples) {
    ASSERT_TRUE(head.isScalpFace(s.face));
    EXPECT_GT(s.position.y(), -100.f);                         // above the nape
    EXPECT_FALSE(s.position.z() > 60.f && s.position.y() < 60.f);  // never on the face
    // The normal points away from the head centre.
    EXPECT_GT(s.normal.dot((s.position - V3(0, 0, -10)).normalized()), 0.2f);
    front += s.position.z() > 0.f;
    back += s.position.z() <= 0.f;
  }
  EXPECT_GT(back, front);  // the scalp reaches further down at the back than at the forehead
}
