// Braid capture on a braid of the second generator (Figure8BraidSynthesizer: figure-eight strands
// about a backward-bending axis, fibres in 4.5 mm tubes, a one-sided depth scan from behind with
// 0.4 mm noise and 3 % outliers), which the patch database was not built from (issue 27, item 6).
#include "algorithms/braid/BraidEvaluation.h"
#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/Figure8BraidSynthesizer.h"

#include <gtest/gtest.h>

#include <string>

using namespace hairdig;

TEST(BraidPipeline, Figure8BraidFromBehind) {
  Figure8BraidOptions g;
  g.lengthMm = 130.f;
  g.periodMm = 48.f;
  g.periodEndMm = 56.f;
  g.fibresPerStrand = 150;
  g.looseFibres = 40;
  g.seed = 21;
  NullProgress np;
  const BraidSynthResult s = synthesizeFigure8Braid(defaultHead(), g, np);
  BraidInputs in;
  in.scan = s.hairCloud;
  in.scaleLines = s.scaleLines;
  BraidOptions o;
  o.types = {BraidType::ThreeStrand, BraidType::FourStrand};
  o.fit.starts = 40;
  o.fit.propagationFrontier = 4;
  o.calibrationFactors = {0.8f, 0.9f, 1.f, 1.12f, 1.25f};
  o.synthesizeStrands = false;
  o.seed = 5;
  const BraidResult r = runBraidCapture(in, o, np);
  EXPECT_EQ(r.bestType, "three-strand");
  ASSERT_EQ(r.structure.curves.braids.size(), 1u);
  EXPECT_EQ(r.structure.curves.braids[0].centerlines.size(), 3u);
  const CenterlineError ce = centerlineError(s.truth, r.structure.curves);
  RecordProperty("centerline_error_mm", std::to_string(ce.mean));
  RecordProperty("coverage", std::to_string(ce.coverage));
  EXPECT_LE(ce.mean, 1.5f);
  EXPECT_GT(ce.coverage, 0.9f);
}
