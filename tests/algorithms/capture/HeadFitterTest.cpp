#include "algorithms/capture/HeadFitter.h"

#include "HeadFitError.h"
#include "algorithms/common/MeshDistance.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/VirtualScanner.h"
#include "io/PointCloudPly.h"
#include "model/Error.h"
#include "support/EllipsoidHead.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace hairdig {
namespace {

using headfit_test::HeadError;
using headfit_test::headError;
using headfit_test::kPi;

SimilarityTransform similarity(float scale, float yawDeg, float pitchDeg, const Eigen::Vector3f& t) {
  SimilarityTransform x;
  x.scale = scale;
  x.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(yawDeg * kPi / 180.f, Eigen::Vector3f::UnitY()) *
                                  Eigen::AngleAxisf(pitchDeg * kPi / 180.f, Eigen::Vector3f::UnitX()));
  x.translation = t;
  return x;
}

// A small scan of `preset` on the default head placed by `truth` (body points, 0.5 mm noise,
// holes, `outliers` of the cloud outliers).
PointCloud smallScan(const std::string& preset, const SimilarityTransform& truth, float outliers) {
  HeadModel moved = defaultHead();
  moved.transform = truth;
  NullProgress np;
  HairstyleSynthOptions ho;
  ho.preset = preset;
  ho.strands = 1500;
  ho.samplesPerStrand = 40;
  const Hairstyle hair = synthesizeHairstyle(moved, ho, np);
  VirtualScanOptions so;
  so.outlierFraction = outliers;
  so.imageSize = 400;
  so.pointSpacingMm = 3.f;
  return synthesizeScan(hair, moved, so, np).cloud;
}

// Fits the default head from its own (identity) placement, i.e. without knowing where the scan's
// head is, and prints the error.
HeadError fitAndMeasure(const std::string& what, const PointCloud& cloud, const SimilarityTransform& truth,
                        HeadFitResult* result = nullptr) {
  NullProgress np;
  const auto t0 = std::chrono::steady_clock::now();
  const HeadFitResult r = fitHeadToCloud(cloud, defaultHead(), HeadFitOptions{}, np);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const HeadError e = headError(defaultHead(), truth, r.transform);
  std::printf("[head fit] %s: %zu points, surface %.3f mm, scalp %.3f mm, vertices %.3f mm, scale %.3f %%, rot %.3f deg, "
              "rms %.3f mm, %.2f s\n",
              what.c_str(), cloud.size(), e.surfaceMm, e.scalpSurfaceMm, e.vertexMm, e.scalePct, e.rotDeg, r.rmsMm, secs);
  EXPECT_FLOAT_EQ(r.fitted.transform.scale, r.transform.scale);
  EXPECT_EQ(r.fitted.mesh.faces.size(), defaultHead().mesh.faces.size());
  // A scan of the default head: the fit's quality passes every threshold (no warning).
  std::printf("[head fit] %s: quality %s\n", what.c_str(), r.quality.summary().c_str());
  EXPECT_TRUE(r.quality.ok()) << r.quality.problems.front();
  EXPECT_GT(r.quality.facePoints, 200u);
  if (result) *result = r;
  return e;
}

TEST(HeadFitter, DefaultPlacementStaysSubMillimetre) {
  const SimilarityTransform truth;
  const HeadError e = fitAndMeasure("curly, 30% outliers, default placement", smallScan("curly", truth, 0.3f), truth);
  EXPECT_LT(e.vertexMm, 1.0);
  EXPECT_LT(e.scalpSurfaceMm, 0.7);
  EXPECT_LT(e.scalePct, 0.5);
  EXPECT_LT(e.rotDeg, 0.5);
}

// The scan's head is 30 mm, 10 % and 15 degrees away from where the fit starts (the old
// ICP-from-the-start fit ended 20-50 mm off here): the global search must find it.
TEST(HeadFitter, FindsAHeadMovedScaledAndYawedUnderLongHair) {
  const SimilarityTransform truth = similarity(1.1f, 15.f, 0.f, {30.f, -30.f, 30.f});
  const PointCloud cloud = smallScan("straight-long", truth, 0.3f);
  HeadFitResult r1, r2;
  const HeadError e = fitAndMeasure("straight-long, 30% outliers, +30 mm/+10%/yaw 15", cloud, truth, &r1);
  EXPECT_LT(e.vertexMm, 2.0);
  EXPECT_LT(e.scalpSurfaceMm, 1.0);
  EXPECT_LT(e.scalePct, 1.0);
  EXPECT_LT(e.rotDeg, 1.0);
  // Deterministic: the same cloud gives the same placement.
  fitAndMeasure("again", cloud, truth, &r2);
  EXPECT_EQ(r1.transform.scale, r2.transform.scale);
  EXPECT_EQ(r1.transform.translation, r2.transform.translation);
  EXPECT_EQ(r1.transform.rotation.coeffs(), r2.transform.rotation.coeffs());
}

TEST(HeadFitter, FindsAShrunkPitchedHeadUnderSixtyPercentOutliers) {
  const SimilarityTransform truth = similarity(0.9f, 0.f, -15.f, {-30.f, 30.f, -30.f});
  const HeadError e = fitAndMeasure("wavy, 60% outliers, -30 mm/-10%/pitch -15", smallScan("wavy", truth, 0.6f), truth);
  EXPECT_LT(e.vertexMm, 2.0);
  EXPECT_LT(e.scalpSurfaceMm, 1.0);
  EXPECT_LT(e.scalePct, 1.0);
  EXPECT_LT(e.rotDeg, 1.0);
}

PointCloud ellipsoidScan(const std::string& preset) {
  const HeadModel head = test::ellipsoidHead();
  NullProgress np;
  HairstyleSynthOptions ho;
  ho.preset = preset;
  ho.strands = 1500;
  ho.samplesPerStrand = 40;
  const Hairstyle hair = synthesizeHairstyle(head, ho, np);
  VirtualScanOptions so;
  so.imageSize = 400;
  so.pointSpacingMm = 3.f;
  return synthesizeScan(hair, head, so, np).cloud;
}

// The case: the default head fitted to a scan of another head shape must not pass
// silently: it either finds no placement (InputError) or its quality misses a threshold.
TEST(HeadFitter, QualityFlagsAFitOfTheDefaultHeadToAnEllipsoidHead) {
  for (const char* preset : {"straight-short", "straight-long"}) {
    const PointCloud cloud = ellipsoidScan(preset);
    NullProgress np;
    HeadFitResult r;
    try {
      r = fitHeadToCloud(cloud, defaultHead(), HeadFitOptions{}, np);
    } catch (const InputError& e) {
      std::printf("[head fit] ellipsoid %s: no placement (%s)\n", preset, e.what());
      continue;
    }
    std::printf("[head fit] ellipsoid %s: %zu points, quality %s\n", preset, cloud.size(), r.quality.summary().c_str());
    for (const auto& p : r.quality.problems) std::printf("  problem: %s\n", p.c_str());
    EXPECT_FALSE(r.quality.ok()) << preset;
    // The fitted head does not explain the ellipsoid's face: far fewer inliers than on its own scans.
    EXPECT_LT(r.quality.inlierShare, HeadFitQualityOptions{}.minInlierShare) << preset;
  }
  // The ellipsoid itself, placed where it was scanned, passes (the measures are about the match,
  // not about the default head).
  const HeadFitQuality own = assessHeadFit(ellipsoidScan("straight-short"), test::ellipsoidHead(), HeadFitOptions{});
  std::printf("[head fit] ellipsoid as scanned: quality %s\n", own.summary().c_str());
  EXPECT_TRUE(own.ok()) << own.problems.front();
  EXPECT_GT(own.inlierShare, 0.75f);
}

// Each measure of assessHeadFit on the default head's own scan: the true placement passes; the
// head grown by 12 % swallows hair and misses the skin; a scale at a bound is named.
TEST(HeadFitter, AssessmentFlagsEachMeasure) {
  const PointCloud cloud = smallScan("straight-short", SimilarityTransform{}, 0.3f);
  const HeadFitQuality truth = assessHeadFit(cloud, defaultHead(), HeadFitOptions{});
  EXPECT_TRUE(truth.ok()) << truth.problems.front();
  EXPECT_GT(truth.inlierShare, 0.75f);
  EXPECT_LT(truth.rmsMm, 0.9f);
  EXPECT_LT(truth.insideShare, 0.03f);
  HeadModel grown = defaultHead();
  grown.transform.scale = 1.12f;
  const HeadFitQuality big = assessHeadFit(cloud, grown, HeadFitOptions{});
  std::printf("[head fit] default head x1.12 on its own scan: %s\n", big.summary().c_str());
  EXPECT_FALSE(big.ok());
  EXPECT_GT(big.insideShare, HeadFitQualityOptions{}.maxInsideShare);
  EXPECT_LT(big.inlierShare, truth.inlierShare - 0.2f);
  HeadFitOptions tight;
  tight.maxScale = 1.005f;
  const HeadFitQuality bound = assessHeadFit(cloud, defaultHead(), tight);
  ASSERT_EQ(bound.problems.size(), 1u);
  EXPECT_NE(bound.problems.front().find("bound"), std::string::npos) << bound.problems.front();
}

TEST(HeadFitter, RejectsACloudWithoutAHead) {
  PointCloud far;
  for (int i = 0; i < 1000; ++i) far.positions.emplace_back(5000.f + float(i % 10), 5000.f + float(i / 10), 0.f);
  NullProgress np;
  EXPECT_THROW(fitHeadToCloud(far, defaultHead(), HeadFitOptions{}, np), InputError);
  EXPECT_THROW(fitHeadToCloud(PointCloud{}, defaultHead(), HeadFitOptions{}, np), InputError);
}

}  // namespace
}  // namespace hairdig
