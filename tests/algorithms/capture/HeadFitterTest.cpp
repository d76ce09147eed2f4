#include "algorithms/capture/HeadFitter.h"
#include "algorithms/capture/CaptureOptionRegistry.h"
#include "algorithms/common/OptionRegistry.h"

#include "algorithms/common/MeshDistance.h"
#include "algorithms/synth/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/VirtualScanner.h"
#include "io/PointCloudPly.h"
#include "model/Error.h"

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

constexpr float kPi = 3.14159265f;

// Error of a fitted placement against the true one: mean distance of the fitted surface (every
// 4th vertex) to the true surface, the same over scalp vertices, mean vertex displacement, scale
// error (%) and rotation error (deg).
struct HeadError {
  double surfaceMm = 0, scalpSurfaceMm = 0, vertexMm = 0, scalePct = 0, rotDeg = 0;
};
HeadError headError(const HeadModel& head, const SimilarityTransform& truth, const SimilarityTransform& fit) {
  HeadModel t = head;
  t.transform = truth;
  const MeshDistance md(t.worldMesh());
  HeadError e;
  std::size_t n = 0, ns = 0;
  for (std::size_t v = 0; v < head.mesh.vertices.size(); v += 4) {
    const Eigen::Vector3f& p = head.mesh.vertices[v];
    const Eigen::Vector3f w = fit.apply(p);
    const double d = md.unsignedDistance(w);
    e.surfaceMm += d;
    e.vertexMm += (w - truth.apply(p)).norm();
    ++n;
    if (head.isScalpVertex(static_cast<int>(v))) e.scalpSurfaceMm += d, ++ns;
  }
  e.surfaceMm /= double(n);
  e.vertexMm /= double(n);
  e.scalpSurfaceMm /= double(std::max<std::size_t>(ns, 1));
  e.scalePct = 100.0 * std::abs(fit.scale / truth.scale - 1.0);
  e.rotDeg = fit.rotation.angularDistance(truth.rotation) * 180.0 / kPi;
  return e;
}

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

TEST(HeadFitter, RejectsACloudWithoutAHead) {
  PointCloud far;
  for (int i = 0; i < 1000; ++i) far.positions.emplace_back(5000.f + float(i % 10), 5000.f + float(i / 10), 0.f);
  NullProgress np;
  EXPECT_THROW(fitHeadToCloud(far, defaultHead(), HeadFitOptions{}, np), InputError);
  EXPECT_THROW(fitHeadToCloud(PointCloud{}, defaultHead(), HeadFitOptions{}, np), InputError);
}


// Measurement table (not part of the normal run): HEADFIT_TABLE_DIR holds <preset>_<pct>.ply scans
// of `hairdig synth scan` (true head = the default head at identity). Each cloud is also moved by
// offset similarities (the head elsewhere); the fit starts from the default head at identity.
TEST(HeadFitter, DISABLED_Table) {
  const char* dir = std::getenv("HEADFIT_TABLE_DIR");
  ASSERT_NE(dir, nullptr);
  const char* presetsEnv = std::getenv("HEADFIT_PRESETS");
  std::vector<std::string> presets{"straight-long", "wavy", "curly", "bob-bangs"};
  if (presetsEnv) {
    presets.clear();
    std::string s = presetsEnv;
    for (std::size_t b = 0; b <= s.size();) {
      std::size_t e = s.find(',', b);
      if (e == std::string::npos) e = s.size();
      presets.push_back(s.substr(b, e - b));
      b = e + 1;
    }
  }
  struct Offset {
    const char* name;
    float scale, yaw, pitch;
    Eigen::Vector3f t;
  };
  const std::vector<Offset> offsets{{"default", 1.f, 0, 0, {0, 0, 0}},
                                    {"A+30/+10%/yaw+15", 1.1f, 15, 0, {30, -30, 30}},
                                    {"B-30/-10%/pitch-15", 0.9f, 0, -15, {-30, 30, -30}},
                                    {"C/-10%/yaw-15,pitch+15", 0.9f, -15, 15, {30, 30, -30}},
                                    {"D/+10%/yaw+15,pitch-15", 1.1f, 15, -15, {-30, -30, 30}},
                                    {"pitch-15", 1.f, 0, -15, {0, 0, 0}},
                                    {"scale0.9", 0.9f, 0, 0, {0, 0, 0}},
                                    {"t-30,30,-30", 1.f, 0, 0, {-30, 30, -30}}};
  const HeadModel& head = defaultHead();
  NullProgress np;
  for (const auto& preset : presets)
    for (int pct : {0, 30, 60}) {
      if (const char* e = std::getenv("HEADFIT_OUTLIERS"); e && std::string(e).find(std::to_string(pct)) == std::string::npos) continue;
      const std::string file = std::string(dir) + "/" + preset + "_" + std::to_string(pct) + ".ply";
      const PointCloud base = readPointCloudPly(file);
      for (std::size_t oi = 0; oi < offsets.size(); ++oi) {
        const Offset& off = offsets[oi];
        if (const char* e = std::getenv("HEADFIT_OFFSETS"); e && std::string(e).find(char('0' + oi)) == std::string::npos) continue;
        SimilarityTransform truth;
        truth.scale = off.scale;
        truth.rotation = Eigen::Quaternionf(Eigen::AngleAxisf(off.yaw * kPi / 180.f, Eigen::Vector3f::UnitY()) *
                                            Eigen::AngleAxisf(off.pitch * kPi / 180.f, Eigen::Vector3f::UnitX()));
        truth.translation = off.t;
        PointCloud cloud = base;
        for (auto& p : cloud.positions) p = truth.apply(p);
        const auto t0 = std::chrono::steady_clock::now();
        std::string err;
        HeadFitResult r;
        try {
          HeadModel start = head;
          if (std::getenv("HEADFIT_START_TRUTH")) start.transform = truth;
          HeadFitOptions fo;
          if (const char* e = std::getenv("HEADFIT_OPT")) {
            // "key=value,...": HeadFitOptions keys of the capture registry (capture --tune headFit.KEY).
            OptionRegistry reg("HEADFIT_OPT");
            registerHeadFitOptions(reg, fo);
            std::istringstream in(e);
            for (std::string kv; std::getline(in, kv, ',');) reg.apply(kv);
          }
          r = fitHeadToCloud(cloud, start, fo, np);
        } catch (const std::exception& e) {
          err = e.what();
        }
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!err.empty()) {
          std::printf("TABLE %-14s %3d%% %-24s FAILED %s (%.2f s)\n", preset.c_str(), pct, off.name, err.c_str(), secs);
          continue;
        }
        const HeadError e = headError(head, truth, r.transform);
        std::printf("TABLE %-14s %3d%% %-24s mean %.2f mm scalp %.2f mm vtx %.2f mm scale %.2f %% rot %.2f deg %.2f s\n",
                    preset.c_str(), pct, off.name, e.surfaceMm, e.scalpSurfaceMm, e.vertexMm, e.scalePct, e.rotDeg, secs);
      }
    }
}

}  // namespace
}  // namespace hairdig
