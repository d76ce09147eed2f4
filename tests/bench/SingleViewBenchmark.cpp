// Benchmarks of the chapter-5 hot paths against the default hairstyle database (loaded from its
// cache, built on first use; HAIRDIG_SV_CACHE overrides the folder): projecting the database for a
// camera, retrieving the best example for one stroke (target <= 100 ms per stroke on two cores),
// and combining five retrieved examples (target <= 5 s).
#include "algorithms/singleview/HairstyleCombination.h"
#include "algorithms/singleview/HairstyleDatabase.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StrokeRetrieval.h"
#include "algorithms/synth/CaptureRig.h"
#include "algorithms/synth/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"

#include <benchmark/benchmark.h>

#include <cstdlib>

using namespace hairdig;

namespace {

const HairstyleDatabase& database() {
  static const HairstyleDatabase db = [] {
    const char* env = std::getenv("HAIRDIG_SV_CACHE");
    NullProgress np;
    return loadOrBuildDefaultDatabase(env ? env : defaultDatabaseCacheDir(), np);
  }();
  return db;
}

const std::vector<Stroke2D>& strokes(const Camera& cam) {
  static const std::vector<Stroke2D> s = [&] {
    HairstyleSynthOptions so;
    so.preset = "wavy";
    so.seed = 901;
    so.strands = 2000;
    NullProgress np;
    return traceStrokesFromTruth(synthesizeHairstyle(defaultHead(), so, np), cam, 5, 3, &defaultHead());
  }();
  return s;
}

void BM_ProjectDatabase(benchmark::State& state) {
  const Camera cam = viewCamera("front", 1024, 1024);
  for (auto _ : state) benchmark::DoNotOptimize(projectDatabase(database(), cam));
}
BENCHMARK(BM_ProjectDatabase)->Unit(benchmark::kMillisecond);

void BM_RetrievePerStroke(benchmark::State& state) {
  const Camera cam = viewCamera("front", 1024, 1024);
  const ProjectedDatabase pd = projectDatabase(database(), cam);
  const auto& s = strokes(cam);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(retrieveExample(pd, s[k++ % s.size()], {}));
}
BENCHMARK(BM_RetrievePerStroke)->Unit(benchmark::kMillisecond);

void BM_CombineFiveExamples(benchmark::State& state) {
  const Camera cam = viewCamera("front", 1024, 1024);
  const ProjectedDatabase pd = projectDatabase(database(), cam);
  const auto matches = retrieveExamples(pd, strokes(cam), {});
  std::vector<CombinationLabel> labels;
  for (const auto& m : matches) labels.push_back({&database().examples[std::size_t(m.example)].strands, m.strand});
  NullProgress np;
  for (auto _ : state) benchmark::DoNotOptimize(combineExamples(labels, defaultHead(), {}, np));
}
BENCHMARK(BM_CombineFiveExamples)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
BENCHMARK_MAIN();
