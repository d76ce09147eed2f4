#include "algorithms/common/DistanceTransform.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hairdig {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// 1-D squared distance transform of f (n samples) into d; v, z are scratch (n and n + 1).
void edt1d(const float* f, float* d, int n, int* v, float* z) {
  int k = 0;
  int first = -1;
  for (int q = 0; q < n; ++q)
    if (f[q] < kInf) {
      first = q;
      break;
    }
  if (first < 0) {
    for (int q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  v[0] = first;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = first + 1; q < n; ++q) {
    if (!(f[q] < kInf)) continue;
    const float fq = f[q] + float(q) * float(q);
    float s = (fq - (f[v[k]] + float(v[k]) * float(v[k]))) / (2.f * float(q - v[k]));
    while (s <= z[k]) {
      --k;
      s = (fq - (f[v[k]] + float(v[k]) * float(v[k]))) / (2.f * float(q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < float(q)) ++k;
    const float dq = float(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

// One pass along an axis: lines of `n` samples with stride `stride`; `lines` line starts.
template <typename StartFn>
void passAxis(std::vector<float>& g, int n, std::size_t stride, std::size_t lines, StartFn start) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lines, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<float> f(n), d(n), z(n + 1);
    std::vector<int> v(n);
    for (std::size_t l = r.begin(); l != r.end(); ++l) {
      const std::size_t s = start(l);
      for (int i = 0; i < n; ++i) f[i] = g[s + i * stride];
      edt1d(f.data(), d.data(), n, v.data(), z.data());
      for (int i = 0; i < n; ++i) g[s + i * stride] = d[i];
    }
  });
}

}  // namespace

std::vector<float> euclideanDistanceTransform(const std::vector<std::uint8_t>& mask, int nx, int ny, int nz) {
  if (nx <= 0 || ny <= 0 || nz <= 0 || mask.size() != std::size_t(nx) * ny * nz)
    throw std::invalid_argument("euclideanDistanceTransform: mask size does not match the dimensions");
  std::vector<float> g(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) g[i] = mask[i] ? 0.f : kInf;
  const std::size_t sx = 1, sy = std::size_t(nx), sz = std::size_t(nx) * ny;
  passAxis(g, nx, sx, std::size_t(ny) * nz, [&](std::size_t l) { return l * sy; });
  passAxis(g, ny, sy, std::size_t(nx) * nz, [&](std::size_t l) { return (l / nx) * sz + (l % nx); });
  passAxis(g, nz, sz, std::size_t(nx) * ny, [&](std::size_t l) { return l; });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, g.size(), 1 << 16), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) g[i] = std::sqrt(g[i]);
  });
  return g;
}

}  // namespace hairdig
