// markStrandOccupancy: only cells a strand passes through are marked, without gaps along it, then
// the dilation cube.
#include "algorithms/common/StrandOccupancy.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace hairdig {

TEST(StrandOccupancy, MarksTheCellsASegmentCrossesThenDilates) {
  // 10 x 10 x 10 cells of 2 mm, cell i centred on 2 i mm (spanning 2 i -+ 1 mm); a diagonal segment
  // in the z = 4 mm plane (cell z 2) from (1, 1) to (19, 11): it crosses cells whose centres lie on
  // both sides of it.
  Hairstyle h;
  const std::vector<Vec3f> pts = {Vec3f(1.f, 1.f, 4.f), Vec3f(19.f, 11.f, 4.f)};
  h.addStrand(pts);
  ScalarGrid g(10, 10, 10, Vec3f::Zero(), 2.f, 7.f);  // the old contents are overwritten
  markStrandOccupancy(h, g, 0);
  int marked = 0;
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x) {
        const float v = g.at(x, y, z);
        ASSERT_TRUE(v == 0.f || v == 1.f);
        if (v == 0.f) continue;
        ++marked;
        EXPECT_EQ(z, 2);
        // The cell's square [2x - 1, 2x + 1] x [2y - 1, 2y + 1] meets the line y = 1 + (x - 1) 10 / 18.
        const float x0 = std::max(1.f, 2.f * x - 1.f), x1 = std::min(19.f, 2.f * x + 1.f);
        ASSERT_LE(x0, x1) << "cell " << x << " beyond the segment's ends";
        const float ylo = 1.f + (x0 - 1.f) * 10.f / 18.f, yhi = 1.f + (x1 - 1.f) * 10.f / 18.f;
        EXPECT_LE(2.f * y - 1.f, yhi + 1e-4f) << x << " " << y;
        EXPECT_GE(2.f * y + 1.f, ylo - 1e-4f) << x << " " << y;
      }
  // Every column x from 1 to 9 is crossed; the line rises 10 mm over 18, so some hold two cells.
  EXPECT_GE(marked, 9);
  EXPECT_LE(marked, 15);
  for (int x = 1; x < 10; ++x) {
    bool any = false;
    for (int y = 0; y < 10; ++y) any = any || g.at(x, y, 2) == 1.f;
    EXPECT_TRUE(any) << "column " << x << " skipped";
  }
  // Dilation 1: the marked cells' 3 x 3 x 3 neighbourhoods, so the z layers 1 and 3 too, 4 and 0 not.
  ScalarGrid d(10, 10, 10, Vec3f::Zero(), 2.f, 0.f);
  markStrandOccupancy(h, d, 1);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) {
      EXPECT_EQ(d.at(x, y, 1), d.at(x, y, 2));
      EXPECT_EQ(d.at(x, y, 3), d.at(x, y, 2));
      EXPECT_EQ(d.at(x, y, 0), 0.f);
      EXPECT_EQ(d.at(x, y, 4), 0.f);
      bool near = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          near = near || (g.inside(x + dx, y + dy, 2) && g.at(x + dx, y + dy, 2) == 1.f);
      EXPECT_EQ(d.at(x, y, 2), near ? 1.f : 0.f) << x << " " << y;
    }
}

}  // namespace hairdig
