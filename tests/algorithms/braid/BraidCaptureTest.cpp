// Braid capture (chapter 4): scale lines, alpha-expansion, patch fitting, structure analysis,
// strand synthesis and the pipeline's error paths, on small generated inputs.
#include "algorithms/braid/BraidCurves.h"
#include "algorithms/braid/BraidEvaluation.h"
#include "algorithms/braid/BraidPatch.h"
#include "algorithms/braid/BraidPatchFitter.h"
#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/braid/BraidScaleLines.h"
#include "algorithms/braid/BraidStructure.h"
#include "algorithms/synth/BraidSynthesizer.h"
#include "algorithms/common/KdTree.h"
#include "algorithms/common/Random.h"
#include "algorithms/scene/DefaultHead.h"
#include "model/Error.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <tbb/global_control.h>

#include <filesystem>
#include <functional>

using namespace hairdig;
using Eigen::Vector3f;

namespace {

// A braid "scan" made directly from the ground-truth tubes: tube surface vertices facing away from
// the body (the visible side), 1.5 mm Gaussian noise, orientations = tube tangents + noise; plus a
// sheet of unbraided hair above the braid start. Cheap, so unit tests can run the whole pipeline.
struct TubeScan {
  BraidSynthResult truth;
  PointCloud cloud;
};

TubeScan tubeScan(BraidType type, float noise = 1.5f, std::uint64_t seed = 3) {
  BraidSynthOptions o;
  o.type = type;
  o.lengthMm = 150.f;
  o.hairStrands = 200;
  o.runScan = false;
  o.seed = seed;
  NullProgress np;
  TubeScan s;
  s.truth = synthesizeBraid(defaultHead(), o, np);
  Rng rng = itemRng(seed, 99);
  for (const auto& b : s.truth.truth.braids)
    for (std::size_t i = 0; i < b.centerlines.size(); ++i) {
      const Tube t = buildTube(b.centerlines[i], b.radius[i], 16);
      for (std::size_t v = 0; v + 2 < t.mesh.vertices.size(); ++v) {
        const Vector3f n = t.mesh.normals[v];
        if (n.z() > 0.3f) continue;   // the braid's back, against the body: not seen
        Vector3f p = t.mesh.vertices[v] + Vector3f(gaussian(rng, noise), gaussian(rng, noise), gaussian(rng, noise));
        // Drop points hidden inside the other tubes.
        bool inside = false;
        for (std::size_t j = 0; j < b.centerlines.size() && !inside; ++j) {
          if (j == i) continue;
          for (std::size_t k = 0; k < b.centerlines[j].size(); k += 2)
            if ((b.centerlines[j][k] - t.mesh.vertices[v]).norm() < 0.95f * b.radius[j][k]) {
              inside = true;
              break;
            }
        }
        if (inside) continue;
        Vector3f o2 = (t.orientations[v] + Vector3f(gaussian(rng, 0.1f), gaussian(rng, 0.1f), gaussian(rng, 0.1f))).normalized();
        if (uniform01(rng) < 0.5f) o2 = -o2;
        s.cloud.positions.push_back(p);
        s.cloud.normals.push_back(n);
        s.cloud.orientations.push_back(o2);
      }
    }
  return s;
}

// The default three-strand tube scan, generated once for the tests that share it.
const TubeScan& threeStrandScan() {
  static const TubeScan s = tubeScan(BraidType::ThreeStrand);
  return s;
}

BraidOptions smallOptions(std::vector<BraidType> types) {
  BraidOptions o;
  o.types = std::move(types);
  o.fit.starts = 40;
  o.fit.propagationFrontier = 4;   // a 150 mm braid: a few fits spread along it are enough
  o.calibrationFactors = {0.8f, 0.9f, 1.f, 1.12f, 1.25f};
  o.synthesizeStrands = false;
  o.seed = 5;
  return o;
}

BraidInputs inputsOf(const TubeScan& s) {
  BraidInputs in;
  in.scan = s.cloud;
  in.scaleLines = s.truth.scaleLines;
  return in;
}

// A flat sheet of straight hair (no braid): 200 x 200 mm in the x-y plane, orientations along y.
PointCloud hairSheet() {
  PointCloud c;
  Rng rng = itemRng(7, 0);
  for (float x = -100.f; x <= 100.f; x += 1.5f)
    for (float y = -200.f; y <= 0.f; y += 1.5f) {
      c.positions.emplace_back(x + gaussian(rng, 0.5f), y, -100.f + 3.f * std::sin(x / 10.f) + gaussian(rng, 0.5f));
      c.normals.emplace_back(0.f, 0.f, -1.f);
      c.orientations.emplace_back(0.f, 1.f, 0.f);
    }
  return c;
}

}  // namespace

TEST(BraidScaleLines, JsonRoundTripAndMeasure) {
  const TubeScan& s = threeStrandScan();
  const auto dir = std::filesystem::temp_directory_path() / ("braid-lines-" + std::to_string(::getpid()) + ".json");
  writeScaleLinesJson(dir.string(), s.truth.scaleLines);
  const BraidScaleLines back = readScaleLinesJson(dir.string());
  std::filesystem::remove(dir);
  EXPECT_TRUE(back.x.a.isApprox(s.truth.scaleLines.x.a));
  EXPECT_TRUE(back.z.b.isApprox(s.truth.scaleLines.z.b));
  const KdTree3 tree(s.cloud.positions);
  const Vector3f m = measureBraidScale(back, tree, "lines.json");
  // The true braid at one third of its length: width and thickness x taper, one period.
  const BraidPatch unit = buildBraidPatch(defaultBraidModel(BraidType::ThreeStrand), false);
  EXPECT_NEAR(m.y(), unit.period, 0.5f);
  EXPECT_GT(m.x(), 0.8f * unit.scale.x());
  EXPECT_LT(m.x(), unit.scale.x());
  const Vector3f sc = braidPatchScale(unit, m);
  EXPECT_NEAR(sc.y(), 1.f, 0.01f);
}

TEST(BraidScaleLines, BadLinesAreInputErrors) {
  const TubeScan& s = threeStrandScan();
  const KdTree3 tree(s.cloud.positions);
  const auto expectError = [&](BraidScaleLines l, const std::string& what) {
    try {
      measureBraidScale(l, tree, "lines.json");
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("lines.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  BraidScaleLines zero = s.truth.scaleLines;
  zero.y.b = zero.y.a;
  expectError(zero, "zero length");
  BraidScaleLines off = s.truth.scaleLines;
  off.x.b += Vector3f(0.f, 0.f, -60.f);
  expectError(off, "off the scanned surface");
  BraidScaleLines par = s.truth.scaleLines;
  par.z = par.y;
  expectError(par, "not roughly orthogonal");
  EXPECT_THROW(parseScaleLinesJson(R"({"format":"hairdig-braid-scale-lines","version":1,"x":[[0,0,0],[1,0,0]],"y":[[0,0,0],[0,1,0]]})", "l.json"),
               InputError);
  EXPECT_THROW(parseScaleLinesJson(R"({"format":"hairdig-braid-scale-lines","version":1,"x":[[0,0,0],[1,0,0]],"y":[[0,0,0],[0,1,0]],"z":[[0,0,0],[0,0,1]],"w":1})", "l.json"),
               InputError);
}

TEST(BraidPatchFitter, RecoversAKnownPoseAndIsDeterministic) {
  const BraidPatch patch = buildBraidPatch(defaultBraidModel(BraidType::ThreeStrand), false);
  const Eigen::Matrix3f R = Eigen::AngleAxisf(0.7f, Vector3f(0.3f, 1.f, 0.2f).normalized()).toRotationMatrix();
  const Vector3f t(5.f, -40.f, 12.f), S(1.1f, 0.95f, 1.05f);
  PointCloud cloud;
  Rng rng = itemRng(4, 4);
  for (std::size_t v = 0; v < patch.surface.vertices.size(); ++v) {
    const Vector3f& p = patch.surface.vertices[v];
    if (p.z() < -2.f) continue;   // front half only
    cloud.positions.push_back(R * S.cwiseProduct(p) + t + Vector3f(gaussian(rng, 0.5f), gaussian(rng, 0.5f), gaussian(rng, 0.5f)));
    cloud.orientations.push_back(R * S.cwiseProduct(patch.orientations[v]).normalized());
  }
  const BraidPatchFitter fitter(cloud);
  PatchFitOptions o;
  const Eigen::Matrix3f R0 = Eigen::AngleAxisf(0.15f, Vector3f::UnitX()).toRotationMatrix() * R;
  const FittedPatch f = fitter.fitFrom(patch, 0, S, R0, t + Vector3f(3.f, 4.f, -2.f), o);
  const FittedGeometry g = fittedGeometry(patch, f);
  float maxErr = 0;
  for (std::size_t i = 0; i < g.centerlines.size(); ++i)
    for (std::size_t k = 10; k + 10 < g.centerlines[i].size(); ++k)
      maxErr = std::max(maxErr, (g.centerlines[i][k] - (R * S.cwiseProduct(patch.centerlines[i][k]) + t)).norm());
  EXPECT_LT(maxErr, 4.f);
  EXPECT_GT(f.inlierFraction, 0.5f);
  FittedPatch shifted;
  shifted.patch = 0;
  shifted.start = 0;
  shifted.scale = S;
  shifted.rotation = R0;
  shifted.translation = t + Vector3f(3.f, 4.f, -2.f);
  EXPECT_LT(f.error, fitter.error(patch, shifted, o));
  EXPECT_NEAR(f.error, fitter.error(patch, f, o), 1e-3f);

  // Random starts: same seed => same fits, regardless of the thread count.
  PatchFitOptions few;
  few.starts = 6;
  NullProgress np;
  std::vector<FittedPatch> a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = fitter.fit(patch, 0, S, few, np);
  }
  b = fitter.fit(patch, 0, S, few, np);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].error, b[i].error);
    EXPECT_TRUE(a[i].translation == b[i].translation);
  }
}

TEST(BraidPipeline, ThreeStrandCenterlinesAndType) {
  const TubeScan& s = threeStrandScan();
  NullProgress np;
  const BraidResult r = runBraidCapture(inputsOf(s), smallOptions({BraidType::ThreeStrand, BraidType::Fishtail}), np);
  EXPECT_EQ(r.bestType, "three-strand");
  ASSERT_EQ(r.structure.curves.braids.size(), 1u);
  EXPECT_EQ(r.structure.curves.braids[0].centerlines.size(), 3u);
  const CenterlineError ce = centerlineError(s.truth.truth, r.structure.curves);
  EXPECT_LT(ce.mean, 3.f);
  EXPECT_GT(ce.coverage, 0.8f);
  // Labels: only selected candidates, and most braid points labelled.
  std::size_t labelled = 0;
  for (int l : r.structure.pointLabel) {
    if (l < 0) continue;
    ++labelled;
    EXPECT_NE(std::find(r.structure.selected.begin(), r.structure.selected.end(), l), r.structure.selected.end());
  }
  EXPECT_GT(labelled, s.cloud.size() / 2);
  EXPECT_FALSE(r.structure.tubes.empty());
}

TEST(BraidPipeline, ToleratesAScaleOffByTwentyPercent) {
  const TubeScan& s = threeStrandScan();
  for (float f : {0.8f, 1.2f}) {
    NullProgress np;
    // Two types in the database: each is calibrated on its own, the right one must still win (Fig. 4.11).
    BraidOptions o = smallOptions({BraidType::ThreeStrand, BraidType::DutchFiveStrand});
    o.scaleFactor = f;
    const BraidResult r = runBraidCapture(inputsOf(s), o, np);
    EXPECT_EQ(r.bestType, "three-strand") << f;
    EXPECT_LT(centerlineError(s.truth.truth, r.structure.curves).mean, 3.f) << f;
    // The calibration moves the estimate back toward the true scale.
    if (f < 1.f) EXPECT_GT(r.scaleCorrection, 1.05f);
    else EXPECT_LT(r.scaleCorrection, 0.95f);
  }
}

TEST(BraidPipeline, StrandsStayInTheirTubes) {
  const TubeScan& s = threeStrandScan();
  NullProgress np;
  BraidOptions o = smallOptions({BraidType::ThreeStrand});
  o.synthesizeStrands = true;
  o.strands.strands = 300;
  const BraidResult r = runBraidCapture(inputsOf(s), o, np);
  // Roots only where the scan has hair near the scalp: around the braid's start here.
  ASSERT_GT(r.strands.strands.strandCount(), 5u);
  EXPECT_GT(r.strands.enteredBraid, 3u);
  // The followed tubes are the structure's centerlines, extended at both ends.
  ASSERT_EQ(r.strands.followed.braids.size(), 1u);
  const auto& lines = r.strands.followed.braids[0].centerlines;
  const auto& orig = r.structure.curves.braids[0].centerlines;
  ASSERT_EQ(lines.size(), orig.size());
  for (std::size_t t = 0; t < lines.size(); ++t) {
    ASSERT_GE(lines[t].size(), orig[t].size());
    EXPECT_NE(std::search(lines[t].begin(), lines[t].end(), orig[t].begin(), orig[t].end()), lines[t].end());
    EXPECT_LE(lines[t].size(), orig[t].size() + std::size_t(o.strands.startExtensionMm + o.strands.endExtensionMm));
  }
  // Every strand that follows a tube ends at that tube's end (its barycentric path).
  for (std::size_t i = 0; i < r.strands.strands.strandCount(); ++i) {
    const int t = r.strands.strandTube[i];
    if (t < 0 || t >= int(lines.size())) continue;
    EXPECT_LT((r.strands.strands.tip(i) - lines[std::size_t(t)].back()).norm(),
              1.5f * r.strands.followed.braids[0].radius[std::size_t(t)].back());
  }
  // Inside its tube a strand keeps its cross-section coordinates: within tubeRhoMax x radius (+ fuzz).
  for (std::size_t i = 0; i < r.strands.strands.strandCount(); ++i) {
    const int t = r.strands.strandTube[i];
    if (t < 0 || t >= int(lines.size())) continue;
    const auto pts = r.strands.strands.strand(i);
    const auto& c = lines[std::size_t(t)];
    const auto& rad = r.strands.followed.braids[0].radius[std::size_t(t)];
    for (std::size_t k = pts.size() - c.size() / 2; k < pts.size(); ++k) {
      float best = 1e9f;
      std::size_t bv = 0;
      for (std::size_t v = 0; v < c.size(); ++v)
        if ((c[v] - pts[k]).norm() < best) {
          best = (c[v] - pts[k]).norm();
          bv = v;
        }
      EXPECT_LT(best, o.strands.tubeRhoMax * rad[bv] + 2.f * o.strands.braidFuzzMm + 0.5f);
    }
  }
}

TEST(BraidPipeline, ErrorsAreInputErrors) {
  const TubeScan& s = threeStrandScan();
  NullProgress np;
  // Empty database.
  EXPECT_THROW(runBraidCapture(inputsOf(s), smallOptions({}), np), InputError);
  // Bad scale lines.
  BraidInputs bad = inputsOf(s);
  bad.scaleLines.x.b = bad.scaleLines.x.a;
  EXPECT_THROW(runBraidCapture(bad, smallOptions({BraidType::ThreeStrand}), np), InputError);
  // No orientations.
  BraidInputs noOri = inputsOf(s);
  noOri.scan.orientations.clear();
  EXPECT_THROW(runBraidCapture(noOri, smallOptions({BraidType::ThreeStrand}), np), InputError);
  // A scan without any braid: a sheet of straight hair.
  BraidInputs sheet;
  sheet.scan = hairSheet();
  sheet.scaleLines.x = {Vector3f(-15.f, -100.f, -100.f), Vector3f(15.f, -100.f, -100.f)};
  sheet.scaleLines.y = {Vector3f(0.f, -130.f, -100.f), Vector3f(0.f, -70.f, -100.f)};
  sheet.scaleLines.z = {Vector3f(0.f, -100.f, -100.f), Vector3f(0.f, -100.f, -108.f)};
  BraidOptions sheetOptions = smallOptions({BraidType::ThreeStrand, BraidType::FourStrand});
  sheetOptions.fit.starts = 12;
  try {
    const BraidResult r = runBraidCapture(sheet, sheetOptions, np);
    ADD_FAILURE() << "a braid was found in a sheet of straight hair: best error " << r.typeErrors.front().error;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no braid"), std::string::npos) << e.what();
  }
}

TEST(BraidCurves, JsonRoundTripAndTubes) {
  const TubeScan s = tubeScan(BraidType::FourStrand);
  const auto p = std::filesystem::temp_directory_path() / ("braid-curves-" + std::to_string(::getpid()) + ".json");
  writeBraidCurvesJson(p.string(), s.truth.truth);
  const BraidCurveSet back = readBraidCurvesJson(p.string());
  std::filesystem::remove(p);
  ASSERT_EQ(back.braids.size(), 1u);
  ASSERT_EQ(back.braids[0].centerlines.size(), 4u);
  EXPECT_EQ(back.type, "four-strand");
  EXPECT_NEAR(centerlineError(s.truth.truth, back).mean, 0.f, 1e-4f);
  std::vector<int> tubeOf;
  const TriangleMesh m = braidTubeMesh(back, 12, &tubeOf);
  EXPECT_EQ(tubeOf.size(), m.vertices.size());
  EXPECT_GT(m.volume(), 0.f);
  EXPECT_THROW(parseBraidCurvesJson(R"({"format":"hairdig-braid-centerlines","version":1,"type":"x","braids":[{"centerlines":[[[0,0,0],[1,0,0]]],"radius":[[1]]}]})", "c.json"),
               InputError);
}

TEST(BraidSynthesizer, TruthIsConsistent) {
  const TubeScan s = tubeScan(BraidType::DutchFiveStrand);
  const auto& b = s.truth.truth.braids.at(0);
  EXPECT_EQ(b.centerlines.size(), 5u);
  // Tubes of different strands do not penetrate (radius <= half the centerline distance).
  for (std::size_t i = 0; i < b.centerlines.size(); ++i)
    for (std::size_t j = i + 1; j < b.centerlines.size(); ++j)
      for (std::size_t k = 0; k < b.centerlines[i].size(); k += 3)
        EXPECT_GE((b.centerlines[i][k] - b.centerlines[j][k]).norm() + 1e-3f, 0.9f * (b.radius[i][k] + b.radius[j][k]));
  // Tubes stay outside the body; every hair strand ends inside its tube.
  for (const auto& c : b.centerlines)
    for (const auto& p : c) EXPECT_GT(defaultHeadSdf(p), 0.f);
  for (std::size_t h = 0; h < s.truth.hair.strandCount(); ++h) {
    const auto& c = b.centerlines[std::size_t(s.truth.strandTube[h])];
    EXPECT_LT((s.truth.hair.tip(h) - c.back()).norm(), b.radius[std::size_t(s.truth.strandTube[h])].back() + 1e-3f);
  }
}

TEST(BraidEvaluation, RetentionFollowsTrueStrandIdentity) {
  // Two straight true strands along -y, 6 mm apart, radius 2.5 mm, 100 mm long.
  BraidCurveSet truth;
  BraidCurves b;
  for (float x : {-3.f, 3.f}) {
    Centerline c;
    for (int k = 0; k <= 100; ++k) c.emplace_back(x, -float(k), 0.f);
    b.centerlines.push_back(c);
    b.radius.push_back(std::vector<float>(c.size(), 2.5f));
  }
  truth.braids.push_back(b);
  Hairstyle h;
  const auto strand = [&](const std::function<float(float)>& xOfY, float yEnd, float yStart = 20.f) {
    std::vector<Vector3f> p;
    for (float y = yStart; y >= yEnd; y -= 1.f) p.emplace_back(xOfY(y), y, 0.f);
    h.addStrand(p);
  };
  // 0: comes from above, grazes tube 0 for 3 mm, then settles in tube 1 to the end: entered 1, stayed.
  strand([](float y) { return y > 3.f ? 8.f : (y > 0.f ? -3.f : 3.5f); }, -100.f);
  // 1: in tube 0, crosses into tube 1 at y = -50: entered 0, left near 50 mm.
  strand([](float y) { return y > -50.f ? -3.5f : 3.5f; }, -100.f);
  // 2: in tube 1, ends at y = -40: entered 1, ended early.
  strand([](float) { return 2.5f; }, -40.f);
  // 3: beside the braid, never inside a tube: not entered.
  strand([](float) { return 20.f; }, -100.f);
  // 4: in tube 0 to 10 mm before its end (within the 15 mm end tolerance): stayed.
  strand([](float) { return -2.f; }, -90.f);
  const StrandRetention r = braidStrandRetention(h, truth);
  ASSERT_EQ(r.enteredLine.size(), 5u);
  EXPECT_EQ(r.enteredLine[0], 1);
  EXPECT_TRUE(r.stayedFlag[0]);
  EXPECT_EQ(r.enteredLine[1], 0);
  EXPECT_FALSE(r.stayedFlag[1]);
  EXPECT_FALSE(r.endedEarly[1]);
  EXPECT_NEAR(r.leftAtMm[1], 50.f, 2.f);
  EXPECT_EQ(r.enteredLine[2], 1);
  EXPECT_FALSE(r.stayedFlag[2]);
  EXPECT_TRUE(r.endedEarly[2]);
  EXPECT_EQ(r.enteredLine[3], -1);
  EXPECT_TRUE(r.stayedFlag[4]);
  EXPECT_EQ(r.entered, 4u);
  EXPECT_EQ(r.stayed, 2u);
  EXPECT_FLOAT_EQ(r.fraction, 0.5f);
}

TEST(BraidPipeline, NoBraidInUnbraidedHairWhateverTheErrorLimit) {
  // The evidence test rejects a sheet of straight hair even when every fit may be a candidate.
  BraidInputs sheet;
  sheet.scan = hairSheet();
  sheet.scaleLines.x = {Vector3f(-15.f, -100.f, -100.f), Vector3f(15.f, -100.f, -100.f)};
  sheet.scaleLines.y = {Vector3f(0.f, -130.f, -100.f), Vector3f(0.f, -70.f, -100.f)};
  sheet.scaleLines.z = {Vector3f(0.f, -100.f, -100.f), Vector3f(0.f, -100.f, -108.f)};
  BraidOptions o = smallOptions({BraidType::ThreeStrand, BraidType::Fishtail});
  o.fit.maxCandidateError = 1e9f;
  o.fit.candidateErrorRatio = 1e9f;
  o.fit.starts = 12;
  o.fit.propagationRounds = 0;
  NullProgress np;
  try {
    const BraidResult r = runBraidCapture(sheet, o, np);
    ADD_FAILURE() << "a braid was found in a sheet of straight hair: " << r.candidates.size() << " candidates, first "
                  << r.candidates.front().fit.error << " mm^2, orientation " << r.candidates.front().evidence.patchOrientation
                  << " vs straight " << r.candidates.front().evidence.straightOrientation << " ("
                  << r.candidates.front().evidence.matched << " samples)";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no braid found"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("straight"), std::string::npos) << e.what();
  }
}

TEST(BraidStructure, TubeIcpAlignsTheThinLocksOfAFishtailWithoutSwappingThem) {
  // The fishtail's 7 locks (radius 1.2-1.7 mm) shifted by 1 mm across the braid: the tube ICP must
  // bring them back toward the scan and leave every lock nearest its own true lock (a per-tube
  // ICP pulled locks into their neighbours at the crossings: retention 0.90 -> 0.98 without it).
  const TubeScan s = tubeScan(BraidType::Fishtail);
  const BraidCurves& truth = s.truth.truth.braids[0];
  BraidCurves c = truth;
  const Vector3f shift(1.f, 0.f, 0.3f);
  for (auto& line : c.centerlines)
    for (auto& p : line) p += shift;
  const auto ownDistanceAndIdentity = [&](const BraidCurves& b, float& meanOwn) {
    double sum = 0;
    std::size_t n = 0, own = 0;
    for (std::size_t i = 0; i < b.centerlines.size(); ++i)
      for (std::size_t k = 5; k + 5 < b.centerlines[i].size(); k += 3) {
        const Vector3f& p = b.centerlines[i][k];
        float best = 1e9f, mine = 1e9f;
        for (std::size_t j = 0; j < truth.centerlines.size(); ++j)
          for (std::size_t q = 0; q + 1 < truth.centerlines[j].size(); ++q) {
            const float d = segmentDistance(p, p, truth.centerlines[j][q], truth.centerlines[j][q + 1]);
            best = std::min(best, d);
            if (j == i) mine = std::min(mine, d);
          }
        sum += mine;
        own += mine <= best + 1e-4f;
        ++n;
      }
    meanOwn = float(sum / double(n));
    return float(double(own) / double(n));
  };
  float before = 0, after = 0;
  ownDistanceAndIdentity(c, before);
  alignBraidTubes(c, s.cloud.positions, s.cloud.orientations, BraidStructureOptions{});
  const float identity = ownDistanceAndIdentity(c, after);
  EXPECT_GT(before, 0.8f);
  EXPECT_LT(after, 0.85f * before);   // measured: 0.95 -> 0.71 mm (1.5 mm noise, one side seen)
  EXPECT_GT(identity, 0.97f);
  ASSERT_EQ(c.radius.size(), c.centerlines.size());
  for (std::size_t i = 0; i < c.centerlines.size(); ++i) EXPECT_EQ(c.radius[i].size(), c.centerlines[i].size());
}
