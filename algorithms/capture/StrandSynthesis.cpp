#include "algorithms/capture/StrandSynthesis.h"

#include "algorithms/common/OrientationField.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/ScalpSampler.h"
#include "algorithms/common/StrandGrower.h"
#include "algorithms/scene/HeadNarrowBandGrid.h"
#include "model/Log.h"

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace hairdig {

namespace {

float sampleOrOutside(const ScalarGrid& sdf, const Vec3f& p) {
  int x, y, z;
  if (!sdf.cellOf(p, x, y, z)) return 1e9f;
  return sdf.sample(p);
}

struct Member {
  int cover = 0;
  std::vector<Vec3f> pts;
  std::vector<int> idx;
  int iMin = 0, iMax = 0;
  Vec3f dir = Vec3f::Zero();
  float length = 0;
};

int nearestIndex(const std::vector<Vec3f>& poly, const Vec3f& p, float* d2 = nullptr) {
  int best = 0;
  float bd = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const float d = (poly[i] - p).squaredNorm();
    if (d < bd) {
      bd = d;
      best = static_cast<int>(i);
    }
  }
  if (d2) *d2 = bd;
  return best;
}

Vec3f radialNormal(const Vec3f& p, const Vec3f& centre) {
  const Vec3f r = p - centre;
  return r.norm() > 1e-6f ? Vec3f(r.normalized()) : Vec3f::UnitY();
}

Vec3f spanDirection(const Vec3f& tangent, const Vec3f& normal) {
  Vec3f s = tangent.cross(normal);
  if (s.norm() < 1e-6f) s = tangent.unitOrthogonal();
  return s.normalized();
}

struct ClusterOut {
  std::vector<std::pair<int, std::int8_t>> orientation;  // member cover, +1 / -1
  std::vector<Ribbon> ribbons;
  std::vector<Wisp> wisps;
  std::size_t dropped = 0;
};

// 1. The cluster's member covers mapped onto the example E (resampled about every 2 mm, each
// sample's nearest example index, oriented along the example); orientation receives the signs.
std::vector<Member> mappedMembers(const Hairstyle& cover, const StrandCluster& cl,
                                  std::vector<std::pair<int, std::int8_t>>& orientation) {
  const std::vector<Vec3f>& E = cl.examplePoints;
  std::vector<Member> mem;
  for (int c : cl.covers) {
    const auto s = cover.strand(static_cast<std::size_t>(c));
    if (s.size() < 2) continue;
    Member m;
    m.cover = c;
    m.length = cover.strandLength(static_cast<std::size_t>(c));
    const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(m.length / 2.f) + 1, 2, 200);
    m.pts = resamplePolyline(s, k);
    for (const auto& p : m.pts) m.idx.push_back(nearestIndex(E, p));
    const bool reversed = m.idx.back() < m.idx.front();
    if (reversed) {
      std::reverse(m.pts.begin(), m.pts.end());
      std::reverse(m.idx.begin(), m.idx.end());
    }
    orientation.push_back({c, static_cast<std::int8_t>(reversed ? -1 : 1)});
    m.iMin = *std::min_element(m.idx.begin(), m.idx.end());
    m.iMax = *std::max_element(m.idx.begin(), m.idx.end());
    m.dir = (m.pts.back() - m.pts.front());
    m.dir = m.dir.norm() > 0 ? Vec3f(m.dir.normalized()) : Vec3f::UnitY();
    mem.push_back(std::move(m));
  }
  return mem;
}

// 2. Ribbons: longest member first, joined by the unused members overlapping its example interval,
// within ribbonAngleDeg of its direction and ribbonDistanceMm of it on average.
std::vector<Ribbon> memberRibbons(int ci, const std::vector<Member>& mem, const ScalpSurface& scalp,
                                  const StrandSynthesisOptions& o) {
  std::vector<Ribbon> ribbons;
  std::vector<int> order(mem.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return mem[a].length > mem[b].length; });
  std::vector<std::uint8_t> used(mem.size(), 0);
  const float cosA = std::cos(o.ribbonAngleDeg * 3.14159265f / 180.f);
  for (int a : order) {
    if (used[a]) continue;
    used[a] = 1;
    const Member& cm = mem[static_cast<std::size_t>(a)];
    Ribbon r;
    r.cluster = ci;
    r.covers.push_back(cm.cover);
    float maxOff = 0;
    for (int b : order) {
      if (used[b]) continue;
      const Member& om = mem[static_cast<std::size_t>(b)];
      if (om.iMax < cm.iMin || om.iMin > cm.iMax) continue;
      if (om.dir.dot(cm.dir) < cosA) continue;
      double sum = 0;
      for (const auto& p : om.pts) {
        float d2 = 0;
        nearestIndex(cm.pts, p, &d2);
        sum += std::sqrt(d2);
      }
      const float mean = static_cast<float>(sum / om.pts.size());
      if (mean > o.ribbonDistanceMm) continue;
      used[b] = 1;
      r.covers.push_back(om.cover);
      maxOff = std::max(maxOff, mean);
    }
    r.iMin = cm.iMin;
    r.iMax = cm.iMax;
    r.width = std::clamp(2.f * maxOff, o.minWidthMm, o.maxWidthMm);
    r.centre = r.iMax > r.iMin ? resamplePolyline(cm.pts, static_cast<std::size_t>(r.iMax - r.iMin + 1))
                               : std::vector<Vec3f>{cm.pts[cm.pts.size() / 2]};
    r.span = spanDirection(cm.dir, radialNormal(r.centre[r.centre.size() / 2], scalp.headCentre()));
    ribbons.push_back(std::move(r));
  }
  return ribbons;
}

// 3. Subsets of non-overlapping ribbons by weighted interval scheduling (weight: the interval
// length, plus 1e4 for a ribbon in no subset yet), until every ribbon is in one.
std::vector<std::vector<int>> ribbonSubsets(const std::vector<Ribbon>& ribbons) {
  const int nr = static_cast<int>(ribbons.size());
  std::vector<int> byEnd(static_cast<std::size_t>(nr));
  std::iota(byEnd.begin(), byEnd.end(), 0);
  std::stable_sort(byEnd.begin(), byEnd.end(), [&](int a, int b) {
    return ribbons[static_cast<std::size_t>(a)].iMax < ribbons[static_cast<std::size_t>(b)].iMax;
  });
  std::vector<std::uint8_t> inSubset(static_cast<std::size_t>(nr), 0);
  std::vector<std::vector<int>> subsets;
  while (true) {
    bool left = false;
    for (auto f : inSubset) left = left || !f;
    if (!left) break;
    std::vector<double> best(static_cast<std::size_t>(nr) + 1, 0.0);
    std::vector<int> prev(static_cast<std::size_t>(nr), 0);
    std::vector<std::uint8_t> take(static_cast<std::size_t>(nr) + 1, 0);
    for (int j = 0; j < nr; ++j) {
      const Ribbon& rj = ribbons[static_cast<std::size_t>(byEnd[j])];
      int p = j;  // number of ribbons (in byEnd order) ending before rj starts
      while (p > 0 && ribbons[static_cast<std::size_t>(byEnd[p - 1])].iMax >= rj.iMin) --p;
      prev[static_cast<std::size_t>(j)] = p;
      const double w = (rj.iMax - rj.iMin + 1) + (inSubset[static_cast<std::size_t>(byEnd[j])] ? 0.0 : 1e4);
      const double withJ = w + best[static_cast<std::size_t>(p)];
      if (withJ > best[static_cast<std::size_t>(j)]) {
        best[static_cast<std::size_t>(j) + 1] = withJ;
        take[static_cast<std::size_t>(j) + 1] = 1;
      } else {
        best[static_cast<std::size_t>(j) + 1] = best[static_cast<std::size_t>(j)];
      }
    }
    std::vector<int> sub;
    for (int j = nr; j > 0;) {
      if (take[static_cast<std::size_t>(j)]) {
        sub.push_back(byEnd[static_cast<std::size_t>(j - 1)]);
        j = prev[static_cast<std::size_t>(j - 1)];
      } else {
        --j;
      }
    }
    std::reverse(sub.begin(), sub.end());
    bool fresh = false;
    for (int r : sub) {
      fresh = fresh || !inSubset[static_cast<std::size_t>(r)];
      inSubset[static_cast<std::size_t>(r)] = 1;
    }
    if (!fresh) break;
    subsets.push_back(std::move(sub));
  }
  return subsets;
}

// 4-5. The wisp of one ribbon subset: the example connected through the ribbons' centres
// (WispConnection), cut maxTipExtension samples after the last matched one, rooted at the last
// sample before the first match within rootSnapMm of the scalp (else the closest); false when the
// root is farther than maxRootGapMm from the scalp or fewer than two samples follow it.
bool subsetWisp(int ci, const std::vector<int>& sub, const std::vector<Ribbon>& ribbons, const std::vector<Vec3f>& E,
                const ScalpSurface& scalp, const StrandSynthesisOptions& o, Wisp& w) {
  const int n = static_cast<int>(E.size());
  w.cluster = ci;
  w.ribbons = sub;
  std::vector<Vec3f> target(E.size(), Vec3f::Zero());
  std::vector<std::uint8_t> fixed(E.size(), 0);
  for (int ri : sub) {
    const Ribbon& r = ribbons[static_cast<std::size_t>(ri)];
    w.width = std::max(w.width, r.width);
    for (int i = r.iMin; i <= r.iMax; ++i) {
      target[static_cast<std::size_t>(i)] = r.centre[static_cast<std::size_t>(std::min<int>(i - r.iMin, static_cast<int>(r.centre.size()) - 1))];
      fixed[static_cast<std::size_t>(i)] = 1;
    }
  }
  w.centreline = connectWisp(E, target, fixed, o.connection);
  w.matched = fixed;
  int first = n, last = -1;
  for (int i = 0; i < n; ++i)
    if (fixed[static_cast<std::size_t>(i)]) {
      first = std::min(first, i);
      last = std::max(last, i);
      ++w.matchedSamples;
    }
  if (o.maxTipExtension >= 0 && last + 1 + o.maxTipExtension < n) {
    const std::size_t keep = static_cast<std::size_t>(last + 1 + o.maxTipExtension);
    w.centreline.resize(keep);
    w.matched.resize(keep);
  }
  const int nk = static_cast<int>(w.centreline.size());
  w.span.resize(w.centreline.size());
  for (int i = 0; i < nk; ++i) {
    const Vec3f t = (w.centreline[static_cast<std::size_t>(std::min(i + 1, nk - 1))] -
                     w.centreline[static_cast<std::size_t>(std::max(i - 1, 0))]);
    w.span[static_cast<std::size_t>(i)] =
        spanDirection(t.norm() > 0 ? Vec3f(t.normalized()) : Vec3f::UnitY(),
                      radialNormal(w.centreline[static_cast<std::size_t>(i)], scalp.headCentre()));
  }
  int rootIdx = -1, closest = 0;
  float closestD = std::numeric_limits<float>::infinity();
  for (int i = std::min(first, n - 1); i >= 0; --i) {
    float d = 0;
    scalp.nearest(w.centreline[static_cast<std::size_t>(i)], &d);
    if (d <= o.rootSnapMm) {
      rootIdx = i;
      break;
    }
    if (d < closestD) {
      closestD = d;
      closest = i;
    }
  }
  if (rootIdx < 0) rootIdx = closest;
  float gap = 0;
  const int si = scalp.nearest(w.centreline[static_cast<std::size_t>(rootIdx)], &gap);
  if (gap > o.maxRootGapMm || nk - rootIdx < 2) return false;
  w.rootIndex = rootIdx;
  w.root = scalp.positions()[static_cast<std::size_t>(si)];
  return true;
}

ClusterOut synthesizeCluster(int ci, const Hairstyle& cover, const StrandCluster& cl, const ScalpSurface& scalp,
                             const StrandSynthesisOptions& o) {
  ClusterOut out;
  const std::vector<Vec3f>& E = cl.examplePoints;
  if (E.size() < 2) return out;
  const std::vector<Member> mem = mappedMembers(cover, cl, out.orientation);
  out.ribbons = memberRibbons(ci, mem, scalp, o);
  for (const auto& sub : ribbonSubsets(out.ribbons)) {
    Wisp w;
    if (subsetWisp(ci, sub, out.ribbons, E, scalp, o, w)) out.wisps.push_back(std::move(w));
    else ++out.dropped;
  }
  return out;
}

// Tangent samples of a polyline (central differences), direction multiplied by sign.
void addTangents(std::span<const Vec3f> s, float sign, float w, std::vector<Vec3f>& pos, std::vector<Vec3f>& dir,
                 std::vector<float>& wt) {
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n; ++i) {
    const Vec3f t = s[static_cast<std::size_t>(std::min(i + 1, n - 1))] - s[static_cast<std::size_t>(std::max(i - 1, 0))];
    const float len = t.norm();
    if (!(len > 1e-6f)) continue;
    pos.push_back(s[static_cast<std::size_t>(i)]);
    dir.push_back(sign * t / len);
    wt.push_back(w);
  }
}

// Step 6, cover-anchored strands (see the header): every oriented cover strand, extended backwards
// through the reversed flow field until it stops at the head; kept when it stopped within
// rootSnapMm of the scalp (then rooted on the nearest scalp point) and, when at least
// extendTipsWhenRootedAtLeast covers were rooted, extended forwards from its tip through the field.
// Cover order; deterministic.
struct AnchoredCovers {
  std::vector<std::vector<Vec3f>> rooted;    // scalp root first
  std::vector<std::vector<Vec3f>> unrooted;  // backward extension stopped away from the scalp
};

AnchoredCovers coverAnchoredStrands(const Hairstyle& cover, const std::vector<std::int8_t>& sign,
                                    const OrientationField& field, const GrowInputs& gi,
                                    const StrandGrowerOptions& go, const ScalpSurface& scalp,
                                    const StrandSynthesisOptions& o,
                                    std::size_t extendTipsWhenRootedAtLeast) {
  OrientationField back = field;
  for (auto& d : back.direction.data()) d = -d;
  GrowInputs bi = gi;
  bi.field = &back;
  StrandGrowerOptions po = go;
  po.minLengthMm = 0.f;
  po.resampleTo = 0;
  std::vector<std::size_t> ids;
  std::vector<std::vector<Vec3f>> oriented;
  for (std::size_t c = 0; c < cover.strandCount(); ++c) {
    if (sign[c] == 0 || cover.strandSize(c) < 2 || cover.strandLength(c) < o.minStrandLengthMm) continue;
    const auto s = cover.strand(c);
    std::vector<Vec3f> pts(s.begin(), s.end());
    if (sign[c] < 0) std::reverse(pts.begin(), pts.end());
    ids.push_back(c);
    oriented.push_back(std::move(pts));
  }
  const std::size_t n = oriented.size();
  std::vector<GrowSeed> backSeeds(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = oriented[k];
    backSeeds[k] = {p.front(), Vec3f(-(p[1] - p[0]).normalized())};
  }
  NullProgress quiet;
  std::vector<std::size_t> fromBack;
  const Hairstyle backs = growStrands(bi, backSeeds, po, quiet, &fromBack);
  std::vector<int> backOf(n, -1);
  for (std::size_t s = 0; s < fromBack.size(); ++s) backOf[fromBack[s]] = static_cast<int>(s);
  std::vector<std::vector<Vec3f>> out(n);
  std::vector<std::uint8_t> rooted(n, 0);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t k) {
    std::vector<Vec3f> pts;
    if (backOf[k] >= 0) {
      const auto b = backs.strand(static_cast<std::size_t>(backOf[k]));
      pts.assign(b.rbegin(), b.rend() - 1);  // reversed, without the seed (= the cover's first sample)
    }
    const Vec3f end = pts.empty() ? oriented[k].front() : pts.front();
    float gap = 0;
    const int si = scalp.nearest(end, &gap);
    rooted[k] = si >= 0 && gap <= o.rootSnapMm;
    if (rooted[k]) pts.insert(pts.begin(), scalp.positions()[static_cast<std::size_t>(si)]);
    pts.insert(pts.end(), oriented[k].begin(), oriented[k].end());
    out[k] = std::move(pts);
  });
  const std::size_t rootedCount = static_cast<std::size_t>(std::count(rooted.begin(), rooted.end(), std::uint8_t(1)));
  if (rootedCount >= extendTipsWhenRootedAtLeast) {
    std::vector<GrowSeed> tipSeeds(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& p = oriented[k];
      tipSeeds[k] = {p.back(), Vec3f((p.back() - p[p.size() - 2]).normalized())};
    }
    std::vector<std::size_t> fromTip;
    const Hairstyle tips = growStrands(gi, tipSeeds, po, quiet, &fromTip);
    for (std::size_t s = 0; s < fromTip.size(); ++s) {
      const auto t = tips.strand(s);
      auto& pts = out[fromTip[s]];
      pts.insert(pts.end(), t.begin() + 1, t.end());
    }
  }
  AnchoredCovers a;
  for (std::size_t k = 0; k < n; ++k)
    if (out[k].size() >= 2) (rooted[k] ? a.rooted : a.unrooted).push_back(std::move(out[k]));
  return a;
}

// Unrooted cover-anchored bodies joined onto rooted strands: the rooted sample nearest to the
// body's first sample within coverJoinMm whose tangent is within coverJoinDeg of the body's start
// direction; the result is that strand's prefix followed by the body. Body order; deterministic.
std::vector<std::vector<Vec3f>> joinToRooted(const std::vector<std::vector<Vec3f>>& bodies,
                                             const std::vector<std::vector<Vec3f>>& rooted,
                                             const StrandSynthesisOptions& o) {
  std::vector<Vec3f> pts;
  std::vector<std::pair<int, int>> ref;
  for (std::size_t s = 0; s < rooted.size(); ++s)
    for (std::size_t i = 1; i + 1 < rooted[s].size(); i += 2) {
      pts.push_back(rooted[s][i]);
      ref.push_back({static_cast<int>(s), static_cast<int>(i)});
    }
  std::vector<std::vector<Vec3f>> out(bodies.size());
  if (pts.empty()) return {};
  const KdTree3 tree(pts, 16);
  const float cosJ = std::cos(o.coverJoinDeg * 3.14159265f / 180.f), r2 = o.coverJoinMm * o.coverJoinMm;
  tbb::parallel_for(std::size_t(0), bodies.size(), [&](std::size_t b) {
    const auto& body = bodies[b];
    const Vec3f d0 = (body[1] - body[0]).normalized();
    int best = -1;
    float bestD = std::numeric_limits<float>::infinity();
    tree.visitRadius(body.front(), o.coverJoinMm, [&](int j, float d2) {
      if (d2 > r2 || d2 > bestD || (d2 == bestD && j > best)) return r2;
      const auto [s, i] = ref[static_cast<std::size_t>(j)];
      const auto& st = rooted[static_cast<std::size_t>(s)];
      const Vec3f t = st[static_cast<std::size_t>(i + 1)] - st[static_cast<std::size_t>(i - 1)];
      if (t.norm() > 1e-6f && t.normalized().dot(d0) >= cosJ) bestD = d2, best = j;
      return r2;
    });
    if (best < 0) return;
    const auto [s, i] = ref[static_cast<std::size_t>(best)];
    const auto& st = rooted[static_cast<std::size_t>(s)];
    std::vector<Vec3f> p(st.begin(), st.begin() + i + 1);
    p.insert(p.end(), body.begin(), body.end());
    out[b] = std::move(p);
  });
  std::vector<std::vector<Vec3f>> kept;
  for (auto& p : out)
    if (!p.empty()) kept.push_back(std::move(p));
  return kept;
}

// The directed samples of the flow field (position, unit direction, weight), and the turned hair
// point orientations the wisp-axis field of curly hair is built from.
struct FieldSamples {
  std::vector<Vec3f> pos, dir;
  std::vector<float> wt;
  std::vector<Vec3f> axisPos, axisDir;
};

// Cover strands of no cluster: the sign the oriented samples near them agree on (else: the end
// nearer the scalp is the root); 0 for clustered covers and single-point strands.
std::vector<std::int8_t> unclusteredCoverSigns(const Hairstyle& cover, const SynthesisResult& res,
                                               const ScalpSurface& scalp, const FieldSamples& f,
                                               const KdTree3* tree, const StrandSynthesisOptions& o) {
  const std::size_t nc = cover.strandCount();
  std::vector<std::int8_t> sign(nc, 0);
  tbb::parallel_for(std::size_t(0), nc, [&](std::size_t c) {
    if (res.coverDirection[c] != 0 || cover.strandSize(c) < 2) return;
    const auto s = cover.strand(c);
    double vote = 0;
    if (tree) {
      for (std::size_t i = 0; i < s.size(); i += 2) {
        float d = 0;
        const int j = tree->nearest(s[i], &d);
        if (j < 0 || d > o.orientReachMm) continue;
        const Vec3f t = s[std::min(i + 1, s.size() - 1)] - s[i == 0 ? 0 : i - 1];
        vote += double(f.wt[static_cast<std::size_t>(j)]) * t.dot(f.dir[static_cast<std::size_t>(j)]);
      }
    }
    if (vote == 0) {
      float d0 = 0, d1 = 0;
      scalp.nearest(s.front(), &d0);
      scalp.nearest(s.back(), &d1);
      vote = d1 >= d0 ? 1 : -1;
    }
    sign[c] = vote > 0 ? 1 : -1;
  });
  return sign;
}

// Hair points (sign-ambiguous orientations): the sign of the nearest oriented sample, else "away
// from the scalp and down" as hair grows; zero for invalid points (or all, without point weight).
std::vector<Vec3f> directedHairPoints(std::span<const Vec3f> hairPos, std::span<const Vec3f> hairDir,
                                      const ScalpSurface& scalp, const FieldSamples& f, const KdTree3* tree,
                                      const StrandSynthesisOptions& o) {
  const std::size_t np = std::min(hairPos.size(), hairDir.size());
  std::vector<Vec3f> pointDir(np, Vec3f::Zero());
  if (o.pointFieldWeight > 0)
    tbb::parallel_for(std::size_t(0), np, [&](std::size_t i) {
      const Vec3f& d = hairDir[i];
      if (!d.allFinite() || d.norm() < 0.5f || !hairPos[i].allFinite()) return;
      float dist = 0;
      const int j = tree ? tree->nearest(hairPos[i], &dist) : -1;
      Vec3f ref;
      if (j >= 0 && dist <= o.orientReachMm) {
        ref = f.dir[static_cast<std::size_t>(j)];
      } else {
        const int sj = scalp.nearest(hairPos[i]);
        ref = scalp.normals()[static_cast<std::size_t>(sj)] - scalp.up();
      }
      pointDir[i] = d.normalized() * (d.dot(ref) >= 0.f ? 1.f : -1.f);
    });
  return pointDir;
}

// Curly hair (HelicalDetail): the directed hair points turned back onto their wisp axes.
void addWispAxisSamples(std::span<const Vec3f> hairPos, const std::vector<Vec3f>& pointDir, const ScalpSurface& scalp,
                        const SynthesisResult& res, const StrandSynthesisOptions& o, FieldSamples& f) {
  std::vector<Vec3f> normals;
  for (std::size_t i = 0; i < pointDir.size(); ++i) {
    if (pointDir[i].squaredNorm() == 0.f) continue;
    Vec3f n = hairPos[i] - scalp.headCentre();
    if (o.fillTowardsAxis && n.dot(scalp.up()) < 0.f) n -= n.dot(scalp.up()) * scalp.up();
    f.axisPos.push_back(hairPos[i]);
    f.axisDir.push_back(pointDir[i]);
    normals.push_back(n);
  }
  f.axisDir = turnToWispAxes(f.axisDir, normals, res.helix, o.helical.axisTurnDeg);
}

// The captured samples of the field: the clustered covers, then the unclustered covers with the
// signs found for them (written into coverSign), then the directed hair points.
FieldSamples capturedSamples(const Hairstyle& cover, const SynthesisResult& res, const ScalpSurface& scalp,
                             const StrandSynthesisOptions& o, std::span<const Vec3f> hairPos,
                             std::span<const Vec3f> hairDir, std::vector<std::int8_t>& coverSign) {
  FieldSamples f;
  for (std::size_t c = 0; c < cover.strandCount(); ++c)
    if (res.coverDirection[c] != 0) addTangents(cover.strand(c), float(res.coverDirection[c]), 1.f, f.pos, f.dir, f.wt);
  const std::size_t nc = cover.strandCount();
  coverSign.assign(res.coverDirection.begin(), res.coverDirection.end());
  const std::size_t oriented = f.pos.size();
  std::unique_ptr<KdTree3> tree;
  if (oriented > 0) tree = std::make_unique<KdTree3>(std::span<const Vec3f>(f.pos.data(), oriented), 16);
  const std::vector<std::int8_t> sign = unclusteredCoverSigns(cover, res, scalp, f, tree.get(), o);
  const std::vector<Vec3f> pointDir = directedHairPoints(hairPos, hairDir, scalp, f, tree.get(), o);
  if (res.helix.curly && o.helical.axisVoxelMm > 0.f) addWispAxisSamples(hairPos, pointDir, scalp, res, o, f);
  for (std::size_t c = 0; c < nc; ++c)
    if (sign[c] != 0) {
      addTangents(cover.strand(c), float(sign[c]), o.unclusteredFieldWeight, f.pos, f.dir, f.wt);
      coverSign[c] = sign[c];
    }
  for (std::size_t i = 0; i < pointDir.size(); ++i)
    if (pointDir[i].squaredNorm() > 0.f) {
      f.pos.push_back(hairPos[i]);
      f.dir.push_back(pointDir[i]);
      f.wt.push_back(o.pointFieldWeight);
    }
  return f;
}

// Wisps fill the gaps of the captured data only: their samples farther than wispGapMm from any
// captured sample (where the example's structure connects ribbons and leads to the scalp).
void addWispGapSamples(const std::vector<Wisp>& wisps, const StrandSynthesisOptions& o, FieldSamples& f) {
  std::vector<Vec3f> wp, wd;
  std::vector<float> ww;
  for (const Wisp& w : wisps) {
    std::vector<Vec3f> line{w.root};
    line.insert(line.end(), w.centreline.begin() + w.rootIndex, w.centreline.end());
    addTangents(line, 1.f, o.wispFieldWeight, wp, wd, ww);
  }
  std::vector<std::uint8_t> gap(wp.size(), 1);
  if (!f.pos.empty()) {
    const KdTree3 captured(f.pos, 16);
    tbb::parallel_for(std::size_t(0), wp.size(), [&](std::size_t i) {
      float d = 0;
      captured.nearest(wp[i], &d);
      gap[i] = d > o.wispGapMm ? 1 : 0;
    });
  }
  for (std::size_t i = 0; i < wp.size(); ++i)
    if (gap[i]) {
      f.pos.push_back(wp[i]);
      f.dir.push_back(wd[i]);
      f.wt.push_back(ww[i]);
    }
}

// Curly hair (HelicalDetail): the cells no captured sample reached take a field of the wisp AXES.
// The scan sees the outer half of each curl, whose tangents all lean one way off the axis (on
// average by atan(4 r / P), about the outward normal, against the handedness); diffused inwards
// they would steer the hidden parts ~45 degrees off the axes. The hair points' orientations turned
// back by that angle about their radial normal and averaged on axisVoxelMm cells estimate the
// axes.
OrientationField withWispAxisField(const OrientationField& curlField, const FieldSamples& f,
                                   const Eigen::AlignedBox3f& box, const OrientationFieldOptions& fo,
                                   const SynthesisResult& res, const StrandSynthesisOptions& o) {
  NullProgress quiet;
  OrientationFieldOptions ao = fo;
  ao.voxelMm = o.helical.axisVoxelMm;
  const OrientationField axisField = buildOrientationField(f.axisPos, f.axisDir, {}, box, ao, quiet);
  OrientationField combinedField = curlField;
  const VectorGrid& cg = combinedField.direction;
  auto& cd = combinedField.direction.data();
  const auto& dens = curlField.density.data();
  tbb::parallel_for(0, cg.nz(), [&](int z) {
    for (int y = 0; y < cg.ny(); ++y)
      for (int x = 0; x < cg.nx(); ++x) {
        const std::size_t c = cg.index(x, y, z);
        if (dens[c] > o.helical.axisMaxDensity) continue;
        const Vec3f d = axisField.sample(cg.cellCenter(x, y, z));
        if (d.squaredNorm() > 0.f) cd[c] = d;
      }
  });
  logDebug("synthesis: axis field from ", f.axisPos.size(), " turned hair points (",
           wispAxisTurnDeg(res.helix, o.helical.axisTurnDeg), " degrees)");
  return combinedField;
}

// Head signed distance on a grid: a narrow band (scene/HeadNarrowBandGrid) wide enough for every
// test made with it (the clearance push, the growth's head test, the fill into the head: all
// within a few voxels of the surface); +-band beyond it.
ScalarGrid headSdfGrid(const HeadDistance& head, const StrandSynthesisOptions& o) {
  const float band = std::max(3.f * o.headVoxelMm, o.headClearanceMm + 2.f * o.headVoxelMm);
  return headNarrowBandGrid(head.head().worldMesh(), o.headVoxelMm, band).distance;
}

// The cells holding a sample, each filled towards the head centre (towards the vertical axis below
// it: the hidden layers of hanging hair) up to fillDepthMm or into the head.
std::vector<std::uint8_t> filledSampleCells(const VectorGrid& g, const std::vector<Vec3f>& pos,
                                            const ScalpSurface& scalp, const ScalarGrid& headSdf,
                                            const StrandSynthesisOptions& o) {
  const int nx = g.nx(), ny = g.ny(), nz = g.nz();
  std::vector<std::uint8_t> seed(g.size(), 0);
  const Vec3f centre = scalp.headCentre();
  const Vec3f up = scalp.up();
  for (const auto& p : pos) {
    int x, y, z;
    if (g.cellOf(p, x, y, z)) seed[g.index(x, y, z)] = 1;
  }
  std::vector<std::uint8_t> filled = seed;
  const float step = 0.5f * o.fieldVoxelMm;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        if (!seed[g.index(x, y, z)]) continue;
        const Vec3f c = g.cellCenter(x, y, z);
        Vec3f toCentre = centre - c;
        if (o.fillTowardsAxis && toCentre.dot(up) > 0.f) toCentre -= toCentre.dot(up) * up;
        const float dist = toCentre.norm();
        if (dist < 1e-3f) continue;
        const Vec3f u = toCentre / dist;
        for (float t = step; t <= std::min(o.fillDepthMm, dist); t += step) {
          const Vec3f q = c + t * u;
          int qx, qy, qz;
          if (!g.cellOf(q, qx, qy, qz)) break;
          filled[g.index(qx, qy, qz)] = 1;
          if (sampleOrOutside(headSdf, q) < 0.f) break;
        }
      }
  return filled;
}

// Hair volume: the filled sample cells dilated by a ball of volumeRadiusMm.
ScalarGrid hairVolume(const VectorGrid& g, const std::vector<std::uint8_t>& filled, const StrandSynthesisOptions& o) {
  const int nx = g.nx(), ny = g.ny(), nz = g.nz();
  ScalarGrid occupancy(nx, ny, nz, g.origin(), g.voxelSize(), 0.f);
  const int k = static_cast<int>(std::ceil(o.volumeRadiusMm / o.fieldVoxelMm));
  std::vector<std::array<int, 3>> offsets;
  for (int dz = -k; dz <= k; ++dz)
    for (int dy = -k; dy <= k; ++dy)
      for (int dx = -k; dx <= k; ++dx)
        if (float(dx * dx + dy * dy + dz * dz) * o.fieldVoxelMm * o.fieldVoxelMm <=
            o.volumeRadiusMm * o.volumeRadiusMm + 1e-3f)
          offsets.push_back({dx, dy, dz});
  tbb::parallel_for(0, nz, [&](int z) {
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        bool in = filled[g.index(x, y, z)] != 0;
        for (std::size_t q = 0; q < offsets.size() && !in; ++q) {
          const int xx = x + offsets[q][0], yy = y + offsets[q][1], zz = z + offsets[q][2];
          in = g.inside(xx, yy, zz) && filled[g.index(xx, yy, zz)];
        }
        if (in) occupancy.at(x, y, z) = 1.f;
      }
  });
  return occupancy;
}

// Keeps n evenly spaced elements of v (all when there are no more).
void thinTo(std::vector<std::vector<Vec3f>>& v, std::size_t n) {
  if (v.size() <= n) return;
  std::vector<std::vector<Vec3f>> sub;
  sub.reserve(n);
  for (std::size_t k = 0; k < n; ++k) sub.push_back(std::move(v[k * v.size() / n]));
  v = std::move(sub);
}

double observedShare(const std::vector<std::uint8_t>& obs) {
  return double(std::count(obs.begin(), obs.end(), std::uint8_t(1))) / double(std::max<std::size_t>(1, obs.size()));
}

// The strands kept so far (root first) with, for scalp-grown ones, the observation flags the
// selection computed (else empty).
struct KeptStrands {
  std::vector<std::vector<Vec3f>> pts;
  std::vector<std::vector<std::uint8_t>> observed;
};

// Growth from scalp roots, in up to 4 rounds until strandCount strands survive (or roots stop
// helping); with `observation`, only strands the capture saw enough of are accepted (curly hair).
void growFromScalp(const HeadDistance& head, const OrientationField& field, const GrowInputs& gi,
                   const StrandGrowerOptions& go, const CoverObservation* observation,
                   const StrandSynthesisOptions& o, SynthesisResult& res, KeptStrands& kept, Progress& progress) {
  NullProgress quiet;
  std::size_t want = o.strandCount - kept.pts.size();
  for (int round = 0; round < 4 && kept.pts.size() < o.strandCount && want > 0; ++round) {
    const std::vector<ScalpSample> roots =
        sampleScalp(head.head(), want, o.seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(round));
    std::vector<GrowSeed> seeds;
    seeds.reserve(roots.size());
    for (const auto& r : roots) {
      const Vec3f start = r.position + o.rootLiftMm * r.normal;
      Vec3f d = field.sample(start);
      if (d.squaredNorm() == 0.f) d = (r.normal + Vec3f(0.f, -1.f, 0.f)).normalized();
      seeds.push_back({start, d});
    }
    res.rootsTried += seeds.size();
    std::vector<std::size_t> from;
    const Hairstyle grown = growStrands(gi, seeds, go, quiet, &from);
    std::vector<std::vector<Vec3f>> candidates(grown.strandCount());
    std::vector<std::vector<std::uint8_t>> candidateObserved(grown.strandCount());
    std::vector<std::uint8_t> accept(grown.strandCount(), 1);
    tbb::parallel_for(std::size_t(0), grown.strandCount(), [&](std::size_t s) {
      std::vector<Vec3f> pts{roots[from[s]].position};
      const auto st = grown.strand(s);
      pts.insert(pts.end(), st.begin(), st.end());
      if (observation) {
        candidateObserved[s] = observation->observed(pts, o.helical);
        accept[s] = observedShare(candidateObserved[s]) >= double(o.helical.minObservedShare);
      }
      candidates[s] = std::move(pts);
    });
    std::size_t added = 0;
    for (std::size_t s = 0; s < candidates.size() && kept.pts.size() < o.strandCount; ++s) {
      if (!accept[s]) continue;
      kept.pts.push_back(std::move(candidates[s]));
      kept.observed.push_back(std::move(candidateObserved[s]));
      ++added;
    }
    res.droppedStrands += seeds.size() - added;
    if (added == 0) break;
    const double survival = double(added) / double(seeds.size());
    want = static_cast<std::size_t>(std::ceil(double(o.strandCount - std::min(o.strandCount, kept.pts.size())) / survival * 1.1)) + 16;
    progress.checkCancelled();
  }
}

// One output strand: curls continued into the unobserved parts (HelicalDetail: observed = near and
// along a cover sample; unobserved tips cut with trimUnobservedTips, observed samples pulled
// towards the covers, the rest re-curled), pushed out of the head, resampled.
std::vector<Vec3f> finishedStrand(std::vector<Vec3f>& pts, std::vector<std::uint8_t>& keptObserved, std::size_t s,
                                  const CoverObservation* observation, const ScalarGrid& headSdf,
                                  const HeadDistance& head, const SynthesisResult& res,
                                  const StrandSynthesisOptions& o) {
  if (observation) {
    std::vector<std::uint8_t> observed =
        keptObserved.empty() ? observation->observed(pts, o.helical) : std::move(keptObserved);
    if (o.helical.trimUnobservedTips) {
      const std::size_t end = observedEnd(observed);
      if (end > 0 && end < pts.size()) {
        pts.resize(std::max<std::size_t>(end, 2));
        observed.resize(pts.size());
      }
    }
    Rng rng = itemRng(o.seed ^ 0x4E11C0ull, s);
    observation->pullTowardsCovers(pts, observed, o.helical.coverPull);
    recurlStrand(pts, observed, res.helix, o.helical, uniform(rng, 0.f, 6.2831853f));
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    // The grid bounds the distance within about a voxel: only points near the head are tested.
    if (sampleOrOutside(headSdf, pts[i]) > o.headClearanceMm + 2.f * o.headVoxelMm) continue;
    Vec3f hn;
    const float sd = head.signedDistance(pts[i], &hn);
    if (sd < o.headClearanceMm) pts[i] += (o.headClearanceMm - sd) * hn;
  }
  std::size_t samples = std::max<std::size_t>(o.samplesPerStrand, 2);
  if (o.outputSpacingMm > 0.f) {
    float len = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) len += (pts[i] - pts[i - 1]).norm();
    samples = std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(len / o.outputSpacingMm)) + 1, samples, 65535);
  }
  return resamplePolyline(pts, samples);
}

// The flow field of the samples over their box and the scalp's, padded; with the wisp-axis field
// in the unreached cells for curly hair.
OrientationField flowField(const FieldSamples& f, const ScalpSurface& scalp, const SynthesisResult& res,
                           const StrandSynthesisOptions& o, Progress& progress) {
  Eigen::AlignedBox3f box;
  for (const auto& p : f.pos) box.extend(p);
  for (const auto& p : scalp.positions()) box.extend(p);
  const float pad = o.volumeRadiusMm + 2.f * o.fieldVoxelMm;
  box.min().array() -= pad;
  box.max().array() += pad;
  OrientationFieldOptions fo;
  fo.voxelMm = o.fieldVoxelMm;
  fo.directed = true;
  fo.diffuse = true;
  NullProgress quiet;
  OrientationField curlField = buildOrientationField(f.pos, f.dir, f.wt, box, fo, quiet);
  progress.checkCancelled();
  if (!(res.helix.curly && o.helical.axisVoxelMm > 0.f && !f.axisPos.empty())) return curlField;
  OrientationField combined = withWispAxisField(curlField, f, box, fo, res, o);
  progress.checkCancelled();
  return combined;
}

// Root emergence (rootEmergenceMm): field cells near the scalp turned towards its normal.
// Cells farther from the head surface than the head grid can err (two of its voxels) are skipped
// without a scalp query.
void liftNearScalp(OrientationField& field, const ScalpSurface& scalp, const ScalarGrid& headSdf,
                   const StrandSynthesisOptions& o) {
  if (!(o.rootEmergenceMm > 0.f) || !(o.rootEmergenceWeight > 0.f) || scalp.size() == 0) return;
  VectorGrid& g = field.direction;
  const float reach = o.rootEmergenceMm + 2.f * o.headVoxelMm;
  tbb::parallel_for(0, g.nz(), [&](int z) {
    for (int y = 0; y < g.ny(); ++y)
      for (int x = 0; x < g.nx(); ++x) {
        Vec3f& d = g.at(x, y, z);
        if (d.squaredNorm() == 0.f) continue;
        const Vec3f c = g.cellCenter(x, y, z);
        if (std::abs(sampleOrOutside(headSdf, c)) > reach) continue;
        float dist = 0;
        const int k = scalp.nearest(c, &dist);
        if (k < 0 || dist >= o.rootEmergenceMm) continue;
        const Vec3f v = d + o.rootEmergenceWeight * (1.f - dist / o.rootEmergenceMm) * scalp.normals()[std::size_t(k)];
        if (v.squaredNorm() > 1e-12f) d = v.normalized();
      }
  });
}

// Step 6 (FromScalp): see the header.
Hairstyle strandsFromScalp(const Hairstyle& cover, SynthesisResult& res, const ScalpSurface& scalp,
                           const HeadDistance& head, const StrandSynthesisOptions& o, std::span<const Vec3f> hairPos,
                           std::span<const Vec3f> hairDir, Progress& progress) {
  res.helix = estimateHelixShape(cover, o.helical);
  logDebug("synthesis: helix fits ", res.helix.fitted, " of ", res.helix.tried, " covers, radius ", res.helix.radiusMm,
           " mm, period ", res.helix.periodMm, " mm, handedness ", res.helix.handedness, " (share ",
           res.helix.handednessShare, ")", res.helix.curly ? " (curly)" : "");
  std::vector<std::int8_t> coverSign;
  FieldSamples samples = capturedSamples(cover, res, scalp, o, hairPos, hairDir, coverSign);
  if (o.wispFieldWeight > 0 && !res.wisps.empty()) addWispGapSamples(res.wisps, o, samples);
  if (samples.pos.empty()) return {};
  progress.report(0.1, "flow field");
  OrientationField field = flowField(samples, scalp, res, o, progress);
  progress.report(0.4, "head distance");
  const ScalarGrid headSdf = headSdfGrid(head, o);
  liftNearScalp(field, scalp, headSdf, o);
  progress.checkCancelled();
  progress.report(0.6, "hair volume");
  const ScalarGrid occupancy = hairVolume(field.direction, filledSampleCells(field.direction, samples.pos, scalp, headSdf, o), o);
  progress.checkCancelled();
  progress.report(0.7, "growth");
  GrowInputs gi;
  gi.field = &field;
  gi.occupancy = o.useHairVolume ? &occupancy : nullptr;
  gi.headSignedDistance = &headSdf;
  StrandGrowerOptions go;
  go.stepMm = o.growStepMm;
  go.maxLengthMm = o.maxStrandLengthMm;
  go.minLengthMm = o.minStrandLengthMm;
  go.maxTurnDeg = o.maxTurnDeg;
  go.headClearanceMm = o.headClearanceMm;
  go.resampleTo = 0;
  KeptStrands kept;
  AnchoredCovers anchored;
  const std::size_t cap = static_cast<std::size_t>(std::floor(double(o.coverStrandShare) * double(o.strandCount)));
  if (cap > 0) {
    progress.report(0.65, "cover-anchored strands");
    // Tips extended: curly hair always (cut at the last observed sample below); straight and wavy
    // hair only when the rooted covers take the whole budget (see coverExtendUncurledTips).
    const std::size_t never = std::numeric_limits<std::size_t>::max();
    const std::size_t extendAt = !o.coverExtendTips                                ? never
                                 : res.helix.curly || o.coverExtendUncurledTips ? 0
                                                                                : cap;
    anchored = coverAnchoredStrands(cover, coverSign, field, gi, go, scalp, o, extendAt);
    thinTo(anchored.rooted, cap);
    kept.pts = anchored.rooted;
    res.coverAnchored = kept.pts.size();
  }
  kept.observed.resize(kept.pts.size());
  const std::size_t rootedCovers = res.coverAnchored;
  // Curly hair: which strand samples the capture saw (HelicalDetail CoverObservation).
  std::unique_ptr<CoverObservation> observation;
  if (res.helix.curly || o.observeUncurled) observation = std::make_unique<CoverObservation>(cover);
  // The selection of scalp-grown strands by their observed share is for curly hair only: on straight
  // hair it drops the hidden inner layers (docs/experiments.md, capture on hair it has not seen).
  const bool selectObserved =
      res.helix.curly && observation && !observation->empty() && o.helical.minObservedShare > 0.f;
  growFromScalp(head, field, gi, go, selectObserved ? observation.get() : nullptr, o, res, kept, progress);
  if (cap > res.coverAnchored && !anchored.unrooted.empty() && o.coverJoinMm > 0.f) {
    // Join the unrooted ones onto the rooted strands; they replace scalp-grown strands (the last ones).
    std::vector<std::vector<Vec3f>> joined = joinToRooted(anchored.unrooted, kept.pts, o);
    thinTo(joined, cap - res.coverAnchored);
    const std::size_t room = o.strandCount > joined.size() ? o.strandCount - joined.size() : 0;
    if (kept.pts.size() > room) kept.pts.resize(std::max(room, res.coverAnchored));
    kept.observed.resize(kept.pts.size());
    res.coverAnchored += joined.size();
    for (auto& j : joined) kept.pts.push_back(std::move(j));
    kept.observed.resize(kept.pts.size());
  }
  logDebug("synthesis: ", kept.pts.size(), " strands: ", rootedCovers, " cover-anchored rooted, then ",
           kept.pts.size() - res.coverAnchored, " grown from the scalp, then ", res.coverAnchored - rootedCovers, " joined");
  std::vector<std::vector<Vec3f>> out(kept.pts.size());
  tbb::parallel_for(std::size_t(0), kept.pts.size(), [&](std::size_t s) {
    out[s] = finishedStrand(kept.pts[s], kept.observed[s], s, observation.get(), headSdf, head, res, o);
  });
  Hairstyle h;
  std::size_t total = 0;
  for (const auto& s : out) total += s.size();
  h.reserve(out.size(), total);
  for (const auto& s : out) h.addStrand(s);
  return h;
}

}  // namespace

SynthesisResult synthesizeFromClusters(const Hairstyle& cover, const VotingResult& voting, const ScalpSurface& scalp,
                                       const HeadDistance& head, const StrandSynthesisOptions& o,
                                       Progress& progress, std::span<const Vec3f> hairPoints,
                                       std::span<const Vec3f> hairOrientations) {
  SynthesisResult res;
  const std::size_t nc = voting.clusters.size();
  std::vector<ClusterOut> outs(nc);
  progress.report(0.0, "ribbons and wisps");
  tbb::parallel_for(std::size_t(0), nc, [&](std::size_t c) {
    outs[c] = synthesizeCluster(static_cast<int>(c), cover, voting.clusters[c], scalp, o);
  });
  progress.checkCancelled();
  for (auto& co : outs) {
    const int base = static_cast<int>(res.ribbons.size());
    for (auto& w : co.wisps) {
      for (auto& r : w.ribbons) r += base;
      res.wisps.push_back(std::move(w));
    }
    for (auto& r : co.ribbons) res.ribbons.push_back(std::move(r));
    res.droppedWisps += co.dropped;
  }
  res.coverDirection.assign(cover.strandCount(), 0);
  for (const auto& co : outs)
    for (const auto& [c, d] : co.orientation) res.coverDirection[static_cast<std::size_t>(c)] = d;
  if (o.finalStrands == FinalStrands::FromScalp) {
    SubProgress sp(progress, 0.1, 1.0, "strands from the scalp");
    res.strands = strandsFromScalp(cover, res, scalp, head, o, hairPoints, hairOrientations, sp);
    progress.report(1.0, "strands");
    return res;
  }
  // 6. strands per wisp (largest remainder apportionment of strandCount by width x matched samples).
  const std::size_t nw = res.wisps.size();
  if (nw == 0 || o.strandCount == 0) return res;
  std::vector<double> weight(nw);
  double total = 0;
  for (std::size_t w = 0; w < nw; ++w) {
    weight[w] = double(std::max(res.wisps[w].width, 0.1f)) * std::max(1, res.wisps[w].matchedSamples);
    total += weight[w];
  }
  std::vector<std::size_t> count(nw), first(nw + 1, 0);
  std::vector<std::pair<double, std::size_t>> frac(nw);
  std::size_t assigned = 0;
  for (std::size_t w = 0; w < nw; ++w) {
    const double exact = double(o.strandCount) * weight[w] / total;
    count[w] = static_cast<std::size_t>(std::floor(exact));
    assigned += count[w];
    frac[w] = {-(exact - std::floor(exact)), w};
  }
  std::sort(frac.begin(), frac.end());
  for (std::size_t k = 0; assigned < o.strandCount; ++k, ++assigned) ++count[frac[k % nw].second];
  for (std::size_t w = 0; w < nw; ++w) first[w + 1] = first[w] + count[w];
  const std::size_t ns = first[nw];
  std::vector<std::vector<Vec3f>> strands(ns);
  tbb::parallel_for(std::size_t(0), nw, [&](std::size_t wi) {
    const Wisp& w = res.wisps[wi];
    const int n = static_cast<int>(w.centreline.size());
    for (std::size_t j = 0; j < count[wi]; ++j) {
      const std::size_t sidx = first[wi] + j;
      Rng rng = itemRng(o.seed, sidx);
      const float u = (2.f * (static_cast<float>(j) + uniform01(rng)) / static_cast<float>(count[wi]) - 1.f) * 0.5f * w.width;
      const float v = uniform(rng, -0.5f, 0.5f) * o.thicknessMm;
      std::vector<Vec3f> pts;
      pts.reserve(static_cast<std::size_t>(n - w.rootIndex) + 1);
      for (int i = w.rootIndex; i < n; ++i) {
        const Vec3f& c = w.centreline[static_cast<std::size_t>(i)];
        const Vec3f nrm = radialNormal(c, scalp.headCentre());
        pts.push_back(c + u * w.span[static_cast<std::size_t>(i)] + v * nrm);
      }
      float gap = 0;
      const int si = scalp.nearest(pts.front(), &gap);
      if (gap > o.maxRootGapMm) continue;
      const Vec3f root = scalp.positions()[static_cast<std::size_t>(si)];
      if (gap > 0.25f) pts.insert(pts.begin(), root);
      else pts.front() = root;
      for (std::size_t i = 1; i < pts.size(); ++i) {
        Vec3f hn;
        const float sd = head.signedDistance(pts[i], &hn);
        if (sd < o.headClearanceMm) pts[i] += (o.headClearanceMm - sd) * hn;
      }
      strands[sidx] = resamplePolyline(pts, std::max<std::size_t>(o.samplesPerStrand, 2));
    }
  });
  progress.checkCancelled();
  std::size_t pts = 0;
  for (const auto& s : strands) pts += s.size();
  res.strands.reserve(ns, pts);
  for (const auto& s : strands) {
    if (s.size() < 2) {
      ++res.droppedStrands;
      continue;
    }
    res.strands.addStrand(s);
  }
  progress.report(1.0, "strands");
  return res;
}

}  // namespace hairdig
