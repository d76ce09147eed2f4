#include "model/Hairstyle.h"

#include <gtest/gtest.h>

using namespace hairdig;

TEST(Hairstyle, AddStrandKeepsFlatOffsets) {
  Hairstyle h;
  std::vector<Vec3f> a = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<Vec3f> b = {{0, 1, 0}, {0, 2, 0}};
  h.addStrand(a);
  h.addStrand(b);
  ASSERT_EQ(h.strandCount(), 2u);
  EXPECT_EQ(h.pointCount(), 5u);
  EXPECT_EQ(h.strandSize(1), 2u);
  EXPECT_EQ(h.root(1), Vec3f(0, 1, 0));
  EXPECT_EQ(h.tip(0), Vec3f(2, 0, 0));
  EXPECT_FLOAT_EQ(h.strandLength(0), 2.f);
  EXPECT_NO_THROW(h.checkInvariants());
}

TEST(Hairstyle, ResampleIsUniformInArcLength) {
  Hairstyle h;
  std::vector<Vec3f> a = {{0, 0, 0}, {1, 0, 0}, {10, 0, 0}};
  h.addStrand(a);
  h.resample(11);
  ASSERT_EQ(h.strandSize(0), 11u);
  for (std::size_t k = 0; k < 11; ++k) EXPECT_NEAR(h.strand(0)[k].x(), float(k), 1e-5f);
}

TEST(Hairstyle, AttributeMismatchIsRejected) {
  Hairstyle h;
  std::vector<Vec3f> a = {{0, 0, 0}, {1, 0, 0}};
  std::vector<float> th = {0.1f};
  EXPECT_THROW(h.addStrand(a, th), std::invalid_argument);
}
