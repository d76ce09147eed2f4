#include "algorithms/scene/HeadDistanceField.h"

#include "algorithms/scene/DefaultHead.h"
#include "algorithms/scene/HeadNarrowBandGrid.h"
#include "algorithms/common/MeshDistance.h"
#include "algorithms/common/Random.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace hairdig {
namespace {

// The analytic field and the exact distance to the default head's mesh are two sources of the
// same quantity: their zero sets agree (the mesh is a tessellation of the SDF's zero set, so near
// the surface the values agree; farther out the blended analytic SDF underestimates), the signs
// agree away from the surface, and both follow the head's similarity transform.
TEST(HeadDistanceField, AnalyticAndMeshAgreeAndFollowTheTransform) {
  HeadModel head = defaultHead();
  head.transform.scale = 1.1f;
  head.transform.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitY()));
  head.transform.translation = Eigen::Vector3f(15.f, -20.f, 30.f);
  const Eigen::AlignedBox3f box(Eigen::Vector3f(-160, -200, -140), Eigen::Vector3f(190, 170, 220));
  NullProgress np;
  const ScalarGrid a = headDistanceGrid(head, box, 14.f, HeadDistanceSource::DefaultHeadAnalytic, np);
  const ScalarGrid m = headDistanceGrid(head, box, 14.f, HeadDistanceSource::Mesh, np);
  ASSERT_EQ(a.nx(), m.nx());
  ASSERT_EQ(a.ny(), m.ny());
  ASSERT_EQ(a.nz(), m.nz());
  EXPECT_EQ(a.nx(), int(std::ceil(350.f / 14.f)) + 1);
  int near = 0, close = 0, inside = 0, outside = 0;
  for (int z = 0; z < a.nz(); ++z)
    for (int y = 0; y < a.ny(); ++y)
      for (int x = 0; x < a.nx(); ++x) {
        const float da = a.at(x, y, z), dm = m.at(x, y, z);
        if (std::abs(dm) < 6.f) {
          ++near;
          close += std::abs(da - dm) < 2.f;
          EXPECT_NEAR(da, dm, 5.f) << "cell " << x << " " << y << " " << z;
        } else if (std::abs(dm) > 30.f) {
          EXPECT_EQ(da < 0, dm < 0) << "cell " << x << " " << y << " " << z;
          (dm < 0 ? inside : outside)++;
        }
      }
  EXPECT_GT(near, 30);
  EXPECT_GE(close, 0.9 * near);
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 1000);
  // The transformed head's centre is inside, far above it is outside by about the distance.
  const Eigen::Vector3f centre = head.transform.apply(Eigen::Vector3f(0, 0, 0));
  EXPECT_LT(a.sample(centre), -30.f);
}

TEST(HeadDistanceField, RejectsAnEmptyBox) {
  NullProgress np;
  EXPECT_THROW(headDistanceGrid(defaultHead(), Eigen::AlignedBox3f(), 5.f, HeadDistanceSource::DefaultHeadAnalytic, np),
               std::invalid_argument);
  EXPECT_THROW(headDistanceGrid(defaultHead(), Eigen::AlignedBox3f(Eigen::Vector3f::Zero(), Eigen::Vector3f::Ones()), 0.f,
                                HeadDistanceSource::Mesh, np),
               std::invalid_argument);
}

// The narrow band holds the exact distance (to the nearest triangle) within the band, the sign of
// the exact inside test away from the surface, +-band beyond, and its gradient points outward.
TEST(HeadNarrowBandGrid, MatchesTheExactDistanceInTheBandAndTheSignBeyond) {
  const TriangleMesh mesh = defaultHead().worldMesh();
  const MeshDistance exact(mesh);
  const HeadNarrowBandGrid g = headNarrowBandGrid(mesh, 6.f, 15.f);
  const ScalarGrid& d = g.distance;
  int inBand = 0, beyondIn = 0, beyondOut = 0;
  for (int z = 0; z < d.nz(); z += 3)
    for (int y = 0; y < d.ny(); y += 3)
      for (int x = 0; x < d.nx(); x += 3) {
        const Eigen::Vector3f p = d.cellCenter(x, y, z);
        const float e = exact.signedDistance(p), v = d.at(x, y, z);
        if (std::abs(e) < 14.f) {
          ++inBand;
          EXPECT_NEAR(std::abs(v), std::abs(e), 1e-3f) << "cell " << x << " " << y << " " << z;
          if (std::abs(e) > 3.f) EXPECT_EQ(v < 0, e < 0) << "cell " << x << " " << y << " " << z;
        } else if (std::abs(e) > 16.f) {
          EXPECT_FLOAT_EQ(v, e < 0 ? -15.f : 15.f) << "cell " << x << " " << y << " " << z;
          (e < 0 ? beyondIn : beyondOut)++;
        }
      }
  EXPECT_GT(inBand, 150);
  EXPECT_GT(beyondIn, 30);
  EXPECT_GT(beyondOut, 300);
  // Near the surface the gradient is the outward direction: stepping along it raises the value.
  Rng rng(5);
  int checked = 0, rising = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3f& vtx = mesh.vertices[std::size_t(rng() % mesh.vertices.size())];
    const Eigen::Vector3f p = vtx + Eigen::Vector3f(uniform(rng, -3.f, 3.f), uniform(rng, -3.f, 3.f), uniform(rng, -3.f, 3.f));
    Eigen::Vector3f grad;
    const float v = g.sample(p, &grad);
    if (std::abs(v) > 8.f) continue;
    ++checked;
    EXPECT_NEAR(grad.norm(), 1.f, 1e-4f);
    rising += g.sample(p + 3.f * grad) > v + 1.5f;
  }
  EXPECT_GT(checked, 150);
  EXPECT_GE(rising, 0.95 * checked);  // a 6 mm grid smooths a few concave spots (ears, nose)
  EXPECT_THROW(headNarrowBandGrid(TriangleMesh{}, 4.f, 10.f), std::invalid_argument);
  EXPECT_THROW(headNarrowBandGrid(mesh, 0.f, 10.f), std::invalid_argument);
}

// HeadDistance is the exact signed distance, and its outward direction takes a point to the
// surface: p + (c - d) * outward lies c mm outside.
TEST(HeadDistance, ExactSignedDistanceAndAnOutwardPush) {
  HeadModel head = defaultHead();
  head.transform.scale = 0.9f;
  head.transform.translation = Eigen::Vector3f(5.f, 10.f, -8.f);
  const HeadDistance hd(head);
  const MeshDistance exact(head.worldMesh());
  Rng rng(11);
  const TriangleMesh mesh = head.worldMesh();
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3f& vtx = mesh.vertices[std::size_t(rng() % mesh.vertices.size())];
    const Eigen::Vector3f p = vtx + Eigen::Vector3f(uniform(rng, -4.f, 4.f), uniform(rng, -4.f, 4.f), uniform(rng, -4.f, 4.f));
    Eigen::Vector3f out;
    const float d = hd.signedDistance(p, &out);
    EXPECT_NEAR(d, exact.signedDistance(p), 1e-4f);
    const Eigen::Vector3f pushed = p + (1.f - d) * out;
    EXPECT_NEAR(exact.signedDistance(pushed), 1.f, 0.35f) << "point " << i;
  }
}

}  // namespace
}  // namespace hairdig
