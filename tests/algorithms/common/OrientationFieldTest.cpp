#include "algorithms/common/OrientationField.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace hairdig;

namespace {

float angleDeg(const Vec3f& a, const Vec3f& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.f, 1.f)) * 180.f / float(M_PI);
}

}  // namespace

// Samples only in a thin slab along +x: diffusion must carry the direction into the whole box,
// and the splatted cells keep theirs.
TEST(OrientationField, DiffusesUniformDirectionIntoEmptyCells) {
  std::vector<Vec3f> pos, dir;
  for (int i = 0; i < 200; ++i) {
    pos.emplace_back(float(i % 20) * 5.f, 0.f, float(i / 20) * 5.f);
    dir.emplace_back(1.f, 0.f, 0.f);
  }
  Eigen::AlignedBox3f box(Vec3f(-10, -60, -10), Vec3f(110, 60, 60));
  NullProgress progress;
  OrientationFieldOptions o;
  o.voxelMm = 2.f;
  const OrientationField f = buildOrientationField(pos, dir, {}, box, o, progress);
  ASSERT_FALSE(f.empty());
  for (Vec3f q : {Vec3f(50, 55, 20), Vec3f(0, -55, 50), Vec3f(100, 30, 0), Vec3f(20, 0, 20)}) {
    const Vec3f d = f.sample(q);
    ASSERT_GT(d.norm(), 0.5f) << q.transpose();
    EXPECT_LT(angleDeg(d, Vec3f(1, 0, 0)), 2.f) << q.transpose();
  }
  EXPECT_GT(f.densityAt(Vec3f(20, 0, 20)), 0.f);
  EXPECT_EQ(f.densityAt(Vec3f(20, 50, 20)), 0.f);
  EXPECT_EQ(f.sample(Vec3f(500, 0, 0)).norm(), 0.f);  // outside the grid
}

// A vortex (directions tangent to circles around the z axis) sampled on two rings: between them
// the diffused field must stay tangent, not average to zero or point radially.
TEST(OrientationField, DiffusionInterpolatesBetweenConstraints) {
  std::vector<Vec3f> pos, dir;
  for (float r : {30.f, 70.f})
    for (int k = 0; k < 720; ++k) {
      const float a = float(k) * float(M_PI) / 360.f;
      for (float z = -20.f; z <= 20.f; z += 2.f) {
        pos.emplace_back(r * std::cos(a), r * std::sin(a), z);
        dir.emplace_back(-std::sin(a), std::cos(a), 0.f);
      }
    }
  NullProgress progress;
  OrientationFieldOptions o;
  o.voxelMm = 2.f;
  const OrientationField f = buildOrientationField(pos, dir, {}, {}, o, progress);
  float worst = 0.f;
  for (int k = 0; k < 16; ++k) {
    const float a = float(k) * float(M_PI) / 8.f + 0.1f;
    const Vec3f q(50.f * std::cos(a), 50.f * std::sin(a), 0.f);
    worst = std::max(worst, angleDeg(f.sample(q), Vec3f(-std::sin(a), std::cos(a), 0.f)));
  }
  EXPECT_LT(worst, 10.f);
}

// Undirected samples along a line with random signs must not cancel out.
TEST(OrientationField, UndirectedSamplesWithRandomSignsKeepTheLine) {
  std::mt19937 rng(3);
  std::vector<Vec3f> pos, dir;
  const Vec3f axis = Vec3f(1, 2, 0.5f).normalized();
  for (int i = 0; i < 4000; ++i) {
    pos.emplace_back(std::uniform_real_distribution<float>(-40, 40)(rng),
                     std::uniform_real_distribution<float>(-40, 40)(rng),
                     std::uniform_real_distribution<float>(-40, 40)(rng));
    dir.push_back((rng() & 1) ? axis : Vec3f(-axis));
  }
  NullProgress progress;
  OrientationFieldOptions o;
  o.directed = false;
  const OrientationField f = buildOrientationField(pos, dir, {}, {}, o, progress);
  EXPECT_FALSE(f.directed);
  for (Vec3f q : {Vec3f(0, 0, 0), Vec3f(30, -20, 10), Vec3f(-35, 35, -35)}) {
    const Vec3f d = f.sample(q, axis);
    ASSERT_GT(d.norm(), 0.5f);
    EXPECT_LT(angleDeg(d, axis), 3.f);
    EXPECT_LT(angleDeg(f.sample(q, -axis), -axis), 3.f);  // aligned with the reference
  }
}

TEST(OrientationField, FromStrandsFollowsTheirTangents) {
  Hairstyle hair;
  for (int s = 0; s < 10; ++s) {
    std::vector<Vec3f> pts;
    for (int i = 0; i < 50; ++i) pts.emplace_back(float(s) * 4.f, 100.f - 2.f * float(i), 0.f);
    hair.addStrand(pts);
  }
  NullProgress progress;
  const OrientationField f = buildOrientationFieldFromStrands(hair, {}, {}, progress);
  EXPECT_TRUE(f.directed);
  EXPECT_LT(angleDeg(f.sample(Vec3f(18, 50, 0)), Vec3f(0, -1, 0)), 1.f);
}

TEST(OrientationField, RejectsMismatchedInput) {
  std::vector<Vec3f> pos(3, Vec3f::Zero()), dir(2, Vec3f::UnitX());
  NullProgress progress;
  EXPECT_THROW(buildOrientationField(pos, dir, {}, {}, {}, progress), std::invalid_argument);
  const OrientationField empty = buildOrientationField({}, {}, {}, {}, {}, progress);
  EXPECT_TRUE(empty.empty());
}
