#include "algorithms/common/StrandMetrics.h"

#include "algorithms/common/KdTree.h"
#include "algorithms/common/MeshDistance.h"
#include "model/Error.h"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <string>

namespace hairdig {

namespace {

using Vec3 = Eigen::Vector3f;
using Mask = std::uint64_t;

// The points (and tangents) of the strands with >= 2 points.
struct OrientedPoints {
  std::vector<Vec3> positions;
  std::vector<Vec3> tangents;
};

OrientedPoints orientedPoints(const Hairstyle& style) {
  const std::vector<Vec3> tangents = strandTangents(style);
  OrientedPoints out;
  out.positions.reserve(style.pointCount());
  out.tangents.reserve(style.pointCount());
  for (std::size_t s = 0; s < style.strandCount(); ++s) {
    if (style.strandSize(s) < 2) continue;
    for (std::size_t i = style.strandBegin(s); i < style.strandEnd(s); ++i) {
      out.positions.push_back(style.points()[i]);
      out.tangents.push_back(tangents[i]);
    }
  }
  return out;
}

struct Criteria {
  std::vector<float> dist2;   // squared distance limit per threshold
  std::vector<float> cosMin;  // |cos| must exceed this per threshold
  float maxDistance = 0;
  Mask all = 0;
};

Criteria makeCriteria(const std::vector<EvalThreshold>& ts) {
  Criteria c;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    c.dist2.push_back(ts[k].distanceMm * ts[k].distanceMm);
    // angle < a  <=>  |cos| > cos(a) for angles in [0, 90].
    c.cosMin.push_back(ts[k].angleDeg >= 90.f ? -1.f : std::cos(ts[k].angleDeg * std::numbers::pi_v<float> / 180.f));
    c.maxDistance = std::max(c.maxDistance, ts[k].distanceMm);
    c.all |= Mask(1) << k;
  }
  return c;
}

// Which thresholds (bits) a query point (q, tangent t) satisfies against a target set.
// `hint` is a target index to try first (the match of the previous point along the query's
// strand; consecutive strand points usually match consecutive target points): the target points
// hint-1 .. hint+2 are tested directly and the KD-tree walk only runs when some threshold is still
// unmatched. On return, hint holds the closest matching target point (or -1). Any match proves a
// threshold, so the answer does not depend on the hint, only the work does.
Mask matchMask(const KdTree3& tree, const std::vector<Vec3>& tangents, const Criteria& c, const Vec3& q,
               const Vec3& t, int& hint) {
  Mask found = 0;
  const std::size_t n = c.dist2.size();
  const auto& targets = tree.points();
  float bestD2 = std::numeric_limits<float>::infinity();
  int best = -1;
  auto test = [&](int idx, float d2) {
    const float cosAbs = std::abs(t.dot(tangents[static_cast<std::size_t>(idx)]));
    bool any = false;
    for (std::size_t k = 0; k < n; ++k)
      if (d2 <= c.dist2[k] && cosAbs > c.cosMin[k]) {
        found |= Mask(1) << k;
        any = true;
      }
    if (any && d2 < bestD2) bestD2 = d2, best = idx;
  };
  if (hint >= 0) {
    const int lo = std::max(hint - 1, 0), hi = std::min(hint + 2, int(targets.size()) - 1);
    for (int j = lo; j <= hi; ++j) test(j, (targets[static_cast<std::size_t>(j)] - q).squaredNorm());
  }
  if (found != c.all) {
    float r = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (!(found >> k & 1)) r = std::max(r, c.dist2[k]);
    tree.visitRadius(q, std::sqrt(r), [&](int idx, float d2) -> float {
      test(idx, d2);
      if (found == c.all) return -1.f;
      float r2 = 0;
      for (std::size_t k = 0; k < n; ++k)
        if (!(found >> k & 1)) r2 = std::max(r2, c.dist2[k]);
      return r2;
    });
  }
  hint = best;
  return found;
}

// Counts per threshold of query points that find a match. Queries are processed in fixed blocks
// (sequential inside a block so the hint follows the strand, blocks in parallel), in chunks so
// progress is reported and cancellation polled.
std::vector<std::size_t> countMatches(const KdTree3& tree, const std::vector<Vec3>& targetTangents,
                                      const Criteria& c, const std::vector<Vec3>& queries,
                                      const std::vector<Vec3>& queryTangents, Progress& progress,
                                      double from, double to, const char* stage) {
  std::vector<Mask> masks(queries.size(), 0);
  constexpr std::size_t kBlock = 256;
  const std::size_t chunk = kBlock * 256;
  for (std::size_t begin = 0; begin < queries.size(); begin += chunk) {
    progress.checkCancelled();
    progress.report(from + (to - from) * double(begin) / double(queries.size()), stage);
    const std::size_t end = std::min(queries.size(), begin + chunk);
    const std::size_t blocks = (end - begin + kBlock - 1) / kBlock;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const auto& r) {
      for (std::size_t b = r.begin(); b != r.end(); ++b) {
        int hint = -1;
        const std::size_t i0 = begin + b * kBlock, i1 = std::min(end, i0 + kBlock);
        for (std::size_t i = i0; i < i1; ++i)
          masks[i] = matchMask(tree, targetTangents, c, queries[i], queryTangents[i], hint);
      }
    });
  }
  std::vector<std::size_t> counts(c.dist2.size(), 0);
  for (Mask m : masks)
    for (std::size_t k = 0; k < counts.size(); ++k) counts[k] += (m >> k) & 1;
  return counts;
}

double ratio(std::size_t num, std::size_t den) { return den == 0 ? 0.0 : double(num) / double(den); }

// Exact decimal of a float option ("2" / "0.1"), so JSON shows the value the user typed.
double shortestDouble(float f) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, f);
  return std::stod(std::string(buf, res.ptr));
}

void validate(const EvalOptions& o) {
  auto bad = [](const std::string& what) { throw InputError("evaluation options: " + what); };
  if (o.thresholds.empty()) bad("at least one threshold is needed");
  if (o.thresholds.size() > 64) bad("at most 64 thresholds are supported");
  for (const auto& t : o.thresholds) {
    if (!(t.distanceMm > 0) || !std::isfinite(t.distanceMm)) bad("threshold distance must be a positive number of mm");
    if (!(t.angleDeg > 0) || !(t.angleDeg <= 180)) bad("threshold angle must be in (0, 180] degrees");
  }
  if (!(o.rootDistanceMm >= 0) || !std::isfinite(o.rootDistanceMm)) bad("root distance must be >= 0 mm");
  if (!(o.lengthBinMm > 0) || !std::isfinite(o.lengthBinMm)) bad("length bin must be a positive number of mm");
  if (o.rootPlaneNeighbours < 1) bad("root plane neighbours must be >= 1");
  if (!(o.insideToleranceMm >= 0) || !std::isfinite(o.insideToleranceMm)) bad("inside tolerance must be >= 0 mm");
  if (o.visible) {
    if (o.visible->hasOrientations() && o.visible->orientations.size() != o.visible->size())
      bad("visible cloud has a wrong number of orientations");
    for (const auto& p : o.visible->positions)
      if (!p.allFinite()) bad("visible cloud has a non-finite point");
  }
}

// Distance of p to the surface sampled by the roots (see header).
float distanceToRootSurface(const KdTree3& roots, const Vec3& p, int k) {
  std::vector<int> idx;
  std::vector<float> dist;
  roots.knn(p, k, idx, dist);
  if (idx.empty()) return std::numeric_limits<float>::infinity();
  float d = dist[0];
  if (idx.size() < 3) return d;
  Vec3 c = Vec3::Zero();
  for (int i : idx) c += roots.point(i);
  c /= float(idx.size());
  Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
  float spread = 0;
  for (int i : idx) {
    const Vec3 e = roots.point(i) - c;
    cov += e * e.transpose();
    spread = std::max(spread, e.norm());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
  if (eig.info() != Eigen::Success) return d;
  // A degenerate (collinear) neighbourhood has no plane: keep the point distance.
  if (eig.eigenvalues()(1) <= 1e-6f * std::max(eig.eigenvalues()(2), 1e-12f)) return d;
  const Vec3 n = eig.eigenvectors().col(0);
  const Vec3 e = p - c;
  const float normal = std::abs(n.dot(e));
  const float lateral = (e - n * n.dot(e)).norm();
  if (lateral <= spread) d = std::min(d, normal);
  return d;
}

TriangleMesh scalpSubmesh(const HeadModel& head, const TriangleMesh& world) {
  if (!head.hasScalp()) return world;
  TriangleMesh out;
  std::vector<int> remap(world.vertices.size(), -1);
  for (std::size_t f = 0; f < world.faces.size(); ++f) {
    if (!head.isScalpFace(int(f))) continue;
    Eigen::Vector3i face;
    for (int j = 0; j < 3; ++j) {
      const int v = world.faces[f][j];
      if (remap[v] < 0) {
        remap[v] = int(out.vertices.size());
        out.vertices.push_back(world.vertices[v]);
      }
      face[j] = remap[v];
    }
    out.faces.push_back(face);
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3f> strandTangents(const Hairstyle& style) {
  std::vector<Vec3> t(style.pointCount(), Vec3::Zero());
  const auto& p = style.points();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, style.strandCount(), 256), [&](const auto& r) {
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      const std::size_t b = style.strandBegin(s), e = style.strandEnd(s);
      if (e - b < 2) continue;
      for (std::size_t i = b; i < e; ++i) {
        const Vec3 d = p[std::min(i + 1, e - 1)] - p[i > b ? i - 1 : b];
        const float len = d.norm();
        if (len > 0) t[i] = d / len;
      }
    }
  });
  return t;
}

double lengthHistogramDistance(const Hairstyle& a, const Hairstyle& b, float binMm) {
  auto histogram = [binMm](const Hairstyle& s, std::size_t& total) {
    std::map<long long, std::size_t> h;
    total = 0;
    for (std::size_t i = 0; i < s.strandCount(); ++i) {
      if (s.strandSize(i) < 2) continue;
      const double bin = std::floor(double(s.strandLength(i)) / binMm);
      ++h[std::isfinite(bin) ? static_cast<long long>(std::clamp(bin, -1e15, 1e15)) : -1];
      ++total;
    }
    return h;
  };
  std::size_t na = 0, nb = 0;
  const auto ha = histogram(a, na), hb = histogram(b, nb);
  if (na == 0 && nb == 0) return 0.0;
  if (na == 0 || nb == 0) return 1.0;
  std::map<long long, double> diff;
  for (const auto& [bin, c] : ha) diff[bin] += double(c) / double(na);
  for (const auto& [bin, c] : hb) diff[bin] -= double(c) / double(nb);
  double l1 = 0;
  for (const auto& [bin, d] : diff) l1 += std::abs(d);
  return std::min(1.0, 0.5 * l1);
}

EvalResult evaluateStrands(const Hairstyle& pred, const Hairstyle& truth, const EvalOptions& options,
                           Progress& progress) {
  validate(options);
  progress.report(0.0, "preparing evaluation");
  const Criteria criteria = makeCriteria(options.thresholds);

  OrientedPoints P, T;
  tbb::parallel_invoke([&] { P = orientedPoints(pred); }, [&] { T = orientedPoints(truth); });
  progress.checkCancelled();

  std::unique_ptr<KdTree3> predTree, truthTree;
  // Leaves of 32 points suit radius walks over tens of neighbours (faster than small leaves).
  tbb::parallel_invoke([&] { predTree = std::make_unique<KdTree3>(P.positions, 32); },
                       [&] { truthTree = std::make_unique<KdTree3>(T.positions, 32); });
  progress.checkCancelled();

  const auto precisionHits =
      countMatches(*truthTree, T.tangents, criteria, P.positions, P.tangents, progress, 0.05, 0.45,
                   "matching predicted points");
  const auto recallHits = countMatches(*predTree, P.tangents, criteria, T.positions, T.tangents, progress, 0.45,
                                       0.85, "matching truth points");

  std::optional<std::vector<std::size_t>> visibleHits;
  std::size_t visibleCount = 0;
  if (options.visible) {
    const PointCloud& vis = *options.visible;
    visibleCount = vis.size();
    std::vector<Vec3> vt(vis.size(), Vec3::Zero());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vis.size(), 512), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        if (vis.hasOrientations() && vis.orientations[i].allFinite() && vis.orientations[i].norm() > 0) {
          vt[i] = vis.orientations[i].normalized();
        } else {
          const int j = truthTree->nearest(vis.positions[i]);
          if (j >= 0) vt[i] = T.tangents[static_cast<std::size_t>(j)];
        }
      }
    });
    visibleHits = countMatches(*predTree, P.tangents, criteria, vis.positions, vt, progress, 0.85, 0.9,
                               "matching visible truth points");
  }

  EvalResult result;
  result.strands = pred.strandCount();
  result.points = pred.pointCount();
  for (std::size_t k = 0; k < options.thresholds.size(); ++k) {
    ThresholdScores s;
    s.t = options.thresholds[k];
    s.precision = ratio(precisionHits[k], P.positions.size());
    s.recall = ratio(recallHits[k], T.positions.size());
    s.f1 = (s.precision + s.recall) > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
    if (visibleHits) s.recallVisible = ratio((*visibleHits)[k], visibleCount);
    result.thresholds.push_back(s);
  }

  // Rooted strands.
  progress.checkCancelled();
  progress.report(0.9, "checking roots");
  std::vector<Vec3> predRoots;
  for (std::size_t s = 0; s < pred.strandCount(); ++s)
    if (pred.strandSize(s) >= 2) predRoots.push_back(pred.root(s));
  std::vector<std::uint8_t> rooted(predRoots.size(), 0);
  std::unique_ptr<MeshDistance> headDistance;
  TriangleMesh headWorld;
  if (options.head && !options.head->mesh.empty()) headWorld = options.head->worldMesh();
  TriangleMesh scalp;
  if (!headWorld.empty() && options.rootedAgainstHeadScalp) scalp = scalpSubmesh(*options.head, headWorld);
  if (!scalp.empty()) {
    const MeshDistance scalpDistance(scalp);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, predRoots.size(), 256), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
        rooted[i] = scalpDistance.unsignedDistance(predRoots[i]) <= options.rootDistanceMm;
    });
  } else {
    std::vector<Vec3> truthRoots;
    for (std::size_t s = 0; s < truth.strandCount(); ++s)
      if (truth.strandSize(s) >= 2) truthRoots.push_back(truth.root(s));
    const KdTree3 rootTree(std::move(truthRoots));
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, predRoots.size(), 256), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i)
        rooted[i] = distanceToRootSurface(rootTree, predRoots[i], options.rootPlaneNeighbours) <= options.rootDistanceMm;
    });
  }
  std::size_t rootedCount = 0;
  for (auto r : rooted) rootedCount += r;
  result.rootedFraction = ratio(rootedCount, predRoots.size());

  // Points inside the head.
  if (!headWorld.empty()) {
    progress.checkCancelled();
    progress.report(0.93, "checking points inside the head");
    const MeshDistance head(headWorld);
    Vec3 lo = headWorld.vertices.front(), hi = lo;
    for (const auto& v : headWorld.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    std::vector<std::uint8_t> inside(P.positions.size(), 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, P.positions.size(), 1024), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        const Vec3& p = P.positions[i];
        // Outside the bounding box means outside the mesh; skip the exact test.
        if ((p.array() <= lo.array()).any() || (p.array() >= hi.array()).any()) continue;
        inside[i] = head.inside(p) && head.unsignedDistance(p) > options.insideToleranceMm;
      }
    });
    std::size_t n = 0;
    for (auto v : inside) n += v;
    result.insideHeadFraction = ratio(n, P.positions.size());
    result.insideHeadKnown = true;
  }

  result.lengthHistogramDistance = lengthHistogramDistance(pred, truth, options.lengthBinMm);
  progress.report(1.0, "evaluation done");
  return result;
}

nlohmann::ordered_json evalResultToJson(const EvalResult& r) {
  auto number = [](float f) -> nlohmann::ordered_json {
    if (std::isfinite(f) && f == std::floor(f) && std::abs(f) < 1e9f) return static_cast<long long>(f);
    return shortestDouble(f);
  };
  nlohmann::ordered_json thresholds = nlohmann::ordered_json::array();
  for (const auto& s : r.thresholds) {
    nlohmann::ordered_json t;
    t["distance_mm"] = number(s.t.distanceMm);
    t["angle_deg"] = number(s.t.angleDeg);
    t["precision"] = s.precision;
    t["recall"] = s.recall;
    t["recall_visible"] = s.recallVisible ? nlohmann::ordered_json(*s.recallVisible) : nlohmann::ordered_json(nullptr);
    t["f1"] = s.f1;
    thresholds.push_back(std::move(t));
  }
  nlohmann::ordered_json j;
  j["thresholds"] = std::move(thresholds);
  j["rooted_fraction"] = r.rootedFraction;
  j["inside_head_fraction"] = r.insideHeadFraction;
  j["length_histogram_distance"] = r.lengthHistogramDistance;
  j["strands"] = r.strands;
  j["points"] = r.points;
  return j;
}

}  // namespace hairdig
