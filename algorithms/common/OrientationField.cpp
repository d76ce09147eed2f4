#include "algorithms/common/OrientationField.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hairdig {

namespace {

// Adds `v` to an accumulator; undirected fields flip v to agree with what is there already.
inline void accumulate(Vec3f& acc, const Vec3f& v, float w, bool directed) {
  if (!directed && acc.dot(v) < 0.f)
    acc -= w * v;
  else
    acc += w * v;
}

void splatSample(VectorGrid& dir, ScalarGrid& density, const Vec3f& p, const Vec3f& d, float w, bool directed) {
  const Vec3f g = dir.toGrid(p);
  const int x0 = int(std::floor(g.x())), y0 = int(std::floor(g.y())), z0 = int(std::floor(g.z()));
  const float fx = g.x() - x0, fy = g.y() - y0, fz = g.z() - z0;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const int x = x0 + dx, y = y0 + dy, z = z0 + dz;
    if (!dir.inside(x, y, z)) continue;
    const float wc = w * (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
    if (wc <= 0.f) continue;
    accumulate(dir.at(x, y, z), d, wc, directed);
    density.at(x, y, z) += wc;
  }
}

// One level of the diffusion pyramid: values plus which cells are held fixed.
struct Level {
  VectorGrid value;
  std::vector<std::uint8_t> fixed;
};

Level coarsen(const Level& fine, bool directed) {
  const VectorGrid& f = fine.value;
  const int nx = (f.nx() + 1) / 2, ny = (f.ny() + 1) / 2, nz = (f.nz() + 1) / 2;
  Level c{VectorGrid(nx, ny, nz, f.origin(), f.voxelSize() * 2.f, Vec3f::Zero()),
          std::vector<std::uint8_t>(std::size_t(nx) * ny * nz, 0)};
  for (int z = 0; z < f.nz(); ++z)
    for (int y = 0; y < f.ny(); ++y)
      for (int x = 0; x < f.nx(); ++x) {
        const std::size_t fi = f.index(x, y, z);
        if (!fine.fixed[fi]) continue;
        const std::size_t ci = c.value.index(x / 2, y / 2, z / 2);
        accumulate(c.value.data()[ci], f.data()[fi], 1.f, directed);
        c.fixed[ci] = 1;
      }
  for (auto& v : c.value.data()) {
    const float n = v.norm();
    if (n > 1e-12f) v /= n;
  }
  return c;
}

// Jacobi sweeps of the vector Laplace equation on the free cells (double-buffered, so the result
// does not depend on how tbb splits the slices).
void relax(Level& level, int sweeps, bool directed) {
  VectorGrid& g = level.value;
  const int nx = g.nx(), ny = g.ny(), nz = g.nz();
  std::vector<Vec3f> next = g.data();
  for (int s = 0; s < sweeps; ++s) {
    const std::vector<Vec3f>& cur = g.data();
    tbb::parallel_for(tbb::blocked_range<int>(0, nz), [&](const tbb::blocked_range<int>& r) {
      for (int z = r.begin(); z < r.end(); ++z)
        for (int y = 0; y < ny; ++y)
          for (int x = 0; x < nx; ++x) {
            const std::size_t i = g.index(x, y, z);
            if (level.fixed[i]) continue;
            Vec3f ref = cur[i];
            Vec3f sum = Vec3f::Zero();
            auto add = [&](int xx, int yy, int zz) {
              if (!g.inside(xx, yy, zz)) return;
              const Vec3f& v = cur[g.index(xx, yy, zz)];
              if (!directed) {
                if (ref.squaredNorm() < 1e-20f) ref = v;
                if (ref.dot(v) < 0.f) {
                  sum -= v;
                  return;
                }
              }
              sum += v;
            };
            add(x - 1, y, z);
            add(x + 1, y, z);
            add(x, y - 1, z);
            add(x, y + 1, z);
            add(x, y, z - 1);
            add(x, y, z + 1);
            const float n = sum.norm();
            next[i] = n > 1e-12f ? Vec3f(sum / n) : Vec3f::Zero();
          }
    });
    g.data().swap(next);  // fixed cells are equal in both buffers; free cells are rewritten each sweep
  }
}

void diffuse(VectorGrid& field, const ScalarGrid& density, const OrientationFieldOptions& o, Progress& progress) {
  std::vector<Level> levels;
  levels.push_back({field, std::vector<std::uint8_t>(field.size(), 0)});
  bool anyFixed = false;
  for (std::size_t i = 0; i < field.size(); ++i) {
    levels[0].fixed[i] = density.data()[i] > 0.f && field.data()[i].squaredNorm() > 0.f;
    anyFixed |= levels[0].fixed[i] != 0;
  }
  if (!anyFixed) return;
  while (std::max({levels.back().value.nx(), levels.back().value.ny(), levels.back().value.nz()}) > 8)
    levels.push_back(coarsen(levels.back(), o.directed));
  for (int l = int(levels.size()) - 1; l >= 0; --l) {
    progress.checkCancelled();
    Level& level = levels[std::size_t(l)];
    if (l + 1 < int(levels.size())) {
      const VectorGrid& coarse = levels[std::size_t(l) + 1].value;
      VectorGrid& g = level.value;
      for (int z = 0; z < g.nz(); ++z)
        for (int y = 0; y < g.ny(); ++y)
          for (int x = 0; x < g.nx(); ++x) {
            const std::size_t i = g.index(x, y, z);
            if (!level.fixed[i]) g.data()[i] = coarse.at(x / 2, y / 2, z / 2);
          }
    }
    relax(level, l + 1 == int(levels.size()) ? 4 * o.sweepsPerLevel : o.sweepsPerLevel, o.directed);
    progress.report(1.0 - double(l) / double(levels.size()), "diffusing the orientation field");
  }
  field = std::move(levels[0].value);
}

}  // namespace

Vec3f OrientationField::sample(const Vec3f& p, const Vec3f& reference) const {
  const VectorGrid& g = direction;
  if (g.size() == 0) return Vec3f::Zero();
  const Vec3f c = g.toGrid(p);
  if (c.x() < -0.5f || c.y() < -0.5f || c.z() < -0.5f || c.x() > g.nx() - 0.5f || c.y() > g.ny() - 0.5f ||
      c.z() > g.nz() - 0.5f)
    return Vec3f::Zero();
  const Vec3f cl = c.cwiseMax(Vec3f::Zero()).cwiseMin(Vec3f(float(g.nx() - 1), float(g.ny() - 1), float(g.nz() - 1)));
  const int x0 = std::min(int(cl.x()), std::max(g.nx() - 2, 0)), y0 = std::min(int(cl.y()), std::max(g.ny() - 2, 0)),
            z0 = std::min(int(cl.z()), std::max(g.nz() - 2, 0));
  const float fx = cl.x() - x0, fy = cl.y() - y0, fz = cl.z() - z0;
  Vec3f ref = reference;
  Vec3f sum = Vec3f::Zero();
  for (int k = 0; k < 8; ++k) {
    const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
    const int x = std::min(x0 + dx, g.nx() - 1), y = std::min(y0 + dy, g.ny() - 1), z = std::min(z0 + dz, g.nz() - 1);
    const float w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
    if (w <= 0.f) continue;
    const Vec3f& v = g.at(x, y, z);
    if (!directed) {
      if (ref.squaredNorm() < 1e-20f) ref = v;
      if (ref.dot(v) < 0.f) {
        sum -= w * v;
        continue;
      }
    }
    sum += w * v;
  }
  const float n = sum.norm();
  return n > 1e-6f ? Vec3f(sum / n) : Vec3f::Zero();
}

float OrientationField::densityAt(const Vec3f& p) const {
  if (density.size() == 0) return 0.f;
  const Vec3f c = density.toGrid(p);
  if (c.x() < -0.5f || c.y() < -0.5f || c.z() < -0.5f || c.x() > density.nx() - 0.5f ||
      c.y() > density.ny() - 0.5f || c.z() > density.nz() - 0.5f)
    return 0.f;
  return density.sample(p);
}

OrientationField buildOrientationField(std::span<const Vec3f> positions, std::span<const Vec3f> directions,
                                       std::span<const float> weights, const Eigen::AlignedBox3f& box,
                                       const OrientationFieldOptions& o, Progress& progress) {
  if (positions.size() != directions.size() || (!weights.empty() && weights.size() != positions.size()))
    throw std::invalid_argument("buildOrientationField: positions, directions and weights differ in size");
  if (!(o.voxelMm > 0.f)) throw std::invalid_argument("buildOrientationField: voxel size must be positive");
  Eigen::AlignedBox3f b = box;
  if (b.isEmpty()) {
    for (const Vec3f& p : positions)
      if (p.allFinite()) b.extend(p);
    if (b.isEmpty()) return {};
    b.min().array() -= o.paddingMm;
    b.max().array() += o.paddingMm;
  }
  const Vec3f ext = b.sizes();
  const int nx = std::max(1, int(std::ceil(ext.x() / o.voxelMm)) + 1);
  const int ny = std::max(1, int(std::ceil(ext.y() / o.voxelMm)) + 1);
  const int nz = std::max(1, int(std::ceil(ext.z() / o.voxelMm)) + 1);
  if (double(nx) * ny * nz > 4e8) throw std::invalid_argument("buildOrientationField: grid too large");
  OrientationField f;
  f.directed = o.directed;
  f.direction = VectorGrid(nx, ny, nz, b.min(), o.voxelMm, Vec3f::Zero());
  f.density = ScalarGrid(nx, ny, nz, b.min(), o.voxelMm, 0.f);
  progress.report(0.0, "splatting orientations");
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3f& d = directions[i];
    const float w = weights.empty() ? 1.f : weights[i];
    const float n = d.norm();
    if (!positions[i].allFinite() || !(n > 1e-9f) || !std::isfinite(n) || !(w > 0.f) || !std::isfinite(w)) continue;
    splatSample(f.direction, f.density, positions[i], d / n, w, o.directed);
  }
  for (auto& v : f.direction.data()) {
    const float n = v.norm();
    v = n > 1e-9f ? Vec3f(v / n) : Vec3f::Zero();
  }
  progress.checkCancelled();
  if (o.diffuse) diffuse(f.direction, f.density, o, progress);
  progress.report(1.0, "orientation field ready");
  return f;
}

OrientationField buildOrientationFieldFromStrands(const Hairstyle& hair, const Eigen::AlignedBox3f& box,
                                                  const OrientationFieldOptions& options, Progress& progress) {
  std::vector<Vec3f> pos, dir;
  std::vector<float> w;
  pos.reserve(hair.pointCount());
  dir.reserve(hair.pointCount());
  w.reserve(hair.pointCount());
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec3f d = pts[i + 1] - pts[i];
      const float len = d.norm();
      if (!(len > 1e-6f)) continue;
      pos.push_back(0.5f * (pts[i] + pts[i + 1]));
      dir.push_back(d / len);
      w.push_back(len);
    }
  }
  return buildOrientationField(pos, dir, w, box, options, progress);
}

}  // namespace hairdig
