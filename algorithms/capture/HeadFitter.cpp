#include "algorithms/capture/HeadFitter.h"

#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"
#include "model/Error.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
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

struct Matcher {
  const SurfaceSamples& surface;
  const KdTree3& tree;
  float spacing;
  const std::vector<Eigen::Vector3d>& points;  // world
  std::vector<Eigen::Vector3d> closest;        // local, per point
  std::vector<float> distance;                 // world mm, +inf = not a skin pair
  std::vector<float> signedDistance;           // world mm along the sample normal (+ outside)
  std::vector<Eigen::Vector3f> local;
  std::vector<int> nearest;

  // Closest surface points of `points` under transform m (the nearest sample, moved within its
  // tangent plane by at most one spacing toward the point); pairs that land on scalp samples or
  // beyond cap get distance +inf.
  void match(const Sim& m, float cap) {
    const std::size_t n = points.size();
    local.resize(n);
    closest.resize(n);
    distance.resize(n);
    signedDistance.resize(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { local[i] = m.applyInverse(points[i]).cast<float>(); });
    nearest.resize(n);
    // Bounded nearest search: only samples within the cap matter, and an unbounded search for
    // far-away hair and outliers would visit much of the tree.
    const float capLocal = cap / static_cast<float>(m.s);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const auto& r) {
      for (std::size_t i = r.begin(); i < r.end(); ++i) {
        int best = -1;
        float bestD2 = capLocal * capLocal;
        tree.visitRadius(local[i], capLocal, [&](int idx, float d2) {
          if (d2 < bestD2 || (d2 == bestD2 && idx < best)) bestD2 = d2, best = idx;
          return bestD2;
        });
        nearest[i] = best;
      }
    });
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
      const int j = nearest[i];
      if (j < 0) {
        distance[i] = std::numeric_limits<float>::infinity();
        closest[i] = local[i].cast<double>();
        return;
      }
      const Eigen::Vector3f& q = local[i];
      const Eigen::Vector3f& s = surface.position[static_cast<std::size_t>(j)];
      const Eigen::Vector3f& nn = surface.normal[static_cast<std::size_t>(j)];
      Eigen::Vector3f lateral = (q - s) - (q - s).dot(nn) * nn;
      const float ln = lateral.norm();
      if (ln > spacing) lateral *= spacing / ln;
      const Eigen::Vector3f c = s + lateral;
      closest[i] = c.cast<double>();
      const float d = static_cast<float>(m.s) * (q - c).norm();
      signedDistance[i] = static_cast<float>(m.s) * (q - s).dot(nn);
      distance[i] = (surface.skin[static_cast<std::size_t>(j)] && d <= cap) ? d : std::numeric_limits<float>::infinity();
    });
  }
};

// The kept pairs: finite distance, best (1 - trim) of them; sorted by (distance, index).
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

struct StartResult {
  Sim sim;
  int iterations = 0;
  std::size_t inliers = 0;
  double rms = 0;
  bool valid = false;
};

}  // namespace

HeadFitResult fitHeadToCloud(const PointCloud& cloud, const HeadModel& head, const HeadFitOptions& o,
                             Progress& progress) {
  if (cloud.empty()) throwInputError(kWhat, "the point cloud is empty");
  if (head.mesh.empty()) throwInputError(kWhat, "the head mesh has no faces");
  if (!(o.trimFraction >= 0 && o.trimFraction < 1)) throwInputError(kWhat, "trimFraction must be in [0, 1)");
  if (!(o.finalPairDistanceMm > 0) || !(o.initialPairDistanceMm >= o.finalPairDistanceMm))
    throwInputError(kWhat, "pair distances must satisfy 0 < final <= initial");
  if (o.iterations < 1) throwInputError(kWhat, "iterations must be >= 1");
  head.checkInvariants();
  progress.report(0.0, "fitting the head");

  // Skin faces: mean scalp weight of the three vertices at most skinMaxScalpWeight.
  const std::size_t nf = head.mesh.faces.size();
  std::vector<std::uint8_t> skinFace(nf, 1);
  if (head.hasScalp())
    for (std::size_t f = 0; f < nf; ++f) {
      const auto& v = head.mesh.faces[f];
      const float w = (head.scalpWeight[v[0]] + head.scalpWeight[v[1]] + head.scalpWeight[v[2]]) / 3.f;
      skinFace[f] = w <= o.skinMaxScalpWeight;
    }
  const SurfaceSamples surface = sampleSurface(head, skinFace, o.surfaceSpacingMm);
  const KdTree3 tree(surface.position);

  // Deterministic stride subsamples of finite points: `pts` for the refinement, `coarse` for the starts.
  auto subsample = [&cloud](std::size_t want) {
    std::vector<Eigen::Vector3d> out;
    const std::size_t n = cloud.size();
    const std::size_t m = want == 0 ? n : std::min(n, want);
    out.reserve(m);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = static_cast<std::size_t>((static_cast<unsigned long long>(k) * n) / m);
      if (std::isfinite(cloud.positions[i].squaredNorm())) out.push_back(cloud.positions[i].cast<double>());
    }
    return out;
  };
  const std::vector<Eigen::Vector3d> pts = subsample(o.samplePoints);
  const std::vector<Eigen::Vector3d> coarse = subsample(std::min(o.samplePoints, o.coarsePoints));

  // Head centre (world, initial transform): rotations and scalings of the starts keep it fixed.
  const Sim s0 = fromTransform(head.transform);
  Eigen::Vector3d blo = head.mesh.vertices.front().cast<double>(), bhi = blo;
  for (const auto& v : head.mesh.vertices) {
    blo = blo.cwiseMin(v.cast<double>());
    bhi = bhi.cwiseMax(v.cast<double>());
  }
  // Starting positions: the head's own transform, and (multiStart) one aligned to the cloud's top.
  std::vector<Sim> positions{s0};
  if (o.multiStart && !coarse.empty()) {
    // Robust top: the 99th percentile of y; the cranium region: cloud points within 120 mm below it.
    std::vector<double> ys(coarse.size());
    for (std::size_t i = 0; i < coarse.size(); ++i) ys[i] = coarse[i].y();
    const std::size_t k = static_cast<std::size_t>(0.99 * static_cast<double>(ys.size() - 1));
    std::nth_element(ys.begin(), ys.begin() + static_cast<std::ptrdiff_t>(k), ys.end());
    const double cloudTop = ys[k];
    Eigen::Vector3d cloudCentre = Eigen::Vector3d::Zero();
    std::size_t cnt = 0;
    for (const auto& p : coarse)
      if (p.y() > cloudTop - 120 && p.y() <= cloudTop) cloudCentre += p, ++cnt;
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
      if (shift.norm() > 1.0) positions.push_back(s);
    }
  }
  std::vector<Sim> starts;
  for (const Sim& base : positions) {
    const Eigen::Vector3d centre = base.apply(0.5 * (blo + bhi));
    std::vector<Eigen::Matrix3d> rotations{Eigen::Matrix3d::Identity()};
    if (o.multiStart)
      for (double sign : {-1.0, 1.0}) {
        rotations.push_back(Eigen::AngleAxisd(sign * o.startYawDeg * kPi / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix());
        rotations.push_back(Eigen::AngleAxisd(sign * o.startPitchDeg * kPi / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix());
      }
    std::vector<double> scales{1.0};
    if (o.multiStart && o.estimateScale) scales = {1.0, 1.0 - o.startScaleStep, 1.0 + o.startScaleStep};
    for (const auto& Rq : rotations)
      for (double k : scales) {
        // world' = k * Rq * (world - centre) + centre
        Sim s;
        s.s = k * base.s;
        s.R = Rq * base.R;
        s.t = k * (Rq * (base.t - centre)) + centre;
        starts.push_back(s);
      }
  }

  auto motion = [&](const Sim& a, const Sim& b) {
    double mx = 0;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p((c & 1) ? bhi.x() : blo.x(), (c & 2) ? bhi.y() : blo.y(), (c & 4) ? bhi.z() : blo.z());
      mx = std::max(mx, (a.apply(p) - b.apply(p)).norm());
    }
    return mx;
  };

  // Balanced trimming: skin points straddle the surface while hair lies only outside it, so keep
  // every skin pair inside the surface and only as many of the outside pairs (the closest ones) as
  // there are inside pairs, times balanceRatio.
  auto balance = [&](Matcher& m) {
    if (!(o.balanceRatio > 0)) return;
    std::vector<Pair> outside;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < m.distance.size(); ++i) {
      if (!std::isfinite(m.distance[i])) continue;
      if (m.signedDistance[i] < 0) ++inside;
      else outside.push_back({m.signedDistance[i], static_cast<std::uint32_t>(i)});
    }
    const std::size_t keep = static_cast<std::size_t>(o.balanceRatio * static_cast<double>(inside));
    if (keep >= outside.size()) return;
    auto less = [](const Pair& x, const Pair& y) { return x.distance < y.distance || (x.distance == y.distance && x.index < y.index); };
    std::nth_element(outside.begin(), outside.begin() + static_cast<std::ptrdiff_t>(keep), outside.end(), less);
    for (std::size_t k = keep; k < outside.size(); ++k) m.distance[outside[k].index] = std::numeric_limits<float>::infinity();
  };

  // Trimmed similarity ICP from `sim` over `points`: the cap shrinks geometrically from capBegin to
  // capEnd over shrinkIterations, then iterates until converged. Scores inliers within capEnd.
  auto runIcp = [&](Sim sim, const std::vector<Eigen::Vector3d>& points, int iterations, float capBegin,
                    float capEnd, int shrinkIterations, bool adaptive, double progressBegin, double progressEnd) {
    Matcher matcher{surface, tree, o.surfaceSpacingMm, points, {}, {}, {}, {}, {}};
    const float ratio = std::pow(capEnd / capBegin, 1.f / static_cast<float>(std::max(1, shrinkIterations)));
    float cap = capBegin;
    StartResult res;
    int it = 0;
    for (; it < iterations; ++it) {
      progress.checkCancelled();
      progress.report(progressBegin + (progressEnd - progressBegin) * it / iterations, "fitting the head");
      matcher.match(sim, cap);
      std::vector<std::uint32_t> kept = keptPairs(matcher.distance, o.trimFraction);
      if (adaptive) {
        std::vector<float> trimmed(matcher.distance.size(), std::numeric_limits<float>::infinity());
        for (std::uint32_t i : kept) trimmed[i] = matcher.distance[i];
        matcher.distance.swap(trimmed);
        balance(matcher);
        kept = keptPairs(matcher.distance, 0.f);
      }
      if (kept.size() < std::max<std::size_t>(o.minPairs, 4)) break;
      Eigen::Matrix3Xd src(3, kept.size()), dst(3, kept.size());
      for (std::size_t k = 0; k < kept.size(); ++k) {
        src.col(static_cast<Eigen::Index>(k)) = matcher.closest[kept[k]];
        dst.col(static_cast<Eigen::Index>(k)) = points[kept[k]];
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
    matcher.match(sim, capEnd);
    if (adaptive) balance(matcher);
    double sum = 0;
    std::size_t in = 0;
    for (float d : matcher.distance)
      if (std::isfinite(d)) sum += double(d) * d, ++in;
    res.sim = sim;
    res.iterations = it;
    res.inliers = in;
    res.rms = in ? std::sqrt(sum / static_cast<double>(in)) : 0;
    res.valid = in >= std::min<std::size_t>(o.minPairs, points.size()) && sim.s >= o.minScale && sim.s <= o.maxScale;
    return res;
  };

  // Coarse: every start on the small subsample; the best few are refined on the full subsample.
  const int nStarts = static_cast<int>(starts.size());
  std::vector<StartResult> coarseResults(starts.size());
  for (int si = 0; si < nStarts; ++si) {
    coarseResults[si] = runIcp(starts[si], coarse, o.coarseIterations, o.initialPairDistanceMm, o.coarsePairDistanceMm,
                               o.coarseIterations * 2 / 3, false, 0.6 * si / nStarts, 0.6 * (si + 1) / nStarts);
  }
  std::vector<int> order(starts.size());
  std::iota(order.begin(), order.end(), 0);
  auto better = [&](const StartResult& a, const StartResult& b) {
    if (a.valid != b.valid) return a.valid;
    if (a.inliers != b.inliers) return a.inliers > b.inliers;
    return a.rms < b.rms;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return better(coarseResults[a], coarseResults[b]); });
  const int refine = std::min<int>(nStarts, std::max(1, o.refinedStarts));
  std::vector<StartResult> results(refine);
  for (int k = 0; k < refine; ++k) {
    results[k] = runIcp(coarseResults[order[k]].sim, pts, o.iterations, o.coarsePairDistanceMm, o.finalPairDistanceMm,
                        o.capShrinkIterations, true, 0.6 + 0.4 * k / refine, 0.6 + 0.4 * (k + 1) / refine);
    results[k].iterations += coarseResults[order[k]].iterations;
  }

  int best = -1;
  for (int k = 0; k < refine; ++k)
    if (results[k].valid && (best < 0 || better(results[k], results[best]))) best = k;
  if (best < 0)
    throwInputError(kWhat, "no placement of the head matches the cloud (fewer than " + std::to_string(o.minPairs) +
                               " face/neck points within " + std::to_string(o.finalPairDistanceMm) +
                               " mm; likely cause: the cloud is in other units than mm, far from the "
                               "head's position, or contains no face, neck or shoulders)");
  const StartResult& r = results[best];
  HeadFitResult out;
  out.transform = toTransform(r.sim);
  out.fitted = head;
  out.fitted.transform = out.transform;
  out.rmsMm = static_cast<float>(r.rms);
  out.inliers = r.inliers;
  out.inlierFraction = pts.empty() ? 0.f : static_cast<float>(r.inliers) / static_cast<float>(pts.size());
  out.iterations = r.iterations;
  out.starts = nStarts;
  progress.report(1.0, "fitting the head");
  return out;
}

}  // namespace hairdig
