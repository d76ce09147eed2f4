#include "algorithms/scene/HeadDistanceField.h"

#include "algorithms/scene/DefaultHead.h"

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

}  // namespace
}  // namespace hairdig
