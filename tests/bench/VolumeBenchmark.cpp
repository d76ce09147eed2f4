// Benchmarks of the volumetric representation (7.2) at the thesis size: occupancy + flow of a
// 10 000-strand style at 128 x 192 x 128 (target <= 10 s on two cores), regrowing 10 000 strands
// from it (target <= 5 s), and the OpenVDB write + read. The regrow run reports the round-trip F1
// at (4 mm, 40 deg) against the source style.
//   build/tests/bench/bench_volume
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/common/HairVolume.h"
#include "algorithms/volume/Regrow.h"
#include "algorithms/volume/VolumeVdb.h"
#include "model/Progress.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

using namespace hairdig;

namespace {

const std::string& presetOf(int i) {
  static const std::vector<std::string> names = hairstylePresetNames();
  return names[std::size_t(i) % names.size()];
}

const Hairstyle& style10k(const std::string& preset) {
  static std::map<std::string, Hairstyle> cache;
  auto it = cache.find(preset);
  if (it != cache.end()) return it->second;
  return cache[preset] = synthesizePreset(preset, 10000);
}

const HairVolume& volumeOf(const std::string& preset) {
  static std::map<std::string, HairVolume> cache;
  auto it = cache.find(preset);
  if (it != cache.end()) return it->second;
  NullProgress p;
  return cache[preset] = buildHairVolume(style10k(preset), HairVolumeOptions{}, p);
}

void BM_Volume10k(benchmark::State& state) {
  const std::string& preset = presetOf(int(state.range(0)));
  state.SetLabel(preset);
  const Hairstyle& h = style10k(preset);
  NullProgress p;
  for (auto _ : state) benchmark::DoNotOptimize(buildHairVolume(h, HairVolumeOptions{}, p).occupancy.size());
}
BENCHMARK(BM_Volume10k)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);

void BM_Regrow10k(benchmark::State& state) {
  const std::string& preset = presetOf(int(state.range(0)));
  state.SetLabel(preset);
  const HairVolume& vol = volumeOf(preset);
  NullProgress p;
  RegrowOptions o;
  o.strands = 10000;
  o.headSdf = [](const Vec3f& q) { return defaultHeadSdf(q); };
  Hairstyle grown;
  for (auto _ : state) grown = regrowStrands(vol, defaultHead(), o, p);
  EvalOptions eo;
  eo.thresholds = {{4.f, 40.f}};
  const EvalResult r = evaluateStrands(grown, style10k(preset), eo, p);
  state.counters["f1_4mm"] = r.thresholds[0].f1;
  state.counters["strands"] = double(grown.strandCount());
}
BENCHMARK(BM_Regrow10k)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);

void BM_VdbWriteRead(benchmark::State& state) {
  const HairVolume& vol = volumeOf("wavy");
  const std::string path = (std::filesystem::temp_directory_path() / "bench_volume.vdb").string();
  for (auto _ : state) {
    writeHairVolumeVdb(path, vol);
    benchmark::DoNotOptimize(readHairVolumeVdb(path).occupancy.size());
  }
  state.counters["bytes"] = double(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_VdbWriteRead)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
