// Benchmarks of the embedded ground truth: the default head, hairstyle synthesis per preset,
// the virtual multi-view scan and the photo render, at the sizes `hairdig demo` uses.
//   build/tests/bench/bench_synth --benchmark_min_time=1
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "algorithms/synth/VirtualScanner.h"
#include "model/Progress.h"

#include <benchmark/benchmark.h>

using namespace hairdig;

namespace {

const Hairstyle& wavy10k() {
  static const Hairstyle h = [] {
    NullProgress p;
    HairstyleSynthOptions o;
    o.preset = "wavy";
    o.strands = 10000;
    return synthesizeHairstyle(defaultHead(), o, p);
  }();
  return h;
}

void BM_DefaultHeadBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(buildDefaultHead().mesh.faces.size());
}
BENCHMARK(BM_DefaultHeadBuild)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_SynthesizeHairstyle10k(benchmark::State& state) {
  const auto presets = hairstylePresetNames();
  HairstyleSynthOptions o;
  o.preset = presets.at(std::size_t(state.range(0)));
  o.strands = 10000;
  NullProgress p;
  state.SetLabel(o.preset);
  for (auto _ : state) benchmark::DoNotOptimize(synthesizeHairstyle(defaultHead(), o, p).pointCount());
}
BENCHMARK(BM_SynthesizeHairstyle10k)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_VirtualScan12Cameras(benchmark::State& state) {
  VirtualScanOptions o;
  NullProgress p;
  for (auto _ : state) benchmark::DoNotOptimize(synthesizeScan(wavy10k(), defaultHead(), o, p).cloud.size());
}
BENCHMARK(BM_VirtualScan12Cameras)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_RenderPhoto1024(benchmark::State& state) {
  PhotoRenderOptions o;
  o.camera = viewCamera("front", 1024, 1024);
  NullProgress p;
  for (auto _ : state) benchmark::DoNotOptimize(renderPhoto(wavy10k(), defaultHead(), o, p).image.pixels.size());
}
BENCHMARK(BM_RenderPhoto1024)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
