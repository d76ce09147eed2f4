#include "algorithms/capture/StrandVoting.h"

#include "algorithms/common/MeanShift.h"
#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <unordered_set>

namespace hairdig {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// R = Ry(a) Rx(b) Rz(c).
Eigen::Vector3f eulerYXZ(const Eigen::Matrix3f& R) {
  const float b = std::asin(std::clamp(-R(1, 2), -1.f, 1.f));
  const float a = std::atan2(R(0, 2), R(2, 2));
  const float c = std::atan2(R(1, 0), R(1, 1));
  return {a, b, c};
}

Eigen::Matrix3f fromEulerYXZ(const Eigen::Vector3f& e) {
  return (Eigen::AngleAxisf(e[0], Eigen::Vector3f::UnitY()) * Eigen::AngleAxisf(e[1], Eigen::Vector3f::UnitX()) *
          Eigen::AngleAxisf(e[2], Eigen::Vector3f::UnitZ()))
      .toRotationMatrix();
}

}  // namespace

std::array<float, 7> voteCoordinates(const RigidTransform& T, const Eigen::Vector3f& c, int example,
                                     const StrandVotingOptions& o) {
  const Eigen::Vector3f t = T.u - c + T.R * c;
  const Eigen::Vector3f r = eulerYXZ(T.R) * o.rotationScale;
  return {t.x(), t.y(), t.z(), r.x(), r.y(), r.z(), o.indexScale * static_cast<float>(example)};
}

RigidTransform transformFromCoordinates(const std::array<float, 7>& x, const Eigen::Vector3f& c,
                                        const StrandVotingOptions& o) {
  RigidTransform T;
  T.R = fromEulerYXZ(Eigen::Vector3f(x[3], x[4], x[5]) / o.rotationScale);
  const Eigen::Vector3f t(x[0], x[1], x[2]);
  T.u = c + t - T.R * c;
  return T;
}

std::vector<int> chooseVotingCovers(const Hairstyle& cover, const StrandVotingOptions& o) {
  std::vector<int> order;
  std::vector<float> len(cover.strandCount());
  for (std::size_t i = 0; i < cover.strandCount(); ++i) {
    len[i] = cover.strandSize(i) >= 2 ? cover.strandLength(i) : 0.f;
    if (len[i] >= o.minCoverLengthMm) order.push_back(static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return len[a] > len[b]; });
  std::vector<int> chosen;
  std::vector<int> rest;
  std::unordered_set<std::int64_t> used;
  const float v = std::max(o.votingVoxelMm, 0.1f);
  for (int i : order) {
    if (chosen.size() >= o.maxVotingCovers) break;
    const auto s = cover.strand(static_cast<std::size_t>(i));
    const Vec3f mid = s[s.size() / 2];
    const std::int64_t key = (static_cast<std::int64_t>(std::floor(mid.x() / v)) & 0x1FFFFF) |
                             ((static_cast<std::int64_t>(std::floor(mid.y() / v)) & 0x1FFFFF) << 21) |
                             ((static_cast<std::int64_t>(std::floor(mid.z() / v)) & 0x1FFFFF) << 42);
    if (used.insert(key).second)
      chosen.push_back(i);
    else
      rest.push_back(i);
  }
  // Fill up with the longest remaining ones when the voxels ran out.
  for (int i : rest) {
    if (chosen.size() >= o.maxVotingCovers) break;
    chosen.push_back(i);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

RigidTransform initialExampleTransform(const ExampleSet& set, int e, std::span<const Vec3f> samples,
                                       const Eigen::Vector3f& up) {
  if (!set.canonical[static_cast<std::size_t>(e)] || samples.empty()) return {};
  const auto ex = set.strands.strand(static_cast<std::size_t>(e));
  Vec3f centroid = Vec3f::Zero();
  for (const auto& p : samples) centroid += p;
  centroid /= static_cast<float>(samples.size());
  // Canonical growth direction: from the pivot towards the example's middle, horizontally.
  Vec3f a = ex[ex.size() / 2] - set.pivot;
  Vec3f b = centroid - set.pivot;
  a -= a.dot(up) * up;
  b -= b.dot(up) * up;
  if (a.norm() < 1e-3f || b.norm() < 1e-3f) return {};
  a.normalize();
  b.normalize();
  const float angle = std::atan2(up.dot(a.cross(b)), a.dot(b));
  return rotationAbout(set.pivot, up, angle);
}

std::vector<Vec3f> rootCandidates(std::span<const Vec3f> samples, const ScalpSurface& scalp, int count, float radius,
                                  std::uint64_t seed, std::uint64_t item) {
  std::vector<Vec3f> out;
  if (samples.empty() || count <= 0) return out;
  float best = std::numeric_limits<float>::infinity();
  int bestIdx = -1;
  for (const auto& p : samples) {
    float d = 0;
    const int j = scalp.nearest(p, &d);
    if (j >= 0 && d < best) {
      best = d;
      bestIdx = j;
    }
  }
  if (bestIdx < 0) return out;
  const Vec3f s0 = scalp.positions()[static_cast<std::size_t>(bestIdx)];
  out.push_back(s0);
  std::vector<int> idx;
  scalp.tree().radius(s0, radius, idx);
  Rng rng = itemRng(seed, item);
  for (int k = 1; k < count && !idx.empty(); ++k) {
    const std::size_t pick = std::uniform_int_distribution<std::size_t>(0, idx.size() - 1)(rng);
    out.push_back(scalp.positions()[static_cast<std::size_t>(idx[pick])]);
  }
  return out;
}

namespace {

// The votes of one cover strand (steps 1-3, Eq. 3.4): every example screened by a short ICP from
// the nearest root, the screenKeep best aligned from every root candidate; a vote per example
// whose best alignment is within errorThreshold. runs counts the ICP runs.
std::vector<Vote> coverVotes(const ExampleIndex& index, int c, const std::vector<Vec3f>& S,
                             const std::vector<Vec3f>& roots, const Eigen::Vector3f& up, const StrandVotingOptions& o,
                             std::size_t& runs) {
  const ExampleSet& set = index.set();
  const int ne = static_cast<int>(set.size());
  std::vector<Vote> votes;
  std::vector<std::pair<float, int>> screen;
  screen.reserve(static_cast<std::size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    const RigidTransform T0 = initialExampleTransform(set, e, S, up);
    const IcpResult r = alignExample(index, e, S, &roots[0], T0, o.screenIterations);
    ++runs;
    screen.push_back({r.error / std::max(1, r.samples), e});
  }
  const std::size_t keep = std::min<std::size_t>(screen.size(), static_cast<std::size_t>(std::max(1, o.screenKeep)));
  std::partial_sort(screen.begin(), screen.begin() + static_cast<std::ptrdiff_t>(keep), screen.end());
  for (std::size_t q = 0; q < keep; ++q) {
    const int e = screen[q].second;
    const RigidTransform T0 = initialExampleTransform(set, e, S, up);
    IcpResult best;
    bool have = false;
    for (const auto& root : roots) {
      const IcpResult r = alignExample(index, e, S, &root, T0, o.icpIterations);
      ++runs;
      if (!have || r.error < best.error) {
        best = r;
        have = true;
      }
    }
    if (!have || best.meanDistance > o.errorThreshold) continue;
    Vote v;
    v.cover = c;
    v.example = e;
    v.T = best.T;
    v.coords = voteCoordinates(best.T, set.pivot, e, o);
    v.error = best.error;
    v.samples = best.samples;
    v.matched = best.matchedExample;
    v.firstMatched = best.firstMatched;
    v.lastMatched = best.lastMatched;
    v.rootMatch = best.rootMatch;
    votes.push_back(v);
  }
  return votes;
}

// Steps 1-3 over the voting covers (parallel, in cover order): res.votes and res.icpRuns.
void castVotes(const ExampleIndex& index, const std::vector<std::vector<Vec3f>>& samples, const ScalpSurface& scalp,
               const StrandVotingOptions& o, Progress& progress, VotingResult& res) {
  const std::size_t nv = res.votingCovers.size();
  const Eigen::Vector3f up = scalp.up();
  std::vector<std::vector<Vote>> perCover(nv);
  std::atomic<std::size_t> done{0}, icpRuns{0};
  std::atomic<bool> cancelled{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 4), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) {
      if (cancelled.load(std::memory_order_relaxed)) return;
      const int c = res.votingCovers[k];
      const auto& S = samples[static_cast<std::size_t>(c)];
      const std::vector<Vec3f> roots =
          rootCandidates(S, scalp, o.rootCandidates, o.rootRadiusMm, o.seed, static_cast<std::uint64_t>(c));
      if (roots.empty()) continue;
      std::size_t runs = 0;
      perCover[k] = coverVotes(index, c, S, roots, up, o, runs);
      icpRuns += runs;
      const std::size_t d = ++done;
      if (d % 16 == 0) {
        if (progress.cancelled()) cancelled = true;
      }
    }
  });
  progress.checkCancelled();
  for (auto& v : perCover) res.votes.insert(res.votes.end(), v.begin(), v.end());
  res.icpRuns = icpRuns.load();
}

// Step 4 for example e: the mean shift over its votes' 6-D coordinates (weight: matched samples)
// and its distinct modes, sought from at most maxSeedsPerExample of the votes.
std::unique_ptr<MeanShift> exampleModes(int e, const std::vector<int>& ids, const std::vector<Vote>& votes,
                                        const StrandVotingOptions& o, std::vector<VoteMode>& found) {
  MeanShiftOptions mso;
  mso.bandwidth = o.bandwidth;
  std::vector<float> pts, w;
  pts.reserve(ids.size() * 6);
  for (int id : ids) {
    const Vote& v = votes[static_cast<std::size_t>(id)];
    for (int k = 0; k < 6; ++k) pts.push_back(v.coords[static_cast<std::size_t>(k)]);
    w.push_back(static_cast<float>(std::max(1, v.matched)));
  }
  auto ms = std::make_unique<MeanShift>(6, std::move(pts), std::move(w), mso);
  const int n = ms->size();
  const int stride = std::max(1, (n + o.maxSeedsPerExample - 1) / std::max(1, o.maxSeedsPerExample));
  for (int s = 0; s < n; s += stride) {
    float x[6];
    std::copy(ms->point(s), ms->point(s) + 6, x);
    const double rho = ms->seek(x);
    bool dup = false;
    for (auto& m : found) {
      double d2 = 0;
      for (int k = 0; k < 6; ++k) d2 += double(m.coords[static_cast<std::size_t>(k)] - x[k]) * (m.coords[static_cast<std::size_t>(k)] - x[k]);
      if (d2 < 0.25 * o.bandwidth * o.bandwidth) {
        dup = true;
        break;
      }
    }
    if (dup) continue;
    VoteMode m;
    m.example = e;
    for (int k = 0; k < 6; ++k) m.coords[static_cast<std::size_t>(k)] = x[k];
    m.coords[6] = o.indexScale * static_cast<float>(e);
    m.density = rho;
    found.push_back(m);
  }
  return ms;
}

// The cover samples in one tree, each knowing its cover strand (membership tests).
struct CoverSampleIndex {
  std::vector<Vec3f> pts;
  std::vector<int> coverOf;
  std::unique_ptr<KdTree3> tree;

  explicit CoverSampleIndex(const std::vector<std::vector<Vec3f>>& samples) {
    for (std::size_t i = 0; i < samples.size(); ++i)
      for (const auto& p : samples[i]) {
        pts.push_back(p);
        coverOf.push_back(static_cast<int>(i));
      }
    tree = std::make_unique<KdTree3>(pts, 16);
  }
};

// The mean shifts and modes of every example, and for every vote its slot in its example's shift.
struct VoteModes {
  std::vector<std::unique_ptr<MeanShift>> shifts;
  std::vector<int> slot;
};

VoteModes findModes(int ne, const StrandVotingOptions& o, VotingResult& res) {
  std::vector<std::vector<int>> byExample(static_cast<std::size_t>(ne));
  for (std::size_t i = 0; i < res.votes.size(); ++i)
    byExample[static_cast<std::size_t>(res.votes[i].example)].push_back(static_cast<int>(i));
  VoteModes vm;
  vm.shifts.resize(static_cast<std::size_t>(ne));
  std::vector<std::vector<VoteMode>> modesOf(static_cast<std::size_t>(ne));
  tbb::parallel_for(0, ne, [&](int e) {
    const auto& ids = byExample[static_cast<std::size_t>(e)];
    if (ids.empty()) return;
    vm.shifts[static_cast<std::size_t>(e)] = exampleModes(e, ids, res.votes, o, modesOf[static_cast<std::size_t>(e)]);
  });
  for (auto& m : modesOf) res.modes.insert(res.modes.end(), m.begin(), m.end());
  vm.slot.assign(res.votes.size(), 0);
  for (int e = 0; e < ne; ++e) {
    const auto& ids = byExample[static_cast<std::size_t>(e)];
    for (std::size_t j = 0; j < ids.size(); ++j) vm.slot[static_cast<std::size_t>(ids[j])] = static_cast<int>(j);
  }
  return vm;
}

// Reveals the cover strands of an accepted mode (Eq. 3.4 with the fixed T): the unclustered covers
// near the transformed example whose matching error is within memberThreshold.
StrandCluster revealCluster(const ExampleIndex& index, const VoteMode& mode, int best, const CoverSampleIndex& covers,
                            const std::vector<std::vector<Vec3f>>& samples, const VotingResult& res,
                            const StrandVotingOptions& o) {
  const ExampleSet& set = index.set();
  const int e = mode.example;
  StrandCluster cl;
  cl.example = e;
  cl.mode = best;
  cl.T = transformFromCoordinates(mode.coords, set.pivot, o);
  cl.density = mode.density;
  const auto ex = set.strands.strand(static_cast<std::size_t>(e));
  for (const auto& p : ex) cl.examplePoints.push_back(cl.T.apply(p));
  std::vector<int> cand, idx;
  for (const auto& p : cl.examplePoints) {
    covers.tree->radius(p, o.memberSearchMm, idx);
    for (int j : idx) cand.push_back(covers.coverOf[static_cast<std::size_t>(j)]);
  }
  std::sort(cand.begin(), cand.end());
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  for (int c : cand) {
    if (res.coverCluster[static_cast<std::size_t>(c)] >= 0) continue;
    const auto& S = samples[static_cast<std::size_t>(c)];
    if (S.empty()) continue;
    const IcpResult r = matchingError(index, e, S, cl.T);
    if (r.meanDistance <= o.memberThreshold) cl.covers.push_back(c);
  }
  return cl;
}

// Greedy clustering: the densest live mode (re-sought when its example's votes changed) is
// accepted when it reveals at least minClusterCovers covers, whose votes then leave every mean
// shift; a mode revealing none drops its own votes.
void clusterModes(const ExampleIndex& index, const std::vector<std::vector<Vec3f>>& samples, VoteModes& vm,
                  const StrandVotingOptions& o, Progress& progress, VotingResult& res) {
  const int ne = static_cast<int>(index.set().size());
  const CoverSampleIndex covers(samples);
  std::vector<std::vector<int>> votesOfCover(samples.size());
  for (std::size_t i = 0; i < res.votes.size(); ++i)
    votesOfCover[static_cast<std::size_t>(res.votes[i].cover)].push_back(static_cast<int>(i));
  std::vector<int> version(static_cast<std::size_t>(ne), 0), modeVersion(res.modes.size(), 0);
  std::vector<std::uint8_t> dead(res.modes.size(), 0);
  while (static_cast<int>(res.clusters.size()) < o.maxClusters) {
    int best = -1;
    for (std::size_t m = 0; m < res.modes.size(); ++m) {
      if (dead[m]) continue;
      if (best < 0 || res.modes[m].density > res.modes[static_cast<std::size_t>(best)].density) best = static_cast<int>(m);
    }
    if (best < 0 || res.modes[static_cast<std::size_t>(best)].density <= 0) break;
    VoteMode& mode = res.modes[static_cast<std::size_t>(best)];
    const int e = mode.example;
    MeanShift& ms = *vm.shifts[static_cast<std::size_t>(e)];
    if (modeVersion[static_cast<std::size_t>(best)] != version[static_cast<std::size_t>(e)]) {
      mode.density = ms.seek(mode.coords.data());
      modeVersion[static_cast<std::size_t>(best)] = version[static_cast<std::size_t>(e)];
      if (mode.density <= 0) dead[static_cast<std::size_t>(best)] = 1;
      continue;
    }
    StrandCluster cl = revealCluster(index, mode, best, covers, samples, res, o);
    dead[static_cast<std::size_t>(best)] = 1;
    if (static_cast<int>(cl.covers.size()) < std::max(1, o.minClusterCovers)) {
      // Nothing revealed: drop the votes of this mode so that it is not found again.
      for (int j : ms.within(mode.coords.data())) ms.setActive(j, false);
      ++version[static_cast<std::size_t>(e)];
      continue;
    }
    const int ci = static_cast<int>(res.clusters.size());
    mode.cluster = ci;
    for (int c : cl.covers) {
      res.coverCluster[static_cast<std::size_t>(c)] = ci;
      for (int vi : votesOfCover[static_cast<std::size_t>(c)]) {
        const int ve = res.votes[static_cast<std::size_t>(vi)].example;
        MeanShift& vs = *vm.shifts[static_cast<std::size_t>(ve)];
        if (vs.active(vm.slot[static_cast<std::size_t>(vi)])) {
          vs.setActive(vm.slot[static_cast<std::size_t>(vi)], false);
          ++version[static_cast<std::size_t>(ve)];
        }
      }
    }
    res.clusters.push_back(std::move(cl));
    if (res.clusters.size() % 64 == 0) progress.checkCancelled();
  }
}

}  // namespace

VotingResult voteAndCluster(const Hairstyle& cover, const ExampleIndex& index, const ScalpSurface& scalp,
                            const StrandVotingOptions& o, Progress& progress) {
  VotingResult res;
  const ExampleSet& set = index.set();
  const int ne = static_cast<int>(set.size());
  res.coverCluster.assign(cover.strandCount(), -1);
  if (ne == 0 || cover.empty()) return res;
  const auto t0 = std::chrono::steady_clock::now();

  // Fitting samples of every cover strand.
  std::vector<std::vector<Vec3f>> samples(cover.strandCount());
  tbb::parallel_for(std::size_t(0), cover.strandCount(), [&](std::size_t i) {
    if (cover.strandSize(i) >= 2 && cover.strandLength(i) >= o.minCoverLengthMm)
      samples[i] = fittingSamples(cover.strand(i), o.coverSpacingMm, o.coverMinSamples, o.coverMaxSamples);
  });

  // 1-3: votes.
  res.votingCovers = chooseVotingCovers(cover, o);
  progress.report(0.0, "voting");
  castVotes(index, samples, scalp, o, progress, res);
  res.votingSeconds = secondsSince(t0);
  progress.report(0.6, "mean shift");

  // 4: mean shift per example, then greedy clusters.
  const auto t1 = std::chrono::steady_clock::now();
  VoteModes vm = findModes(ne, o, res);
  progress.checkCancelled();
  clusterModes(index, samples, vm, o, progress, res);
  res.clusteringSeconds = secondsSince(t1);
  progress.report(1.0, "clusters");
  return res;
}

}  // namespace hairdig
