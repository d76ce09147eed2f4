#include "algorithms/capture/DatabaseSelection.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

namespace hairdig {

DatabaseSelection selectDatabases(const Hairstyle& cover, const std::vector<ExampleDatabase>& dbs,
                                  const HeadModel& head, const ScalpSurface& scalp,
                                  const ExampleDatabaseOptions& dbOptions, const StrandVotingOptions& voting,
                                  const DatabaseSelectionOptions& o, Progress& progress) {
  DatabaseSelection sel;
  const int nd = static_cast<int>(dbs.size());
  if (nd == 0) return sel;
  StrandVotingOptions vo = voting;
  vo.maxVotingCovers = o.sampleCovers;
  vo.votingVoxelMm = std::max(voting.votingVoxelMm, 25.f);
  const std::vector<int> covers = chooseVotingCovers(cover, vo);
  const std::size_t nc = covers.size();
  std::vector<std::vector<Vec3f>> samples(nc);
  for (std::size_t k = 0; k < nc; ++k)
    samples[k] = fittingSamples(cover.strand(static_cast<std::size_t>(covers[k])), vo.coverSpacingMm,
                                vo.coverMinSamples, vo.coverMaxSamples);
  const float top = scalpTopLocalY(head);
  const float cap = o.capFactor * voting.errorThreshold;
  std::vector<std::vector<double>> score(static_cast<std::size_t>(nd), std::vector<double>(nc, cap));
  for (int d = 0; d < nd; ++d) {
    progress.report(double(d) / nd, "database selection");
    progress.checkCancelled();
    ExampleSet set;
    placeExampleDatabases(set, dbs, {d}, head, dbOptions, top, o.thinning);
    const ExampleIndex index(set);
    const int ne = static_cast<int>(set.size());
    tbb::parallel_for(std::size_t(0), nc, [&](std::size_t k) {
      const auto& S = samples[k];
      const auto roots = rootCandidates(S, scalp, o.rootCandidates, vo.rootRadiusMm, vo.seed,
                                        static_cast<std::uint64_t>(covers[k]));
      if (roots.empty() || ne == 0) return;
      std::vector<std::pair<float, int>> screen;
      for (int e = 0; e < ne; ++e) {
        const IcpResult r = alignExample(index, e, S, &roots[0], initialExampleTransform(set, e, S, scalp.up()),
                                         vo.screenIterations);
        screen.push_back({r.error / std::max(1, r.samples), e});
      }
      const std::size_t keep = std::min<std::size_t>(screen.size(), static_cast<std::size_t>(std::max(1, o.screenKeep)));
      std::partial_sort(screen.begin(), screen.begin() + static_cast<std::ptrdiff_t>(keep), screen.end());
      double best = cap;
      for (std::size_t q = 0; q < keep; ++q) {
        const int e = screen[q].second;
        for (const auto& root : roots) {
          const IcpResult r = alignExample(index, e, S, &root, initialExampleTransform(set, e, S, scalp.up()),
                                           o.icpIterations);
          best = std::min(best, double(r.meanDistance));
        }
      }
      score[static_cast<std::size_t>(d)][k] = best;
    });
  }
  for (int d = 0; d < nd; ++d) {
    DatabaseScore s;
    s.database = d;
    s.name = exampleDatabaseName(dbs[static_cast<std::size_t>(d)].params);
    const auto& v = score[static_cast<std::size_t>(d)];
    s.meanScore = nc ? std::accumulate(v.begin(), v.end(), 0.0) / double(nc) : cap;
    std::size_t fit = 0;
    for (double x : v) fit += x <= voting.errorThreshold ? 1 : 0;
    s.fitFraction = nc ? double(fit) / double(nc) : 0.0;
    sel.scores.push_back(s);
  }
  // Greedy iterative selection.
  std::vector<double> cur(nc, cap);
  auto meanWith = [&](int d) {
    double m = 0;
    for (std::size_t k = 0; k < nc; ++k) m += std::min(cur[k], score[static_cast<std::size_t>(d)][k]);
    return nc ? m / double(nc) : cap;
  };
  double curMean = cap;
  while (static_cast<int>(sel.selected.size()) < std::min(o.maxDatabases, nd)) {
    int best = -1;
    double bestMean = 0;
    for (int d = 0; d < nd; ++d) {
      if (std::find(sel.selected.begin(), sel.selected.end(), d) != sel.selected.end()) continue;
      const double m = meanWith(d);
      if (best < 0 || m < bestMean - 1e-12) {
        best = d;
        bestMean = m;
      }
    }
    if (best < 0) break;
    const bool need = static_cast<int>(sel.selected.size()) < std::max(1, o.minDatabases);
    if (!need && bestMean > curMean * (1.0 - o.minImprovement)) break;
    sel.selected.push_back(best);
    for (std::size_t k = 0; k < nc; ++k) cur[k] = std::min(cur[k], score[static_cast<std::size_t>(best)][k]);
    curMean = bestMean;
  }
  progress.report(1.0, "database selection");
  return sel;
}

}  // namespace hairdig
