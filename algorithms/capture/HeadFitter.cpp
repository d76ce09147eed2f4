#include "algorithms/capture/HeadFitter.h"

#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"
#include "model/Error.h"
#include "model/Grid3.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <vector>

namespace hairdig {

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* kWhat = "head fit";

struct Sim {
  double s = 1;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return s * (R * p) + t; }
  Eigen::Vector3d applyInverse(const Eigen::Vector3d& p) const { return R.transpose() * (p - t) / s; }
};

Sim fromTransform(const SimilarityTransform& x) {
  Sim m;
  m.s = x.scale;
  m.R = x.rotation.cast<double>().normalized().toRotationMatrix();
  m.t = x.translation.cast<double>();
  return m;
}

SimilarityTransform toTransform(const Sim& m) {
  SimilarityTransform x;
  x.scale = static_cast<float>(m.s);
  x.rotation = Eigen::Quaternionf(Eigen::Quaterniond(m.R).normalized().cast<float>());
  x.translation = m.t.cast<float>();
  return x;
}

// m followed by a similarity about the LOCAL point `pivot`: local q -> m(pivot + k Rd (q - pivot) + u).
Sim composeLocal(const Sim& m, const Eigen::Vector3d& pivot, double k, const Eigen::Matrix3d& Rd, const Eigen::Vector3d& u) {
  Sim out;
  out.s = m.s * k;
  out.R = m.R * Rd;
  out.t = m.apply(pivot + u - k * (Rd * pivot));
  return out;
}

Eigen::Matrix3d yawPitchRoll(double yawDeg, double pitchDeg, double rollDeg) {
  return (Eigen::AngleAxisd(yawDeg * kPi / 180.0, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(pitchDeg * kPi / 180.0, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(rollDeg * kPi / 180.0, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

struct Pair {
  float distance;  // world mm
  std::uint32_t index;
};

// Area-uniform samples of the head surface in its local frame (face normal, skin flag per sample).
struct SurfaceSamples {
  std::vector<Eigen::Vector3f> position, normal;
  std::vector<std::uint8_t> skin;
};

SurfaceSamples sampleSurface(const HeadModel& head, const std::vector<std::uint8_t>& skinFace, float spacing) {
  SurfaceSamples out;
  const auto& V = head.mesh.vertices;
  const float cellArea = spacing * spacing;
  for (std::size_t f = 0; f < head.mesh.faces.size(); ++f) {
    const auto& F = head.mesh.faces[f];
    const Eigen::Vector3f a = V[F[0]], b = V[F[1]], c = V[F[2]];
    const Eigen::Vector3f cr = (b - a).cross(c - a);
    const float area = 0.5f * cr.norm();
    if (!(area > 0)) continue;
    Rng rng = itemRng(0x4EADF17u, f);
    const int count = std::max(1, static_cast<int>(std::floor(area / cellArea + uniform01(rng))));
    const Eigen::Vector3f n = cr.normalized();
    for (int k = 0; k < count; ++k) {
      const float r1 = std::sqrt(uniform01(rng)), r2 = uniform01(rng);
      out.position.push_back((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c);
      out.normal.push_back(n);
      out.skin.push_back(skinFace[f]);
    }
  }
  return out;
}

// The closest sample of q (tree), moved within its tangent plane by at most one spacing: the
// closest surface point c and the signed distance along the sample normal (+ outside).
inline int closestOnSurface(const SurfaceSamples& surface, int j, const Eigen::Vector3f& q, float spacing,
                            Eigen::Vector3f& c, float& signedDistance) {
  const Eigen::Vector3f& s = surface.position[static_cast<std::size_t>(j)];
  const Eigen::Vector3f& nn = surface.normal[static_cast<std::size_t>(j)];
  const float along = (q - s).dot(nn);
  Eigen::Vector3f lateral = (q - s) - along * nn;
  const float ln = lateral.norm();
  if (ln > spacing) lateral *= spacing / ln;
  c = s + lateral;
  signedDistance = along;
  return j;
}

// Signed distance (local mm, + outside) and skin flag of the head on a local grid; the sign is that
// of the nearest sample's normal, which is right for a closed, outward-oriented mesh.
struct LocalField {
  ScalarGrid sdf;
  Grid3<std::uint8_t> skin;
  Eigen::Vector3f hi;  // largest grid coordinate (n - 1)

  // False outside the table; d in local mm.
  bool sample(const Eigen::Vector3f& q, float& d, bool& isSkin) const {
    const Eigen::Vector3f g = sdf.toGrid(q);
    if (!(g.x() >= 0 && g.y() >= 0 && g.z() >= 0 && g.x() < hi.x() && g.y() < hi.y() && g.z() < hi.z())) return false;
    const int x0 = static_cast<int>(g.x()), y0 = static_cast<int>(g.y()), z0 = static_cast<int>(g.z());
    const float fx = g.x() - float(x0), fy = g.y() - float(y0), fz = g.z() - float(z0);
    const std::size_t sx = 1, sy = static_cast<std::size_t>(sdf.nx()), sz = sy * static_cast<std::size_t>(sdf.ny());
    const std::size_t i = sdf.index(x0, y0, z0);
    const float* v = sdf.data().data();
    const float c00 = v[i] + fx * (v[i + sx] - v[i]);
    const float c10 = v[i + sy] + fx * (v[i + sy + sx] - v[i + sy]);
    const float c01 = v[i + sz] + fx * (v[i + sz + sx] - v[i + sz]);
    const float c11 = v[i + sz + sy] + fx * (v[i + sz + sy + sx] - v[i + sz + sy]);
    const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
    d = c0 + fz * (c1 - c0);
    isSkin = skin.data()[sdf.index(x0 + (fx > 0.5f), y0 + (fy > 0.5f), z0 + (fz > 0.5f))] != 0;
    return true;
  }
};

// Two levels: a coarse table (coarseFactor x voxel) everywhere, the fine one exactly only where the
// coarse value is within band of the surface (elsewhere the coarse value, whose sign is right and
// whose magnitude is beyond every truncation that reads it).
LocalField buildField(const SurfaceSamples& surface, const KdTree3& tree, const Eigen::Vector3f& lo,
                      const Eigen::Vector3f& hi, float voxel, float spacing, float band, Progress& progress) {
  auto exact = [&](const Eigen::Vector3f& q, float& d, std::uint8_t& skin) {
    const int j = tree.nearest(q);
    Eigen::Vector3f c;
    float along = 0;
    closestOnSurface(surface, j, q, spacing, c, along);
    const float dist = (q - c).norm();
    d = along < 0 ? -dist : dist;
    skin = surface.skin[static_cast<std::size_t>(j)];
  };
  const Eigen::Vector3f ext = hi - lo;
  constexpr int kCoarse = 3;
  const float cv = kCoarse * voxel;
  ScalarGrid coarse(static_cast<int>(std::ceil(ext.x() / cv)) + 2, static_cast<int>(std::ceil(ext.y() / cv)) + 2,
                    static_cast<int>(std::ceil(ext.z() / cv)) + 2, lo, cv);
  tbb::parallel_for(0, coarse.nz(), [&](int z) {
    std::uint8_t skin;
    for (int y = 0; y < coarse.ny(); ++y)
      for (int x = 0; x < coarse.nx(); ++x) exact(coarse.cellCenter(x, y, z), coarse.at(x, y, z), skin);
  });
  progress.checkCancelled();
  // A distance function is 1-Lipschitz: trilinear interpolation errs by at most the distance to the
  // farthest cell corner.
  const float thresh = band + cv * std::sqrt(3.f);
  const int nx = static_cast<int>(std::ceil(ext.x() / voxel)) + 2, ny = static_cast<int>(std::ceil(ext.y() / voxel)) + 2,
            nz = static_cast<int>(std::ceil(ext.z() / voxel)) + 2;
  LocalField f{ScalarGrid(nx, ny, nz, lo, voxel), Grid3<std::uint8_t>(nx, ny, nz, lo, voxel),
               Eigen::Vector3f(float(nx - 1), float(ny - 1), float(nz - 1))};
  tbb::parallel_for(0, nz, [&](int z) {
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const Eigen::Vector3f q = f.sdf.cellCenter(x, y, z);
        const float dc = coarse.sample(q);
        if (std::abs(dc) > thresh) {
          f.sdf.at(x, y, z) = dc;
          f.skin.at(x, y, z) = 0;
        } else {
          exact(q, f.sdf.at(x, y, z), f.skin.at(x, y, z));
        }
      }
  });
  return f;
}

// FNV-1a over raw bytes (the cache key of the tables below).
void hashBytes(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
}

// The table of buildField for this head (local mesh, skin faces) and grid, built once and reused:
// the GUI refits the same head and every fit of one head builds the same table. The key is the
// content (vertices, faces, skin flags, box, voxel, band), so a changed head never gets a stale
// table; the last few tables are kept.
std::shared_ptr<const LocalField> cachedField(const HeadModel& head, const std::vector<std::uint8_t>& skinFace,
                                              const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float voxel,
                                              float band, Progress& progress) {
  std::uint64_t key = 1469598103934665603ull;
  hashBytes(key, head.mesh.vertices.data(), head.mesh.vertices.size() * sizeof(head.mesh.vertices[0]));
  hashBytes(key, head.mesh.faces.data(), head.mesh.faces.size() * sizeof(head.mesh.faces[0]));
  hashBytes(key, skinFace.data(), skinFace.size());
  const float params[8] = {lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), voxel, band};
  hashBytes(key, params, sizeof(params));
  static std::mutex mutex;
  static std::vector<std::pair<std::uint64_t, std::shared_ptr<const LocalField>>> cache;
  constexpr std::size_t kKept = 4;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [k, f] : cache)
      if (k == key) return f;
  }
  const SurfaceSamples coarseSurface = sampleSurface(head, skinFace, voxel);
  const KdTree3 coarseTree(coarseSurface.position);
  auto field = std::make_shared<const LocalField>(buildField(coarseSurface, coarseTree, lo, hi, voxel, voxel, band, progress));
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= kKept) cache.erase(cache.begin());
  cache.emplace_back(key, field);
  return field;
}

// The truncated one-sided inlier score of placement m (see the header) over world points.
double robustScore(const LocalField& field, const std::vector<Eigen::Vector3f>& pts, const Sim& m, float tau,
                   float insidePenalty) {
  const Eigen::Matrix3f A = (m.R.transpose() / m.s).cast<float>();
  const Eigen::Vector3f b = (-(m.R.transpose() * m.t) / m.s).cast<float>();
  const float s = static_cast<float>(m.s), invTau2 = 1.f / (tau * tau);
  double sum = 0;
  for (const auto& p : pts) {
    float d;
    bool skin;
    if (!field.sample(A * p + b, d, skin)) continue;
    d *= s;
    if (d < -tau)
      sum -= insidePenalty;
    else if (skin && d < tau)
      sum += 1.f - d * d * invTau2;
  }
  return sum;
}

// Deterministic stride subsample of the finite cloud points.
template <typename T>
std::vector<Eigen::Matrix<T, 3, 1>> subsample(const PointCloud& cloud, std::size_t want) {
  std::vector<Eigen::Matrix<T, 3, 1>> out;
  const std::size_t n = cloud.size();
  const std::size_t m = want == 0 ? n : std::min(n, want);
  out.reserve(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = static_cast<std::size_t>((static_cast<unsigned long long>(k) * n) / m);
    if (std::isfinite(cloud.positions[i].squaredNorm())) out.push_back(cloud.positions[i].cast<T>());
  }
  return out;
}

struct Matcher {
  const SurfaceSamples& surface;
  const KdTree3& tree;
  float spacing;
  bool oneSided;
  const std::vector<Eigen::Vector3d>& points;  // world
  std::vector<Eigen::Vector3d> closest;        // local, per point
  std::vector<float> distance;                 // world mm, +inf = no pair
  std::vector<float> signedDistance;           // world mm along the sample normal (+ outside)
  std::vector<std::uint8_t> skinPair;          // 1 = skin pair, 0 = scalp pair inside the head
  std::vector<Eigen::Vector3f> local;
  std::vector<int> nearest;

  // Closest surface points of `points` under transform m; pairs beyond cap, and scalp pairs
  // outside the head (or all scalp pairs without oneSided), get distance +inf.
  void match(const Sim& m, float cap) {
    const std::size_t n = points.size();
    local.resize(n);
    closest.resize(n);
    distance.resize(n);
    signedDistance.resize(n);
    skinPair.resize(n);
    nearest.resize(n);
    // Bounded nearest search: only samples within the cap matter, and an unbounded search for
    // far-away hair and outliers would visit much of the tree.
    const float capLocal = cap / static_cast<float>(m.s);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& r) {
      for (std::size_t i = r.begin(); i < r.end(); ++i) {
        local[i] = m.applyInverse(points[i]).cast<float>();
        int best = -1;
        float bestD2 = capLocal * capLocal;
        tree.visitRadius(local[i], capLocal, [&](int idx, float d2) {
          if (d2 < bestD2 || (d2 == bestD2 && idx < best)) bestD2 = d2, best = idx;
          return bestD2;
        });
        nearest[i] = best;
        if (best < 0) {
          distance[i] = std::numeric_limits<float>::infinity();
          closest[i] = local[i].cast<double>();
          skinPair[i] = 0;
          continue;
        }
        Eigen::Vector3f c;
        float along = 0;
        closestOnSurface(surface, best, local[i], spacing, c, along);
        closest[i] = c.cast<double>();
        const float d = static_cast<float>(m.s) * (local[i] - c).norm();
        signedDistance[i] = static_cast<float>(m.s) * along;
        const bool skin = surface.skin[static_cast<std::size_t>(best)] != 0;
        skinPair[i] = skin;
        const bool use = skin || (oneSided && along < 0);
        distance[i] = (use && d <= cap) ? d : std::numeric_limits<float>::infinity();
      }
    });
  }
};

// The kept pairs: finite distance, best (1 - trim) of them; sorted by index.
std::vector<std::uint32_t> keptPairs(const std::vector<float>& distance, float trim) {
  std::vector<Pair> pairs;
  pairs.reserve(distance.size());
  for (std::size_t i = 0; i < distance.size(); ++i)
    if (std::isfinite(distance[i])) pairs.push_back({distance[i], static_cast<std::uint32_t>(i)});
  const std::size_t keep = static_cast<std::size_t>(std::ceil((1.0 - trim) * static_cast<double>(pairs.size())));
  auto less = [](const Pair& a, const Pair& b) { return a.distance < b.distance || (a.distance == b.distance && a.index < b.index); };
  if (keep < pairs.size()) {
    std::nth_element(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(keep), pairs.end(), less);
    pairs.resize(keep);
  }
  std::vector<std::uint32_t> idx(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) idx[k] = pairs[k].index;
  std::sort(idx.begin(), idx.end());
  return idx;
}

// Skin faces: mean scalp weight of the three vertices at most maxScalpWeight (all without a scalp).
std::vector<std::uint8_t> skinFaces(const HeadModel& head, float maxScalpWeight) {
  const std::size_t nf = head.mesh.faces.size();
  std::vector<std::uint8_t> skin(nf, 1);
  if (head.hasScalp())
    for (std::size_t f = 0; f < nf; ++f) {
      const auto& v = head.mesh.faces[f];
      const float w = (head.scalpWeight[v[0]] + head.scalpWeight[v[1]] + head.scalpWeight[v[2]]) / 3.f;
      skin[f] = w <= maxScalpWeight;
    }
  return skin;
}

// The quality measures of assessHeadFit on a sampled surface (see the header).
HeadFitQuality assessOnSurface(const PointCloud& cloud, const HeadModel& head, const SurfaceSamples& surface,
                               const KdTree3& tree, const HeadFitOptions& o) {
  const HeadFitQualityOptions& q = o.quality;
  HeadFitQuality out;
  out.scale = head.transform.scale;
  out.minScale = o.minScale;
  out.maxScale = o.maxScale;
  const std::vector<Eigen::Vector3f> pts = subsample<float>(cloud, q.points);
  out.assessedPoints = pts.size();
  std::vector<Eigen::Vector3f> local(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) local[i] = head.transform.applyInverse(pts[i]);
  std::vector<int> nearest;
  tree.nearestBatch(local, nearest);
  double sum2 = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (nearest[i] < 0) continue;
    Eigen::Vector3f c;
    float along = 0;
    closestOnSurface(surface, nearest[i], local[i], o.surfaceSpacingMm, c, along);
    const float d = head.transform.scale * (local[i] - c).norm();
    const float signedD = along < 0 ? -d : d;
    if (surface.skin[static_cast<std::size_t>(nearest[i])]) {
      if (d > q.faceBandMm) continue;
      ++out.facePoints;
      if (d <= q.inlierMm) ++out.inliers, sum2 += double(d) * d;
    } else if (d <= q.scalpBandMm) {
      ++out.scalpPoints;
      out.insidePoints += signedD < -q.insideDepthMm;
    }
  }
  out.inlierShare = out.facePoints ? float(out.inliers) / float(out.facePoints) : 0.f;
  out.rmsMm = out.inliers ? static_cast<float>(std::sqrt(sum2 / double(out.inliers))) : 0.f;
  out.insideShare = out.scalpPoints ? float(out.insidePoints) / float(out.scalpPoints) : 0.f;
  char buf[200];
  if (out.inlierShare < q.minInlierShare) {
    std::snprintf(buf, sizeof buf, "only %.0f %% of the %zu face/neck points lie within %.1f mm of the head's skin (threshold %.0f %%)",
                  100.0 * out.inlierShare, out.facePoints, double(q.inlierMm), 100.0 * q.minInlierShare);
    out.problems.emplace_back(buf);
  }
  if (out.rmsMm > q.maxRmsMm) {
    std::snprintf(buf, sizeof buf, "the face/neck inliers' RMS distance is %.2f mm (threshold %.2f mm)", double(out.rmsMm),
                  double(q.maxRmsMm));
    out.problems.emplace_back(buf);
  }
  if (out.scale <= o.minScale * (1 + q.scaleBoundMargin) || out.scale >= o.maxScale * (1 - q.scaleBoundMargin)) {
    std::snprintf(buf, sizeof buf, "the scale %.3f is at the fit's bound (%.2f-%.2f)", double(out.scale), double(o.minScale),
                  double(o.maxScale));
    out.problems.emplace_back(buf);
  }
  if (out.insideShare > q.maxInsideShare) {
    std::snprintf(buf, sizeof buf, "%.0f %% of the %zu points around the scalp lie more than %.0f mm inside the head (threshold %.0f %%)",
                  100.0 * out.insideShare, out.scalpPoints, double(q.insideDepthMm), 100.0 * q.maxInsideShare);
    out.problems.emplace_back(buf);
  }
  return out;
}

struct Candidate {
  Sim sim;
  double score = -std::numeric_limits<double>::infinity();
};

struct IcpResult {
  Sim sim;
  int iterations = 0;
  std::size_t inliers = 0;
  double rms = 0;
};

void checkHeadFitOptions(const HeadFitOptions& o) {
  if (!(o.trimFraction >= 0 && o.trimFraction < 1)) throwInputError(kWhat, "trimFraction must be in [0, 1)");
  if (!(o.finalPairDistanceMm > 0) || !(o.icpInitialPairDistanceMm >= o.finalPairDistanceMm))
    throwInputError(kWhat, "pair distances must satisfy 0 < final <= initial");
  if (!(o.refineTauMm > 0) || !(o.searchTauMm >= o.refineTauMm)) throwInputError(kWhat, "tau must satisfy 0 < refine <= search");
  if (!(o.sdfVoxelMm > 0) || !(o.surfaceSpacingMm > 0)) throwInputError(kWhat, "voxel and spacing must be > 0");
  if (o.searchAngles < 0 || o.searchScales < 0 || !(o.searchTranslationMm >= 0) || !(o.searchStepMm > 0))
    throwInputError(kWhat, "search ranges must be >= 0 and the step > 0");
  if (o.iterations < 0) throwInputError(kWhat, "iterations must be >= 0");
}

// Pivot of the rotations and scalings (local): the centre of the scalp vertices' box (the
// cranium), else of the whole mesh (blo, bhi).
Eigen::Vector3d craniumPivot(const HeadModel& head, const Eigen::Vector3f& blo, const Eigen::Vector3f& bhi) {
  Eigen::Vector3f plo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), phi = -plo;
  for (std::size_t v = 0; v < head.mesh.vertices.size(); ++v)
    if (!head.hasScalp() || head.isScalpVertex(static_cast<int>(v)))
      plo = plo.cwiseMin(head.mesh.vertices[v]), phi = phi.cwiseMax(head.mesh.vertices[v]);
  if (!(plo.x() <= phi.x())) plo = blo, phi = bhi;
  return (0.5f * (plo + phi)).cast<double>();
}

// Base placements: the head's own transform and (when different) one aligned to the cloud's top:
// the cloud's cranium region (points within 120 mm below its robust top, the 99th percentile of y)
// over the head's top 110 mm, hairAboveCrownMm below the cloud's top.
std::vector<Sim> basePlacements(const HeadModel& head, const std::vector<Eigen::Vector3f>& refinePts,
                                const HeadFitOptions& o) {
  const Sim s0 = fromTransform(head.transform);
  std::vector<Sim> bases{s0};
  std::vector<float> ys(refinePts.size());
  for (std::size_t i = 0; i < refinePts.size(); ++i) ys[i] = refinePts[i].y();
  const std::size_t k = static_cast<std::size_t>(0.99 * static_cast<double>(ys.size() - 1));
  std::nth_element(ys.begin(), ys.begin() + static_cast<std::ptrdiff_t>(k), ys.end());
  const double cloudTop = ys[k];
  Eigen::Vector3d cloudCentre = Eigen::Vector3d::Zero();
  std::size_t cnt = 0;
  for (const auto& p : refinePts)
    if (p.y() > cloudTop - 120 && p.y() <= cloudTop) cloudCentre += p.cast<double>(), ++cnt;
  double headTop = -1e30;
  for (const auto& v : head.mesh.vertices) headTop = std::max(headTop, s0.apply(v.cast<double>()).y());
  Eigen::Vector3d headCentre = Eigen::Vector3d::Zero();
  std::size_t hc = 0;
  for (const auto& v : head.mesh.vertices) {
    const Eigen::Vector3d w = s0.apply(v.cast<double>());
    if (w.y() > headTop - 110) headCentre += w, ++hc;
  }
  if (cnt > 0 && hc > 0) {
    Eigen::Vector3d shift = cloudCentre / static_cast<double>(cnt) - headCentre / static_cast<double>(hc);
    shift.y() = (cloudTop - o.hairAboveCrownMm) - headTop;
    Sim s = s0;
    s.t += shift;
    if (shift.norm() > 0.5 * o.searchStepMm) bases.push_back(s);
  }
  return bases;
}

// 1. Grid search: bases x rotations x scales x translations (translations in the base's local
// frame, so a candidate's local coordinates are the base's minus a constant), each scored by the
// truncated score with searchTauMm.
struct GridSearch {
  std::vector<Sim> frames;  // base composed with rotation and scale about the pivot
  int nt = 0, side = 1;
  std::size_t nTrans = 1;
  std::vector<double> score;  // frames x translations
  double stepMm = 1;

  // The placement of grid cell c.
  Sim sim(std::size_t c) const {
    const std::size_t fi = c / nTrans, ti = c % nTrans;
    const int ix = static_cast<int>(ti % side) - nt, iy = static_cast<int>((ti / side) % side) - nt,
              iz = static_cast<int>(ti / (side * side)) - nt;
    const Sim& m = frames[fi];
    const Eigen::Vector3d u = (stepMm / m.s) * Eigen::Vector3d(ix, iy, iz);
    Sim out = m;
    out.t += m.s * (m.R * u);
    return out;
  }
};

GridSearch gridSearch(const std::vector<Sim>& bases, const Eigen::Vector3d& pivot, const LocalField& field,
                      const std::vector<Eigen::Vector3f>& searchPts, const HeadFitOptions& o, Progress& progress) {
  std::vector<Eigen::Matrix3d> rotations;
  for (int a = -o.searchAngles; a <= o.searchAngles; ++a)
    for (int b = -o.searchAngles; b <= o.searchAngles; ++b)
      rotations.push_back(yawPitchRoll(a * o.searchAngleStepDeg, b * o.searchAngleStepDeg, 0));
  std::vector<double> scales;
  for (int k = -(o.estimateScale ? o.searchScales : 0); k <= (o.estimateScale ? o.searchScales : 0); ++k)
    scales.push_back(1.0 + k * o.searchScaleStep);
  GridSearch g;
  g.stepMm = o.searchStepMm;
  g.nt = static_cast<int>(std::floor(o.searchTranslationMm / o.searchStepMm + 1e-6));
  g.side = 2 * g.nt + 1;
  g.nTrans = static_cast<std::size_t>(g.side) * g.side * g.side;
  for (const Sim& base : bases)
    for (const auto& Rd : rotations)
      for (double k : scales) g.frames.push_back(composeLocal(base, pivot, k, Rd, Eigen::Vector3d::Zero()));
  g.score.resize(g.frames.size() * g.nTrans);
  const float tauS = o.searchTauMm, invTau2 = 1.f / (tauS * tauS);
  const int nt = g.nt, side = g.side;
  const std::size_t nTrans = g.nTrans;
  tbb::parallel_for(std::size_t(0), g.frames.size(), [&](std::size_t fi) {
    progress.checkCancelled();
    const Sim& m = g.frames[fi];
    const float s = static_cast<float>(m.s);
    std::vector<Eigen::Vector3f> z(searchPts.size());
    for (std::size_t i = 0; i < searchPts.size(); ++i) z[i] = m.applyInverse(searchPts[i].cast<double>()).cast<float>();
    const float stepLocal = o.searchStepMm / s;
    for (std::size_t ti = 0; ti < nTrans; ++ti) {
      const int ix = static_cast<int>(ti % side) - nt, iy = static_cast<int>((ti / side) % side) - nt,
                iz = static_cast<int>(ti / (side * side)) - nt;
      const Eigen::Vector3f u = stepLocal * Eigen::Vector3f(float(ix), float(iy), float(iz));
      double sum = 0;
      for (const auto& q : z) {
        float d;
        bool skin;
        if (!field.sample(q - u, d, skin)) continue;
        d *= s;
        if (d < -tauS)
          sum -= o.insidePenalty;
        else if (skin && d < tauS)
          sum += 1.f - d * d * invTau2;
      }
      g.score[fi * nTrans + ti] = sum;
    }
  });
  return g;
}

// Distinct best grid candidates (non-maximum suppression on the pivot position, rotation and
// scale), at most searchKeep of the best 2000.
std::vector<Candidate> distinctCandidates(const GridSearch& g, const Eigen::Vector3d& pivot, const HeadFitOptions& o) {
  const std::vector<double>& gridScore = g.score;
  std::vector<std::size_t> order(gridScore.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const std::size_t pre = std::min<std::size_t>(order.size(), 2000);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(pre), order.end(),
                    [&](std::size_t a, std::size_t b) { return gridScore[a] > gridScore[b] || (gridScore[a] == gridScore[b] && a < b); });
  std::vector<Candidate> cands;
  for (std::size_t k = 0; k < pre && static_cast<int>(cands.size()) < std::max(1, o.searchKeep); ++k) {
    const Sim m = g.sim(order[k]);
    bool distinct = true;
    for (const auto& c : cands) {
      const double dp = (m.apply(pivot) - c.sim.apply(pivot)).norm();
      const double da = Eigen::AngleAxisd(m.R.transpose() * c.sim.R).angle() * 180.0 / kPi;
      if (dp < 1.5 * o.searchStepMm && da < 1.5 * o.searchAngleStepDeg && std::abs(m.s / c.sim.s - 1) < 1.5 * o.searchScaleStep)
        distinct = false;
    }
    if (distinct) cands.push_back({m, gridScore[order[k]]});
  }
  return cands;
}

// Trimmed similarity ICP (Umeyama on the kept pairs) with the balanced skin term and the one-sided
// hair term; the pair cap shrinks geometrically from capBegin to capEnd over capShrinkIterations.
struct SimilarityIcp {
  const SurfaceSamples& surface;
  const KdTree3& tree;
  const HeadFitOptions& o;
  Eigen::Vector3f blo, bhi;  // the head mesh's local box
  Progress& progress;

  // The largest displacement of the box corners between placements a and b.
  double motion(const Sim& a, const Sim& b) const {
    double mx = 0;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p((c & 1) ? bhi.x() : blo.x(), (c & 2) ? bhi.y() : blo.y(), (c & 4) ? bhi.z() : blo.z());
      mx = std::max(mx, (a.apply(p) - b.apply(p)).norm());
    }
    return mx;
  }

  // Balanced trimming of the skin pairs: every skin pair inside the surface, and as many of the
  // outside ones (the closest) as there are inside ones, times balanceRatio.
  void balance(Matcher& m) const {
    if (!(o.balanceRatio > 0)) return;
    std::vector<Pair> outside;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < m.distance.size(); ++i) {
      if (!std::isfinite(m.distance[i]) || !m.skinPair[i]) continue;
      if (m.signedDistance[i] < 0) ++inside;
      else outside.push_back({m.signedDistance[i], static_cast<std::uint32_t>(i)});
    }
    const std::size_t keep = static_cast<std::size_t>(o.balanceRatio * static_cast<double>(inside));
    if (keep >= outside.size()) return;
    auto less = [](const Pair& x, const Pair& y) { return x.distance < y.distance || (x.distance == y.distance && x.index < y.index); };
    std::nth_element(outside.begin(), outside.begin() + static_cast<std::ptrdiff_t>(keep), outside.end(), less);
    for (std::size_t k = keep; k < outside.size(); ++k) m.distance[outside[k].index] = std::numeric_limits<float>::infinity();
  }

  IcpResult run(Sim sim, const std::vector<Eigen::Vector3d>& pts, float capBegin, float capEnd, int iterations,
                double progressBegin, double progressEnd) const {
    Matcher matcher{surface, tree, o.surfaceSpacingMm, o.oneSidedHair, pts, {}, {}, {}, {}, {}, {}};
    const float ratio = std::pow(capEnd / capBegin, 1.f / static_cast<float>(std::max(1, o.capShrinkIterations)));
    float cap = capBegin;
    IcpResult res;
    int it = 0;
    for (; it < iterations; ++it) {
      progress.checkCancelled();
      progress.report(progressBegin + (progressEnd - progressBegin) * it / iterations, "fitting the head");
      matcher.match(sim, cap);
      std::vector<std::uint32_t> kept = keptPairs(matcher.distance, o.trimFraction);
      std::vector<float> trimmed(matcher.distance.size(), std::numeric_limits<float>::infinity());
      for (std::uint32_t i : kept) trimmed[i] = matcher.distance[i];
      matcher.distance.swap(trimmed);
      balance(matcher);
      kept = keptPairs(matcher.distance, 0.f);
      if (kept.size() < std::max<std::size_t>(o.minPairs, 4)) break;
      Eigen::Matrix3Xd src(3, kept.size()), dst(3, kept.size());
      for (std::size_t k = 0; k < kept.size(); ++k) {
        src.col(static_cast<Eigen::Index>(k)) = matcher.closest[kept[k]];
        dst.col(static_cast<Eigen::Index>(k)) = pts[kept[k]];
      }
      const Eigen::Matrix4d A = Eigen::umeyama(src, dst, o.estimateScale);
      Sim next;
      const Eigen::Matrix3d SR = A.topLeftCorner<3, 3>();
      next.s = o.estimateScale ? std::cbrt(SR.determinant()) : 1.0;
      next.R = SR / next.s;
      next.t = A.topRightCorner<3, 1>();
      if (!(next.s >= o.minScale && next.s <= o.maxScale) || !next.t.allFinite()) break;
      const double moved = motion(sim, next);
      sim = next;
      const bool capDone = cap <= capEnd * 1.0001f;
      cap = std::max(capEnd, cap * ratio);
      if (capDone && moved < o.convergenceMm) {
        ++it;
        break;
      }
    }
    res.sim = sim;
    res.iterations = it;
    return res;
  }

  // Skin inliers and their RMS within finalPairDistanceMm (balanced), for the result and the check.
  void inlierStats(const Sim& sim, const std::vector<Eigen::Vector3d>& icpPts, std::size_t& inliers, double& rms) const {
    Matcher matcher{surface, tree, o.surfaceSpacingMm, false, icpPts, {}, {}, {}, {}, {}, {}};
    matcher.match(sim, o.finalPairDistanceMm);
    balance(matcher);
    double sum = 0;
    inliers = 0;
    for (float d : matcher.distance)
      if (std::isfinite(d)) sum += double(d) * d, ++inliers;
    rms = inliers ? std::sqrt(sum / static_cast<double>(inliers)) : 0;
  }
};

// The centroid (local) of the skin inliers of placement cur within tau, else `pivot`: rotations
// and scalings about it keep the constrained region (face, neck) in place instead of swinging it
// about the cranium.
Eigen::Vector3d skinInlierPivot(const LocalField& field, const std::vector<Eigen::Vector3f>& refinePts, const Sim& cur,
                                float tau, const Eigen::Vector3d& pivot) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (const auto& p : refinePts) {
    const Eigen::Vector3d q = cur.applyInverse(p.cast<double>());
    float d;
    bool skin;
    if (field.sample(q.cast<float>(), d, skin) && skin && std::abs(d) * cur.s < tau) sum += q, ++n;
  }
  return n >= 10 ? Eigen::Vector3d(sum / static_cast<double>(n)) : pivot;
}

// A compass (pattern) search on the fine score over (translation, yaw, pitch, roll, scale), tau
// halving from compassTauMm to refineTauMm: it settles the weakly constrained directions (sliding
// along the face and neck) that the point-to-point ICP approaches only slowly.
void compassSearch(Candidate& cand, const LocalField& field, const std::vector<Eigen::Vector3f>& refinePts,
                   const Eigen::Vector3d& pivot, const HeadFitOptions& o, Progress& progress) {
  const double angleOfStep = o.searchAngleStepDeg / o.searchStepMm;  // degrees per mm of step
  const double scaleOfStep = o.searchScaleStep / o.searchStepMm;      // scale per mm of step
  Sim cur = cand.sim;
  std::vector<float> taus;
  for (float t = o.compassTauMm; t > o.refineTauMm; t *= 0.5f) taus.push_back(t);
  taus.push_back(o.refineTauMm);
  for (float tau : taus) {
    progress.checkCancelled();
    double best = robustScore(field, refinePts, cur, tau, o.insidePenalty);
    const Eigen::Vector3d inlierPivot = skinInlierPivot(field, refinePts, cur, tau, pivot);
    for (double step = 0.5 * tau; step >= o.refineMinStepMm;) {
      bool improved = false;
      for (int dim = 0; dim < 7; ++dim) {
        if (dim == 6 && !o.estimateScale) continue;
        for (double sign : {-1.0, 1.0}) {
          Eigen::Vector3d u = Eigen::Vector3d::Zero();
          Eigen::Matrix3d Rd = Eigen::Matrix3d::Identity();
          double k = 1;
          const double a = sign * step * angleOfStep;
          if (dim < 3) u[dim] = sign * step / cur.s;
          else if (dim == 3) Rd = yawPitchRoll(a, 0, 0);
          else if (dim == 4) Rd = yawPitchRoll(0, a, 0);
          else if (dim == 5) Rd = yawPitchRoll(0, 0, a);
          else k = 1 + sign * step * scaleOfStep;
          const Sim next = composeLocal(cur, inlierPivot, k, Rd, u);
          if (!(next.s >= o.minScale && next.s <= o.maxScale)) continue;
          const double sc = robustScore(field, refinePts, next, tau, o.insidePenalty);
          if (sc > best) best = sc, cur = next, improved = true;
        }
      }
      if (!improved) step *= 0.5;
    }
    cand.score = best;
  }
  cand.sim = cur;
}

// The cloud subsets the stages work on (deterministic stride subsamples).
struct FitPoints {
  std::vector<Eigen::Vector3f> search, refine;
  std::vector<Eigen::Vector3d> refineD, icp;
};

// 2. A short ICP on refinePoints points from each candidate (the cap shrinking from the search
// truncation), then the compass search; ranked by the fine score.
void refineCandidates(std::vector<Candidate>& cands, const SimilarityIcp& icp, const LocalField& field,
                      const FitPoints& pts, const Eigen::Vector3d& pivot, const HeadFitOptions& o, Progress& progress) {
  for (std::size_t ci = 0; ci < cands.size(); ++ci) {
    const double p0 = 0.3 + 0.2 * static_cast<double>(ci) / cands.size(), p1 = 0.3 + 0.2 * static_cast<double>(ci + 1) / cands.size();
    const IcpResult r = icp.run(cands[ci].sim, pts.refineD, o.searchTauMm, o.finalPairDistanceMm, o.coarseIterations, p0, p1);
    if (r.sim.s >= o.minScale && r.sim.s <= o.maxScale) cands[ci].sim = r.sim;
    cands[ci].score = robustScore(field, pts.refine, cands[ci].sim, o.refineTauMm, o.insidePenalty);
  }
  tbb::parallel_for(std::size_t(0), cands.size(),
                    [&](std::size_t ci) { compassSearch(cands[ci], field, pts.refine, pivot, o, progress); });
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
}

}  // namespace

HeadFitResult fitHeadToCloud(const PointCloud& cloud, const HeadModel& head, const HeadFitOptions& o,
                             Progress& progress) {
  if (cloud.empty()) throwInputError(kWhat, "the point cloud is empty");
  if (head.mesh.empty()) throwInputError(kWhat, "the head mesh has no faces");
  checkHeadFitOptions(o);
  head.checkInvariants();
  progress.report(0.0, "fitting the head");

  const std::vector<std::uint8_t> skinFace = skinFaces(head, o.skinMaxScalpWeight);
  const SurfaceSamples surface = sampleSurface(head, skinFace, o.surfaceSpacingMm);
  const KdTree3 tree(surface.position);

  Eigen::Vector3f blo = head.mesh.vertices.front(), bhi = blo;
  for (const auto& v : head.mesh.vertices) blo = blo.cwiseMin(v), bhi = bhi.cwiseMax(v);
  const Eigen::Vector3f margin = Eigen::Vector3f::Constant(o.sdfMarginMm);
  // The table reads distances up to the search truncation at the smallest searched scale.
  const double smallest = std::max(0.3, 1.0 - (o.estimateScale ? o.searchScales * o.searchScaleStep : 0.0));
  const std::shared_ptr<const LocalField> fieldPtr =
      cachedField(head, skinFace, blo - margin, bhi + margin, o.sdfVoxelMm,
                  static_cast<float>(o.searchTauMm / (smallest * head.transform.scale)), progress);
  const LocalField& field = *fieldPtr;
  progress.report(0.1, "fitting the head");
  const Eigen::Vector3d pivot = craniumPivot(head, blo, bhi);

  FitPoints pts;
  pts.search = subsample<float>(cloud, o.searchPoints);
  pts.refine = subsample<float>(cloud, o.refinePoints);
  pts.refineD = subsample<double>(cloud, o.refinePoints);
  pts.icp = subsample<double>(cloud, o.samplePoints);
  const std::vector<Eigen::Vector3d>& icpPts = pts.icp;
  if (icpPts.empty()) throwInputError(kWhat, "the point cloud has no finite point");

  const GridSearch grid = gridSearch(basePlacements(head, pts.refine, o), pivot, field, pts.search, o, progress);
  progress.report(0.3, "fitting the head");
  std::vector<Candidate> cands = distinctCandidates(grid, pivot, o);
  const SimilarityIcp icp{surface, tree, o, blo, bhi, progress};
  refineCandidates(cands, icp, field, pts, pivot, o, progress);
  progress.report(0.5, "fitting the head");

  // 3. The best refinedStarts candidates refined by ICP on samplePoints points.
  // The ICP's exact closest points beat the tabulated distance, so its best result is taken unless
  // its fine score falls below the best searched one by more than icpScoreTolerance (table noise).
  Candidate best = cands.front();
  bool icpAccepted = false;
  int iterations = 0;
  const int refine = o.iterations > 0 ? std::min<int>(static_cast<int>(cands.size()), std::max(1, o.refinedStarts)) : 0;
  Candidate bestIcp;
  for (int k = 0; k < refine; ++k) {
    const IcpResult r = icp.run(cands[k].sim, icpPts, o.icpInitialPairDistanceMm, o.finalPairDistanceMm, o.iterations,
                                0.5 + 0.45 * k / refine, 0.5 + 0.45 * (k + 1) / refine);
    const double sc = robustScore(field, pts.refine, r.sim, o.refineTauMm, o.insidePenalty);
    if (sc > bestIcp.score) bestIcp = {r.sim, sc}, iterations = r.iterations;
  }
  if (refine > 0 && bestIcp.score >= (1.0 - o.icpScoreTolerance) * best.score) best = bestIcp, icpAccepted = true;
  std::size_t inliers = 0;
  double rms = 0;
  icp.inlierStats(best.sim, icpPts, inliers, rms);
  if (inliers < std::min<std::size_t>(o.minPairs, icpPts.size()) || !(best.sim.s >= o.minScale && best.sim.s <= o.maxScale))
    throwInputError(kWhat, "no placement of the head matches the cloud (fewer than " + std::to_string(o.minPairs) +
                               " face/neck points within " + std::to_string(o.finalPairDistanceMm) +
                               " mm; likely cause: the cloud is in other units than mm, far from the "
                               "head's position, or contains no face, neck or shoulders)");
  HeadFitResult out;
  out.transform = toTransform(best.sim);
  out.fitted = head;
  out.fitted.transform = out.transform;
  out.rmsMm = static_cast<float>(rms);
  out.inliers = inliers;
  out.inlierFraction = static_cast<float>(inliers) / static_cast<float>(icpPts.size());
  out.iterations = iterations;
  out.starts = static_cast<int>(grid.score.size());
  out.score = static_cast<float>(best.score);
  out.icpAccepted = icpAccepted;
  out.quality = assessOnSurface(cloud, out.fitted, surface, tree, o);
  progress.report(1.0, "fitting the head");
  return out;
}

HeadFitQuality assessHeadFit(const PointCloud& cloud, const HeadModel& head, const HeadFitOptions& o) {
  if (head.mesh.empty()) throwInputError(kWhat, "the head mesh has no faces");
  if (!(o.surfaceSpacingMm > 0)) throwInputError(kWhat, "spacing must be > 0");
  const SurfaceSamples surface = sampleSurface(head, skinFaces(head, o.skinMaxScalpWeight), o.surfaceSpacingMm);
  const KdTree3 tree(surface.position);
  return assessOnSurface(cloud, head, surface, tree, o);
}

std::string HeadFitQuality::summary() const {
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "inliers %.0f %% of %zu face/neck points, RMS %.2f mm, scale %.3f (bounds %.2f-%.2f), hair inside %.1f %% of %zu",
                100.0 * inlierShare, facePoints, double(rmsMm), double(scale), double(minScale), double(maxScale),
                100.0 * insideShare, scalpPoints);
  return buf;
}

}  // namespace hairdig
