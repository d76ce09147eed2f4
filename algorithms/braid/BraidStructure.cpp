#include "algorithms/braid/BraidStructure.h"

#include "algorithms/braid/BraidTubes.h"
#include "algorithms/common/KdTree.h"
#include "model/Error.h"
#include "model/Hairstyle.h"

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <stdexcept>

namespace hairdig {

namespace {

struct Cover {
  int label;
  float term;
};

// Mean nearest-vertex distance from the points of a (restricted by `use`) to polyline b.
float meanDistance(const Centerline& a, const std::vector<char>& use, const Centerline& b) {
  double s = 0;
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!use[k]) continue;
    float d = std::numeric_limits<float>::infinity();
    for (std::size_t q = 0; q + 1 < b.size(); ++q) d = std::min(d, segmentDistance(a[k], a[k], b[q], b[q + 1]));
    s += d;
    ++n;
  }
  return n ? float(s / n) : std::numeric_limits<float>::infinity();
}

Centerline smoothPolyline(Centerline c, int passes) {
  for (int p = 0; p < passes; ++p) {
    Centerline q = c;
    for (std::size_t k = 1; k + 1 < c.size(); ++k) q[k] = 0.25f * c[k - 1] + 0.5f * c[k] + 0.25f * c[k + 1];
    c = std::move(q);
  }
  return c;
}

Centerline resampleMm(const Centerline& c, float step) {
  if (c.size() < 2) return c;
  float len = 0;
  for (std::size_t k = 1; k < c.size(); ++k) len += (c[k] - c[k - 1]).norm();
  const std::size_t n = std::max<std::size_t>(2, std::size_t(std::lround(len / step)) + 1);
  return resamplePolyline(c, n);
}

// Non-rigid ICP of a braid's tube set to the braid points C_b (the last step of section 4.5).
// Every iteration: each ring vertex v = c + r n of every tube takes the closest braid point q
// within one radius whose orientation agrees with the tube (|cos| >= 0.8) and whose closest
// centerline is this tube's (a point on a neighbouring tube never pulls this one); its normal
// residual ((q - v) . n) n is a sample of the displacement at c. All centerline vertices then move
// by half the Gaussian-weighted mean (sigma tubeIcpSmoothingMm, in space) of the samples of *all*
// tubes nearby, tangential part removed: one displacement field for the whole braid, so the tubes
// move together and their crossings keep the patch geometry (a per-tube field pulls the thin
// locks of a fishtail into their neighbours).
void alignTubes(BraidCurves& curves, const std::vector<Eigen::Vector3f>& cpos, const std::vector<Eigen::Vector3f>& cori,
                const KdTree3& ctree, const BraidStructureOptions& o) {
  if (cpos.empty() || curves.centerlines.empty()) return;
  const int nc = int(curves.centerlines.size());
  const float sigma = std::max(0.5f, o.tubeIcpSmoothingMm);
  for (int it = 0; it < o.tubeIcpIterations; ++it) {
    std::vector<Eigen::Vector3f> cv;
    std::vector<int> cline;
    for (int i = 0; i < nc; ++i)
      for (const auto& p : curves.centerlines[i]) {
        cv.push_back(p);
        cline.push_back(i);
      }
    const KdTree3 lineTree(cv);
    std::vector<TubeFrames> frames;
    for (const auto& c : curves.centerlines) frames.push_back(parallelTransportFrames(c));
    // Residual samples per centerline vertex (parallel), concatenated in vertex order.
    std::vector<std::vector<Eigen::Vector3f>> perVertex(cv.size());
    std::vector<std::size_t> firstOf(std::size_t(nc) + 1, 0);
    for (int i = 0; i < nc; ++i) firstOf[std::size_t(i) + 1] = firstOf[std::size_t(i)] + curves.centerlines[i].size();
    tbb::parallel_for(std::size_t(0), cv.size(), [&](std::size_t g) {
      const int i = cline[g];
      const std::size_t k = g - firstOf[std::size_t(i)];
      const TubeFrames& fr = frames[std::size_t(i)];
      const float r = curves.radius[i][k];
      for (int sdx = 0; sdx < o.tubeSides; ++sdx) {
        const float th = 6.2831853f * float(sdx) / float(o.tubeSides);
        const Eigen::Vector3f nrm = std::cos(th) * fr.normal[k] + std::sin(th) * fr.binormal[k];
        const Eigen::Vector3f v = cv[g] + r * nrm;
        float d = 0;
        const int q = ctree.nearest(v, &d);
        if (q < 0 || d > r) continue;
        if (std::abs(cori[std::size_t(q)].dot(fr.tangent[k])) < 0.8f) continue;
        if (cline[std::size_t(lineTree.nearest(cpos[std::size_t(q)]))] != i) continue;
        perVertex[g].push_back((cpos[std::size_t(q)] - v).dot(nrm) * nrm);
      }
    });
    std::vector<Eigen::Vector3f> samplePos, sampleVec;
    for (std::size_t g = 0; g < cv.size(); ++g)
      for (const auto& d : perVertex[g]) {
        samplePos.push_back(cv[g]);
        sampleVec.push_back(d);
      }
    if (samplePos.empty()) break;
    const KdTree3 sampleTree(samplePos);
    const float inv2s2 = 0.5f / (sigma * sigma), r2 = 4.f * sigma * sigma;
    std::vector<Eigen::Vector3f> step(cv.size(), Eigen::Vector3f::Zero());
    tbb::parallel_for(std::size_t(0), cv.size(), [&](std::size_t g) {
      Eigen::Vector3f acc = Eigen::Vector3f::Zero();
      float ws = 0;
      sampleTree.visitRadius(cv[g], 2.f * sigma, [&](int j, float d2) {
        const float w = std::exp(-d2 * inv2s2);
        acc += w * sampleVec[std::size_t(j)];
        ws += w;
        return r2;
      });
      if (ws > 1e-3f) step[g] = 0.5f * acc / ws;
    });
    std::size_t g = 0;
    for (int i = 0; i < nc; ++i) {
      Centerline& c = curves.centerlines[i];
      const TubeFrames& fr = frames[std::size_t(i)];
      for (std::size_t k = 0; k < c.size(); ++k, ++g) c[k] += step[g] - step[g].dot(fr.tangent[k]) * fr.tangent[k];
    }
  }
}

}  // namespace

void alignBraidTubes(BraidCurves& curves, const std::vector<Eigen::Vector3f>& points,
                     const std::vector<Eigen::Vector3f>& orientations, const BraidStructureOptions& o) {
  if (points.size() != orientations.size()) throw std::invalid_argument("alignBraidTubes: one orientation per point");
  if (curves.radius.size() != curves.centerlines.size()) throw std::invalid_argument("alignBraidTubes: one radius per centerline");
  std::vector<Eigen::Vector3f> ori(orientations.size());
  for (std::size_t i = 0; i < ori.size(); ++i) ori[i] = orientations[i].normalized();
  const KdTree3 tree(points);
  alignTubes(curves, points, ori, tree, o);
}

namespace {

// The Eq. 4.2 covers of every scan point: the candidates whose nearest vertex lies within
// coverThreshold in the distance d^2 + alpha (2 - 2 |o . o_v|) (section 4.5, coverage).
std::vector<std::vector<Cover>> patchCoverage(const PointCloud& scan, const std::vector<BraidCandidate>& cands,
                                              const BraidStructureOptions& o) {
  const std::size_t N = scan.size();
  const int L = int(cands.size());
  std::vector<KdTree3> trees;
  std::vector<Eigen::AlignedBox3f> boxes(cands.size());
  const float reach = std::sqrt(o.coverThreshold);
  for (int l = 0; l < L; ++l) {
    trees.emplace_back(cands[l].geometry.vertices);
    for (const auto& v : cands[l].geometry.vertices) boxes[l].extend(v);
    boxes[l].min().array() -= reach;
    boxes[l].max().array() += reach;
  }
  std::vector<std::vector<Cover>> cover(N);
  tbb::parallel_for(std::size_t(0), N, [&](std::size_t i) {
    const Eigen::Vector3f& p = scan.positions[i];
    const Eigen::Vector3f on = scan.orientations[i].normalized();
    for (int l = 0; l < L; ++l) {
      if (!boxes[l].contains(p)) continue;
      float d = 0;
      const int v = trees[l].nearest(p, &d);
      if (v < 0 || d > reach) continue;
      const float ot = std::max(0.f, 2.f - 2.f * std::abs(on.dot(cands[l].geometry.orientations[std::size_t(v)])));
      const float term = d * d + o.alpha * ot;
      if (term <= o.coverThreshold) cover[i].push_back({l, term});
    }
  });
  return cover;
}

// The multi-label problem of Eq. 4.3 over the covered points: E_d (Eq. 4.4) from the patch's fit
// error and the point's cover term, Potts E_s (Eq. 4.5) between near neighbours of similar
// orientation.
MrfProblem labellingProblem(const PointCloud& scan, const std::vector<BraidCandidate>& cands,
                            const std::vector<std::vector<Cover>>& cover, const std::vector<int>& pointOf,
                            const BraidStructureOptions& o) {
  const int L = int(cands.size());
  MrfProblem g;
  g.nodes = int(pointOf.size());
  g.labels = L;
  g.unary.assign(std::size_t(g.nodes) * std::size_t(L), o.uncoveredCost);
  for (int n = 0; n < g.nodes; ++n)
    for (const Cover& c : cover[std::size_t(pointOf[n])])
      g.unary[std::size_t(n) * std::size_t(L) + std::size_t(c.label)] =
          std::min(o.uncoveredCost, cands[c.label].fit.error + o.pointWeight * c.term);
  std::vector<Eigen::Vector3f> bp;
  bp.reserve(pointOf.size());
  for (int i : pointOf) bp.push_back(scan.positions[std::size_t(i)]);
  const KdTree3 bt(bp);
  std::vector<int> idx;
  std::vector<float> dist;
  bt.knnBatch(bp, o.neighbors + 1, idx, dist);
  const float cosMin = std::cos(o.neighborMaxAngleDeg * 3.14159265f / 180.f);
  const int K = o.neighbors + 1;
  for (int n = 0; n < g.nodes; ++n)
    for (int q = 0; q < K; ++q) {
      const int m = idx[std::size_t(n) * K + q];
      if (m <= n || dist[std::size_t(n) * K + q] > o.neighborRadiusMm) continue;
      const float c = std::abs(scan.orientations[std::size_t(pointOf[n])].normalized().dot(
          scan.orientations[std::size_t(pointOf[m])].normalized()));
      if (c < cosMin) continue;
      g.edges.emplace_back(n, m);
    }
  const double smoothCost = o.smoothCost;   // Potts E_s (Eq. 4.5)
  g.pairwise = [smoothCost](int, int a, int b) { return a == b ? 0.0 : smoothCost; };
  return g;
}

// Writes the labels into res.pointLabel and selects the patches owning >= minLabelPoints points;
// of two selected patches at one place (they cannot both be links of a chain) the one owning fewer
// points is dropped. Returns the points owned per candidate (0 for a dropped duplicate).
std::vector<int> selectPatches(const std::vector<BraidCandidate>& cands, const std::vector<int>& pointOf,
                               const std::vector<int>& labels, const BraidStructureOptions& o,
                               BraidStructureResult& res) {
  const int L = int(cands.size());
  std::vector<int> count(static_cast<std::size_t>(L), 0);
  for (std::size_t n = 0; n < pointOf.size(); ++n) {
    res.pointLabel[std::size_t(pointOf[n])] = labels[n];
    ++count[std::size_t(labels[n])];
  }
  for (int l = 0; l < L; ++l)
    if (count[std::size_t(l)] >= o.minLabelPoints) res.selected.push_back(l);
  std::vector<int> byPoints = res.selected;
  std::stable_sort(byPoints.begin(), byPoints.end(),
                   [&](int a, int b) { return count[std::size_t(a)] > count[std::size_t(b)]; });
  std::vector<int> kept;
  for (int l : byPoints) {
    bool dup = false;
    for (int k : kept)
      if ((cands[l].fit.center - cands[k].fit.center).norm() <
          o.duplicateFraction * 0.5f * (cands[l].period + cands[k].period))
        dup = true;
    if (dup) count[std::size_t(l)] = 0;
    else kept.push_back(l);
  }
  std::sort(kept.begin(), kept.end());
  res.selected = std::move(kept);
  return count;
}

using Adjacency = std::vector<std::vector<char>>;

// Adjacency of the selected patches: enough label edges between their points, or centres closer
// than one period with parallel axes (section 4.5, connection).
Adjacency patchAdjacency(const MrfProblem& g, const std::vector<int>& labels, const std::vector<int>& selected,
                         const std::vector<BraidCandidate>& cands, const BraidStructureOptions& o) {
  const int S = int(selected.size());
  std::vector<int> selIndex(cands.size(), -1);
  for (int s = 0; s < S; ++s) selIndex[std::size_t(selected[s])] = s;
  std::map<std::pair<int, int>, int> labelEdges;
  for (const auto& e : g.edges) {
    const int a = selIndex[std::size_t(labels[std::size_t(e.first)])], b = selIndex[std::size_t(labels[std::size_t(e.second)])];
    if (a < 0 || b < 0 || a == b) continue;
    ++labelEdges[{std::min(a, b), std::max(a, b)}];
  }
  Adjacency adj(static_cast<std::size_t>(S), std::vector<char>(std::size_t(S), 0));
  for (const auto& [k, v] : labelEdges)
    if (v >= o.minAdjacentEdges) adj[k.first][k.second] = adj[k.second][k.first] = 1;
  for (int a = 0; a < S; ++a)
    for (int b = a + 1; b < S; ++b) {
      const BraidCandidate& A = cands[selected[a]];
      const BraidCandidate& B = cands[selected[b]];
      const float per = 0.5f * (A.period + B.period);
      if ((A.fit.center - B.fit.center).norm() < per && std::abs(A.fit.axis().dot(B.fit.axis())) > 0.7f)
        adj[a][b] = adj[b][a] = 1;
    }
  return adj;
}

// The head side of the braids: the centroid of the uncovered points, else far up.
Eigen::Vector3f headReference(const PointCloud& scan, const std::vector<char>& covered) {
  double cnt = 0;
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (!covered[i]) {
      acc += scan.positions[i].cast<double>();
      cnt += 1;
    }
  if (cnt > 0) return (acc / cnt).cast<float>();
  return Eigen::Vector3f(0.f, 1e4f, 0.f);
}

// Connected components of the adjacency graph: the component index of every node, and the count.
std::vector<int> components(const Adjacency& adj, int& ncomp) {
  const int S = int(adj.size());
  std::vector<int> comp(static_cast<std::size_t>(S), -1);
  ncomp = 0;
  for (int s = 0; s < S; ++s) {
    if (comp[s] >= 0) continue;
    std::vector<int> stack{s};
    comp[s] = ncomp;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      for (int b = 0; b < S; ++b)
        if (adj[a][b] && comp[b] < 0) {
          comp[b] = ncomp;
          stack.push_back(b);
        }
    }
    ++ncomp;
  }
  return comp;
}

// The selected-patch indices of one braid, ordered head -> tip.
struct Chain {
  std::vector<int> chain;
};

// The longest path (in centre distance) through the Prim spanning tree of one component `mem`,
// oriented so that it starts at the end nearer headRef.
Chain longestChain(const std::vector<int>& mem, const Adjacency& adj, const std::function<float(int, int)>& centreDist,
                   const std::function<float(int)>& headDist) {
  const int S = int(adj.size());
  std::vector<std::vector<int>> tree(static_cast<std::size_t>(S));
  std::vector<char> in(static_cast<std::size_t>(S), 0);
  in[mem[0]] = 1;
  for (std::size_t added = 1; added < mem.size(); ++added) {
    float best = std::numeric_limits<float>::infinity();
    int ba = -1, bb = -1;
    for (int a : mem)
      if (in[a])
        for (int b : mem)
          if (!in[b] && adj[a][b] && centreDist(a, b) < best) {
            best = centreDist(a, b);
            ba = a;
            bb = b;
          }
    if (bb < 0) break;
    in[bb] = 1;
    tree[ba].push_back(bb);
    tree[bb].push_back(ba);
  }
  const auto farthest = [&](int from, std::vector<int>& parent) {
    std::vector<float> dist(static_cast<std::size_t>(S), -1.f);
    parent.assign(std::size_t(S), -1);
    std::vector<int> st{from};
    dist[from] = 0;
    int far = from;
    while (!st.empty()) {
      const int a = st.back();
      st.pop_back();
      if (dist[a] > dist[far]) far = a;
      for (int b : tree[a])
        if (dist[b] < 0) {
          dist[b] = dist[a] + centreDist(a, b);
          parent[b] = a;
          st.push_back(b);
        }
    }
    return far;
  };
  std::vector<int> parent;
  const int e1 = farthest(mem[0], parent);
  const int e2 = farthest(e1, parent);
  Chain p;
  for (int v = e2; v >= 0; v = parent[v]) p.chain.push_back(v);   // e2 ... e1
  if (headDist(p.chain.back()) < headDist(p.chain.front())) std::reverse(p.chain.begin(), p.chain.end());
  return p;
}

// One chain per connected component of the selected patches (components, spanning tree, longest
// path), then the chains that fit much worse than the best one are dropped (patches on unbraided
// hair); the largest chains come first.
std::vector<Chain> patchChains(const Adjacency& adj, const std::vector<BraidCandidate>& cands,
                               const std::vector<int>& selected, const std::vector<int>& count,
                               const Eigen::Vector3f& headRef, const BraidStructureOptions& o) {
  const int S = int(selected.size());
  int ncomp = 0;
  const std::vector<int> comp = components(adj, ncomp);
  const auto centreDist = [&](int a, int b) {
    return (cands[selected[a]].fit.center - cands[selected[b]].fit.center).norm();
  };
  const auto headDist = [&](int a) { return (cands[selected[a]].fit.center - headRef).norm(); };
  std::vector<Chain> braids;
  for (int c = 0; c < ncomp; ++c) {
    std::vector<int> mem;
    for (int s = 0; s < S; ++s)
      if (comp[s] == c) mem.push_back(s);
    braids.push_back(longestChain(mem, adj, centreDist, headDist));
  }
  std::vector<double> mean(braids.size(), 0.0);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < braids.size(); ++b) {
    double se = 0, sw = 0;
    for (int sidx : braids[b].chain) {
      const int l = selected[sidx];
      se += double(cands[l].fit.error) * count[std::size_t(l)];
      sw += count[std::size_t(l)];
    }
    mean[b] = sw > 0 ? se / sw : 1e30;
    best = std::min(best, mean[b]);
  }
  std::vector<Chain> keep;
  for (std::size_t b = 0; b < braids.size(); ++b)
    if (mean[b] <= o.chainErrorRatio * best) keep.push_back(std::move(braids[b]));
  // Largest braids first (by patch count, then by position for determinism).
  std::stable_sort(keep.begin(), keep.end(), [](const Chain& a, const Chain& b) { return a.chain.size() > b.chain.size(); });
  return keep;
}

// The centerlines of every patch of a chain, each oriented along the chain (head -> tip), and the
// chain direction between consecutive patches (the patch axis, away from the head, for one patch).
struct ChainLines {
  std::vector<std::vector<Centerline>> lines;
  std::vector<Eigen::Vector3f> dirs;
};

ChainLines orientedCenterlines(const std::vector<const BraidCandidate*>& P, const Eigen::Vector3f& headRef) {
  const int m = int(P.size());
  ChainLines out;
  out.lines.resize(std::size_t(m));
  std::vector<Eigen::Vector3f>& dirs = out.dirs;
  dirs.resize(std::size_t(std::max(1, m - 1)));
  for (int k = 0; k + 1 < m; ++k) dirs[k] = (P[k + 1]->fit.center - P[k]->fit.center).normalized();
  if (m == 1) {
    dirs[0] = P[0]->fit.axis();
    if ((P[0]->fit.center + dirs[0] - headRef).norm() < (P[0]->fit.center - dirs[0] - headRef).norm()) dirs[0] = -dirs[0];
  }
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3f d = dirs[std::min(k, int(dirs.size()) - 1)];
    for (Centerline c : P[k]->geometry.centerlines) {
      if ((c.back() - c.front()).dot(d) < 0) std::reverse(c.begin(), c.end());
      out.lines[k].push_back(std::move(c));
    }
  }
  return out;
}

// cost[i][j]: mean distance of line i of patch a (restricted to the overlap with patch b) to line j
// of patch b; the end-to-start gap when the overlap has fewer than 3 points.
std::vector<std::vector<float>> centerlineCosts(const std::vector<Centerline>& A, const std::vector<Centerline>& B,
                                                const BraidCandidate& pa, const BraidCandidate& pb,
                                                const Eigen::Vector3f& d) {
  const float halfB = 0.5f * pb.period, halfA = 0.5f * pa.period;
  const int nA = int(A.size()), nB = int(B.size());
  std::vector<std::vector<float>> cost(static_cast<std::size_t>(nA), std::vector<float>(std::size_t(nB)));
  for (int i = 0; i < nA; ++i) {
    std::vector<char> use(A[i].size());
    int used = 0;
    for (std::size_t q = 0; q < A[i].size(); ++q) {
      const float s = (A[i][q] - pb.fit.center).dot(d);
      use[q] = s >= -halfB && (A[i][q] - pa.fit.center).dot(d) <= halfA;
      used += use[q];
    }
    for (int j = 0; j < nB; ++j)
      cost[i][j] = used >= 3 ? meanDistance(A[i], use, B[j]) : (A[i].back() - B[j].front()).norm();
  }
  return cost;
}

// match[j]: the line of patch a continued by line j of patch b (-1: none), the assignment of least
// total cost (all injections for up to 8 lines, greedy otherwise).
std::vector<int> leastCostMatch(const std::vector<std::vector<float>>& cost, int nA, int nB) {
  std::vector<int> match(static_cast<std::size_t>(nB), -1);
  const int lo = std::min(nA, nB), hi = std::max(nA, nB);
  if (hi <= 8) {
    std::vector<int> perm(static_cast<std::size_t>(hi));
    std::iota(perm.begin(), perm.end(), 0);
    float best = std::numeric_limits<float>::infinity();
    std::vector<int> bestPerm = perm;
    do {
      float c = 0;
      for (int q = 0; q < lo; ++q) c += nA <= nB ? cost[q][perm[q]] : cost[perm[q]][q];
      if (c < best) {
        best = c;
        bestPerm = perm;
      }
    } while (std::next_permutation(perm.begin(), perm.end()));
    for (int q = 0; q < lo; ++q) {
      if (nA <= nB) match[bestPerm[q]] = q;
      else match[q] = bestPerm[q];
    }
    return match;
  }
  std::vector<char> usedA(static_cast<std::size_t>(nA), 0), usedB(std::size_t(nB), 0);
  for (int r = 0; r < lo; ++r) {
    float best = std::numeric_limits<float>::infinity();
    int bi = -1, bj = -1;
    for (int i = 0; i < nA; ++i)
      for (int j = 0; j < nB; ++j)
        if (!usedA[i] && !usedB[j] && cost[i][j] < best) {
          best = cost[i][j];
          bi = i;
          bj = j;
        }
    usedA[bi] = usedB[bj] = 1;
    match[bj] = bi;
  }
  return match;
}

// strandOf[k][i]: the braid strand that line i of patch k belongs to, matching the lines of
// consecutive patches; nstrands receives the number of strands.
std::vector<std::vector<int>> strandIndices(const ChainLines& cl, const std::vector<const BraidCandidate*>& P,
                                            int& nstrands) {
  const int m = int(P.size());
  std::vector<std::vector<int>> strandOf(static_cast<std::size_t>(m));
  nstrands = int(cl.lines[0].size());
  strandOf[0].resize(cl.lines[0].size());
  std::iota(strandOf[0].begin(), strandOf[0].end(), 0);
  for (int k = 0; k + 1 < m; ++k) {
    const auto& A = cl.lines[k];
    const auto& B = cl.lines[k + 1];
    const int nA = int(A.size()), nB = int(B.size());
    const std::vector<int> match = leastCostMatch(centerlineCosts(A, B, *P[k], *P[k + 1], cl.dirs[k]), nA, nB);
    strandOf[k + 1].resize(std::size_t(nB));
    for (int j = 0; j < nB; ++j) strandOf[k + 1][j] = match[j] >= 0 ? strandOf[k][match[j]] : nstrands++;
  }
  return strandOf;
}

// Each strand's pieces concatenated, every piece cut at the planes midway between its patch's
// centre and its neighbours'.
std::vector<Centerline> concatenateAtCutPlanes(const ChainLines& cl, const std::vector<std::vector<int>>& strandOf,
                                               int nstrands, const std::vector<const BraidCandidate*>& P) {
  const int m = int(P.size());
  const auto& dirs = cl.dirs;
  std::vector<Centerline> strands(static_cast<std::size_t>(nstrands));
  for (int k = 0; k < m; ++k)
    for (std::size_t i = 0; i < cl.lines[k].size(); ++i) {
      Centerline& out = strands[std::size_t(strandOf[k][i])];
      for (const auto& p : cl.lines[k][i]) {
        if (k > 0 && (p - 0.5f * (P[k - 1]->fit.center + P[k]->fit.center)).dot(dirs[k - 1]) < 0) continue;
        if (k + 1 < m && (p - 0.5f * (P[k]->fit.center + P[k + 1]->fit.center)).dot(dirs[k]) >= 0) continue;
        if (!out.empty() && (p - out.back()).squaredNorm() < 1e-8f) continue;
        out.push_back(p);
      }
    }
  return strands;
}

Centerline withoutRepeats(const Centerline& c) {
  Centerline clean;
  for (const auto& p : c)
    if (clean.empty() || (p - clean.back()).squaredNorm() > 1e-8f) clean.push_back(p);
  return clean;
}

// The strands with their ends trimmed where no braid point is near, resampled at 1 mm and
// smoothed; strands shorter than two points are dropped.
BraidCurves trimmedCenterlines(const std::vector<Centerline>& strands, const KdTree3& ctree, float maxRadius,
                               const BraidStructureOptions& o) {
  BraidCurves curves;
  for (const auto& c : strands) {
    std::size_t b = 0, e = c.size();
    const auto near = [&](const Eigen::Vector3f& p) {
      float d = 0;
      ctree.nearest(p, &d);
      return d <= o.trimDistanceMm + maxRadius;
    };
    while (b < e && !near(c[b])) ++b;
    while (e > b && !near(c[e - 1])) --e;
    Centerline t(c.begin() + std::ptrdiff_t(b), c.begin() + std::ptrdiff_t(e));
    if (t.size() < 2) continue;
    t = resampleMm(t, 1.f);
    t = smoothPolyline(std::move(t), o.smoothingPasses);
    Centerline clean = withoutRepeats(t);
    if (clean.size() >= 2) curves.centerlines.push_back(std::move(clean));
  }
  return curves;
}

// Tube radius: half the distance to the nearest other centerline, windowed minimum (6 vertices
// each side), clamped to [0.3, 1.2] x the patches' tube radius.
void assignTubeRadii(BraidCurves& curves, float maxRadius) {
  const int nc = int(curves.centerlines.size());
  curves.radius.resize(std::size_t(nc));
  for (int i = 0; i < nc; ++i) {
    std::vector<Eigen::Vector3f> others;
    for (int j = 0; j < nc; ++j)
      if (j != i) others.insert(others.end(), curves.centerlines[j].begin(), curves.centerlines[j].end());
    const KdTree3 ot(others);
    const Centerline& c = curves.centerlines[i];
    std::vector<float> r(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) {
      float d = 0;
      ot.nearest(c[k], &d);
      r[k] = std::clamp(0.5f * d, 0.3f * maxRadius, 1.2f * maxRadius);
    }
    std::vector<float> w(c.size());
    const int win = 6;
    for (int k = 0; k < int(c.size()); ++k) {
      float mn = r[k];
      for (int q = std::max(0, k - win); q <= std::min(int(c.size()) - 1, k + win); ++q) mn = std::min(mn, r[q]);
      w[k] = mn;
    }
    curves.radius[i] = std::move(w);
  }
}

// The covered points C_b with unit orientations (for trimming and the tube ICP).
struct BraidPoints {
  std::vector<Eigen::Vector3f> pos, ori;
};

BraidPoints coveredPoints(const PointCloud& scan, const std::vector<char>& covered) {
  BraidPoints c;
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (covered[i]) {
      c.pos.push_back(scan.positions[i]);
      c.ori.push_back(scan.orientations[i].normalized());
    }
  return c;
}

// The connected, trimmed, smoothed centerlines of one chain with their radii, aligned to the braid
// points by the tube ICP (section 4.5); fewer than two centerlines means no braid here.
BraidCurves connectChain(const std::vector<const BraidCandidate*>& P, const Eigen::Vector3f& headRef,
                         const BraidPoints& cp, const KdTree3& ctree, const BraidStructureOptions& o) {
  const ChainLines cl = orientedCenterlines(P, headRef);
  int nstrands = 0;
  const std::vector<std::vector<int>> strandOf = strandIndices(cl, P, nstrands);
  const std::vector<Centerline> strands = concatenateAtCutPlanes(cl, strandOf, nstrands, P);
  float maxRadius = 0;
  for (const auto* c : P) maxRadius = std::max(maxRadius, c->geometry.tubeRadius);
  BraidCurves curves = trimmedCenterlines(strands, ctree, maxRadius, o);
  if (curves.centerlines.size() < 2) return curves;
  assignTubeRadii(curves, maxRadius);
  // Tube ICP: one smooth displacement field for all tubes of the braid, toward the braid points.
  alignTubes(curves, cp.pos, cp.ori, ctree, o);
  for (auto& c : curves.centerlines) c = withoutRepeats(c);
  for (std::size_t i = 0; i < curves.centerlines.size(); ++i)
    curves.radius[i].resize(curves.centerlines[i].size(), curves.radius[i].back());
  return curves;
}

// The braid type with the most owned points over the chains' patches ("custom" without any).
std::string majorityType(const std::map<std::string, int>& typeVotes) {
  std::string bestType = "custom";
  int bestVotes = -1;
  for (const auto& [t, v] : typeVotes)
    if (v > bestVotes) {
      bestVotes = v;
      bestType = t;
    }
  return bestType;
}

}  // namespace

BraidStructureResult analyzeBraidStructure(const PointCloud& scan, const std::vector<BraidCandidate>& cands,
                                           const BraidStructureOptions& o, Progress& progress,
                                           const std::string& name) {
  BraidStructureResult res;
  const std::size_t N = scan.size();
  res.pointLabel.assign(N, -1);
  res.covered.assign(N, 0);
  if (cands.empty()) throwInputError(name, "no braid found: no patch fitted the scan well enough");
  if (!scan.hasOrientations()) throwInputError(name, "the scan needs per-point hair orientations");

  // 1. Coverage.
  progress.report(0.0, "coverage");
  const std::vector<std::vector<Cover>> cover = patchCoverage(scan, cands, o);
  std::vector<int> pointOf;
  for (std::size_t i = 0; i < N; ++i)
    if (!cover[i].empty()) {
      pointOf.push_back(int(i));
      res.covered[i] = 1;
    }
  res.braidPoints = pointOf.size();
  if (pointOf.empty()) throwInputError(name, "no braid found: no fitted patch covers any scan point");
  progress.checkCancelled();

  // 2. Labelling (Eq. 4.3-4.5).
  progress.report(0.2, "labelling");
  const MrfProblem g = labellingProblem(scan, cands, cover, pointOf, o);
  SubProgress expansionProgress(progress, 0.2, 0.5, "labelling");
  MrfExpansionResult expansion = alphaExpansion(g, {}, o.expansion, expansionProgress);
  res.energy = expansion.energy;
  const std::vector<int> labels = std::move(expansion.labels);
  progress.checkCancelled();
  const std::vector<int> count = selectPatches(cands, pointOf, labels, o, res);
  if (res.selected.empty()) throwInputError(name, "no braid found: no fitted patch owns enough scan points");
  // Points of unselected labels stay in C_b but get no patch label.
  for (int& l : res.pointLabel)
    if (l >= 0 && count[std::size_t(l)] < o.minLabelPoints) l = -1;

  // 3. Adjacency of the selected patches, one chain per braid.
  progress.report(0.5, "connecting centerlines");
  const Adjacency adj = patchAdjacency(g, labels, res.selected, cands, o);
  const Eigen::Vector3f headRef = headReference(scan, res.covered);
  const std::vector<Chain> braids = patchChains(adj, cands, res.selected, count, headRef, o);
  const BraidPoints cp = coveredPoints(scan, res.covered);
  const KdTree3 ctree(cp.pos);

  // 4. Connection along every chain, 5. radius and tube ICP.
  std::map<std::string, int> typeVotes;
  for (const Chain& br : braids) {
    std::vector<const BraidCandidate*> P;
    for (int s : br.chain) P.push_back(&cands[res.selected[s]]);
    res.chains.push_back({});
    for (int s : br.chain) res.chains.back().push_back(res.selected[s]);
    for (std::size_t k = 0; k < P.size(); ++k)
      typeVotes[braidTypeName(P[k]->type)] += count[std::size_t(res.chains.back()[k])];
    BraidCurves curves = connectChain(P, headRef, cp, ctree, o);
    if (curves.centerlines.size() < 2) continue;
    res.curves.braids.push_back(std::move(curves));
  }
  if (res.curves.braids.empty()) throwInputError(name, "no braid found: the selected patches do not form a braid");
  res.curves.type = majorityType(typeVotes);
  res.tubes = braidTubeMesh(res.curves, o.tubeSides);
  progress.report(1.0, "structure done");
  return res;
}

}  // namespace hairdig
