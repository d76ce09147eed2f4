#include "algorithms/scene/HairShading.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {

// One separable pass along `axis`: out = sum of w[d] * in[i + d] for d in [-r, r].
void convolveAxis(const ScalarGrid& in, ScalarGrid& out, int axis, int r, const float* w) {
  const int dims[3] = {in.nx(), in.ny(), in.nz()};
  const std::ptrdiff_t stride[3] = {1, in.nx(), static_cast<std::ptrdiff_t>(in.nx()) * in.ny()};
  const float* src = in.data().data();
  float* dst = out.data().data();
  tbb::parallel_for(0, in.nz(), [&](int z) {
    for (int y = 0; y < in.ny(); ++y)
      for (int x = 0; x < in.nx(); ++x) {
        const int c[3] = {x, y, z};
        const std::size_t i = in.index(x, y, z);
        float v = 0;
        for (int d = -r; d <= r; ++d) {
          const int q = c[axis] + d;
          if (q < 0 || q >= dims[axis]) continue;
          v += w[d + r] * src[static_cast<std::ptrdiff_t>(i) + d * stride[axis]];
        }
        dst[i] = v;
      }
  });
}

}  // namespace

ScalarGrid hairDensityGrid(const Hairstyle& hair, float voxelMm, int maxCells) {
  Eigen::Vector3f lo, hi;
  if (!hair.bounds(lo, hi) || hair.pointCount() < 2) return {};
  const float margin = 3 * voxelMm;
  lo -= Eigen::Vector3f::Constant(margin);
  hi += Eigen::Vector3f::Constant(margin);
  const float voxel = std::max(voxelMm, (hi - lo).maxCoeff() / static_cast<float>(maxCells - 1));
  const Eigen::Vector3i n = ((hi - lo) / voxel).array().ceil().cast<int>() + 1;
  ScalarGrid g(n.x(), n.y(), n.z(), lo, voxel, 0.f);
  const float invVol = 1.f / (voxel * voxel * voxel);
  // Sequential splat (trilinear weights) keeps the sums independent of the thread count.
  for (std::size_t i = 0; i < hair.strandCount(); ++i) {
    const auto s = hair.strand(i);
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      const float len = (s[k + 1] - s[k]).norm();
      const int sub = std::max(1, static_cast<int>(std::ceil(len / voxel)));
      for (int j = 0; j < sub; ++j) {
        const Eigen::Vector3f c = g.toGrid(s[k] + (s[k + 1] - s[k]) * ((j + 0.5f) / sub));
        const int x = static_cast<int>(std::floor(c.x())), y = static_cast<int>(std::floor(c.y())),
                  z = static_cast<int>(std::floor(c.z()));
        const float fx = c.x() - x, fy = c.y() - y, fz = c.z() - z;
        const float w = len / sub * invVol;
        for (int corner = 0; corner < 8; ++corner) {
          const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
          if (!g.inside(x + dx, y + dy, z + dz)) continue;
          g.at(x + dx, y + dy, z + dz) += w * (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
        }
      }
    }
  }
  ScalarGrid tmp = g;
  const float k121[3] = {0.25f, 0.5f, 0.25f};
  convolveAxis(g, tmp, 0, 1, k121);
  convolveAxis(tmp, g, 1, 1, k121);
  convolveAxis(g, tmp, 2, 1, k121);
  return tmp;
}

ScalarGrid boxBlurred(const ScalarGrid& grid, int radius, int passes) {
  if (grid.size() == 0 || radius < 1 || passes < 1) return grid;
  std::vector<float> w(2 * radius + 1, 1.f / (2 * radius + 1));
  ScalarGrid a = grid, b = grid;
  for (int p = 0; p < passes; ++p) {
    convolveAxis(a, b, 0, radius, w.data());
    convolveAxis(b, a, 1, radius, w.data());
    convolveAxis(a, b, 2, radius, w.data());
    std::swap(a, b);
  }
  return a;
}

float referenceDensity(const ScalarGrid& density) {
  const auto& v = density.data();
  if (v.empty()) return 1.f;
  const float maxV = *std::max_element(v.begin(), v.end());
  std::vector<float> occupied;
  for (float x : v)
    if (x > 0.02f * maxV) occupied.push_back(x);
  if (occupied.empty()) return 1.f;
  const std::size_t k = occupied.size() * 3 / 4;
  std::nth_element(occupied.begin(), occupied.begin() + k, occupied.end());
  return std::max(occupied[k], 1e-9f);
}

float opticalPath(const ScalarGrid& density, const Eigen::Vector3f& p, const Eigen::Vector3f& dir, float startMm,
                  float maxMm) {
  if (density.size() == 0) return 0.f;
  const float voxel = density.voxelSize();
  const Eigen::Vector3f lo = density.origin();
  const Eigen::Vector3f hi = lo + voxel * Eigen::Vector3f(density.nx() - 1, density.ny() - 1, density.nz() - 1);
  float tEnter = startMm, tExit = maxMm;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-9f) {
      if (p[a] < lo[a] || p[a] > hi[a]) return 0.f;
      continue;
    }
    float t0 = (lo[a] - p[a]) / dir[a], t1 = (hi[a] - p[a]) / dir[a];
    if (t0 > t1) std::swap(t0, t1);
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  // Nearest-cell lookups along the ray (the density is already smooth at the voxel scale).
  float sum = 0;
  const Eigen::Vector3f g0 = density.toGrid(p + tEnter * dir);
  const int nx = density.nx(), ny = density.ny(), nz = density.nz();
  const float* v = density.data().data();
  const int steps = tExit > tEnter ? static_cast<int>(std::ceil((tExit - tEnter) / voxel)) : 0;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector3f g = g0 + static_cast<float>(i) * dir;
    const int x = static_cast<int>(g.x() + 0.5f), y = static_cast<int>(g.y() + 0.5f), z = static_cast<int>(g.z() + 0.5f);
    if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) continue;
    sum += v[(static_cast<std::size_t>(z) * ny + y) * nx + x];
  }
  return sum * voxel;
}

ScalarGrid lightTransmittance(const ScalarGrid& density, const Eigen::Vector3f& dir, float sigma, float maxMm,
                              int coarsen, std::span<const std::span<const Eigen::Vector3f>> needed) {
  if (density.size() == 0) return {};
  coarsen = std::max(1, coarsen);
  const float voxel = density.voxelSize() * coarsen;
  const int nx = (density.nx() - 1) / coarsen + 1, ny = (density.ny() - 1) / coarsen + 1,
            nz = (density.nz() - 1) / coarsen + 1;
  ScalarGrid t(nx, ny, nz, density.origin(), voxel, 1.f);
  std::vector<char> want;
  if (!needed.empty()) {
    // The 2x2x2 cells a trilinear lookup at each point reads.
    want.assign(t.size(), 0);
    for (const auto& pts : needed)
      for (const auto& p : pts) {
        const Eigen::Vector3f g = t.toGrid(p);
        const int x = static_cast<int>(std::floor(g.x())), y = static_cast<int>(std::floor(g.y())),
                  z = static_cast<int>(std::floor(g.z()));
        for (int c = 0; c < 8; ++c) {
          const int xx = std::clamp(x + (c & 1), 0, nx - 1), yy = std::clamp(y + ((c >> 1) & 1), 0, ny - 1),
                    zz = std::clamp(z + ((c >> 2) & 1), 0, nz - 1);
          want[t.index(xx, yy, zz)] = 1;
        }
      }
  }
  tbb::parallel_for(0, nz, [&](int z) {
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        if (want.empty() || want[t.index(x, y, z)])
          t.at(x, y, z) = std::exp(-sigma * opticalPath(density, t.cellCenter(x, y, z), dir, 0.5f * voxel, maxMm));
  });
  return t;
}

StrandLighting hairKajiyaKay(const Eigen::Vector3f& T, const Eigen::Vector3f& N, const Eigen::Vector3f& V,
                             const Eigen::Vector3f& L, float shift1, float e1, float shift2, float e2) {
  StrandLighting r;
  const float tl = T.dot(L);
  const float sinTL = std::sqrt(std::max(0.f, 1.f - tl * tl));
  const float nl = N.dot(L);
  const float facing = std::clamp(0.5f + 0.5f * nl, 0.f, 1.f);
  r.diffuse = sinTL * (0.12f + 0.88f * facing * facing);
  const Eigen::Vector3f H = (L + V).normalized();
  const float mask = std::clamp((nl + 0.15f) / 0.45f, 0.f, 1.f);
  const Eigen::Vector3f t1 = (T + shift1 * N).normalized(), t2 = (T + shift2 * N).normalized();
  const float th1 = t1.dot(H), th2 = t2.dot(H);
  r.primary = mask * std::pow(std::sqrt(std::max(0.f, 1.f - th1 * th1)), e1);
  r.secondary = mask * std::pow(std::sqrt(std::max(0.f, 1.f - th2 * th2)), e2);
  return r;
}

float srgbToLinear(float c) {
  c = std::clamp(c, 0.f, 1.f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float c) {
  c = std::clamp(c, 0.f, 1.f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.f / 2.4f) - 0.055f;
}

Eigen::Vector3f srgbToLinear(const Eigen::Vector3f& c) {
  return {srgbToLinear(c.x()), srgbToLinear(c.y()), srgbToLinear(c.z())};
}

}  // namespace hairdig
