#include "algorithms/polystrip/Polystrips.h"

#include "algorithms/common/KdTree.h"
#include "model/Error.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hairdig {

float Polystrip::lengthMm() const {
  float l = 0;
  for (std::size_t i = 1; i < center.size(); ++i) l += (center[i] - center[i - 1]).norm();
  return l;
}

Vec3f Polystrip::vertex(std::size_t i, int j) const {
  if (j == 0) return center[i] - leftWidthMm * binormal[i];
  if (j == 2) return center[i] + rightWidthMm * binormal[i];
  return center[i];
}

namespace {

Vec3f tangentAt(const std::vector<Vec3f>& c, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, c.size() - 1);
  const Vec3f d = c[b] - c[a];
  const float n = d.norm();
  return n > 1e-6f ? Vec3f(d / n) : Vec3f::UnitY();
}

// Outward normal of the closest outer-surface point: -grad of the inside distance.
Vec3f surfaceNormal(const ScalarGrid& inside, const Vec3f& p, const Vec3f& fallbackCentre) {
  const float h = inside.voxelSize();
  const Vec3f g(inside.sample(p + Vec3f(h, 0, 0)) - inside.sample(p - Vec3f(h, 0, 0)),
                inside.sample(p + Vec3f(0, h, 0)) - inside.sample(p - Vec3f(0, h, 0)),
                inside.sample(p + Vec3f(0, 0, h)) - inside.sample(p - Vec3f(0, 0, h)));
  const float n = g.norm();
  if (n > 1e-4f) return -g / n;
  const Vec3f d = p - fallbackCentre;
  return d.norm() > 1e-6f ? Vec3f(d.normalized()) : Vec3f::UnitZ();
}

// Fills binormal / normal of a strip from its centre curve and the surface.
void frame(Polystrip& s, const ScalarGrid& inside, const Vec3f& centre) {
  s.binormal.resize(s.center.size());
  s.normal.resize(s.center.size());
  Vec3f prevB = Vec3f::Zero();
  for (std::size_t i = 0; i < s.center.size(); ++i) {
    const Vec3f t = tangentAt(s.center, i);
    Vec3f n = surfaceNormal(inside, s.center[i], centre);
    n = n - n.dot(t) * t;
    if (n.norm() < 1e-3f) n = t.unitOrthogonal();
    n.normalize();
    Vec3f b = t.cross(n).normalized();
    if (i > 0 && b.dot(prevB) < 0) {  // keep a consistent side along the strip
      b = -b;
      n = -n;
    }
    s.binormal[i] = b;
    s.normal[i] = n;
    prevB = b;
  }
}

}  // namespace

Polystrip averagePolystrips(const Polystrip& a, const Polystrip& b, std::size_t samples) {
  Polystrip out;
  const std::vector<Vec3f> ca = a.center.size() == samples ? a.center : resamplePolyline(a.center, samples);
  const std::vector<Vec3f> cb = b.center.size() == samples ? b.center : resamplePolyline(b.center, samples);
  auto resampleDir = [&](const std::vector<Vec3f>& dirs) {
    std::vector<Vec3f> r(samples);
    for (std::size_t i = 0; i < samples; ++i) {
      const float t = float(i) / float(samples - 1) * float(dirs.size() - 1);
      const std::size_t k = std::min(std::size_t(t), dirs.size() - 2);
      const float f = t - float(k);
      r[i] = (dirs[k] * (1 - f) + dirs[k + 1] * f);
    }
    return r;
  };
  const auto ba = resampleDir(a.binormal), bb = resampleDir(b.binormal);
  const auto na = resampleDir(a.normal), nb = resampleDir(b.normal);
  out.center.resize(samples);
  out.binormal.resize(samples);
  out.normal.resize(samples);
  const float sign = (ba[samples / 2].dot(bb[samples / 2]) < 0) ? -1.f : 1.f;
  for (std::size_t i = 0; i < samples; ++i) {
    out.center[i] = 0.5f * (ca[i] + cb[i]);
    Vec3f bi = ba[i] + sign * bb[i];
    if (bi.norm() < 1e-4f) bi = ba[i];
    out.binormal[i] = bi.normalized();
    Vec3f ni = na[i] + sign * nb[i];
    if (ni.norm() < 1e-4f) ni = na[i];
    out.normal[i] = ni.normalized();
  }
  out.leftWidthMm = 0.5f * (a.leftWidthMm + (sign > 0 ? b.leftWidthMm : b.rightWidthMm));
  out.rightWidthMm = 0.5f * (a.rightWidthMm + (sign > 0 ? b.rightWidthMm : b.leftWidthMm));
  out.patch = true;
  return out;
}

std::vector<Polystrip> buildPolystrips(const Hairstyle& hair, const PolystripOptions& o, Progress& progress) {
  if (o.samples < 2 || o.strandSamples < 2) throw InputError("polystrips: samples must be >= 2");
  if (!(o.initialHalfWidthMm > 0) || !(o.widthStepMm > 0) || !(o.maxHalfWidthMm >= o.initialHalfWidthMm) ||
      !(o.depthToleranceMm > 0) || !(o.coverFraction > 0 && o.coverFraction <= 1) ||
      !(o.maxAngleDeg > 0 && o.maxAngleDeg <= 90))
    throw InputError("polystrips: invalid widths, tolerances or cover fraction");
  // Strands with segments, resampled for the coverage test.
  std::vector<std::size_t> ids;
  for (std::size_t s = 0; s < hair.strandCount(); ++s)
    if (hair.strandSize(s) >= 2 && hair.strandLength(s) > 1e-3f) ids.push_back(s);
  if (ids.empty()) throw InputError("polystrips: the hairstyle has no strand with two or more points");
  const std::size_t m = o.strandSamples;
  std::vector<Vec3f> pts(ids.size() * m), tans(ids.size() * m);
  std::vector<float> length(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::vector<Vec3f> r = resamplePolyline(hair.strand(ids[k]), m);
    for (std::size_t i = 0; i < m; ++i) {
      pts[k * m + i] = r[i];
      tans[k * m + i] = tangentAt(r, i);
    }
    length[k] = hair.strandLength(ids[k]);
  }
  // The outer hair surface.
  HairVolumeOptions vo;
  vo.resolution = o.surfaceResolution;
  Vec3f lo, hi;
  hair.bounds(lo, hi);
  vo.box = Eigen::AlignedBox3f(lo - Vec3f::Constant(20.f), hi + Vec3f::Constant(20.f));
  ScalarGrid inside;
  {
    SubProgress sub(progress, 0.0, 0.1, "hair surface");
    inside = insideDistance(hairOccupancy(hair, makeVolumeGrid(vo), vo, sub));
  }
  const Vec3f centre = 0.5f * (lo + hi);
  const KdTree3 tree(pts, 32);
  std::vector<std::size_t> order(ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });
  std::vector<char> removed(ids.size(), 0);
  std::size_t remaining = ids.size();
  const float cosMax = std::cos(o.maxAngleDeg * float(M_PI) / 180.f);
  const std::size_t need = std::size_t(std::ceil(o.coverFraction * float(m)));
  std::vector<Polystrip> strips;
  std::vector<int> hits;
  std::vector<char> seen(ids.size(), 0);
  std::vector<std::size_t> cand;
  std::size_t cursor = 0;
  while (remaining > 0) {
    while (removed[order[cursor]]) ++cursor;
    const std::size_t c = order[cursor];
    Polystrip s;
    s.center.assign(pts.begin() + c * m, pts.begin() + (c + 1) * m);
    if (o.samples != m) s.center = resamplePolyline(hair.strand(ids[c]), o.samples);
    frame(s, inside, centre);
    const std::size_t rows = s.center.size();
    // Candidate strands near the centre curve.
    cand.clear();
    const float reach = o.maxHalfWidthMm + o.depthToleranceMm + 1.f;
    for (const Vec3f& q : s.center) {
      tree.radius(q, reach, hits);
      for (int h : hits) {
        const std::size_t k = std::size_t(h) / m;
        if (!removed[k] && !seen[k] && k != c) {
          seen[k] = 1;
          cand.push_back(k);
        }
      }
    }
    std::sort(cand.begin(), cand.end());
    // Per candidate: the left/right extents it needs, or "never" when it is not on the slab.
    std::vector<float> needL, needR;
    std::vector<std::size_t> candOk;
    for (std::size_t k : cand) {
      seen[k] = 0;
      std::vector<float> across;
      for (std::size_t i = 0; i < m; ++i) {
        const Vec3f& p = pts[k * m + i];
        std::size_t best = 0;
        float bestD = 1e30f;
        for (std::size_t r = 0; r < rows; ++r) {
          const float d = (p - s.center[r]).squaredNorm();
          if (d < bestD) {
            bestD = d;
            best = r;
          }
        }
        const Vec3f t = tangentAt(s.center, best);
        const Vec3f d = p - s.center[best];
        const float seg = 0.5f * (s.center[std::min(best + 1, rows - 1)] - s.center[best > 0 ? best - 1 : 0]).norm();
        if (std::abs(d.dot(t)) > seg + 0.5f) continue;
        if (std::abs(d.dot(s.normal[best])) > o.depthToleranceMm) continue;
        if (std::abs(tans[k * m + i].dot(t)) < cosMax) continue;
        across.push_back(d.dot(s.binormal[best]));
      }
      if (across.size() < need) continue;
      std::sort(across.begin(), across.end());
      // The extents that hold `need` of its points: the best window of `need` consecutive values.
      float bl = 1e30f, br = 1e30f, bestW = 1e30f;
      for (std::size_t a = 0; a + need <= across.size(); ++a) {
        const float l = std::max(0.f, -across[a]), r = std::max(0.f, across[a + need - 1]);
        if (std::max(l, r) < bestW) {
          bestW = std::max(l, r);
          bl = l;
          br = r;
        }
      }
      candOk.push_back(k);
      needL.push_back(bl);
      needR.push_back(br);
    }
    float L = o.initialHalfWidthMm, R = o.initialHalfWidthMm;
    auto covered = [&](float l, float r) {
      std::size_t n = 0;
      for (std::size_t q = 0; q < candOk.size(); ++q) n += needL[q] <= l && needR[q] <= r;
      return n;
    };
    std::size_t have = covered(L, R);
    while (true) {
      const float l2 = std::min(L + o.widthStepMm, o.maxHalfWidthMm), r2 = std::min(R + o.widthStepMm, o.maxHalfWidthMm);
      const std::size_t gl = l2 > L ? covered(l2, R) : have, gr = r2 > R ? covered(L, r2) : have;
      if (gl <= have && gr <= have) break;
      if (gl >= gr) L = l2, have = gl;
      else R = r2, have = gr;
    }
    s.leftWidthMm = L;
    s.rightWidthMm = R;
    std::size_t count = 1;
    removed[c] = 1;
    for (std::size_t q = 0; q < candOk.size(); ++q)
      if (needL[q] <= L && needR[q] <= R) {
        removed[candOk[q]] = 1;
        ++count;
      }
    s.strands = count;
    remaining -= count;
    strips.push_back(std::move(s));
    if (strips.size() % 32 == 0) {
      progress.checkCancelled();
      progress.report(0.1 + 0.9 * double(ids.size() - remaining) / double(ids.size()), "grouping strands into strips");
    }
  }
  progress.report(1.0, "polystrips");
  return strips;
}

}  // namespace hairdig
