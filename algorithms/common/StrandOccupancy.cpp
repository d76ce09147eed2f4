#include "algorithms/common/StrandOccupancy.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hairdig {

void markStrandOccupancy(const Hairstyle& hair, ScalarGrid& g, int dilation) {
  std::vector<std::uint8_t> mark(g.size(), 0);
  const float voxel = g.voxelSize();
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const float len = (pts[k + 1] - pts[k]).norm();
      const int steps = std::max(1, int(std::ceil(len / (0.5f * voxel))));
      for (int t = 0; t <= steps; ++t) {
        int x, y, z;
        if (g.cellOf(pts[k] + (pts[k + 1] - pts[k]) * (float(t) / steps), x, y, z)) mark[g.index(x, y, z)] = 1;
      }
    }
  }
  std::fill(g.data().begin(), g.data().end(), 0.f);
  for (int z = 0; z < g.nz(); ++z)
    for (int y = 0; y < g.ny(); ++y)
      for (int x = 0; x < g.nx(); ++x) {
        if (!mark[g.index(x, y, z)]) continue;
        for (int dz = -dilation; dz <= dilation; ++dz)
          for (int dy = -dilation; dy <= dilation; ++dy)
            for (int dx = -dilation; dx <= dilation; ++dx)
              if (g.inside(x + dx, y + dy, z + dz)) g.at(x + dx, y + dy, z + dz) = 1.f;
      }
}

}  // namespace hairdig
