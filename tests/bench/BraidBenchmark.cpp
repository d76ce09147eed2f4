// Braid capture benchmarks (chapter 4): one patch fitted with 100 random starts (target <= 10 s on
// 2 cores), the 1 mm orientation field over a braid region (target <= 10 s), and the whole
// pipeline on synthetic braids of each type with 1.5 mm noise at the scale estimate x 1, 0.8 and 1.2
// (target <= 90 s), reporting the
// accuracy counters: centerline error (mm, target <= 3), whether the right type has the lowest
// fitting error (and its rank), the scale calibration factor and the strand retention (target
// >= 0.9). Run:
//   build/tests/bench/bench_braid --benchmark_filter=Fit
#include "algorithms/braid/BraidEvaluation.h"
#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/synth/BraidSynthesizer.h"
#include "algorithms/common/OrientationField.h"
#include "algorithms/scene/DefaultHead.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

using namespace hairdig;

namespace {

const BraidSynthResult& synthetic(BraidType type) {
  static std::map<BraidType, std::unique_ptr<BraidSynthResult>> cache;
  auto& p = cache[type];
  if (!p) {
    BraidSynthOptions o;
    o.type = type;
    o.seed = 1;
    NullProgress np;
    p = std::make_unique<BraidSynthResult>(synthesizeBraid(defaultHead(), o, np));
  }
  return *p;
}

void BM_FitOnePatch100Starts(benchmark::State& state) {
  const BraidSynthResult& s = synthetic(BraidType::ThreeStrand);
  const BraidPatchFitter fitter(s.hairCloud);
  const BraidPatch patch = buildBraidPatch(defaultBraidModel(BraidType::ThreeStrand), false);
  const Eigen::Vector3f est = braidPatchScale(patch, measureBraidScale(s.scaleLines, fitter.tree(), "lines"));
  PatchFitOptions o;
  o.starts = 100;
  NullProgress np;
  float best = 0;
  for (auto _ : state) {
    const auto fits = fitter.fit(patch, 0, est, o, np);
    best = 1e9f;
    for (const auto& f : fits) best = std::min(best, f.error);
  }
  state.counters["best_error_mm2"] = best;
}
BENCHMARK(BM_FitOnePatch100Starts)->Unit(benchmark::kSecond)->Iterations(1);

void BM_BraidField1mm(benchmark::State& state) {
  const BraidSynthResult& s = synthetic(BraidType::ThreeStrand);
  Eigen::AlignedBox3f box;
  std::vector<Vec3f> p, d;
  for (const auto& c : s.truth.braids[0].centerlines)
    for (const auto& q : c) box.extend(q);
  box.min().array() -= 15.f;
  box.max().array() += 15.f;
  for (std::size_t i = 0; i < s.hairCloud.size(); ++i)
    if (box.contains(s.hairCloud.positions[i])) {
      p.push_back(s.hairCloud.positions[i]);
      d.push_back(s.hairCloud.orientations[i]);
    }
  OrientationFieldOptions fo;
  fo.voxelMm = 1.f;
  fo.directed = false;
  NullProgress np;
  for (auto _ : state) {
    const OrientationField f = buildOrientationField(p, d, {}, box, fo, np);
    state.counters["cells"] = double(f.direction.size());
  }
}
BENCHMARK(BM_BraidField1mm)->Unit(benchmark::kSecond)->Iterations(1);

void BM_BraidPipeline(benchmark::State& state) {
  const BraidType type = BraidType(state.range(0));
  const float scaleFactor = float(state.range(1)) / 100.f;
  const BraidSynthResult& s = synthetic(type);
  BraidInputs in;
  in.scan = s.hairCloud;
  in.scaleLines = s.scaleLines;
  BraidOptions o;
  o.scaleFactor = scaleFactor;
  NullProgress np;
  for (auto _ : state) {
    const BraidResult r = runBraidCapture(in, o, np);
    const CenterlineError ce = centerlineError(s.truth, r.structure.curves);
    const StrandRetention ret = braidStrandRetention(r.strands.strands, s.truth);
    state.counters["centerline_error_mm"] = ce.mean;
    state.counters["truth_coverage"] = ce.coverage;
    state.counters["right_type_lowest"] = r.bestType == braidTypeName(type) ? 1 : 0;
    for (std::size_t k = 0; k < r.typeErrors.size(); ++k)
      if (r.typeErrors[k].type == braidTypeName(type)) state.counters["right_type_rank"] = double(k + 1);
    state.counters["scale_correction"] = r.scaleCorrection;
    for (const auto& [stage, sec] : r.stageSeconds) state.counters[stage + "_s"] = sec;
    state.counters["retention"] = ret.fraction;
    state.counters["braid_field_s"] = r.strands.braidFieldSeconds;
  }
  state.SetLabel(std::string(braidTypeName(type)) + " scale x" + std::to_string(scaleFactor));
}
BENCHMARK(BM_BraidPipeline)
    ->ArgsProduct({{int(BraidType::ThreeStrand), int(BraidType::FourStrand), int(BraidType::DutchFiveStrand),
                    int(BraidType::Fishtail)},
                   {100, 80, 120}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
