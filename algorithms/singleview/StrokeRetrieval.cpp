#include "algorithms/singleview/StrokeRetrieval.h"

#include "algorithms/singleview/StandardHead.h"

#include "algorithms/singleview/MaskCoverage.h"
#include "model/Error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace hairdig {

namespace {

constexpr float kFar = 1e7f;

inline float pointSegmentDistance(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  const Eigen::Vector2f ab = b - a;
  const float l2 = ab.squaredNorm();
  float t = l2 > 0 ? (p - a).dot(ab) / l2 : 0.f;
  t = std::clamp(t, 0.f, 1.f);
  return (p - (a + t * ab)).norm();
}

// Strands per group box of a ProjectedDatabase example (see projectDatabase).
constexpr std::size_t kGroupStrands = 32;
// Segments per chunk box of a projected strand (see projectChunkBoxes).
constexpr std::size_t kChunkSegments = 6;

// A box distance made a safe lower bound of the float point-to-segment distances inside the box
// (their rounding stays far below this margin for coordinates of a few thousand pixels).
inline float safeLowerBound(float boxDistance) { return std::max(0.f, boxDistance * (1.f - 1e-5f) - 1e-2f); }

inline float boxDistance(const Eigen::Vector2f& p, const Eigen::Vector4f& b) {
  const float dx = std::max({b[0] - p.x(), 0.f, p.x() - b[2]});
  const float dy = std::max({b[1] - p.y(), 0.f, p.y() - b[3]});
  return std::sqrt(dx * dx + dy * dy);
}

// Morton (Z-order) code of a pixel position, 2 px cells, clamped to 2^20 cells per axis.
inline std::uint64_t mortonKey(float x, float y) {
  auto spread = [](float v) {
    std::uint64_t a = std::uint64_t(std::clamp(v * 0.5f + 262144.f, 0.f, 1048575.f));
    std::uint64_t r = 0;
    for (int bit = 0; bit < 20; ++bit) r |= ((a >> bit) & 1u) << (2 * bit);
    return r;
  };
  return spread(x) | (spread(y) << 1);
}

// A projected point that is not there (behind the camera or, with visibleStrandsOnly, hidden
// behind the head): segments touching it do not count.
inline bool absent(const Eigen::Vector2f& p) { return p.x() >= 0.5f * kFar; }

inline float minDistance(const Eigen::Vector2f& q, std::span<const Eigen::Vector2f> s, bool seg) {
  float best = std::numeric_limits<float>::infinity();
  if (seg && s.size() >= 2) {
    for (std::size_t j = 0; j + 1 < s.size(); ++j)
      if (!absent(s[j]) && !absent(s[j + 1])) best = std::min(best, pointSegmentDistance(q, s[j], s[j + 1]));
  } else {
    for (const auto& p : s) best = std::min(best, (q - p).norm());
  }
  return best;
}

// Distance from q to the polyline s plus the orientation penalty w (1 - |cos|) between the unit
// stroke tangent t and the nearest segment (w = 0: minDistance).
inline float orientedDistance(const Eigen::Vector2f& q, const Eigen::Vector2f& t, std::span<const Eigen::Vector2f> s,
                              bool seg, float w) {
  if (!(w > 0) || s.size() < 2) return minDistance(q, s, seg);
  float best = std::numeric_limits<float>::infinity();
  std::size_t at = 0;
  if (seg) {
    for (std::size_t j = 0; j + 1 < s.size(); ++j) {
      if (absent(s[j]) || absent(s[j + 1])) continue;
      const float d = pointSegmentDistance(q, s[j], s[j + 1]);
      if (d < best) best = d, at = j;
    }
  } else {
    for (std::size_t j = 0; j < s.size(); ++j) {
      const float d = (q - s[j]).norm();
      if (d < best) best = d, at = std::min(j, s.size() - 2);
    }
  }
  const Eigen::Vector2f d = s[at + 1] - s[at];
  const float n = d.norm();
  return n > 1e-6f ? best + w * (1.f - std::abs(d.dot(t)) / n) : best;
}

// Unit tangents of the stroke samples (central differences).
std::vector<Eigen::Vector2f> strokeTangents(std::span<const Eigen::Vector2f> u) {
  std::vector<Eigen::Vector2f> t(u.size(), Eigen::Vector2f::Zero());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const Eigen::Vector2f d = u[std::min(i + 1, u.size() - 1)] - u[i > 0 ? i - 1 : 0];
    if (d.norm() > 1e-6f) t[i] = d.normalized();
  }
  return t;
}

// Whether a projected strand vertex enters the reverse sum: every vertex, or (reverseInsideImage)
// only those inside the photo.
inline bool countsInReverse(const Eigen::Vector2f& p, const StrokeRetrievalOptions& o, const Eigen::Vector2f& size) {
  if (absent(p)) return false;
  return !o.reverseInsideImage || (p.x() >= 0 && p.y() >= 0 && p.x() <= size.x() && p.y() <= size.y());
}

// Atomic min on a float bound.
void lowerBound(std::atomic<float>& bound, float v) {
  float cur = bound.load(std::memory_order_relaxed);
  while (v < cur && !bound.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
  }
}

// Every point of h projected into the camera (pixels); points behind the camera, or hidden behind
// the head by marginMm when headDepth is given (matching the camera's size), get the sentinel.
std::vector<Eigen::Vector2f> projectPoints(const Hairstyle& h, const Camera& camera, const HeadDepthMap* headDepth,
                                           float marginMm) {
  if (headDepth && (headDepth->width != camera.width || headDepth->height != camera.height)) headDepth = nullptr;
  const Eigen::Matrix3f KR = (camera.K() * camera.R).cast<float>();
  const Eigen::Vector3f Kt = (camera.K() * camera.t).cast<float>();
  std::vector<Eigen::Vector2f> pts(h.pointCount());
  for (std::size_t k = 0; k < h.pointCount(); ++k) {
    const Eigen::Vector3f x = KR * h.points()[k] + Kt;
    pts[k] = x.z() > 1.f ? Eigen::Vector2f(x.x() / x.z(), x.y() / x.z()) : Eigen::Vector2f(kFar, kFar);
    if (headDepth && !absent(pts[k]) && headDepth->occluded(camera, h.points()[k], marginMm))
      pts[k] = Eigen::Vector2f(kFar, kFar);
  }
  return pts;
}

// Per strand, the boxes of its chunks of kChunkSegments consecutive segments (chunk c spans the
// points c * kChunkSegments .. min((c + 1) * kChunkSegments, size - 1), present points only);
// strand s's chunks are chunkBoxes[begin[s] .. begin[s + 1]).
void projectChunkBoxes(const Hairstyle& h, const std::vector<Eigen::Vector2f>& pts, std::vector<Eigen::Vector4f>& chunkBoxes,
                       std::vector<std::uint32_t>& begin) {
  begin.assign(h.strandCount() + 1, 0);
  chunkBoxes.clear();
  for (std::size_t s = 0; s < h.strandCount(); ++s) {
    begin[s] = std::uint32_t(chunkBoxes.size());
    const std::size_t b = h.strandBegin(s), m = h.strandSize(s);
    for (std::size_t c = 0; m >= 2 && c * kChunkSegments < m - 1; ++c) {
      Eigen::Vector4f box(kFar * 10, kFar * 10, -kFar * 10, -kFar * 10);
      for (std::size_t k = c * kChunkSegments; k <= std::min((c + 1) * kChunkSegments, m - 1); ++k) {
        const Eigen::Vector2f& p = pts[b + k];
        if (absent(p)) continue;
        box.head<2>() = box.head<2>().cwiseMin(p);
        box.tail<2>() = box.tail<2>().cwiseMax(p);
      }
      chunkBoxes.push_back(box);
    }
  }
  begin[h.strandCount()] = std::uint32_t(chunkBoxes.size());
}

}  // namespace

ProjectedDatabase projectDatabase(const HairstyleDatabase& db, const Camera& camera, const HeadDepthMap* headDepth,
                                  float occlusionMarginMm) {
  ProjectedDatabase pd;
  pd.database = &db;
  pd.camera = camera;
  pd.points.resize(db.size());
  pd.boxes.resize(db.size());
  pd.order.resize(db.size());
  pd.chunkBoxes.resize(db.size());
  pd.chunkBegin.resize(db.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, db.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t e = r.begin(); e < r.end(); ++e) {
      const Hairstyle& h = db.examples[e].strands;
      auto& pts = pd.points[e];
      auto& boxes = pd.boxes[e];
      pts = projectPoints(h, camera, headDepth, occlusionMarginMm);
      boxes.resize(h.strandCount());
      for (std::size_t s = 0; s < h.strandCount(); ++s) {
        Eigen::Vector4f b(kFar * 10, kFar * 10, -kFar * 10, -kFar * 10);
        for (std::size_t k = h.strandBegin(s); k < h.strandEnd(s); ++k) {
          if (absent(pts[k])) continue;
          b[0] = std::min(b[0], pts[k].x());
          b[1] = std::min(b[1], pts[k].y());
          b[2] = std::max(b[2], pts[k].x());
          b[3] = std::max(b[3], pts[k].y());
        }
        boxes[s] = b;
      }
      projectChunkBoxes(h, pts, pd.chunkBoxes[e], pd.chunkBegin[e]);
      // The strands in image order (Morton code of their box centres, ties by index), then one box
      // per group of kGroupStrands consecutive strands of that order (their union): spatially
      // coherent groups have tight boxes, so a query skips whole groups far from the stroke
      // (bestStrandOfExample). Strands that project nowhere go last.
      auto& order = pd.order[e];
      order.resize(h.strandCount());
      std::vector<std::uint64_t> key(h.strandCount());
      for (std::size_t s = 0; s < h.strandCount(); ++s) {
        order[s] = std::uint32_t(s);
        const Eigen::Vector4f& b = boxes[s];
        key[s] = b[0] > b[2] ? ~std::uint64_t(0) : mortonKey(0.5f * (b[0] + b[2]), 0.5f * (b[1] + b[3]));
      }
      std::sort(order.begin(), order.end(),
                [&](std::uint32_t a, std::uint32_t b) { return key[a] != key[b] ? key[a] < key[b] : a < b; });
      for (std::size_t g = 0; g < h.strandCount(); g += kGroupStrands) {
        Eigen::Vector4f u(kFar * 10, kFar * 10, -kFar * 10, -kFar * 10);
        for (std::size_t q = g; q < std::min(h.strandCount(), g + kGroupStrands); ++q) {
          u.head<2>() = u.head<2>().cwiseMin(boxes[order[q]].head<2>());
          u.tail<2>() = u.tail<2>().cwiseMax(boxes[order[q]].tail<2>());
        }
        boxes.push_back(u);
      }
    }
  });
  return pd;
}

std::vector<Eigen::Vector2f> resampleStroke(const Stroke2D& stroke, int n) {
  n = std::max(n, 2);
  std::vector<Eigen::Vector2f> out;
  if (stroke.points.empty()) return out;
  if (stroke.points.size() == 1 || stroke.length() <= 0) return std::vector<Eigen::Vector2f>(n, stroke.points.front());
  std::vector<Vec3f> p3;
  p3.reserve(stroke.points.size());
  for (const auto& p : stroke.points) p3.emplace_back(p.x(), p.y(), 0.f);
  // Drop repeated points so resamplePolyline gets a proper polyline.
  std::vector<Vec3f> clean{p3.front()};
  for (std::size_t i = 1; i < p3.size(); ++i)
    if ((p3[i] - clean.back()).norm() > 1e-6f) clean.push_back(p3[i]);
  if (clean.size() < 2) return std::vector<Eigen::Vector2f>(n, stroke.points.front());
  for (const auto& q : resamplePolyline(clean, std::size_t(n))) out.emplace_back(q.x(), q.y());
  return out;
}

double strokeStrandDistance(std::span<const Eigen::Vector2f> u, std::span<const Eigen::Vector2f> s, bool seg) {
  double d = 0;
  for (const auto& q : u) d += minDistance(q, s, seg);
  return d;
}

double strokeMatchCost(std::span<const Eigen::Vector2f> u, std::span<const Eigen::Vector2f> s,
                       const StrokeRetrievalOptions& o, const Eigen::Vector2f& imageSize) {
  double d = 0;
  const std::vector<Eigen::Vector2f> t = strokeTangents(u);
  for (std::size_t i = 0; i < u.size(); ++i) d += orientedDistance(u[i], t[i], s, o.pointToSegment, o.orientationWeightPx);
  if (o.reverseWeight > 0 && !s.empty()) {
    double r = 0;
    std::size_t n = 0;
    for (const auto& p : s)
      if (countsInReverse(p, o, imageSize)) r += minDistance(p, u, o.pointToSegment), ++n;
    if (n) d += double(o.reverseWeight) * double(u.size()) / double(n) * r;
  }
  return d;
}

namespace {

// One stroke's samples prepared for many strands: positions also as coordinate arrays (the box
// bounds of a strand, its group and its chunks, for all samples at once), tangents, the boxes of
// the stroke's chunks of kChunkSegments segments (bounds of the reverse sum's distances), scratch.
struct StrokeQuery {
  std::span<const Eigen::Vector2f> u;
  std::vector<Eigen::Vector2f> tangents;
  Eigen::ArrayXf x, y;
  std::vector<Eigen::Vector4f> chunks;
  std::vector<float> scratch;
  explicit StrokeQuery(std::span<const Eigen::Vector2f> samples) : u(samples), tangents(strokeTangents(samples)) {
    x.resize(Eigen::Index(u.size()));
    y.resize(Eigen::Index(u.size()));
    for (std::size_t i = 0; i < u.size(); ++i) x[Eigen::Index(i)] = u[i].x(), y[Eigen::Index(i)] = u[i].y();
    for (std::size_t c = 0; u.size() >= 2 && c * kChunkSegments < u.size() - 1; ++c) {
      Eigen::Vector4f box(kFar * 10, kFar * 10, -kFar * 10, -kFar * 10);
      for (std::size_t k = c * kChunkSegments; k <= std::min((c + 1) * kChunkSegments, u.size() - 1); ++k) {
        box.head<2>() = box.head<2>().cwiseMin(u[k]);
        box.tail<2>() = box.tail<2>().cwiseMax(u[k]);
      }
      chunks.push_back(box);
    }
  }
  // A safe lower bound of sum_i boxDistance(u_i, b) (vectorised; margins as safeLowerBound).
  float boxBound(const Eigen::Vector4f& b) const {
    const float d = ((b[0] - x).max(x - b[2]).max(0.f).square() + (b[1] - y).max(y - b[3]).max(0.f).square()).sqrt().sum();
    return std::max(0.f, d * (1.f - 1e-5f) - 1e-2f * float(u.size()));
  }
};

// min over the segments of polyline `line` (chunk c spanning the points c * kChunkSegments ..
// min((c + 1) * kChunkSegments, size - 1), bounds lb[c]) of the distance from q: the nearest chunk
// first, then the others whose bound is below the best so far. The value equals minDistance's.
inline float chunkedMinDistance(const Eigen::Vector2f& q, std::span<const Eigen::Vector2f> line, const float* lb,
                                std::size_t nc) {
  std::size_t first = 0;
  for (std::size_t c = 1; c < nc; ++c)
    if (lb[c] < lb[first]) first = c;
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < nc; ++k) {
    const std::size_t c = k == 0 ? first : (k <= first ? k - 1 : k);
    if (lb[c] >= best) continue;
    const std::size_t j1 = std::min((c + 1) * kChunkSegments, line.size() - 1);
    for (std::size_t j = c * kChunkSegments; j < j1; ++j)
      if (!absent(line[j]) && !absent(line[j + 1])) best = std::min(best, pointSegmentDistance(q, line[j], line[j + 1]));
  }
  return best;
}

// The forward sum of D'(U, S) (Eq. 5.1 with the orientation penalty) for strand s of example e
// into `sum`, summed over the stroke samples in order exactly as strokeMatchCost does; false as
// soon as it must exceed `limit`. With segments and no orientation penalty (the defaults) the
// strand's chunk boxes give each sample's distance a lower bound: the strand is dropped when the
// partial sum plus the bounds of the samples still to come exceeds the limit (only strands whose
// sum exceeds it), and a sample's minimum skips the chunks whose bound is not below the nearest
// segment found so far (the minimum, hence the sum, is unchanged bit for bit).
bool forwardSum(const ProjectedDatabase& pd, std::size_t e, std::size_t s, StrokeQuery& sq,
                std::span<const Eigen::Vector2f> sp, const StrokeRetrievalOptions& o, float limit, float& sum) {
  const std::span<const Eigen::Vector2f> u = sq.u;
  const std::size_t c0 = pd.chunkBegin[e][s], nc = pd.chunkBegin[e][s + 1] - c0;
  if (!o.pointToSegment || o.orientationWeightPx > 0 || sp.size() < 2 || nc == 0) {
    for (std::size_t i = 0; i < u.size(); ++i) {
      sum += orientedDistance(u[i], sq.tangents[i], sp, o.pointToSegment, o.orientationWeightPx);
      if (sum > limit) return false;
    }
    return true;
  }
  const Eigen::Vector4f* cb = pd.chunkBoxes[e].data() + c0;
  // scratch: per chunk its bound for every sample (K each), per sample the bound of the rest of
  // the sum, per sample its chunks' bounds gathered for chunkedMinDistance.
  const std::size_t K = u.size();
  std::vector<float>& lb = sq.scratch;
  lb.resize(K * nc + K + 1 + nc);
  float* rest = lb.data() + K * nc;
  float* own = rest + K + 1;
  Eigen::Map<Eigen::ArrayXf> minLb(rest, Eigen::Index(K));
  for (std::size_t c = 0; c < nc; ++c) {
    const Eigen::Vector4f& b = cb[c];
    Eigen::Map<Eigen::ArrayXf> d(lb.data() + c * K, Eigen::Index(K));
    d = (((b[0] - sq.x).max(sq.x - b[2]).max(0.f).square() + (b[1] - sq.y).max(sq.y - b[3]).max(0.f).square()).sqrt() *
             (1.f - 1e-5f) - 1e-2f).max(0.f);
    if (c == 0) minLb = d;
    else minLb = minLb.min(d);
  }
  // Suffix sums in place: rest[i] = the bounds of samples i .. K - 1.
  rest[K] = 0.f;
  for (std::size_t i = K; i-- > 0;) rest[i] += rest[i + 1];
  if (rest[0] > limit) return false;
  for (std::size_t i = 0; i < K; ++i) {
    for (std::size_t c = 0; c < nc; ++c) own[c] = lb[c * K + i];
    sum += chunkedMinDistance(u[i], sp, own, nc);
    if (sum > limit || sum + rest[i + 1] > limit) return false;
  }
  return true;
}

// The reverse sum of D'(U, S) into `sum` (added in strand order, as strokeMatchCost does); false
// as soon as it exceeds `limit`. With segments each vertex's distance to the stroke skips the
// stroke chunks whose box is not nearer than the best segment so far (same value).
bool reverseSum(StrokeQuery& sq, std::span<const Eigen::Vector2f> sp, const StrokeRetrievalOptions& o,
                const Eigen::Vector2f& imageSize, float limit, float& sum) {
  std::size_t n = 0;
  for (const auto& p : sp) n += countsInReverse(p, o, imageSize);
  if (!n) return true;
  const float scale = o.reverseWeight * float(sq.u.size()) / float(n);
  const std::size_t nc = sq.chunks.size();
  const bool chunked = o.pointToSegment && sq.u.size() >= 2 && nc > 0;
  float lb[64];
  for (const auto& p : sp) {
    if (!countsInReverse(p, o, imageSize)) continue;
    float d;
    if (chunked && nc <= 64) {
      for (std::size_t c = 0; c < nc; ++c) lb[c] = safeLowerBound(boxDistance(p, sq.chunks[c]));
      d = chunkedMinDistance(p, sq.u, lb, nc);
    } else {
      d = minDistance(p, sq.u, o.pointToSegment);
    }
    sum += scale * d;
    if (sum > limit) return false;
  }
  return true;
}

// D'(U, S) of strand s of example e into `sum` (float, summed in the order of strokeMatchCost);
// false as soon as it must exceed `limit` (its box bound, then the forward and the reverse sums).
bool strandCost(const ProjectedDatabase& pd, std::size_t e, std::size_t s, StrokeQuery& sq,
                const StrokeRetrievalOptions& o, float limit, float& sum) {
  const Hairstyle& h = pd.database->examples[e].strands;
  if (sq.boxBound(pd.boxes[e][s]) > limit) return false;
  const std::span<const Eigen::Vector2f> sp(pd.points[e].data() + h.strandBegin(s), h.strandSize(s));
  if (!forwardSum(pd, e, s, sq, sp, o, limit, sum)) return false;
  if (o.reverseWeight > 0 && !sp.empty())
    return reverseSum(sq, sp, o, Eigen::Vector2f(float(pd.camera.width), float(pd.camera.height)), limit, sum);
  return true;
}

// Best strand of example e among every step-th strand of its image order whose cost is <= the
// shared bound (strict pruning: a strand is skipped only when its partial sum exceeds the bound;
// ties go to the smaller strand index, so the visiting order does not change the answer).
RetrievalMatch bestStrandOfExample(const ProjectedDatabase& pd, std::size_t e, std::span<const Eigen::Vector2f> u,
                                   const StrokeRetrievalOptions& o, std::atomic<float>& bound, std::size_t step) {
  const Hairstyle& h = pd.database->examples[e].strands;
  const auto& boxes = pd.boxes[e];
  RetrievalMatch best;
  StrokeQuery sq(u);
  const std::size_t n = h.strandCount();
  const auto& order = pd.order[e];
  // Groups best first (by the lower bound of their box, ties by index): the best strands are met
  // early, the limit falls fast, and the first group whose bound exceeds it ends the search, since
  // every later group's bound is larger. A group's box bounds every strand of it from below, so
  // skipping groups skips only strands whose cost exceeds the limit: same result.
  std::vector<std::pair<float, std::uint32_t>> groups((n + kGroupStrands - 1) / kGroupStrands);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    groups[g] = {sq.boxBound(boxes[n + g]), std::uint32_t(g)};
  }
  std::sort(groups.begin(), groups.end());
  for (const auto& [glb, g] : groups) {
    if (glb > std::min(bound.load(std::memory_order_relaxed), float(best.cost))) break;
    for (std::size_t q = g * kGroupStrands; q < std::min(n, (g + 1) * kGroupStrands); ++q) {
      if (q % step) continue;
      const float limit = std::min(bound.load(std::memory_order_relaxed), float(best.cost));
      const std::size_t s = order[q];
      float sum = 0;
      if (!strandCost(pd, e, s, sq, o, limit, sum)) continue;
      // Ties go to the smaller strand index (the strands are visited in image order).
      if (sum < best.cost || (sum == best.cost && int(s) < best.strand)) {
        best.cost = sum;
        best.example = int(e);
        best.strand = int(s);
        lowerBound(bound, sum);
      }
    }
  }
  return best;
}

}  // namespace

namespace {

// Per example, its best strand for the stroke samples u, for every example whose cost c satisfies
// c + floor <= (1 + slack) (c* + floor), c* the best example's cost (the others are pruned:
// example = -1). Strict pruning against that limit of the running best, so the kept examples'
// costs are exact.
std::vector<RetrievalMatch> perExampleMatches(const ProjectedDatabase& pd, std::span<const Eigen::Vector2f> u,
                                              const StrokeRetrievalOptions& o, float slack, float floor) {
  const HairstyleDatabase& db = *pd.database;
  std::atomic<float> bound{std::numeric_limits<float>::infinity()};
  const float scale = 1.f + std::max(0.f, slack);
  auto limitOf = [&](float b) { return slack > 0 ? (b + floor) * scale - floor : b; };
  // A sparse pre-pass (every prePassStep-th strand) gives an achievable cost as the initial bound,
  // so the full pass prunes from its first strand; the bound is the cost of a real strand, hence
  // never below the optimum, and strict pruning keeps the answer of the full search.
  auto pass = [&](std::size_t step, std::vector<RetrievalMatch>* out) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, db.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t e = r.begin(); e < r.end(); ++e) {
        std::atomic<float> local{limitOf(bound.load(std::memory_order_relaxed))};
        RetrievalMatch m = bestStrandOfExample(pd, e, u, o, local, step);
        if (m.example >= 0) lowerBound(bound, float(m.cost));
        if (out) (*out)[e] = m;
      }
    });
  };
  if (o.prePassStep > 1) pass(std::size_t(o.prePassStep), nullptr);
  std::vector<RetrievalMatch> perExample(db.size());
  pass(1, &perExample);
  const float limit = limitOf(bound.load());
  for (auto& m : perExample)
    if (m.example >= 0 && m.cost > limit) m = RetrievalMatch{};
  return perExample;
}

RetrievalMatch bestOf(const std::vector<RetrievalMatch>& perExample, int samples) {
  RetrievalMatch out;
  for (const auto& m : perExample)
    if (m.example >= 0 && m.cost < out.cost) out = m;   // examples in order: ties keep the first
  out.samples = samples;
  return out;
}

}  // namespace

RetrievalMatch retrieveExample(const ProjectedDatabase& pd, const Stroke2D& stroke, const StrokeRetrievalOptions& o) {
  if (!pd.database || pd.database->empty()) throw InputError("hairstyle database: it holds no example");
  if (stroke.points.empty()) throw InputError("strokes: a stroke has no point");
  const std::vector<Eigen::Vector2f> u = resampleStroke(stroke, o.strokeSamples);
  return bestOf(perExampleMatches(pd, u, o, 0.f, 0.f), int(u.size()));
}

std::vector<RetrievalMatch> retrieveExamples(const ProjectedDatabase& pd, std::span<const Stroke2D> strokes,
                                             const StrokeRetrievalOptions& o, const MaskCells* mask,
                                             const HeadDepthMap* headDepth) {
  std::vector<RetrievalMatch> out;
  out.reserve(strokes.size());
  const bool joint = strokes.size() > 1 && o.consistencyWeight > 0 && o.candidateSlack > 0;
  if (!joint) {
    for (const auto& s : strokes) out.push_back(retrieveExample(pd, s, o));
    return out;
  }
  if (!pd.database || pd.database->empty()) throw InputError("hairstyle database: it holds no example");
  const std::size_t K = strokes.size(), E = pd.database->size();
  std::vector<std::vector<Eigen::Vector2f>> u(K);
  std::vector<std::vector<RetrievalMatch>> per(K);
  std::vector<double> best(K);
  for (std::size_t k = 0; k < K; ++k) {
    if (strokes[k].points.empty()) throw InputError("strokes: a stroke has no point");
    u[k] = resampleStroke(strokes[k], o.strokeSamples);
    per[k] = perExampleMatches(pd, u[k], o, o.candidateSlack, o.consistencyFloorPx * float(u[k].size()));
    best[k] = bestOf(per[k], int(u[k].size())).cost;
  }
  // Normalised cost of example e for stroke j, (c + s0) / (best_j + s0), truncated at
  // consistencyCap (an example that misses one stroke entirely is not ruled out by it).
  const double cap = std::max(1.0, double(o.consistencyCap));
  auto ratio = [&](std::size_t j, double c) {
    const double s0 = double(o.consistencyFloorPx) * double(u[j].size());
    return std::min(cap, (c + s0) / (best[j] + s0));
  };
  // Candidates of every stroke, and their costs on the other strokes (computed where retrieval
  // pruned them, up to the truncation).
  std::vector<std::pair<std::size_t, std::size_t>> need;   // (stroke j, example e)
  std::vector<std::uint8_t> candidate(E, 0);
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t e = 0; e < E; ++e) candidate[e] |= per[k][e].example >= 0;
  for (std::size_t j = 0; j < K; ++j)
    for (std::size_t e = 0; e < E; ++e)
      if (candidate[e] && per[j][e].example < 0) need.emplace_back(j, e);
  std::vector<double> extra(need.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, need.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const auto [j, e] = need[i];
      const double s0 = double(o.consistencyFloorPx) * double(u[j].size());
      std::atomic<float> limit{float(cap * (best[j] + s0) - s0)};
      const RetrievalMatch m = bestStrandOfExample(pd, e, u[j], o, limit, 1);
      extra[i] = m.example >= 0 ? m.cost : std::numeric_limits<double>::infinity();
    }
  });
  // Mask coverage of the candidates: the share of hair cells they leave empty plus their spill.
  std::vector<double> uncovered(E, 0.0);
  if (mask && o.coverageWeight > 0.f) {
    std::vector<int> ids;
    for (std::size_t e = 0; e < E; ++e)
      if (candidate[e]) ids.push_back(int(e));
    const std::vector<MaskCoverage> cov = examplesMaskCoverage(pd, ids, *mask, headDepth);
    for (std::size_t q = 0; q < ids.size(); ++q) uncovered[std::size_t(ids[q])] = 1.0 - cov[q].coverage + cov[q].spill;
  }
  std::vector<std::vector<double>> cost(K, std::vector<double>(E, std::numeric_limits<double>::infinity()));
  for (std::size_t j = 0; j < K; ++j)
    for (std::size_t e = 0; e < E; ++e)
      if (per[j][e].example >= 0) cost[j][e] = per[j][e].cost;
  for (std::size_t i = 0; i < need.size(); ++i) cost[need[i].first][need[i].second] = extra[i];
  for (std::size_t k = 0; k < K; ++k) {
    double bestScore = std::numeric_limits<double>::infinity();
    RetrievalMatch chosen;
    for (std::size_t e = 0; e < E; ++e) {
      if (per[k][e].example < 0) continue;
      double others = 0;
      for (std::size_t j = 0; j < K; ++j)
        if (j != k) others += ratio(j, cost[j][e]);
      const double score = ratio(k, cost[k][e]) + double(o.consistencyWeight) * others / double(K - 1) +
                           double(o.coverageWeight) * uncovered[e];
      if (score < bestScore) bestScore = score, chosen = per[k][e];
    }
    chosen.samples = int(u[k].size());
    out.push_back(chosen);
  }
  return out;
}

std::vector<double> exampleConsensusCosts(const ProjectedDatabase& pd, std::span<const Stroke2D> strokes,
                                          std::span<const int> examples, const StrokeRetrievalOptions& o,
                                          float excessCapPx) {
  if (!pd.database) throw InputError("hairstyle database: none given");
  const std::size_t K = strokes.size(), E = examples.size();
  for (const int e : examples)
    if (e < 0 || std::size_t(e) >= pd.database->size()) throw InputError("consensus cost: an example is not in the database");
  std::vector<std::vector<Eigen::Vector2f>> u(K);
  for (std::size_t k = 0; k < K; ++k) {
    if (strokes[k].points.empty()) throw InputError("strokes: a stroke has no point");
    u[k] = resampleStroke(strokes[k], o.strokeSamples);
  }
  std::vector<double> cost(K * E, std::numeric_limits<double>::infinity());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, K * E, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      std::atomic<float> bound{std::numeric_limits<float>::infinity()};
      const RetrievalMatch m = bestStrandOfExample(pd, std::size_t(examples[i % E]), u[i / E], o, bound, 1);
      if (m.example >= 0) cost[i] = m.cost / double(u[i / E].size());
    }
  });
  std::vector<double> out(E, 0.0);
  for (std::size_t k = 0; k < K; ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < E; ++e) best = std::min(best, cost[k * E + e]);
    for (std::size_t e = 0; e < E; ++e) {
      const double c = cost[k * E + e];
      out[e] += !std::isfinite(c) ? c : std::isfinite(best) ? std::min(c - best, double(excessCapPx)) : 0.0;
    }
  }
  for (auto& v : out) v = K ? v / double(K) : 0.0;
  return out;
}

double exampleStrokeCost(const Hairstyle& h, const Camera& camera, const Stroke2D& stroke,
                         const StrokeRetrievalOptions& o, const HeadDepthMap* headDepth) {
  const std::vector<Eigen::Vector2f> u = resampleStroke(stroke, o.strokeSamples);
  const std::vector<Eigen::Vector2f> pts = projectPoints(h, camera, headDepth, o.occlusionMarginMm);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < h.strandCount(); ++s)
    if (h.strandSize(s) > 0)
      best = std::min(best, strokeMatchCost(u, {pts.data() + h.strandBegin(s), h.strandSize(s)}, o,
                                            Eigen::Vector2f(float(camera.width), float(camera.height))));
  return best;
}

void validateStrokes(std::span<const Stroke2D> strokes, int width, int height, const std::string& name) {
  if (strokes.empty()) throwInputError(name, "no stroke: draw at least one guide stroke from root to tip");
  const float tol = 2.f;
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    const Stroke2D& s = strokes[k];
    const std::string which = "stroke " + std::to_string(k);
    if (s.points.size() < 2) throwInputError(name, which + " has fewer than 2 points");
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const auto& p = s.points[i];
      if (!p.allFinite()) throwInputError(name, which + " point " + std::to_string(i) + " is not finite");
      if (p.x() < -tol || p.y() < -tol || p.x() > width - 1 + tol || p.y() > height - 1 + tol)
        throwInputError(name, which + " point " + std::to_string(i) + " (" + std::to_string(p.x()) + ", " +
                                  std::to_string(p.y()) + ") lies outside the " + std::to_string(width) + "x" +
                                  std::to_string(height) + " photo");
    }
    if (s.length() < 5.f) throwInputError(name, which + " is shorter than 5 pixels");
  }
}

}  // namespace hairdig
