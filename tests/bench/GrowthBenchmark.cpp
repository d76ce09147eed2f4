// Benchmarks of the shared orientation field and strand growth (algorithms/common) at the sizes
// the chapters use: the field of a 10 000-strand style at 4 mm and at 128 x 192 x 128 over the
// hair box, and 10 000 strands regrown from the scalp. Each run also reports the round-trip F1 at
// (4 mm, 40 deg) of the regrown strands against the source style as a counter.
//   build/tests/bench/bench_growth --benchmark_min_time=1
#include "algorithms/common/MeshDistance.h"
#include "algorithms/common/OrientationField.h"
#include "algorithms/common/ScalpSampler.h"
#include "algorithms/common/StrandGrower.h"
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "model/Progress.h"

#include <benchmark/benchmark.h>

#include <map>

using namespace hairdig;

namespace {

const Hairstyle& style10k(const std::string& preset) {
  static std::map<std::string, Hairstyle> cache;
  auto it = cache.find(preset);
  if (it != cache.end()) return it->second;
  return cache[preset] = synthesizePreset(preset, 10000);
}

Eigen::AlignedBox3f hairBox(const Hairstyle& h) {
  Vec3f lo, hi;
  h.bounds(lo, hi);
  return Eigen::AlignedBox3f(lo - Vec3f::Constant(12.f), hi + Vec3f::Constant(12.f));
}

const ScalarGrid& headSdf() {
  static const ScalarGrid g = [] {
    NullProgress p;
    ScalarGrid sdf(80, 110, 80, Vec3f(-160, -330, -160), 4.f, 0.f);
    for (int z = 0; z < sdf.nz(); ++z)
      for (int y = 0; y < sdf.ny(); ++y)
        for (int x = 0; x < sdf.nx(); ++x) sdf.at(x, y, z) = defaultHeadSdf(sdf.cellCenter(x, y, z));
    return sdf;
  }();
  return g;
}

void BM_FieldFromStrands4mm(benchmark::State& state) {
  const Hairstyle& h = style10k("wavy");
  NullProgress p;
  for (auto _ : state) benchmark::DoNotOptimize(buildOrientationFieldFromStrands(h, hairBox(h), {}, p).direction.size());
}
BENCHMARK(BM_FieldFromStrands4mm)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_FieldFromStrands128x192x128(benchmark::State& state) {
  const Hairstyle& h = style10k("wavy");
  NullProgress p;
  const Eigen::AlignedBox3f box = hairBox(h);
  OrientationFieldOptions o;
  o.voxelMm = std::max({box.sizes().x() / 127.f, box.sizes().y() / 191.f, box.sizes().z() / 127.f});
  for (auto _ : state) benchmark::DoNotOptimize(buildOrientationFieldFromStrands(h, box, o, p).direction.size());
}
BENCHMARK(BM_FieldFromStrands128x192x128)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_Regrow10kFromScalp(benchmark::State& state) {
  const std::string preset = state.range(0) == 0 ? "straight-long" : state.range(0) == 1 ? "wavy" : "curly";
  state.SetLabel(preset);
  const Hairstyle& h = style10k(preset);
  NullProgress p;
  const OrientationField field = buildOrientationFieldFromStrands(h, hairBox(h), {}, p);
  std::vector<GrowSeed> seeds;
  for (const ScalpSample& s : sampleScalp(defaultHead(), 10000, 7)) seeds.push_back({s.position + 2.f * s.normal, Vec3f::Zero()});
  GrowInputs in;
  in.field = &field;
  in.headSignedDistance = &headSdf();
  StrandGrowerOptions o;
  o.minFieldDensity = 0.05f;
  o.maxLengthMm = 450.f;
  Hairstyle grown;
  for (auto _ : state) grown = growStrands(in, seeds, o, p);
  EvalOptions eo;
  eo.thresholds = {{4.f, 40.f}};
  eo.head = &defaultHead();
  const EvalResult r = evaluateStrands(grown, h, eo, p);
  state.counters["f1_4mm"] = r.thresholds[0].f1;
  state.counters["precision"] = r.thresholds[0].precision;
  state.counters["recall"] = r.thresholds[0].recall;
  state.counters["strands"] = double(grown.strandCount());
}
BENCHMARK(BM_Regrow10kFromScalp)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
