// bench_capture: strand voting and synthesis (thesis 3.4-3.5) on cover strands cut from a
// synthetic straight-long hairstyle, with a small draped example database (no simulation).
#include "algorithms/capture/StrandSynthesis.h"
#include "algorithms/capture/StrandVoting.h"
#include "algorithms/common/Random.h"
#include "algorithms/synth/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace hairdig;

namespace {

Hairstyle coverFromTruth(const Hairstyle& truth) {
  Hairstyle cover;
  for (std::size_t s = 0; s < truth.strandCount(); s += 2) {
    Rng rng = itemRng(9, s);
    const auto pts = resamplePolyline(truth.strand(s), static_cast<std::size_t>(truth.strandLength(s)) + 2);
    for (std::size_t i = 0; i + 30 < pts.size(); i += 90) {
      std::vector<Vec3f> piece(pts.begin() + static_cast<std::ptrdiff_t>(i), pts.begin() + static_cast<std::ptrdiff_t>(i + 30));
      for (auto& p : piece) p += Vec3f(gaussian(rng, 0.3f), gaussian(rng, 0.3f), gaussian(rng, 0.3f));
      cover.addStrand(piece);
    }
  }
  return cover;
}

ExampleSet drapedExamples() {
  ExampleSet set;
  set.databaseNames = {"draped"};
  set.pivot = Vec3f(0, 20, 0);
  const float R = 92.f;
  for (float L : {150.f, 250.f, 350.f})
    for (int k = 0; k < 16; ++k) {
      std::vector<Vec3f> p;
      for (int i = 0; i < 100; ++i) {
        const float s = L * i / 99.f, arc = R * 1.5707963f;
        Vec3f q = s < arc ? Vec3f(0.f, R * std::cos(s / R), -R * std::sin(s / R)) : Vec3f(0.f, -(s - arc), -R);
        q.x() += 0.1f * (k - 7.5f) * std::min(s, arc) * 0.5f;
        p.push_back(q + set.pivot);
      }
      set.strands.addStrand(p);
      set.database.push_back(0);
      set.sourceStrand.push_back(k);
      set.canonical.push_back(1);
    }
  return set;
}

void BM_VoteAndSynthesize(benchmark::State& state) {
  const HeadModel& head = defaultHead();
  NullProgress np;
  HairstyleSynthOptions hs;
  hs.strands = 2000;
  const Hairstyle truth = synthesizeHairstyle(head, hs, np);
  const Hairstyle cover = coverFromTruth(truth);
  const ExampleSet set = drapedExamples();
  const ExampleIndex index(set);
  const ScalpSurface scalp(head);
  const HeadProximity prox(head);
  StrandVotingOptions vo;
  vo.maxVotingCovers = static_cast<std::size_t>(state.range(0));
  StrandSynthesisOptions so;
  so.strandCount = 30000;
  for (auto _ : state) {
    const VotingResult v = voteAndCluster(cover, index, scalp, vo, np);
    const SynthesisResult r = synthesizeFromClusters(cover, v, scalp, prox, so, np);
    benchmark::DoNotOptimize(r.strands.pointCount());
    state.counters["votes"] = static_cast<double>(v.votes.size());
    state.counters["clusters"] = static_cast<double>(v.clusters.size());
    state.counters["strands"] = static_cast<double>(r.strands.strandCount());
  }
}
BENCHMARK(BM_VoteAndSynthesize)->Arg(300)->Arg(1200)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
