#include "algorithms/capture/StrandSynthesis.h"

#include "algorithms/common/Random.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hairdig {

HeadProximity::HeadProximity(const HeadModel& head) {
  const TriangleMesh m = head.worldMesh();
  std::vector<Vec3f> n(m.vertices.size(), Vec3f::Zero());
  for (const auto& f : m.faces) {
    const Vec3f a = m.vertices[static_cast<std::size_t>(f[0])], b = m.vertices[static_cast<std::size_t>(f[1])],
                c = m.vertices[static_cast<std::size_t>(f[2])];
    const Vec3f fn = (b - a).cross(c - a);  // area weighted
    for (int k = 0; k < 3; ++k) n[static_cast<std::size_t>(f[k])] += fn;
  }
  for (auto& x : n) x = x.norm() > 0 ? Vec3f(x.normalized()) : Vec3f::UnitY();
  normals_ = std::move(n);
  tree_ = std::make_unique<KdTree3>(m.vertices, 16);
}

float HeadProximity::signedDistance(const Vec3f& p, Vec3f* normal) const {
  if (tree_->empty()) {
    if (normal) *normal = Vec3f::UnitY();
    return std::numeric_limits<float>::infinity();
  }
  const int v = tree_->nearest(p);
  const Vec3f& nv = normals_[static_cast<std::size_t>(v)];
  if (normal) *normal = nv;
  return (p - tree_->point(v)).dot(nv);
}

namespace {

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
  std::vector<Ribbon> ribbons;
  std::vector<Wisp> wisps;
  std::size_t dropped = 0;
};

ClusterOut synthesizeCluster(int ci, const Hairstyle& cover, const StrandCluster& cl, const ScalpSurface& scalp,
                             const StrandSynthesisOptions& o) {
  ClusterOut out;
  const std::vector<Vec3f>& E = cl.examplePoints;
  const int n = static_cast<int>(E.size());
  if (n < 2) return out;
  // 1. members mapped onto the example.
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
    if (m.idx.back() < m.idx.front()) {
      std::reverse(m.pts.begin(), m.pts.end());
      std::reverse(m.idx.begin(), m.idx.end());
    }
    m.iMin = *std::min_element(m.idx.begin(), m.idx.end());
    m.iMax = *std::max_element(m.idx.begin(), m.idx.end());
    m.dir = (m.pts.back() - m.pts.front());
    m.dir = m.dir.norm() > 0 ? Vec3f(m.dir.normalized()) : Vec3f::UnitY();
    mem.push_back(std::move(m));
  }
  std::vector<int> order(mem.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return mem[a].length > mem[b].length; });
  // 2. ribbons.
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
    out.ribbons.push_back(std::move(r));
  }
  // 3. subsets by weighted interval scheduling.
  const int nr = static_cast<int>(out.ribbons.size());
  std::vector<int> byEnd(static_cast<std::size_t>(nr));
  std::iota(byEnd.begin(), byEnd.end(), 0);
  std::stable_sort(byEnd.begin(), byEnd.end(), [&](int a, int b) {
    return out.ribbons[static_cast<std::size_t>(a)].iMax < out.ribbons[static_cast<std::size_t>(b)].iMax;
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
      const Ribbon& rj = out.ribbons[static_cast<std::size_t>(byEnd[j])];
      int p = j;  // number of ribbons (in byEnd order) ending before rj starts
      while (p > 0 && out.ribbons[static_cast<std::size_t>(byEnd[p - 1])].iMax >= rj.iMin) --p;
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
  // 4-5. wisps.
  for (const auto& sub : subsets) {
    Wisp w;
    w.cluster = ci;
    w.ribbons = sub;
    std::vector<Vec3f> target(E.size(), Vec3f::Zero());
    std::vector<std::uint8_t> fixed(E.size(), 0);
    for (int ri : sub) {
      const Ribbon& r = out.ribbons[static_cast<std::size_t>(ri)];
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
    if (gap > o.maxRootGapMm || nk - rootIdx < 2) {
      ++out.dropped;
      continue;
    }
    w.rootIndex = rootIdx;
    w.root = scalp.positions()[static_cast<std::size_t>(si)];
    out.wisps.push_back(std::move(w));
  }
  return out;
}

}  // namespace

SynthesisResult synthesizeFromClusters(const Hairstyle& cover, const VotingResult& voting, const ScalpSurface& scalp,
                                       const HeadProximity& head, const StrandSynthesisOptions& o,
                                       Progress& progress) {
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
