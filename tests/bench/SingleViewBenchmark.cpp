// Benchmarks of the chapter-5 hot paths against the default hairstyle database (loaded from its
// cache, built on first use; HAIRDIG_SV_CACHE overrides the folder, HAIRDIG_SV_DB names a database
// file to use instead, e.g. one built from resources/database/portraits.json): projecting the database for a
// camera, retrieving the best example for one stroke (target <= 100 ms per stroke on two cores),
// and combining five retrieved examples (target <= 5 s); the 2-D orientation map of a 1024 px
// portrait (target <= 1.5 s, error no worse than a dense 180-orientation bank).
#include "algorithms/singleview/HairstyleCombination.h"
#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/common/OrientationMap2D.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StrokeRetrieval.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <ctime>

using namespace hairdig;

namespace {

const HairstyleDatabase& database() {
  static const HairstyleDatabase db = [] {
    NullProgress np;
    if (const char* file = std::getenv("HAIRDIG_SV_DB")) return readHairstyleDatabase(file);
    const char* env = std::getenv("HAIRDIG_SV_CACHE");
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
  StrokeRetrievalOptions o;
  o.prePassStep = int(state.range(0));
  std::size_t k = 0;
  const std::clock_t c0 = std::clock();
  for (auto _ : state) benchmark::DoNotOptimize(retrieveExample(pd, s[k++ % s.size()], o));
  // All threads' CPU time per stroke (the wall time depends on the machine's load).
  state.counters["cpu_ms_all_threads"] =
      1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC / double(std::max<std::int64_t>(1, state.iterations()));
}
BENCHMARK(BM_RetrievePerStroke)->Unit(benchmark::kMillisecond)->Arg(16)->Arg(0);

// The five strokes together (retrieveExamples: candidates within the slack of each stroke and the
// consistent choice among them; Arg 0 = consistencyWeight 0, every stroke on its own). Time per
// iteration is for all five strokes; ms_per_stroke divides the wall time by five.
void BM_RetrieveFiveStrokes(benchmark::State& state) {
  const Camera cam = viewCamera("front", 1024, 1024);
  const ProjectedDatabase pd = projectDatabase(database(), cam);
  const auto& s = strokes(cam);
  StrokeRetrievalOptions o;
  if (state.range(0) == 0) o.consistencyWeight = 0;
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) benchmark::DoNotOptimize(retrieveExamples(pd, s, o));
  const double n = double(std::max<std::int64_t>(1, state.iterations())) * double(s.size());
  state.counters["ms_per_stroke"] =
      1000.0 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
  state.counters["cpu_ms_all_threads_per_stroke"] = 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC / n;
}
BENCHMARK(BM_RetrieveFiveStrokes)->Unit(benchmark::kMillisecond)->Arg(1)->Arg(0);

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

// The 2-D orientation map of a 1024 x 1024 synthetic portrait inside its hair mask (target
// <= 1.5 s on two cores), with the mean sign-free angular error against the renderer's true map
// as a counter: the default 32-bin bank with sub-bin peaks and refinement, the same bank raw, and
// a dense 180-orientation bank raw and refined (the reference the default must not be worse than).
struct PortraitFixture {
  RenderedPhoto photo;
};

const PortraitFixture& portrait() {
  static const PortraitFixture f = [] {
    HairstyleSynthOptions so;
    so.preset = "wavy";
    so.seed = 911;
    so.length = 330.f;
    NullProgress np;
    const Hairstyle truth = synthesizeHairstyle(defaultHead(), so, np);
    PhotoRenderOptions ro;
    ro.camera = viewCamera("front", 1024, 1024);
    return PortraitFixture{renderPhoto(truth, defaultHead(), ro, np)};
  }();
  return f;
}

double meanMapErrorDeg(const OrientationMap& m, const RenderedPhoto& p) {
  double e = 0;
  std::size_t n = 0;
  for (int y = 0; y < p.hairMask.height; ++y)
    for (int x = 0; x < p.hairMask.width; ++x)
      if (p.hairMask.row(y)[x]) {
        const std::size_t i = m.index(x, y);
        e += orientationAngleDifference(m.angle[i], p.orientation.angle[i]);
        ++n;
      }
  return n ? e / n * 180.0 / 3.14159265358979323846 : 90.0;
}

void BM_OrientationMap1024(benchmark::State& state) {
  const PortraitFixture& f = portrait();
  OrientationMap2DOptions o;
  o.orientations = int(state.range(0));
  o.refinementIterations = int(state.range(1));
  NullProgress np;
  OrientationMap m;
  // Process CPU time (all threads) per map: on a loaded machine wall time says little, and on two
  // idle cores the map takes at least cpu_s_all_threads / 2.
  const std::clock_t c0 = std::clock();
  for (auto _ : state) {
    m = computeOrientationMap(f.photo.image, &f.photo.hairMask, o, np);
    benchmark::DoNotOptimize(m.angle.data());
  }
  state.counters["cpu_s_all_threads"] = double(std::clock() - c0) / CLOCKS_PER_SEC / double(state.iterations());
  state.counters["mean_error_deg"] = meanMapErrorDeg(m, f.photo);
}
BENCHMARK(BM_OrientationMap1024)
    ->ArgNames({"bins", "refine"})
    ->Args({32, 3})
    ->Args({32, 0})
    ->Args({180, 0})
    ->Args({180, 3})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
BENCHMARK_MAIN();
