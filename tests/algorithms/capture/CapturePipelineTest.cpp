#include "algorithms/capture/CapturePipeline.h"
#include "algorithms/capture/VotesJson.h"

#include "algorithms/common/Random.h"
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/VirtualScanner.h"
#include "model/Error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace hairdig;

namespace {

// Cover strands made from the truth: the outer part of each strand (the samples farthest from the
// head centre at their height are what a scan sees; here simply every strand) cut into 20-150 mm
// pieces with 0.3 mm noise and a random direction.
Hairstyle truthCoverStrands(const Hairstyle& truth, std::uint64_t seed) {
  Hairstyle cover;
  for (std::size_t s = 0; s < truth.strandCount(); s += 3) {
    Rng rng = itemRng(seed, s);
    const auto pts = resamplePolyline(truth.strand(s), static_cast<std::size_t>(truth.strandLength(s)) + 2);
    std::size_t i = 0;
    while (i + 20 < pts.size()) {
      const std::size_t len = 20 + static_cast<std::size_t>(uniform01(rng) * 130.f);
      const std::size_t end = std::min(pts.size(), i + len);
      std::vector<Vec3f> piece(pts.begin() + static_cast<std::ptrdiff_t>(i), pts.begin() + static_cast<std::ptrdiff_t>(end));
      for (auto& p : piece) p += Vec3f(gaussian(rng, 0.3f), gaussian(rng, 0.3f), gaussian(rng, 0.3f));
      if (uniform01(rng) < 0.5f) std::reverse(piece.begin(), piece.end());
      if (piece.size() >= 2) cover.addStrand(piece);
      i = end + static_cast<std::size_t>(uniform01(rng) * 30.f);
    }
  }
  return cover;
}

// A small straight-long-like example database (no simulation in unit tests): canonical strands
// draped from the top of the 90 mm boundary sphere to the back and hanging down, for 8 azimuthal
// bends and 3 lengths.
ExampleDatabase drapedDatabase() {
  ExampleDatabase db;
  const float R = 92.f;
  for (float L : {150.f, 250.f, 350.f})
    for (int k = 0; k < 8; ++k) {
      const float side = 0.15f * (k - 3.5f);
      std::vector<Vec3f> p;
      for (int i = 0; i < 100; ++i) {
        const float s = L * i / 99.f, arc = R * 1.5707963f;
        Vec3f q = s < arc ? Vec3f(0.f, R * std::cos(s / R), -R * std::sin(s / R)) : Vec3f(0.f, -(s - arc), -R);
        q.x() += side * std::min(s, arc) * 0.5f;
        p.push_back(q);
      }
      db.strands.addStrand(p);
      db.info.push_back({0.f, L});
    }
  return db;
}

// A small generated scan of a preset (30 % outliers, body points, 3 mm spacing) captured on the
// true head with the draped database and cheap voting, 2000 output strands.
struct SmallScanCapture {
  Hairstyle truth;
  VirtualScan scan;
  CaptureOptions options;
  CaptureResult result;
};

SmallScanCapture captureSmallScan(const std::string& preset, std::size_t truthStrands,
                                  HairstyleSynthOptions hs = HairstyleSynthOptions{}) {
  const HeadModel& head = defaultHead();
  NullProgress np;
  SmallScanCapture run;
  hs.preset = preset;
  hs.strands = truthStrands;
  run.truth = synthesizeHairstyle(head, hs, np);
  VirtualScanOptions so;
  so.outlierFraction = 0.3f;
  so.pointSpacingMm = 3.f;
  run.scan = synthesizeScan(run.truth, head, so, np);
  std::vector<ExampleDatabase> dbs{drapedDatabase()};
  CaptureInputs in;
  in.cloud = run.scan.cloud;
  in.head = head;
  in.headIsFitted = true;
  in.databases = &dbs;
  run.options.databaseOptions.phiSamples = 8;
  run.options.voteExamples = {1, 1, 100};
  run.options.voting.maxVotingCovers = 200;
  run.options.synthesis.strandCount = 2000;
  run.result = runCapture(in, run.options, np);
  return run;
}

// The hair points the capture kept (positions, estimated orientations), as synthesizeFromClusters takes them.
struct HairPoints {
  std::vector<Vec3f> positions, orientations;
};
HairPoints capturedHairPoints(const SmallScanCapture& run) {
  HairPoints h;
  for (std::size_t i = 0; i < run.scan.cloud.size(); ++i)
    if (run.result.isHair[i]) h.positions.push_back(run.scan.cloud.positions[i]), h.orientations.push_back(run.result.orientations[i]);
  return h;
}

}  // namespace

TEST(CapturePipeline, TruthCoverStrandsGiveRootedPreciseStrandsAndGuiFiles) {
  const HeadModel& head = defaultHead();
  HairstyleSynthOptions hs;
  hs.preset = "straight-long";
  hs.strands = 900;
  NullProgress np;
  const Hairstyle truth = synthesizeHairstyle(head, hs, np);
  std::vector<ExampleDatabase> dbs{drapedDatabase()};
  CaptureInputs in;
  in.head = head;
  in.headIsFitted = true;  // the truth head: this test is about voting and synthesis
  in.cloud.positions = {Vec3f(0, 0, 0)};
  in.databases = &dbs;
  in.coverStrands = truthCoverStrands(truth, 3);
  // Validation needs a plausible cloud: the truth points with orientations.
  const auto tan = strandTangents(truth);
  in.cloud.positions = truth.points();
  in.cloud.orientations = tan;
  CaptureOptions o;
  o.databaseOptions.phiSamples = 8;
  o.voteExamples = {1, 1, 100};
  o.voting.maxVotingCovers = 300;
  o.synthesis.strandCount = 3000;
  const CaptureResult r = runCapture(in, o, np);
  ASSERT_GT(r.voting.clusters.size(), 5u);
  ASSERT_GE(r.strands().strandCount(), 2800u);  // strands whose root would leave the scalp are dropped
  EvalOptions eo;
  eo.head = &head;
  const EvalResult e = evaluateStrands(r.strands(), truth, eo, np);
  EXPECT_GT(e.thresholds[1].precision, 0.6);   // 3 mm / 30 deg
  EXPECT_GT(e.rootedFraction, 0.95);
  EXPECT_LT(e.insideHeadFraction, 0.01);
  // Final strands grown from dense scalp roots through the directed field of the oriented
  // cluster members (FinalStrands::FromScalp, step 6 of StrandSynthesis) fill the hair volume;
  // strands spread across the wisps only (the earlier step 6) miss most of it: F1 far lower.
  std::size_t oriented = 0;
  for (auto d : r.synthesis.coverDirection) oriented += d != 0;
  EXPECT_GT(oriented, 50u);
  const ScalpSurface scalp(r.head);
  const HeadDistance prox(r.head);
  StrandSynthesisOptions across = o.synthesis;
  across.finalStrands = FinalStrands::AcrossWisps;
  const SynthesisResult old = synthesizeFromClusters(r.coverStrands, r.voting, scalp, prox, across, np);
  const EvalResult eOld = evaluateStrands(old.strands, truth, eo, np);
  std::printf("final strands F1 (3 mm, 30 deg): from scalp %.3f (P %.3f R %.3f), across wisps %.3f (P %.3f R %.3f)\n",
              e.thresholds[1].f1, e.thresholds[1].precision, e.thresholds[1].recall, eOld.thresholds[1].f1,
              eOld.thresholds[1].precision, eOld.thresholds[1].recall);
  EXPECT_GT(e.thresholds[1].f1, eOld.thresholds[1].f1 + 0.05);
  // Stage timings for every stage that ran, votes JSON lists every vote once.
  EXPECT_GE(r.stages.size(), 4u);
  const auto j = votesToJson(r);
  std::size_t votes = 0;
  for (const auto& ex : j["examples"]) {
    votes += ex["votes"].size();
    EXPECT_EQ(ex["votes"].size(), ex["projection"].size());
  }
  EXPECT_EQ(votes, r.voting.votes.size());
  EXPECT_EQ(j["clusters"].size(), r.voting.clusters.size());
  // Every member of a cluster has its direction (+1 / -1) in the clusters' cover_directions.
  for (const auto& c : j["clusters"]) {
    ASSERT_EQ(c["cover_directions"].size(), c["covers"].size());
    for (const auto& d : c["cover_directions"]) EXPECT_EQ(std::abs(d.get<int>()), 1);
  }
  for (const auto& ex : j["examples"])
    for (const auto& v : ex["votes"])
      EXPECT_EQ(v["cover_direction"].get<int>(), r.synthesis.coverDirection[v["cover"].get<std::size_t>()]);
}

// The whole front end on a small generated scan (outliers, body points, noise) with the true
// head: every output strand starts on the scalp, none enters the head, and the strands cover the
// hair the cameras saw (visible recall) precisely.
TEST(CapturePipeline, SmallScanGivesRootedStrandsCoveringTheVisibleHair) {
  const HeadModel& head = defaultHead();
  NullProgress np;
  const SmallScanCapture run = captureSmallScan("straight-long", 1500);
  const Hairstyle& truth = run.truth;
  const VirtualScan& scan = run.scan;
  const CaptureResult& r = run.result;
  ASSERT_EQ(r.strands().strandCount(), 2000u);
  EvalOptions eo;
  eo.head = &head;
  eo.visible = &scan.visibleTruth;
  const EvalResult e = evaluateStrands(r.strands(), truth, eo, np);
  std::printf("small scan: P %.3f Rvis %.3f rooted %.3f inside %.4f\n", e.thresholds[1].precision,
              *e.thresholds[1].recallVisible, e.rootedFraction, e.insideHeadFraction);
  EXPECT_GT(e.rootedFraction, 0.95);
  EXPECT_LT(e.insideHeadFraction, 0.01);
  EXPECT_GT(e.thresholds[1].precision, 0.8);
  EXPECT_GT(*e.thresholds[1].recallVisible, 0.6);
  EXPECT_FALSE(r.synthesis.helix.curly);  // straight hair keeps its field-grown shape
  for (std::size_t s = 0; s < r.strands().strandCount(); ++s) {
    const auto st = r.strands().strand(s);
    ASSERT_GE(st.size(), 2u);
    for (std::size_t i = 1; i < st.size(); ++i) ASSERT_LE((st[i] - st[i - 1]).norm(), 2.01f);  // outputSpacingMm
  }
}

// Straight hair: the cover-anchored strands end at their cover's tip unless the rooted covers fill
// the strand budget (then the tips continue through the field, the only strands below them); with
// room left, scalp-grown strands cover the hidden hair below more precisely (measured on the
// default straight-long scans: P .921 -> .937 at the same recall).
TEST(CapturePipeline, StraightCoverTipsExtendOnlyWhenTheCoversFillTheBudget) {
  NullProgress np;
  const SmallScanCapture run = captureSmallScan("straight-long", 1500);
  const CaptureResult& r = run.result;
  ASSERT_FALSE(r.synthesis.helix.curly);
  std::vector<Vec3f> ends;
  for (std::size_t c = 0; c < r.coverStrands.strandCount(); ++c) {
    const auto s = r.coverStrands.strand(c);
    if (s.size() < 2) continue;
    ends.push_back(s.front());
    ends.push_back(s.back());
  }
  const KdTree3 tree(ends, 16);
  // Output strands whose tip lies on a cover strand's end (within 1 mm).
  auto tipsOnCoverEnds = [&](const Hairstyle& h) {
    std::size_t n = 0;
    for (std::size_t s = 0; s < h.strandCount(); ++s) {
      float d = 0;
      tree.nearest(h.strand(s).back(), &d);
      n += d <= 1.f;
    }
    return n;
  };
  const ScalpSurface scalp(r.head);
  const HeadDistance prox(r.head);
  const HairPoints hairPoints = capturedHairPoints(run);
  const auto& hp = hairPoints.positions;
  const auto& hd = hairPoints.orientations;
  StrandSynthesisOptions roomy = run.options.synthesis;
  roomy.strandCount = r.coverStrands.strandCount() + 1000;  // room for scalp-grown strands
  roomy.observeUncurled = false;  // the extension rule alone (the observation rule trims extended tips)
  const SynthesisResult withRoom = synthesizeFromClusters(r.coverStrands, r.voting, scalp, prox, roomy, np, hp, hd);
  ASSERT_GT(withRoom.coverAnchored, 100u);
  ASSERT_GE(withRoom.strands.strandCount(), withRoom.coverAnchored + 1000);
  roomy.coverExtendUncurledTips = true;
  const SynthesisResult extended = synthesizeFromClusters(r.coverStrands, r.voting, scalp, prox, roomy, np, hp, hd);
  const std::size_t kept = tipsOnCoverEnds(withRoom.strands), ext = tipsOnCoverEnds(extended.strands);
  std::printf("tips on cover ends: %zu of %zu anchored (extended: %zu); budget full: %zu of %zu\n", kept,
              withRoom.coverAnchored, ext, tipsOnCoverEnds(r.strands()), r.synthesis.coverAnchored);
  EXPECT_GE(double(kept), 0.9 * double(withRoom.coverAnchored));
  EXPECT_LT(double(ext), 0.5 * double(kept));
  // The default run (2000 strands) is budget-full: its anchored strands continue beyond the covers.
  EXPECT_GE(r.synthesis.coverAnchored, std::size_t(0.9 * 2000));
  EXPECT_LT(double(tipsOnCoverEnds(r.strands())), 0.5 * double(r.synthesis.coverAnchored));
}

// Curly hair on a small generated scan (30 % outliers, true head): the curl-tolerant coherence
// test keeps the curly hair points (the plain mean |cos| test dropped ~40 % of them), and the
// cover-anchored final strands (cover strands joined to the scalp) reach far more of the visible
// hair than strands grown from the scalp only (measured: visible recall 0.19 from the scalp only).
TEST(CapturePipeline, CurlyScanKeepsTheCurlsAndCoverAnchoredStrandsRaiseRecall) {
  const HeadModel& head = defaultHead();
  NullProgress np;
  const SmallScanCapture run = captureSmallScan("curly", 1000);
  const Hairstyle& truth = run.truth;
  const VirtualScan& scan = run.scan;
  const CaptureResult& r = run.result;
  const CaptureOptions& o = run.options;
  std::size_t hair = 0, kept = 0, outliersKept = 0, outliers = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    hair += scan.cloud.labels[i] == 0;
    kept += scan.cloud.labels[i] == 0 && r.isHair[i];
    outliers += scan.cloud.labels[i] == 2;
    outliersKept += scan.cloud.labels[i] == 2 && r.isHair[i];
  }
  EvalOptions eo;
  eo.head = &head;
  eo.visible = &scan.visibleTruth;
  const EvalResult e = evaluateStrands(r.strands(), truth, eo, np);
  const ScalpSurface scalp(r.head);
  const HeadDistance prox(r.head);
  StrandSynthesisOptions fromScalpOnly = o.synthesis;
  fromScalpOnly.coverStrandShare = 0.f;
  const HairPoints hairPoints = capturedHairPoints(run);
  const auto& hp = hairPoints.positions;
  const auto& hd = hairPoints.orientations;
  const SynthesisResult old = synthesizeFromClusters(r.coverStrands, r.voting, scalp, prox, fromScalpOnly, np, hp, hd);
  const EvalResult eOld = evaluateStrands(old.strands, truth, eo, np);
  // The curls continued into the unobserved parts (HelicalDetail) against the field-grown shape.
  // (Without the observation rule of straight hair, observeUncurled: the field-grown shape as it
  // was. With it, measured: F1 .379 P .621 Rvis .364 against the curls' .373 / .647 / .350.)
  StrandSynthesisOptions flat = o.synthesis;
  flat.helical.enabled = false;
  flat.observeUncurled = false;
  const SynthesisResult flatRes = synthesizeFromClusters(r.coverStrands, r.voting, scalp, prox, flat, np, hp, hd);
  const EvalResult eFlat = evaluateStrands(flatRes.strands, truth, eo, np);
  // The hidden parts grown along the diffused curl field instead of the hair points' wisp axes.
  StrandSynthesisOptions curlField = o.synthesis;
  curlField.helical.axisVoxelMm = 0.f;
  const SynthesisResult curlRes = synthesizeFromClusters(r.coverStrands, r.voting, scalp, prox, curlField, np, hp, hd);
  const EvalResult eCurl = evaluateStrands(curlRes.strands, truth, eo, np);
  std::printf("curly small scan: hidden parts along the curl field: F1 %.3f P %.3f Rvis %.3f\n", eCurl.thresholds[1].f1,
              eCurl.thresholds[1].precision, *eCurl.thresholds[1].recallVisible);
  // Observed = near a cover only (4 mm, any direction), unobserved tips kept, every grown strand kept.
  StrandSynthesisOptions nearOnly = o.synthesis;
  nearOnly.helical.observedMm = 4.f;
  nearOnly.helical.observedMaxDeg = 90.f;
  nearOnly.helical.trimUnobservedTips = false;
  nearOnly.helical.minObservedShare = 0.f;
  const SynthesisResult nearRes = synthesizeFromClusters(r.coverStrands, r.voting, scalp, prox, nearOnly, np, hp, hd);
  const EvalResult eNear = evaluateStrands(nearRes.strands, truth, eo, np);
  std::printf("curly small scan: observed = near a cover only, tips kept, all grown strands: F1 %.3f P %.3f Rvis %.3f\n",
              eNear.thresholds[1].f1, eNear.thresholds[1].precision, *eNear.thresholds[1].recallVisible);
  ASSERT_EQ(nearRes.strands.strandCount(), r.strands().strandCount());
  std::printf("curly small scan: helix r %.2f mm P %.2f mm hand %d (%zu of %zu covers); F1 %.3f P %.3f Rvis %.3f, "
              "field-grown shape F1 %.3f P %.3f Rvis %.3f\n",
              r.synthesis.helix.radiusMm, r.synthesis.helix.periodMm, r.synthesis.helix.handedness,
              r.synthesis.helix.fitted, r.synthesis.helix.tried, e.thresholds[1].f1, e.thresholds[1].precision,
              *e.thresholds[1].recallVisible, eFlat.thresholds[1].f1, eFlat.thresholds[1].precision,
              *eFlat.thresholds[1].recallVisible);
  EXPECT_TRUE(r.synthesis.helix.curly);
  EXPECT_FALSE(flatRes.helix.curly);
  std::printf("curly small scan: hair points kept %.3f, outliers kept %.3f; P %.3f Rvis %.3f rooted %.3f "
              "(%zu cover-anchored); from the scalp only P %.3f Rvis %.3f\n",
              double(kept) / double(hair), double(outliersKept) / double(outliers), e.thresholds[1].precision,
              *e.thresholds[1].recallVisible, e.rootedFraction, r.synthesis.coverAnchored,
              eOld.thresholds[1].precision, *eOld.thresholds[1].recallVisible);
  // The plain mean |cos| coherence test alone (the axial path disabled).
  HairSegmentationOptions plain = o.segmentation;
  plain.minAxialCoherence = 2.f;
  const HairSegmentationResult seg = segmentHair(scan.cloud, head, plain, np);
  std::size_t keptPlain = 0, outliersPlain = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    keptPlain += scan.cloud.labels[i] == 0 && seg.isHair[i];
    outliersPlain += scan.cloud.labels[i] == 2 && seg.isHair[i];
  }
  std::printf("plain coherence test: hair points kept %.3f, outliers kept %.3f\n", double(keptPlain) / double(hair),
              double(outliersPlain) / double(outliers));
  EXPECT_GT(double(kept), double(keptPlain) + 0.1 * double(hair));
  // It lets more of the outliers that lie in the hair layer through (measured 0.16 -> 0.28 of all
  // outliers here; the cover strands' precision stays as it was).
  EXPECT_LT(double(outliersKept), double(outliersPlain) + 0.15 * double(outliers));
  EXPECT_GT(r.synthesis.coverAnchored, r.strands().strandCount() / 10);
  EXPECT_GT(e.rootedFraction, 0.95);
  EXPECT_LT(e.insideHeadFraction, 0.01);
  EXPECT_GT(*e.thresholds[1].recallVisible, 0.3);  // measured 0.349
  EXPECT_GT(*e.thresholds[1].recallVisible, *eOld.thresholds[1].recallVisible + 0.1);  // 0.189 from the scalp only
  EXPECT_GT(e.thresholds[1].precision, 0.5);  // measured 0.588
  // Measured F1 .371 vs .353 (exact head distance, observed-tip rule of straight hair off in the
  // field-grown variant).
  EXPECT_GT(e.thresholds[1].f1, eFlat.thresholds[1].f1 + 0.01);
  // The wisp-axis field for the hidden parts (HelicalDetailOptions::axisVoxelMm) is more precise
  // than the diffused curl field (measured 0.588 vs 0.541).
  EXPECT_GT(e.thresholds[1].precision, eCurl.thresholds[1].precision + 0.02);
  // Observed along the covers, trimmed tips and the scalp-grown strands that reach the captured
  // hair (HelicalDetailOptions observedMaxDeg, trimUnobservedTips, minObservedShare) are more precise
  // than near-only observation with every grown strand and tip.
  // Measured 0.588 vs 0.571, visible recall 0.349 vs 0.338 (every strand here is cover-anchored, so
  // minObservedShare has no part in it).
  EXPECT_GT(e.thresholds[1].precision, eNear.thresholds[1].precision + 0.01);
  EXPECT_GT(*e.thresholds[1].recallVisible, *eNear.thresholds[1].recallVisible - 0.03);
  // Every output strand ends where the capture saw it: its tip lies near a cover (the tip sample
  // may move by the resampling and the push out of the head); measured 2000 of 2000, 1134 with the
  // tips kept.
  const CoverObservation observation(r.coverStrands);
  HelicalDetailOptions loose = o.synthesis.helical;
  loose.observedMm += 1.f;
  loose.observedMaxDeg = 90.f;
  std::size_t seenTips = 0, seenNear = 0;
  for (std::size_t s = 0; s < r.strands().strandCount(); ++s) {
    const auto st = r.strands().strand(s);
    const std::vector<Vec3f> tip(st.end() - 2, st.end());
    seenTips += observation.observed(tip, loose).back();
    const auto stn = nearRes.strands.strand(s);
    const std::vector<Vec3f> tipn(stn.end() - 2, stn.end());
    seenNear += observation.observed(tipn, loose).back();
  }
  std::printf("curly small scan: tips near a cover %zu of %zu (tips kept: %zu)\n", seenTips, r.strands().strandCount(),
              seenNear);
  EXPECT_GT(double(seenTips), 0.9 * double(r.strands().strandCount()));
  EXPECT_GT(seenTips, seenNear + r.strands().strandCount() / 10);
}

// Curls the example databases were not made from (issue 27 item 3): the generator's second curl
// model, a helix of 6 mm radius and 22 mm period around an axis wandering 4 mm off the wisp, radius
// and period varying by 20 % along the strand. The capture still finds the curl, roots every strand
// and keeps out of the head; P and visible recall at 3 mm / 30 deg are floors of what it reaches
// on this small scan (full-size numbers: docs/experiments.md, 2026-12-25).
TEST(CapturePipeline, WanderingCurlsAreCapturedAsCurls) {
  const HeadModel& head = defaultHead();
  NullProgress np;
  HairstyleSynthOptions hs;
  hs.curlRadius = 6.f;
  hs.curlPeriod = 22.f;
  hs.curlWander = 4.f;
  hs.curlWanderPeriod = 60.f;
  hs.curlVariation = 0.2f;
  const SmallScanCapture run = captureSmallScan("curly", 1000, hs);
  const CaptureResult& r = run.result;
  EvalOptions eo;
  eo.head = &head;
  eo.visible = &run.scan.visibleTruth;
  const EvalResult e = evaluateStrands(r.strands(), run.truth, eo, np);
  std::printf("wandering curls, small scan: helix r %.2f mm P %.2f mm (%zu of %zu covers); P %.3f Rvis %.3f F1 %.3f "
              "rooted %.3f inside %.4f\n",
              r.synthesis.helix.radiusMm, r.synthesis.helix.periodMm, r.synthesis.helix.fitted, r.synthesis.helix.tried,
              e.thresholds[1].precision, *e.thresholds[1].recallVisible, e.thresholds[1].f1, e.rootedFraction,
              e.insideHeadFraction);
  EXPECT_TRUE(r.synthesis.helix.curly);
  EXPECT_GT(e.rootedFraction, 0.95);
  EXPECT_LT(e.insideHeadFraction, 0.01);
  // Measured (2026-12-25): P .649, visible recall .267, F1 .317 (the small scan: 1000 strands, 3 mm
  // spacing, the draped database; the curly preset's small scan: P .647, Rvis .350).
  EXPECT_GT(e.thresholds[1].precision, 0.6);
  EXPECT_GT(*e.thresholds[1].recallVisible, 0.22);
}

TEST(CapturePipeline, UnusableInputGivesInputErrors) {
  NullProgress np;
  CaptureInputs in;
  in.head = defaultHead();
  CaptureOptions o;
  EXPECT_THROW(runCapture(in, o, np), InputError);  // empty cloud
  // The head is taken as placed: a head fit of a random cloud is HeadFitter's test (and slow);
  // here the validation and segmentation must refuse the clouds.
  in.headIsFitted = true;
  // Orientations all NaN.
  Rng rng = itemRng(1, 1);
  for (int i = 0; i < 2000; ++i) {
    in.cloud.positions.emplace_back(uniform(rng, -100, 100), uniform(rng, -100, 120), uniform(rng, -100, 100));
    in.cloud.orientations.emplace_back(NAN, NAN, NAN);
  }
  try {
    runCapture(in, o, np);
    FAIL() << "no error for NaN orientations";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("orientation"), std::string::npos) << e.what();
  }
  // Metres instead of millimetres.
  for (auto& p : in.cloud.positions) p *= 0.001f;
  for (auto& d : in.cloud.orientations) d = Vec3f::UnitY();
  EXPECT_THROW(runCapture(in, o, np), InputError);
}

TEST(CapturePipeline, DatabaseSpecParsing) {
  const auto params = thesisDatabaseParameters();
  CaptureOptions o;
  std::vector<std::string> sketches;
  parseDatabaseSpec("all", params, o, sketches);
  EXPECT_EQ(o.databaseMode, DatabaseMode::All);
  parseDatabaseSpec("3,c0.01_k1.0", params, o, sketches);
  EXPECT_EQ(o.databaseMode, DatabaseMode::List);
  EXPECT_EQ(o.databaseList, (std::vector<int>{3, 0}));
  parseDatabaseSpec("sketch:s.json", params, o, sketches);
  EXPECT_EQ(sketches, std::vector<std::string>{"s.json"});
  EXPECT_EQ(o.databaseMode, DatabaseMode::None);
  EXPECT_THROW(parseDatabaseSpec("c9_k9", params, o, sketches), InputError);
  EXPECT_THROW(parseDatabaseSpec("18", params, o, sketches), InputError);
}
