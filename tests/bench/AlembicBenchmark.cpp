// Benchmarks of the Alembic curves writer and reader (io/AlembicCurves.h) at the size of a dense
// groom: 30 000 strands x 100 points (3 M points, 1.5 mm segments) with per-point thickness, as
// `--out *.abc` writes it. Target: writing the file (serialise + atomic write) <= 1 s.
#include "io/AlembicCurves.h"
#include "io/AtomicFile.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

using namespace hairdig;

namespace {

const Hairstyle& denseGroom() {
  static const Hairstyle h = [] {
    Hairstyle s;
    const std::size_t strands = 30000, points = 100;
    s.reserve(strands, strands * points);
    std::vector<Vec3f> pts(points);
    std::vector<float> th(points);
    for (std::size_t i = 0; i < strands; ++i) {
      const float a = 0.001f * float(i), b = 0.37f * float(i);
      Vec3f p(100.f * std::cos(a) * std::sin(b), 100.f * std::abs(std::cos(b)), 100.f * std::sin(a) * std::sin(b));
      for (std::size_t k = 0; k < points; ++k) {
        pts[k] = p;
        th[k] = 0.07f * (1.f - 0.5f * float(k) / float(points));
        p += Vec3f(0.1f * std::sin(0.3f * float(k) + a), -1.5f, 0.1f * std::cos(0.2f * float(k) + b));
      }
      s.addStrand(pts, th);
    }
    return s;
  }();
  return h;
}

std::string benchPath() {
  return (std::filesystem::temp_directory_path() / ("hairdig_bench_" + std::to_string(::getpid()) + ".abc")).string();
}

void BM_WriteAbc30kx100(benchmark::State& state) {
  const Hairstyle& hs = denseGroom();
  const std::string path = benchPath();
  for (auto _ : state) writeAlembicCurves(path, hs, LengthUnit::Centimetre);
  state.counters["MB"] = double(std::filesystem::file_size(path)) / 1e6;
  state.counters["points"] = double(hs.pointCount());
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteAbc30kx100)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadAbc30kx100(benchmark::State& state) {
  const std::string path = benchPath();
  writeAlembicCurves(path, denseGroom(), LengthUnit::Centimetre);
  for (auto _ : state) benchmark::DoNotOptimize(readAlembicCurves(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadAbc30kx100)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
