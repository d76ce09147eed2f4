#include "algorithms/scene/HeadNarrowBandGrid.h"

#include "algorithms/common/Random.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace hairdig {

namespace {

using V3 = Eigen::Vector3f;

V3 safeNormalized(const V3& v, const V3& fallback) {
  const float n = v.norm();
  return n > 1e-8f ? V3(v / n) : fallback;
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5); returns
// barycentric weights of a, b, c.
V3 closestOnTriangle(const V3& p, const V3& a, const V3& b, const V3& c, V3& bary) {
  const V3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) { bary = V3(1, 0, 0); return a; }
  const V3 bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) { bary = V3(0, 1, 0); return b; }
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const float v = d1 / (d1 - d3);
    bary = V3(1 - v, v, 0);
    return a + v * ab;
  }
  const V3 cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) { bary = V3(0, 0, 1); return c; }
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const float w = d2 / (d2 - d6);
    bary = V3(1 - w, 0, w);
    return a + w * ac;
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    bary = V3(0, 1 - w, w);
    return b + w * (c - b);
  }
  const float denom = 1.f / (va + vb + vc);
  const float v = vb * denom, w = vc * denom;
  bary = V3(1 - v - w, v, w);
  return a + ab * v + ac * w;
}

// Per cell within the band: the distance to its nearest triangle (ties to the lower face index)
// and the signed value; +inf where no triangle is within the band.
struct BandCells {
  std::vector<float> dist;
  std::vector<int> face;
  std::vector<float> value;
  explicit BandCells(std::size_t total)
      : dist(total, std::numeric_limits<float>::infinity()), face(total, std::numeric_limits<int>::max()),
        value(total, 0.f) {}
  void offer(std::size_t id, float d, int f, float v) {
    if (d < dist[id] || (d == dist[id] && f < face[id])) {
      dist[id] = d;
      face[id] = f;
      value[id] = v;
    }
  }
};

BandCells scanTriangles(const TriangleMesh& mesh, const ScalarGrid& g, float band) {
  TriangleMesh withNormals = mesh;
  if (withNormals.normals.size() != withNormals.vertices.size()) withNormals.computeVertexNormals();
  const std::size_t total = g.size();
  const float h = g.voxelSize();
  const V3 lo = g.origin();
  tbb::enumerable_thread_specific<BandCells> locals([&] { return BandCells(total); });
  const int nf = int(mesh.faces.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 256), [&](const tbb::blocked_range<int>& r) {
    BandCells& b = locals.local();
    for (int f = r.begin(); f != r.end(); ++f) {
      const auto& F = mesh.faces[f];
      const V3& a = mesh.vertices[F[0]];
      const V3& bb = mesh.vertices[F[1]];
      const V3& c = mesh.vertices[F[2]];
      const V3 tlo = a.cwiseMin(bb).cwiseMin(c) - V3::Constant(band);
      const V3 thi = a.cwiseMax(bb).cwiseMax(c) + V3::Constant(band);
      const int i0 = std::max(0, int(std::ceil((tlo.x() - lo.x()) / h)));
      const int j0 = std::max(0, int(std::ceil((tlo.y() - lo.y()) / h)));
      const int k0 = std::max(0, int(std::ceil((tlo.z() - lo.z()) / h)));
      const int i1 = std::min(g.nx() - 1, int(std::floor((thi.x() - lo.x()) / h)));
      const int j1 = std::min(g.ny() - 1, int(std::floor((thi.y() - lo.y()) / h)));
      const int k1 = std::min(g.nz() - 1, int(std::floor((thi.z() - lo.z()) / h)));
      for (int k = k0; k <= k1; ++k)
        for (int j = j0; j <= j1; ++j)
          for (int i = i0; i <= i1; ++i) {
            const V3 p = lo + h * V3(float(i), float(j), float(k));
            V3 bary;
            const V3 q = closestOnTriangle(p, a, bb, c, bary);
            const float dist = (p - q).norm();
            if (dist > band) continue;
            const V3 n = bary.x() * withNormals.normals[F[0]] + bary.y() * withNormals.normals[F[1]] +
                         bary.z() * withNormals.normals[F[2]];
            b.offer(g.index(i, j, k), dist, f, (p - q).dot(n) < 0.f ? -dist : dist);
          }
    }
  });
  BandCells merged(total);
  for (const BandCells& b : locals)
    for (std::size_t id = 0; id < total; ++id) merged.offer(id, b.dist[id], b.face[id], b.value[id]);
  return merged;
}

// The cells outside the band reachable from the grid's border without crossing the band.
std::vector<std::uint8_t> outsideOfBand(const ScalarGrid& g, const std::vector<float>& bandDist) {
  const int nx = g.nx(), ny = g.ny(), nz = g.nz();
  std::vector<std::uint8_t> outside(g.size(), 0);
  std::deque<std::size_t> queue;
  auto push = [&](int i, int j, int k) {
    const std::size_t id = g.index(i, j, k);
    if (outside[id] || std::isfinite(bandDist[id])) return;
    outside[id] = 1;
    queue.push_back(id);
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1) push(i, j, k);
  while (!queue.empty()) {
    const std::size_t id = queue.front();
    queue.pop_front();
    const int i = int(id % nx), j = int((id / nx) % ny), k = int(id / (std::size_t(nx) * ny));
    if (i > 0) push(i - 1, j, k);
    if (i + 1 < nx) push(i + 1, j, k);
    if (j > 0) push(i, j - 1, k);
    if (j + 1 < ny) push(i, j + 1, k);
    if (k > 0) push(i, j, k - 1);
    if (k + 1 < nz) push(i, j, k + 1);
  }
  return outside;
}

std::uint64_t gridKey(const TriangleMesh& mesh, float h, float band) {
  std::uint64_t key = splitmix64(mesh.vertices.size() * 31u + mesh.faces.size());
  auto mix = [&](std::uint32_t bits) { key = splitmix64(key ^ bits); };
  for (const auto& v : mesh.vertices)
    for (int c = 0; c < 3; ++c) {
      std::uint32_t b;
      std::memcpy(&b, &v[c], 4);
      mix(b);
    }
  for (const auto& f : mesh.faces)
    for (int c = 0; c < 3; ++c) mix(std::uint32_t(f[c]));
  std::uint32_t hb, bb;
  std::memcpy(&hb, &h, 4);
  std::memcpy(&bb, &band, 4);
  mix(hb);
  mix(bb);
  return key;
}

}  // namespace

float HeadNarrowBandGrid::sample(const V3& p, V3* grad) const {
  const ScalarGrid& g = distance;
  const int nx = g.nx(), ny = g.ny(), nz = g.nz();
  const V3 q = g.toGrid(p);
  const float fx = std::clamp(q.x(), 0.f, float(nx - 1) - 1e-3f);
  const float fy = std::clamp(q.y(), 0.f, float(ny - 1) - 1e-3f);
  const float fz = std::clamp(q.z(), 0.f, float(nz - 1) - 1e-3f);
  const int i = int(fx), j = int(fy), k = int(fz);
  const float tx = fx - i, ty = fy - j, tz = fz - k;
  float c[8];
  for (int m = 0; m < 8; ++m) c[m] = g.at(i + (m & 1), j + ((m >> 1) & 1), k + ((m >> 2) & 1));
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float x00 = lerp(c[0], c[1], tx), x10 = lerp(c[2], c[3], tx);
  const float x01 = lerp(c[4], c[5], tx), x11 = lerp(c[6], c[7], tx);
  const float y0 = lerp(x00, x10, ty), y1 = lerp(x01, x11, ty);
  const float v = lerp(y0, y1, tz);
  // Outside the grid box: add the distance to the box.
  const V3 outside = (q - V3(fx, fy, fz)) * g.voxelSize();
  if (grad) {
    const float gx = lerp(lerp(c[1] - c[0], c[3] - c[2], ty), lerp(c[5] - c[4], c[7] - c[6], ty), tz);
    const float gy = lerp(lerp(c[2] - c[0], c[3] - c[1], tx), lerp(c[6] - c[4], c[7] - c[5], tx), tz);
    const float gz = lerp(lerp(c[4] - c[0], c[5] - c[1], tx), lerp(c[6] - c[2], c[7] - c[3], tx), ty);
    *grad = safeNormalized(V3(gx, gy, gz), outside.norm() > 0 ? V3(outside.normalized()) : V3::UnitY());
  }
  return v + outside.norm();
}

HeadNarrowBandGrid headNarrowBandGrid(const TriangleMesh& mesh, float h, float band) {
  if (mesh.vertices.empty() || mesh.faces.empty()) throw std::invalid_argument("headNarrowBandGrid: empty mesh");
  if (!(h > 0.f) || !(band > 0.f)) throw std::invalid_argument("headNarrowBandGrid: voxel and band must be > 0");
  V3 lo = V3::Constant(1e30f), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const float pad = band + 2.f * h;
  const V3 ext = hi - lo + V3::Constant(2.f * pad);
  HeadNarrowBandGrid g;
  g.band = band;
  g.distance = ScalarGrid(int(std::ceil(ext.x() / h)) + 1, int(std::ceil(ext.y() / h)) + 1,
                          int(std::ceil(ext.z() / h)) + 1, lo - V3::Constant(pad), h, 0.f);
  const BandCells cells = scanTriangles(mesh, g.distance, band);
  const std::vector<std::uint8_t> outside = outsideOfBand(g.distance, cells.dist);
  std::vector<float>& d = g.distance.data();
  for (std::size_t id = 0; id < d.size(); ++id)
    d[id] = std::isfinite(cells.dist[id]) ? cells.value[id] : (outside[id] ? band : -band);
  return g;
}

std::shared_ptr<const HeadNarrowBandGrid> cachedHeadNarrowBandGrid(const TriangleMesh& mesh, float h, float band) {
  const std::uint64_t key = gridKey(mesh, h, band);
  // The last few grids (a database build alternates between styles of a few volumes, each with
  // its own band), most recent first.
  constexpr std::size_t kKeep = 4;
  static std::mutex mutex;
  static std::deque<std::pair<std::uint64_t, std::shared_ptr<const HeadNarrowBandGrid>>> cached;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (auto it = cached.begin(); it != cached.end(); ++it)
      if (it->first == key) {
        auto hit = *it;
        cached.erase(it);
        cached.push_front(hit);
        return hit.second;
      }
  }
  auto grid = std::make_shared<const HeadNarrowBandGrid>(headNarrowBandGrid(mesh, h, band));
  std::lock_guard<std::mutex> lock(mutex);
  cached.emplace_front(key, grid);
  if (cached.size() > kKeep) cached.pop_back();
  return grid;
}

}  // namespace hairdig
