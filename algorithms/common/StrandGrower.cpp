#include "algorithms/common/StrandGrower.h"

#include "algorithms/common/MeshDistance.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace hairdig {

namespace {

// Trilinear value of a scalar grid, `outside` beyond its cells.
float sampleOr(const ScalarGrid& g, const Vec3f& p, float outside) {
  const Vec3f c = g.toGrid(p);
  if (c.x() < -0.5f || c.y() < -0.5f || c.z() < -0.5f || c.x() > g.nx() - 0.5f || c.y() > g.ny() - 0.5f ||
      c.z() > g.nz() - 0.5f)
    return outside;
  return g.sample(p);
}

Vec3f gradientOf(const ScalarGrid& g, const Vec3f& p) {
  const float h = g.voxelSize();
  const Vec3f grad((g.sample(p + Vec3f(h, 0, 0)) - g.sample(p - Vec3f(h, 0, 0))),
                   (g.sample(p + Vec3f(0, h, 0)) - g.sample(p - Vec3f(0, h, 0))),
                   (g.sample(p + Vec3f(0, 0, h)) - g.sample(p - Vec3f(0, 0, h))));
  const float n = grad.norm();
  return n > 1e-9f ? Vec3f(grad / n) : Vec3f::Zero();
}

class Growth {
 public:
  Growth(const GrowInputs& in, const StrandGrowerOptions& o)
      : in_(in), o_(o), cosMaxTurn_(std::cos(o.maxTurnDeg * float(M_PI) / 180.f)) {}

  // Field direction at p, aligned with `ref`; `sign` reverses a directed field (backward growth).
  Vec3f direction(const Vec3f& p, const Vec3f& ref, float sign) const {
    Vec3f d = in_.field->sample(p, ref) * sign;
    if (!in_.field->directed && d.dot(ref) < 0.f) d = -d;
    return d;
  }

  bool admissible(Vec3f& p) const {
    if (!p.allFinite()) return false;
    if (in_.occupancy && sampleOr(*in_.occupancy, p, 0.f) < o_.occupancyThreshold) return false;
    if (o_.minFieldDensity > 0.f && in_.field->densityAt(p) < o_.minFieldDensity) return false;
    if (in_.headSignedDistance) {
      const float sd = sampleOr(*in_.headSignedDistance, p, 1e9f);
      if (sd < o_.headClearanceMm) {
        const Vec3f n = gradientOf(*in_.headSignedDistance, p);
        if (n.squaredNorm() == 0.f) return false;
        p += (o_.headClearanceMm - sd) * n;
        if (sampleOr(*in_.headSignedDistance, p, 1e9f) < 0.5f * o_.headClearanceMm) return false;
      }
    }
    return true;
  }

  // Appends the points grown from `start` (excluded) in direction `d0`.
  void grow(const Vec3f& start, Vec3f d0, float sign, std::vector<Vec3f>& out) const {
    Vec3f p = start, prev = d0;
    const float h = o_.stepMm;
    float length = 0.f;
    while (length + h <= o_.maxLengthMm + 1e-4f) {
      const Vec3f d1 = direction(p, prev, sign);
      if (d1.squaredNorm() == 0.f) break;
      const Vec3f mid = p + 0.5f * h * d1;
      const Vec3f d2 = direction(mid, d1, sign);
      if (d2.squaredNorm() == 0.f) break;
      if (d2.dot(prev) < cosMaxTurn_) break;
      Vec3f next = p + h * d2;
      if (!admissible(next)) break;
      const Vec3f actual = next - p;
      const float len = actual.norm();
      if (!(len > 1e-6f)) break;
      out.push_back(next);
      length += len;
      prev = actual / len;
      p = next;
    }
  }

  std::vector<Vec3f> strand(const GrowSeed& seed) const {
    std::vector<Vec3f> pts;
    Vec3f p = seed.position;
    if (!p.allFinite()) return pts;
    Vec3f d0 = seed.direction;
    if (d0.squaredNorm() > 0.f) {
      d0.normalize();
      if (in_.field->directed) {
        const Vec3f f = in_.field->sample(p);
        if (f.squaredNorm() > 0.f && f.dot(d0) < 0.f) {
          // A directed field pointing against the requested start: follow the field anyway.
          d0 = f;
        }
      }
    } else {
      d0 = in_.field->sample(p);
    }
    if (d0.squaredNorm() == 0.f) return pts;
    if (!o_.bidirectional) {
      pts.push_back(p);
      grow(p, d0, 1.f, pts);
      return pts;
    }
    std::vector<Vec3f> back;
    grow(p, -d0, -1.f, back);
    pts.assign(back.rbegin(), back.rend());
    pts.push_back(p);
    grow(p, d0, 1.f, pts);
    return pts;
  }

 private:
  const GrowInputs& in_;
  const StrandGrowerOptions& o_;
  float cosMaxTurn_;
};

float polylineLength(const std::vector<Vec3f>& p) {
  float l = 0.f;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

}  // namespace

Hairstyle growStrands(const GrowInputs& inputs, std::span<const GrowSeed> seeds, const StrandGrowerOptions& options,
                      Progress& progress, std::vector<std::size_t>* kept) {
  if (!inputs.field || inputs.field->empty()) throw std::invalid_argument("growStrands: no orientation field");
  if (!(options.stepMm > 0.f)) throw std::invalid_argument("growStrands: step must be positive");
  std::vector<std::vector<Vec3f>> grown(seeds.size());
  const Growth growth(inputs, options);
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::mutex reportMutex;
  progress.report(0.0, "growing strands");
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, seeds.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
    if (stop.load(std::memory_order_relaxed)) return;
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      std::vector<Vec3f> pts = growth.strand(seeds[i]);
      if (pts.size() >= 2 && polylineLength(pts) >= options.minLengthMm) {
        if (options.resampleTo >= 2) pts = resamplePolyline(pts, options.resampleTo);
        grown[i] = std::move(pts);
      }
    }
    const std::size_t n = done.fetch_add(r.size()) + r.size();
    std::unique_lock lock(reportMutex, std::try_to_lock);
    if (lock.owns_lock()) {
      if (progress.cancelled()) stop = true;
      progress.report(double(n) / double(std::max<std::size_t>(seeds.size(), 1)), "growing strands");
    }
  });
  progress.checkCancelled();
  Hairstyle out;
  std::size_t total = 0;
  for (const auto& g : grown) total += g.size();
  out.reserve(seeds.size(), total);
  if (kept) kept->clear();
  for (std::size_t i = 0; i < grown.size(); ++i) {
    if (grown[i].empty()) continue;
    out.addStrand(grown[i]);
    if (kept) kept->push_back(i);
  }
  progress.report(1.0, "strands grown");
  return out;
}

ScalarGrid signedDistanceGrid(const MeshDistance& mesh, const Eigen::AlignedBox3f& box, float voxelMm,
                              Progress& progress) {
  if (box.isEmpty() || !(voxelMm > 0.f)) throw std::invalid_argument("signedDistanceGrid: empty box or bad voxel");
  const Vec3f ext = box.sizes();
  const int nx = int(std::ceil(ext.x() / voxelMm)) + 1, ny = int(std::ceil(ext.y() / voxelMm)) + 1,
            nz = int(std::ceil(ext.z() / voxelMm)) + 1;
  ScalarGrid g(nx, ny, nz, box.min(), voxelMm, 0.f);
  std::atomic<int> slices{0};
  std::mutex reportMutex;
  tbb::parallel_for(tbb::blocked_range<int>(0, nz), [&](const tbb::blocked_range<int>& r) {
    for (int z = r.begin(); z < r.end(); ++z) {
      if (progress.cancelled()) return;
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) g.at(x, y, z) = mesh.signedDistance(g.cellCenter(x, y, z));
      const int n = ++slices;
      std::unique_lock lock(reportMutex, std::try_to_lock);
      if (lock.owns_lock()) progress.report(double(n) / nz, "head distance grid");
    }
  });
  progress.checkCancelled();
  return g;
}

}  // namespace hairdig
