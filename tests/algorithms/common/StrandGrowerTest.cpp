#include "algorithms/common/StrandGrower.h"

#include "algorithms/common/MeshDistance.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

using namespace hairdig;

namespace {

// A directed field pointing down (-y) everywhere in a 200 mm box around the origin.
OrientationField downwardField() {
  std::vector<Vec3f> pos, dir;
  for (int i = 0; i < 20; ++i)
    for (int k = 0; k < 20; ++k) {
      pos.emplace_back(-95.f + 10.f * float(i), 0.f, -95.f + 10.f * float(k));
      dir.emplace_back(0.f, -1.f, 0.f);
    }
  NullProgress progress;
  OrientationFieldOptions o;
  o.voxelMm = 4.f;
  return buildOrientationField(pos, dir, {}, Eigen::AlignedBox3f(Vec3f(-100, -100, -100), Vec3f(100, 100, 100)), o,
                               progress);
}

float strandLength(std::span<const Vec3f> s) {
  float l = 0.f;
  for (std::size_t i = 1; i < s.size(); ++i) l += (s[i] - s[i - 1]).norm();
  return l;
}

}  // namespace

TEST(StrandGrower, FollowsTheFieldUntilMaxLength) {
  const OrientationField field = downwardField();
  std::vector<GrowSeed> seeds{{Vec3f(0, 80, 0), Vec3f::Zero()}, {Vec3f(30, 60, -20), Vec3f::Zero()}};
  StrandGrowerOptions o;
  o.maxLengthMm = 100.f;
  NullProgress progress;
  GrowInputs in;
  in.field = &field;
  const Hairstyle hair = growStrands(in, seeds, o, progress);
  ASSERT_EQ(hair.strandCount(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(hair.strandSize(s), 100u);
    EXPECT_NEAR(strandLength(hair.strand(s)), 100.f, 1.5f);
    EXPECT_NEAR(hair.tip(s).x(), seeds[s].position.x(), 0.5f);
    EXPECT_NEAR(hair.tip(s).y(), seeds[s].position.y() - 100.f, 1.5f);
  }
}

TEST(StrandGrower, StopsAtTheOccupancyBoundary) {
  const OrientationField field = downwardField();
  // Occupied only above y = 0.
  ScalarGrid occ(51, 51, 51, Vec3f(-100, -100, -100), 4.f, 0.f);
  for (int z = 0; z < 51; ++z)
    for (int y = 0; y < 51; ++y)
      for (int x = 0; x < 51; ++x) occ.at(x, y, z) = occ.cellCenter(x, y, z).y() >= 0.f ? 1.f : 0.f;
  std::vector<GrowSeed> seeds{{Vec3f(10, 60, 10), Vec3f::Zero()}};
  NullProgress progress;
  GrowInputs in;
  in.field = &field;
  in.occupancy = &occ;
  const Hairstyle hair = growStrands(in, seeds, {}, progress);
  ASSERT_EQ(hair.strandCount(), 1u);
  EXPECT_NEAR(hair.tip(0).y(), -2.f, 3.f);  // occupancy 0.5 half a cell below y = 0
}

TEST(StrandGrower, NeverEntersTheHead) {
  const OrientationField field = downwardField();
  // A sphere of radius 40 at the origin as the "head".
  ScalarGrid sdf(51, 51, 51, Vec3f(-100, -100, -100), 4.f, 0.f);
  for (int z = 0; z < 51; ++z)
    for (int y = 0; y < 51; ++y)
      for (int x = 0; x < 51; ++x) sdf.at(x, y, z) = sdf.cellCenter(x, y, z).norm() - 40.f;
  std::vector<GrowSeed> seeds;
  for (int i = 0; i < 9; ++i) seeds.push_back({Vec3f(-32.f + 8.f * float(i), 70.f, 5.f), Vec3f::Zero()});
  NullProgress progress;
  GrowInputs in;
  in.field = &field;
  in.headSignedDistance = &sdf;
  StrandGrowerOptions o;
  o.resampleTo = 0;
  const Hairstyle hair = growStrands(in, seeds, o, progress);
  ASSERT_EQ(hair.strandCount(), seeds.size());
  for (const Vec3f& p : hair.points()) EXPECT_GT(p.norm(), 39.f) << p.transpose();
}

TEST(StrandGrower, BidirectionalGrowsBothWays) {
  std::vector<Vec3f> pos, dir;
  for (int i = -50; i <= 50; ++i) {
    pos.emplace_back(float(i), 0.f, 0.f);
    dir.push_back(i % 2 ? Vec3f::UnitX() : Vec3f(-Vec3f::UnitX()));  // undirected: signs mixed
  }
  NullProgress progress;
  OrientationFieldOptions fo;
  fo.directed = false;
  fo.diffuse = false;
  fo.voxelMm = 2.f;
  const OrientationField field = buildOrientationField(pos, dir, {}, {}, fo, progress);
  StrandGrowerOptions o;
  o.bidirectional = true;
  o.minFieldDensity = 0.1f;
  o.resampleTo = 0;
  GrowInputs in;
  in.field = &field;
  std::vector<GrowSeed> seeds{{Vec3f(0, 0, 0), Vec3f::Zero()}};
  const Hairstyle hair = growStrands(in, seeds, o, progress);
  ASSERT_EQ(hair.strandCount(), 1u);
  const float lo = std::min(hair.root(0).x(), hair.tip(0).x()), hi = std::max(hair.root(0).x(), hair.tip(0).x());
  EXPECT_LT(lo, -45.f);
  EXPECT_GT(hi, 45.f);
  for (const Vec3f& p : hair.points()) EXPECT_NEAR(p.y(), 0.f, 0.5f);
}

TEST(StrandGrower, SameResultWhateverTheThreadCount) {
  const OrientationField field = downwardField();
  std::vector<GrowSeed> seeds;
  for (int i = 0; i < 500; ++i)
    seeds.push_back({Vec3f(-90.f + float(i % 37) * 5.f, 90.f - float(i % 11), -90.f + float(i / 37) * 10.f),
                     Vec3f(0.1f, -1.f, 0.f)});
  NullProgress progress;
  GrowInputs in;
  in.field = &field;
  Hairstyle a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = growStrands(in, seeds, {}, progress);
  }
  b = growStrands(in, seeds, {}, progress);
  ASSERT_EQ(a.offsets(), b.offsets());
  EXPECT_EQ(a.points(), b.points());
}

TEST(StrandGrower, SignedDistanceGridMatchesTheMesh) {
  // An axis-aligned cube of side 40 as a closed mesh.
  TriangleMesh cube;
  const float h = 20.f;
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (auto& t : f) cube.faces.emplace_back(t[0], t[1], t[2]);
  MeshDistance dist(cube);
  NullProgress progress;
  const ScalarGrid g = signedDistanceGrid(dist, Eigen::AlignedBox3f(Vec3f(-40, -40, -40), Vec3f(40, 40, 40)), 5.f,
                                          progress);
  EXPECT_NEAR(g.sample(Vec3f(0, 0, 0)), -20.f, 0.5f);
  EXPECT_NEAR(g.sample(Vec3f(30, 0, 0)), 10.f, 0.5f);
  EXPECT_NEAR(g.sample(Vec3f(0, -35, 0)), 15.f, 0.5f);
}
