// Benchmarks of the evaluation metrics and the KD-tree they run on, on synthetic hairstyles of
// the size of a real capture (10 000 strands x 100 points, 1.5 mm segments, roots on a 100 mm
// sphere). The prediction is the truth with 1 mm Gaussian noise per point, so every threshold
// gives a non-trivial score and the radius searches do real work.
#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/scene/DefaultHead.h"

#include "tests/support/SphereHead.h"

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

using namespace hairdig;
using hairdig::test::sphereHead;
using Eigen::Vector3f;

namespace {

Hairstyle syntheticStyle(std::size_t strands, std::size_t points, std::uint64_t seed, float noiseMm) {
  std::vector<std::vector<Vector3f>> all(strands);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, strands), [&](const auto& r) {
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      Rng rng = itemRng(seed, s);
      // Root on the upper hemisphere; the strand leaves along the normal and falls under gravity.
      Vector3f n;
      do n = Vector3f(gaussian(rng), std::abs(gaussian(rng)), gaussian(rng));
      while (n.norm() < 1e-3f);
      n.normalize();
      Vector3f p = 100.f * n, d = n;
      Rng noise = itemRng(seed + 1, s);
      auto& pts = all[s];
      pts.reserve(points);
      for (std::size_t i = 0; i < points; ++i) {
        pts.push_back(p + Vector3f(gaussian(noise, noiseMm), gaussian(noise, noiseMm), gaussian(noise, noiseMm)));
        d = (d + Vector3f(0, -0.08f, 0) + 0.05f * Vector3f(gaussian(rng), gaussian(rng), gaussian(rng))).normalized();
        p += 1.5f * d;
        if (p.norm() < 101.f) p = 101.f * p.normalized();   // stay outside the head
      }
    }
  });
  Hairstyle h;
  h.reserve(strands, strands * points);
  for (const auto& pts : all) h.addStrand(pts);
  return h;
}

const Hairstyle& truthStyle() {
  static const Hairstyle h = syntheticStyle(10000, 100, 1, 0.f);
  return h;
}
const Hairstyle& noisyStyle() {
  static const Hairstyle h = syntheticStyle(10000, 100, 1, 1.f);
  return h;
}

void reportScores(benchmark::State& state, const EvalResult& r) {
  state.counters["f1_2mm"] = r.thresholds[0].f1;
  state.counters["f1_4mm"] = r.thresholds[2].f1;
  state.counters["rooted"] = r.rootedFraction;
  state.counters["points"] = double(r.points);
}

// Prediction = truth + 1 mm noise, no head (roots against the truth roots).
void BM_EvaluateNoisy(benchmark::State& state) {
  const Hairstyle& truth = truthStyle();
  const Hairstyle& pred = noisyStyle();
  NullProgress progress;
  EvalResult r;
  for (auto _ : state) r = evaluateStrands(pred, truth, EvalOptions{}, progress);
  reportScores(state, r);
}
BENCHMARK(BM_EvaluateNoisy)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// A style against itself (every query stops at its first match).
void BM_EvaluateSelf(benchmark::State& state) {
  const Hairstyle& truth = truthStyle();
  NullProgress progress;
  EvalResult r;
  for (auto _ : state) r = evaluateStrands(truth, truth, EvalOptions{}, progress);
  reportScores(state, r);
}
BENCHMARK(BM_EvaluateSelf)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// An unrelated hairstyle of the same kind (other random strands on the same head): most queries
// find no match early and walk their whole 4 mm neighbourhood, the slow case.
void BM_EvaluateUnrelated(benchmark::State& state) {
  static const Hairstyle other = syntheticStyle(10000, 100, 2, 0.f);
  const Hairstyle& truth = truthStyle();
  NullProgress progress;
  EvalResult r;
  for (auto _ : state) r = evaluateStrands(other, truth, EvalOptions{}, progress);
  reportScores(state, r);
}
BENCHMARK(BM_EvaluateUnrelated)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// With a head (scalp distance + 1M inside tests against a 20k-triangle sphere) and a visible cloud
// of a third of the truth points.
void BM_EvaluateNoisyWithHeadAndVisible(benchmark::State& state) {
  const Hairstyle& truth = truthStyle();
  const Hairstyle& pred = noisyStyle();
  static const HeadModel head = sphereHead(100.f, 100, 100);
  PointCloud visible;
  for (std::size_t i = 0; i < truth.pointCount(); i += 3) visible.positions.push_back(truth.points()[i]);
  EvalOptions o;
  o.head = &head;
  o.visible = &visible;
  NullProgress progress;
  EvalResult r;
  for (auto _ : state) r = evaluateStrands(pred, truth, o, progress);
  reportScores(state, r);
  state.counters["inside"] = r.insideHeadFraction;
}
BENCHMARK(BM_EvaluateNoisyWithHeadAndVisible)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// With the embedded default head (50k triangles, neck and shoulders): the inside test runs on
// every predicted point within the head's bounding box.
void BM_EvaluateNoisyWithDefaultHead(benchmark::State& state) {
  const Hairstyle& truth = truthStyle();
  const Hairstyle& pred = noisyStyle();
  EvalOptions o;
  o.head = &defaultHead();
  NullProgress progress;
  EvalResult r;
  for (auto _ : state) r = evaluateStrands(pred, truth, o, progress);
  reportScores(state, r);
  state.counters["inside"] = r.insideHeadFraction;
}
BENCHMARK(BM_EvaluateNoisyWithDefaultHead)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_KdTreeBuild1M(benchmark::State& state) {
  const auto& pts = truthStyle().points();
  for (auto _ : state) {
    KdTree3 tree(pts);
    benchmark::DoNotOptimize(tree.size());
  }
}
BENCHMARK(BM_KdTreeBuild1M)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_KdTreeNearestBatch1M(benchmark::State& state) {
  const KdTree3 tree(truthStyle().points());
  const auto& queries = noisyStyle().points();
  std::vector<int> idx;
  for (auto _ : state) {
    tree.nearestBatch(queries, idx);
    benchmark::DoNotOptimize(idx.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(queries.size()));
}
BENCHMARK(BM_KdTreeNearestBatch1M)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_KdTreeRadius4mm(benchmark::State& state) {
  const KdTree3 tree(truthStyle().points());
  const auto& queries = noisyStyle().points();
  std::vector<int> idx;
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    tree.radius(queries[i], 4.f, idx);
    found += idx.size();
    i = (i + 7919) % queries.size();
  }
  state.counters["neighbours"] = benchmark::Counter(double(found), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_KdTreeRadius4mm);

}  // namespace

BENCHMARK_MAIN();
