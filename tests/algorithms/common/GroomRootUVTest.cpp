// groom_root_uv (algorithms/common/GroomRootUV.h): the head's UV under each strand root, checked
// against hand-computed barycentric interpolations on a two-triangle head, placed by a similarity
// transform so the world placement is exercised too.
#include "algorithms/common/GroomRootUV.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace hairdig;

namespace {

// A 10 x 10 mm square in the local z = 0 plane: A(0,0) B(10,0) C(0,10) D(10,10), triangles ABC
// and BDC, with UVs that are no affine function of x, y (so a wrong triangle or weight shows).
HeadModel squareHead() {
  HeadModel h;
  h.mesh.vertices = {Vec3f(0, 0, 0), Vec3f(10, 0, 0), Vec3f(0, 10, 0), Vec3f(10, 10, 0)};
  h.mesh.faces = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(1, 3, 2)};
  h.mesh.texcoords = {Vec2f(0.1f, 0.2f), Vec2f(0.9f, 0.3f), Vec2f(0.2f, 0.8f), Vec2f(0.7f, 0.9f)};
  h.transform.scale = 2.f;
  h.transform.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(0.5f, Vec3f(0, 1, 0)));
  h.transform.translation = Vec3f(5, 170, -3);
  return h;
}

}  // namespace

TEST(GroomRootUV, BarycentricUvUnderEachRoot) {
  const HeadModel head = squareHead();
  const auto world = [&](float x, float y, float z) { return head.transform.apply(Vec3f(x, y, z)); };
  const Vec3f normal = head.transform.applyToDirection(Vec3f(0, 0, 1));
  Hairstyle hs;
  // Root 1: 5 mm (world) above local (2, 3): in ABC with weights (0.5, 0.2, 0.3):
  //   uv = 0.5 (0.1, 0.2) + 0.2 (0.9, 0.3) + 0.3 (0.2, 0.8) = (0.29, 0.40).
  hs.addStrand(std::vector<Vec3f>{world(2, 3, 0) + 5.f * normal, world(2, 3, 0) + 20.f * normal});
  // Root 2: 4 mm below local (7, 8): in BDC with weights (0.2, 0.5, 0.3):
  //   uv = 0.2 (0.9, 0.3) + 0.5 (0.7, 0.9) + 0.3 (0.2, 0.8) = (0.59, 0.75).
  hs.addStrand(std::vector<Vec3f>{world(7, 8, 0) - 4.f * normal, world(7, 8, 0)});
  // Root 3: beyond the corner D: the closest point is D itself, uv (0.7, 0.9).
  hs.addStrand(std::vector<Vec3f>{world(14, 13, 0) + 1.f * normal});
  const std::vector<Vec2f> uv = groomRootUVs(hs, head);
  ASSERT_EQ(uv.size(), 3u);
  EXPECT_NEAR(uv[0].x(), 0.29f, 1e-5f);
  EXPECT_NEAR(uv[0].y(), 0.40f, 1e-5f);
  EXPECT_NEAR(uv[1].x(), 0.59f, 1e-5f);
  EXPECT_NEAR(uv[1].y(), 0.75f, 1e-5f);
  EXPECT_NEAR(uv[2].x(), 0.7f, 1e-5f);
  EXPECT_NEAR(uv[2].y(), 0.9f, 1e-5f);
  EXPECT_EQ(groomRootUVs(hs, head), uv);  // deterministic
}

TEST(GroomRootUV, NoTexcoordsNoUVs) {
  HeadModel head = squareHead();
  head.mesh.texcoords.clear();
  Hairstyle hs;
  hs.addStrand(std::vector<Vec3f>{Vec3f(1, 1, 1), Vec3f(1, 2, 1)});
  EXPECT_TRUE(groomRootUVs(hs, head).empty());
}

TEST(GroomRootUV, BarycentricCoordinates) {
  const Vec3f a(0, 0, 0), b(4, 0, 0), c(0, 2, 0);
  const Eigen::Vector3f w = barycentricCoordinates(Vec3f(1, 0.5f, 3), a, b, c);  // off the plane: projected
  EXPECT_NEAR(w[0], 0.5f, 1e-6f);
  EXPECT_NEAR(w[1], 0.25f, 1e-6f);
  EXPECT_NEAR(w[2], 0.25f, 1e-6f);
  // A degenerate triangle gives its nearest vertex.
  EXPECT_EQ(barycentricCoordinates(Vec3f(3.9f, 0, 0), a, b, b), Eigen::Vector3f(0, 1, 0));
}
