#include "algorithms/common/MeshDistance.h"
#include "algorithms/scene/DefaultHead.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <random>

using namespace hairdig;
using V3 = Eigen::Vector3f;

namespace {

// Axis-aligned box [lo, hi], outward-oriented triangles.
TriangleMesh boxMesh(const V3& lo, const V3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.faces.emplace_back(q[0], q[1], q[2]);
    m.faces.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

// UV sphere of radius r.
TriangleMesh sphereMesh(float r, int rings, int segments) {
  TriangleMesh m;
  m.vertices.emplace_back(0.f, r, 0.f);
  for (int i = 1; i < rings; ++i) {
    const float th = float(M_PI) * i / rings;
    for (int j = 0; j < segments; ++j) {
      const float ph = 2.f * float(M_PI) * j / segments;
      m.vertices.emplace_back(r * std::sin(th) * std::cos(ph), r * std::cos(th), r * std::sin(th) * std::sin(ph));
    }
  }
  m.vertices.emplace_back(0.f, -r, 0.f);
  const int south = int(m.vertices.size()) - 1;
  auto v = [&](int ring, int seg) { return 1 + (ring - 1) * segments + (seg % segments); };
  for (int j = 0; j < segments; ++j) m.faces.emplace_back(0, v(1, j + 1), v(1, j));
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.faces.emplace_back(v(i, j), v(i, j + 1), v(i + 1, j + 1));
      m.faces.emplace_back(v(i, j), v(i + 1, j + 1), v(i + 1, j));
    }
  for (int j = 0; j < segments; ++j) m.faces.emplace_back(south, v(rings - 1, j), v(rings - 1, j + 1));
  return m;
}

}  // namespace

TEST(MeshDistance, BoxGroundTruth) {
  const TriangleMesh box = boxMesh(V3(0, 0, 0), V3(10, 20, 30));
  ASSERT_GT(box.volume(), 0.f);
  const MeshDistance md(box);
  EXPECT_NEAR(md.unsignedDistance(V3(5, 10, 15)), 5.f, 1e-5f);
  EXPECT_NEAR(md.unsignedDistance(V3(13, 10, 15)), 3.f, 1e-5f);
  EXPECT_NEAR(md.unsignedDistance(V3(13, 24, 15)), 5.f, 1e-5f);  // edge region: 3-4-5
  EXPECT_NEAR(md.unsignedDistance(V3(-1, -2, -2)), 3.f, 1e-5f);  // corner region
  EXPECT_TRUE(md.inside(V3(5, 10, 15)));
  EXPECT_TRUE(md.inside(V3(0.01f, 0.01f, 29.99f)));
  EXPECT_FALSE(md.inside(V3(-0.01f, 10, 15)));
  EXPECT_FALSE(md.inside(V3(50, 50, 50)));
  EXPECT_NEAR(md.signedDistance(V3(5, 10, 15)), -5.f, 1e-5f);
  EXPECT_NEAR(md.signedDistance(V3(5, 10, 40)), 10.f, 1e-5f);

  V3 n;
  int face = -1;
  const V3 c = md.closestPoint(V3(13, 10, 15), &n, &face);
  EXPECT_NEAR((c - V3(10, 10, 15)).norm(), 0.f, 1e-5f);
  EXPECT_NEAR(n.dot(V3::UnitX()), 1.f, 1e-5f);
  ASSERT_GE(face, 0);
  ASSERT_LT(face, int(box.faces.size()));
  // The reported face really contains the closest point (it is one of the two +x triangles).
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(box.vertices[box.faces[face][k]].x(), 10.f);

  float t = -1;
  int hitFace = -1;
  ASSERT_TRUE(md.intersectRay(V3(-5, 10, 15), V3(2, 0, 0), t, &hitFace));
  EXPECT_NEAR(t, 2.5f, 1e-5f);  // t in units of |dir|
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(box.vertices[box.faces[hitFace][k]].x(), 0.f);
  ASSERT_TRUE(md.intersectRay(V3(5, 10, 15), V3(0, 0, 1), t));  // from inside: first hit is the far wall
  EXPECT_NEAR(t, 15.f, 1e-5f);
  EXPECT_FALSE(md.intersectRay(V3(-5, 10, 15), V3(-1, 0, 0), t));
  EXPECT_FALSE(md.intersectRay(V3(-5, 10, 15), V3(0, 0, 0), t));
}

TEST(MeshDistance, SphereMatchesAnalyticDistance) {
  const float r = 50.f;
  const TriangleMesh sphere = sphereMesh(r, 64, 128);
  const MeshDistance md(sphere);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-90.f, 90.f);
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const V3 p(u(rng), u(rng), u(rng));
    const float truth = p.norm() - r;
    // The polygon lies inside the sphere by at most the chord sagitta (~0.3 mm here).
    EXPECT_NEAR(md.signedDistance(p), truth, 0.35f) << p.transpose();
    if (std::abs(truth) > 0.5f) {
      EXPECT_EQ(md.inside(p), truth < 0.f) << p.transpose();
      ++checked;
    }
    V3 n;
    const V3 c = md.closestPoint(p, &n);
    EXPECT_NEAR(c.norm(), r, 0.35f);
    if (p.norm() > 5.f) {
      EXPECT_GT(n.dot(p.normalized()), 0.95f);
    }
  }
  EXPECT_GT(checked, 2500);
}

TEST(MeshDistance, EmptyMesh) {
  const MeshDistance md{TriangleMesh{}};
  EXPECT_TRUE(md.empty());
  EXPECT_TRUE(std::isinf(md.unsignedDistance(V3::Zero())));
  EXPECT_FALSE(md.inside(V3::Zero()));
  float t;
  EXPECT_FALSE(md.intersectRay(V3::Zero(), V3::UnitX(), t));
}

TEST(MeshDistance, NonManifoldInputKeepsFaceIndices) {
  // Three triangles sharing one edge: the third cannot join the half-edge structure.
  TriangleMesh m;
  m.vertices = {V3(0, 0, 0), V3(10, 0, 0), V3(0, 10, 0), V3(0, -10, 0), V3(0, 0, 10)};
  m.faces = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(1, 0, 3), Eigen::Vector3i(0, 1, 4)};
  const MeshDistance md(m);
  int face = -1;
  md.closestPoint(V3(3, 0.1f, 8), nullptr, &face);
  EXPECT_EQ(face, 2);
  md.closestPoint(V3(3, -5, -0.5f), nullptr, &face);
  EXPECT_EQ(face, 1);
}

TEST(MeshDistance, ThreadSafeOnDefaultHead) {
  const HeadModel& head = defaultHead();
  const MeshDistance md(head.mesh);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  const std::size_t n = 20000;
  std::vector<V3> pts(n);
  for (std::size_t i = 0; i < n; ++i)
    pts[i] = head.mesh.vertices[(i * 7919) % head.mesh.vertices.size()] + 12.f * V3(u(rng), u(rng), u(rng));
  std::vector<float> serialD(n), parallelD(n);
  std::vector<char> serialIn(n), parallelIn(n);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i) serialD[i] = md.unsignedDistance(pts[i]);
  const auto t1 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i) serialIn[i] = md.inside(pts[i]);
  const auto t2 = std::chrono::steady_clock::now();
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    parallelD[i] = md.unsignedDistance(pts[i]);
    parallelIn[i] = md.inside(pts[i]);
  });
  EXPECT_EQ(serialD, parallelD);
  EXPECT_EQ(serialIn, parallelIn);
  // inside() agrees with the analytic SDF the head was built from, away from the surface.
  int disagree = 0, compared = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float s = defaultHeadSdf(pts[i]);
    if (std::abs(s) < 1.f) continue;
    ++compared;
    disagree += (s < 0.f) != bool(serialIn[i]);
  }
  EXPECT_GT(compared, n / 2);
  EXPECT_LE(disagree, compared / 1000);
  const double dq = n / std::chrono::duration<double>(t1 - t0).count();
  const double iq = n / std::chrono::duration<double>(t2 - t1).count();
  std::printf("MeshDistance on %zu faces, near-surface queries, 1 thread: %.0f distance/s, %.0f inside/s\n",
              head.mesh.faces.size(), dq, iq);
  EXPECT_GT(dq, 1000.0);
  EXPECT_GT(iq, 1000.0);
}
