// bench_capture: strand voting and synthesis (thesis 3.4-3.5) on cover strands cut from a
// synthetic straight-long hairstyle, with a small draped example database (no simulation); and
// BM_CaptureQuality: the whole chapter-3 pipeline (runCapture with the 18 simulated databases,
// cached) on `synth scan` of a preset with outliers, scored like `hairdig demo` against the
// truth (3 mm / 30 deg), next to the scalp-growth baseline with as many strands.
#include "algorithms/capture/CapturePipeline.h"
#include "algorithms/capture/ExampleDatabase.h"
#include "algorithms/capture/ScalpGrowthBaseline.h"
#include "algorithms/capture/StrandSynthesis.h"
#include "algorithms/capture/StrandVoting.h"
#include "algorithms/common/Random.h"
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/VirtualScanner.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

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
  const HeadDistance prox(head);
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

const char* const kPresets[] = {"straight-long", "wavy", "curly"};

void setCounters(benchmark::State& state, const char* prefix, const EvalResult& e) {
  const auto& t = e.thresholds[1];
  const std::string p(prefix);
  state.counters[p + "_P"] = t.precision;
  state.counters[p + "_Rvis"] = t.recallVisible ? *t.recallVisible : 0.0;
  state.counters[p + "_R"] = t.recall;
  state.counters[p + "_F1"] = t.f1;
  state.counters[p + "_rooted"] = e.rootedFraction;
  state.counters[p + "_inside"] = e.insideHeadFraction;
}

// Experiment hook: HAIRDIG_SYNTH_VARIANTS="key=value,key=value;..." re-runs the synthesis with
// each variant on the same clusters and prints its scores.
void applyVariant(StrandSynthesisOptions& o, const std::string& spec) {
  std::stringstream ss(spec);
  std::string kv;
  while (std::getline(ss, kv, ',')) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = kv.substr(0, eq);
    const float v = std::stof(kv.substr(eq + 1));
    if (k == "voxel") o.fieldVoxelMm = v;
    else if (k == "wisp") o.wispFieldWeight = v;
    else if (k == "uncl") o.unclusteredFieldWeight = v;
    else if (k == "radius") o.volumeRadiusMm = v;
    else if (k == "fill") o.fillDepthMm = v;
    else if (k == "step") o.growStepMm = v;
    else if (k == "maxlen") o.maxStrandLengthMm = v;
    else if (k == "turn") o.maxTurnDeg = v;
    else if (k == "gap") o.wispGapMm = v;
    else if (k == "pts") o.pointFieldWeight = v;
    else if (k == "axis") o.fillTowardsAxis = v > 0;
    else if (k == "vol") o.useHairVolume = v > 0;
    else if (k == "spacing") o.outputSpacingMm = v;
    else if (k == "mode") o.finalStrands = v > 0 ? FinalStrands::AcrossWisps : FinalStrands::FromScalp;
  }
}

void BM_CaptureQuality(benchmark::State& state) {
  const HeadModel& head = defaultHead();
  NullProgress np;
  HairstyleSynthOptions hs;
  hs.preset = kPresets[state.range(0)];
  hs.strands = 10000;
  const Hairstyle truth = synthesizeHairstyle(head, hs, np);
  VirtualScanOptions so;
  so.outlierFraction = static_cast<float>(state.range(1)) / 100.f;
  const VirtualScan scan = synthesizeScan(truth, head, so, np);
  const std::vector<ExampleDatabase> dbs = loadOrSimulateExampleDatabases(
      defaultExampleCacheDir(), thesisDatabaseParameters(), ExampleDatabaseOptions{}, np);
  EvalOptions eo;
  eo.visible = &scan.visibleTruth;
  eo.head = &head;
  for (auto _ : state) {
    CaptureInputs in;
    in.cloud = scan.cloud;
    in.head = head;
    in.headIsFitted = state.range(2) != 0;  // the true head (measures the strands alone)
    in.databases = &dbs;
    CaptureOptions o;
    const auto t0 = std::chrono::steady_clock::now();
    const CaptureResult r = runCapture(in, o, np);
    state.counters["capture_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.counters["strands"] = static_cast<double>(r.strands().strandCount());
    state.counters["clusters"] = static_cast<double>(r.voting.clusters.size());
    state.counters["modes"] = static_cast<double>(r.voting.modes.size());
    state.counters["votes"] = static_cast<double>(r.voting.votes.size());
    setCounters(state, "cap", evaluateStrands(r.strands(), truth, eo, np));
    ScalpBaselineOptions bo;
    bo.strands = r.strands().strandCount();
    setCounters(state, "base", evaluateStrands(growBaselineFromScalp(scan.cloud, r.isHair, r.head, bo, np), truth, eo, np));
    if (const char* variants = std::getenv("HAIRDIG_SYNTH_VARIANTS")) {
      const ScalpSurface scalp(r.head);
      const HeadDistance prox(r.head);
      std::stringstream vs(variants);
      std::string spec;
      while (std::getline(vs, spec, ';')) {
        StrandSynthesisOptions syn = o.synthesis;
        applyVariant(syn, spec);
        const auto t1 = std::chrono::steady_clock::now();
        std::vector<Vec3f> hp, hd;
        for (std::size_t i = 0; i < scan.cloud.size(); ++i)
          if (r.isHair[i]) {
            hp.push_back(scan.cloud.positions[i]);
            hd.push_back(scan.cloud.orientations[i]);
          }
        const SynthesisResult sr = synthesizeFromClusters(r.coverStrands, r.voting, scalp, prox, syn, np, hp, hd);
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        const EvalResult e = evaluateStrands(sr.strands, truth, eo, np);
        const auto& t = e.thresholds[1];
        std::printf("variant %-40s P %.3f Rvis %.3f R %.3f F1 %.3f rooted %.3f inside %.4f strands %zu  %.1fs\n",
                    spec.c_str(), t.precision, t.recallVisible ? *t.recallVisible : 0.0, t.recall, t.f1, e.rootedFraction,
                    e.insideHeadFraction, sr.strands.strandCount(), sec);
        std::fflush(stdout);
      }
    }
  }
}
// Args: preset (0 straight-long, 1 wavy, 2 curly), outlier percent, true head (1) or fitted (0).
BENCHMARK(BM_CaptureQuality)
    ->ArgsProduct({{0, 1, 2}, {0, 30, 60}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// The speed target of issue 3: a scan of about 100 000 points (wavy, 30 % outliers, 3.3 mm point
// spacing) to 30 000 strands, end to end (head fit, segmentation, cover strands, database
// selection, voting, synthesis; the 18 databases are loaded from the cache), with the seconds of
// every stage as counters.
void BM_Capture100k(benchmark::State& state) {
  const HeadModel& head = defaultHead();
  NullProgress np;
  HairstyleSynthOptions hs;
  hs.preset = "wavy";
  hs.strands = 10000;
  const Hairstyle truth = synthesizeHairstyle(head, hs, np);
  VirtualScanOptions so;
  so.outlierFraction = 0.3f;
  so.pointSpacingMm = 3.3f;
  const VirtualScan scan = synthesizeScan(truth, head, so, np);
  const std::vector<ExampleDatabase> dbs = loadOrSimulateExampleDatabases(
      defaultExampleCacheDir(), thesisDatabaseParameters(), ExampleDatabaseOptions{}, np);
  for (auto _ : state) {
    CaptureInputs in;
    in.cloud = scan.cloud;
    in.head = head;
    in.databases = &dbs;
    const auto t0 = std::chrono::steady_clock::now();
    const CaptureResult r = runCapture(in, CaptureOptions{}, np);
    state.counters["total_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.counters["points"] = static_cast<double>(scan.cloud.size());
    state.counters["strands"] = static_cast<double>(r.strands().strandCount());
    for (const auto& st : r.stages) state.counters[st.name + "_s"] = st.seconds;
  }
}
BENCHMARK(BM_Capture100k)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
