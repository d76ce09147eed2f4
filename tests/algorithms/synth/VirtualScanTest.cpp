// Tests of the capture rig, the CPU rasteriser and the virtual MVS scanner.
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/CpuRasterizer.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/VirtualScanner.h"
#include "model/Error.h"
#include "SynthTestScene.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace hairdig;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Latitude circles on a sphere of `radius`, polar angles [p0, p1] deg, `spacing` mm apart.
void addLatitudeShell(Hairstyle& h, float radius, float p0Deg, float p1Deg, float spacing) {
  const float dPolar = spacing / radius;
  for (float polar = p0Deg * float(kPi) / 180; polar <= p1Deg * float(kPi) / 180; polar += dPolar) {
    const float r = radius * std::sin(polar), y = radius * std::cos(polar);
    const int n = std::max(8, int(2 * kPi * r / 2.0f));
    std::vector<Eigen::Vector3f> s;
    for (int i = 0; i <= n; ++i) {
      const float a = float(2 * kPi) * i / n;
      s.emplace_back(r * std::sin(a), y, r * std::cos(a));
    }
    h.addStrand(s);
  }
}

VirtualScanOptions quickOptions() {
  VirtualScanOptions o;
  o.cameras = 8;
  o.imageSize = 320;
  return o;
}

// The shared scene of the statistics tests: an icosphere head with 1500 analytic strands.
const HeadModel& sphereHead() {
  static const HeadModel head = test::icosphereHead(100, 3);
  return head;
}
const Hairstyle& sphereHair() {
  static const Hairstyle hair = test::analyticHair(1500, 150, 40);
  return hair;
}

bool sameCloud(const PointCloud& a, const PointCloud& b) {
  return a.positions == b.positions && a.orientations == b.orientations && a.normals == b.normals &&
         a.confidence == b.confidence && a.labels == b.labels;
}

}  // namespace

// ---------------------------------------------------------------- capture rig

TEST(CaptureRig, RingCamerasLookAtTheTarget) {
  const Eigen::Vector3d target(5, 20, -3);
  for (int count : {1, 4, 12, 24}) {
    const auto cams = captureRing(count, 600, 20, target, 640, 480, 30);
    ASSERT_EQ(int(cams.size()), count);
    for (const auto& c : cams) {
      Eigen::Vector2d px;
      double depth;
      ASSERT_TRUE(c.project(target, px, &depth));
      EXPECT_NEAR(px.x(), 320, 1e-6);
      EXPECT_NEAR(px.y(), 240, 1e-6);
      EXPECT_GT(depth, 400);
      // Image y points down: a point above the target is higher in the image.
      Eigen::Vector2d up;
      ASSERT_TRUE(c.project(target + Eigen::Vector3d(0, 30, 0), up));
      EXPECT_LT(up.y(), px.y());
    }
    for (std::size_t i = 0; i < cams.size(); ++i)
      for (std::size_t j = i + 1; j < cams.size(); ++j)
        EXPECT_GT((cams[i].center() - cams[j].center()).norm(), 10.0);
  }
  // Camera 0 stands in front (+z); large rigs have cameras above the main ring.
  const auto cams = captureRing(12, 600, 20, target, 640, 480, 30);
  EXPECT_GT(cams[0].center().z(), target.z() + 500);
  int above = 0;
  for (const auto& c : cams) above += c.center().y() > 200;
  EXPECT_GE(above, 3);
  EXPECT_THROW(captureRing(0, 600, 0, target, 640, 480, 30), InputError);
  EXPECT_THROW(captureRing(4, -1, 0, target, 640, 480, 30), InputError);
}

TEST(CaptureRig, NamedViews) {
  const Camera front = viewCamera("front", 800, 600);
  EXPECT_GT(front.center().z(), 500);
  EXPECT_NEAR(front.R.row(2).dot(Eigen::RowVector3d(0, 0, -1)), 1.0, 1e-9);
  EXPECT_EQ(front.width, 800);
  EXPECT_EQ(front.height, 600);
  // From the front the person's left (+x) is on the image right.
  Eigen::Vector2d l, r;
  ASSERT_TRUE(front.project(Eigen::Vector3d(50, 0, 0), l));
  ASSERT_TRUE(front.project(Eigen::Vector3d(-50, 0, 0), r));
  EXPECT_GT(l.x(), r.x());
  EXPECT_LT(viewCamera("back", 64, 64).center().z(), -500);
  EXPECT_LT(viewCamera("right", 64, 64).center().x(), -500);
  EXPECT_LT(viewCamera("side", 64, 64).center().x(), -500);
  EXPECT_GT(viewCamera("left", 64, 64).center().x(), 500);
  const Eigen::Vector3d tq = viewCamera("three-quarter", 64, 64).center();
  EXPECT_GT(tq.z(), 300);
  EXPECT_LT(tq.x(), -300);
  for (const auto& name : viewCameraNames()) EXPECT_NO_THROW(viewCamera(name, 32, 32));
  EXPECT_THROW(viewCamera("top", 64, 64), InputError);
}

// ---------------------------------------------------------------- rasteriser

TEST(CpuRasterizer, TriangleDepthAndCoverage) {
  const Camera cam = Camera::lookAt({0, 0, 500}, {0, 0, 0}, {0, 1, 0}, 40, 200, 200);
  // A quad in the plane z = 0 covering x, y in [-50, 50], and a smaller one nearer (z = 100).
  std::vector<Eigen::Vector3f> v = {{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0},
                                    {-10, -10, 100}, {10, -10, 100}, {10, 10, 100}, {-10, 10, 100}};
  std::vector<Eigen::Vector3i> f = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  const TriangleBatch batch{v, f, 10};
  const RasterBuffer rb = rasterize(cam, std::span(&batch, 1), {});
  ASSERT_EQ(rb.width, 200);
  int covered = 0;
  for (int y = 0; y < rb.height; ++y)
    for (int x = 0; x < rb.width; ++x) {
      const std::size_t i = rb.index(x, y);
      const Eigen::Vector3d ray = cam.rayDirection(Eigen::Vector2d(x, y));
      const Eigen::Vector3d eye = cam.center();
      const Eigen::Vector3d onFar = eye + ray * (-eye.z() / ray.z());
      const Eigen::Vector3d onNear = eye + ray * ((100 - eye.z()) / ray.z());
      const bool nearHit = std::abs(onNear.x()) < 9.5 && std::abs(onNear.y()) < 9.5;
      const bool farHit = std::abs(onFar.x()) < 49.5 && std::abs(onFar.y()) < 49.5;
      if (nearHit) {
        EXPECT_GE(rb.id[i], 12u);
        EXPECT_NEAR(rb.depth[i], cam.toCamera(onNear).z(), 1e-2);
      } else if (farHit) {
        EXPECT_LE(rb.id[i], 11u);
        EXPECT_NEAR(rb.depth[i], cam.toCamera(onFar).z(), 1e-2);
      } else if (std::abs(onFar.x()) > 50.5 || std::abs(onFar.y()) > 50.5) {
        EXPECT_EQ(rb.id[i], RasterBuffer::kEmpty);
      }
      covered += rb.id[i] != RasterBuffer::kEmpty;
    }
  EXPECT_GT(covered, 1000);
}

TEST(CpuRasterizer, SegmentDepthWidthAndParameter) {
  const Camera cam = Camera::lookAt({0, 0, 500}, {0, 0, 0}, {0, 1, 0}, 40, 300, 300);
  // A horizontal segment from (-60, 0, -100) to (60, 0, 100): depth changes along it.
  std::vector<Eigen::Vector3f> p = {{-60, 0, -100}, {60, 0, 100}};
  std::vector<std::uint32_t> off = {0, 2};
  SegmentBatch seg{p, off, 0.f, 5.f, 0};
  const RasterBuffer rb = rasterize(cam, {}, std::span(&seg, 1));
  Eigen::Vector2d a, b;
  cam.project(p[0].cast<double>(), a);
  cam.project(p[1].cast<double>(), b);
  const int row = int(std::lround(a.y()));
  int n = 0;
  for (int x = int(std::ceil(a.x())) + 1; x < int(std::floor(b.x())); ++x) {
    const std::size_t i = rb.index(x, row);
    ASSERT_EQ(rb.id[i], 0u) << x;
    // Depth and parameter agree with the 3-D point of the segment seen through this pixel.
    const float t = rb.uv[i].x();
    const Eigen::Vector3f q = p[0] + t * (p[1] - p[0]);
    Eigen::Vector2d qp;
    double qz;
    cam.project(q.cast<double>(), qp, &qz);
    EXPECT_NEAR(qp.x(), x, 0.05);
    EXPECT_NEAR(rb.depth[i], qz, 0.05);
    ++n;
  }
  EXPECT_GT(n, 50);
  // 5 px wide: rows +-2 are covered, rows +-4 are not.
  const int mid = int(std::lround(0.5 * (a.x() + b.x())));
  EXPECT_EQ(rb.id[rb.index(mid, row + 2)], 0u);
  EXPECT_EQ(rb.id[rb.index(mid, row - 2)], 0u);
  EXPECT_EQ(rb.id[rb.index(mid, row + 4)], RasterBuffer::kEmpty);
  EXPECT_EQ(rb.id[rb.index(mid, row - 4)], RasterBuffer::kEmpty);
}

TEST(CpuRasterizer, SupersampledCameraMapsPixelsToBlocks) {
  const Camera cam = Camera::lookAt({0, 0, 500}, {0, 0, 0}, {0, 1, 0}, 40, 100, 80);
  const Camera ss = supersampledCamera(cam, 3);
  EXPECT_EQ(ss.width, 300);
  EXPECT_EQ(ss.height, 240);
  const Eigen::Vector3d p(13, -7, 20);
  Eigen::Vector2d a, b;
  cam.project(p, a);
  ss.project(p, b);
  // Pixel x of the coarse image covers fine pixels [3x, 3x+3): centres map as x -> 3x + 1.
  EXPECT_NEAR(b.x(), 3 * a.x() + 1, 1e-9);
  EXPECT_NEAR(b.y(), 3 * a.y() + 1, 1e-9);
}

TEST(CpuRasterizer, IndependentOfThreadCount) {
  const HeadModel head = test::icosphereHead(100, 3);
  const Hairstyle hair = test::analyticHair(800, 150, 40);
  const Camera cam = Camera::lookAt({300, 100, 400}, {0, 0, 0}, {0, 1, 0}, 40, 320, 320);
  const TriangleBatch tri{head.mesh.vertices, head.mesh.faces, 0};
  const SegmentBatch seg{hair.points(), hair.offsets(), 0.4f, 1.f, 0x80000000u};
  RasterBuffer one, two;
  tbb::task_arena(1).execute([&] { one = rasterize(cam, std::span(&tri, 1), std::span(&seg, 1)); });
  tbb::task_arena(2).execute([&] { two = rasterize(cam, std::span(&tri, 1), std::span(&seg, 1)); });
  EXPECT_EQ(one.depth, two.depth);
  EXPECT_EQ(one.id, two.id);
  EXPECT_TRUE(one.uv == two.uv);
  CpuRasterizer reused;
  const RasterBuffer again = reused.render(cam, std::span(&tri, 1), std::span(&seg, 1));
  const RasterBuffer again2 = reused.render(cam, std::span(&tri, 1), std::span(&seg, 1));
  EXPECT_EQ(again.id, one.id);
  EXPECT_EQ(again2.depth, one.depth);
}

// ---------------------------------------------------------------- virtual scanner

TEST(VirtualScan, SeesTheOuterLayerOnly) {
  const HeadModel head = test::icosphereHead(100, 3);
  Hairstyle hair;
  addLatitudeShell(hair, 125, 2, 178, 1.5f);    // outer layer, opaque with 2.5 mm strands
  const std::size_t outerStrands = hair.strandCount();
  addLatitudeShell(hair, 113, 15, 165, 3.f);    // inner layer, 12 mm below
  addLatitudeShell(hair, 60, 20, 160, 5.f);     // inside the head
  VirtualScanOptions o = quickOptions();
  o.cameras = 12;
  o.imageSize = 400;
  o.strandThicknessMm = 2.5f;
  NullProgress np;
  const VirtualScan scan = synthesizeScan(hair, head, o, np);
  ASSERT_FALSE(scan.visibleTruth.empty());
  std::size_t outerUpper = 0, inner = 0, inside = 0;
  for (const auto& p : scan.visibleTruth.positions) {
    const float r = p.norm();
    if (r > 120) outerUpper += p.y() > -30;
    else if (r > 105) ++inner;
    else ++inside;
  }
  // The truth samples the scanner tested on the upper outer layer: one per mm of arc + 1.
  std::size_t expectedUpper = 0;
  for (std::size_t i = 0; i < outerStrands; ++i)
    if (hair.root(i).y() > -30) expectedUpper += std::size_t(std::floor(hair.strandLength(i) / o.truthSampleStepMm)) + 1;
  EXPECT_EQ(inside, 0u);
  EXPECT_LT(inner, expectedUpper / 200);
  EXPECT_GT(outerUpper, 0.9 * expectedUpper);
  // Truth orientations are the strand tangents (horizontal circles).
  for (std::size_t i = 0; i < scan.visibleTruth.size(); i += 97)
    EXPECT_NEAR(scan.visibleTruth.orientations[i].y(), 0.f, 1e-3f);
}

TEST(VirtualScan, HeadHidesStrandsBehindIt) {
  // Strands inside the head sphere and strands pressed below the skin are never seen.
  const HeadModel head = test::icosphereHead(100, 3);
  Hairstyle hair = test::analyticHair(400, 120, 30);
  const std::size_t visibleStrands = hair.strandCount();
  for (int k = 0; k < 50; ++k) {
    const float a = 0.12f * k;
    std::vector<Eigen::Vector3f> s = {{80 * std::sin(a), -20.f + k, 80 * std::cos(a)}, {70 * std::sin(a), 30.f, 70 * std::cos(a)}};
    hair.addStrand(s);
  }
  VirtualScanOptions o = quickOptions();
  NullProgress np;
  const VirtualScan scan = synthesizeScan(hair, head, o, np);
  for (const auto& p : scan.visibleTruth.positions) EXPECT_GT(p.norm(), 99.f);
  EXPECT_GT(scan.visibleTruth.size(), 1000u);
  (void)visibleStrands;
}

TEST(VirtualScan, OutlierFractionMatches) {
  const HeadModel& head = sphereHead();
  const Hairstyle& hair = sphereHair();
  NullProgress np;
  for (float f : {0.0f, 0.15f, 0.5f}) {
    VirtualScanOptions o = quickOptions();
    o.outlierFraction = f;
    const VirtualScan scan = synthesizeScan(hair, head, o, np);
    ASSERT_GT(scan.cloud.size(), 1000u);
    const double out = double(std::count(scan.cloud.labels.begin(), scan.cloud.labels.end(), 2)) / scan.cloud.size();
    EXPECT_NEAR(out, f, 0.02) << f;
    scan.cloud.checkInvariants();
  }
}

TEST(VirtualScan, PositionNoiseMatchesOption) {
  const HeadModel& head = sphereHead();
  const Hairstyle& hair = sphereHair();
  NullProgress np;
  for (float sigma : {0.5f, 1.5f}) {
    VirtualScanOptions o = quickOptions();
    o.positionNoiseMm = sigma;
    const VirtualScan scan = synthesizeScan(hair, head, o, np);
    double sum2 = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
      if (scan.cloud.labels[i] != 0) {
        EXPECT_EQ(scan.truthIndex[i], -1);
        continue;
      }
      ASSERT_GE(scan.truthIndex[i], 0);
      sum2 += (scan.cloud.positions[i] - scan.visibleTruth.positions[scan.truthIndex[i]]).squaredNorm();
      ++n;
    }
    ASSERT_GT(n, 2000u);
    const double perAxis = std::sqrt(sum2 / (3.0 * n));
    EXPECT_NEAR(perAxis, sigma, 0.2 * sigma);
  }
}

TEST(VirtualScan, OrientationNoiseMatchesOption) {
  const HeadModel& head = sphereHead();
  const Hairstyle& hair = sphereHair();
  NullProgress np;
  for (float sigmaDeg : {0.f, 10.f}) {
    VirtualScanOptions o = quickOptions();
    o.orientationNoiseDeg = sigmaDeg;
    const VirtualScan scan = synthesizeScan(hair, head, o, np);
    std::vector<double> angles;
    int flipped = 0;
    for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
      if (scan.cloud.labels[i] != 0) continue;
      const Eigen::Vector3f& d = scan.cloud.orientations[i];
      ASSERT_NEAR(d.norm(), 1.f, 1e-4f);
      const float dot = d.dot(scan.visibleTruth.orientations[scan.truthIndex[i]]);
      flipped += dot < 0;
      angles.push_back(std::acos(std::min(1.0, double(std::abs(dot)))) * 180 / kPi);
    }
    ASSERT_GT(angles.size(), 2000u);
    double sum2 = 0;
    for (double a : angles) sum2 += a * a;
    const double rms = std::sqrt(sum2 / angles.size());
    std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
    const double median = angles[angles.size() / 2];
    if (sigmaDeg == 0) {
      EXPECT_LT(rms, 0.05);
    } else {
      EXPECT_NEAR(rms, sigmaDeg, 0.1 * sigmaDeg);
      EXPECT_NEAR(median, 0.6745 * sigmaDeg, 0.1 * sigmaDeg);   // half-normal median
    }
    // Signs are random (orientations are sign-ambiguous).
    EXPECT_NEAR(double(flipped) / angles.size(), 0.5, 0.05);
  }
}

TEST(VirtualScan, LabelsNormalsAndBodyPoints) {
  const HeadModel& head = sphereHead();
  const Hairstyle& hair = sphereHair();
  NullProgress np;
  VirtualScanOptions o = quickOptions();
  o.positionNoiseMm = 0;
  const VirtualScan scan = synthesizeScan(hair, head, o, np);
  const auto& c = scan.cloud;
  ASSERT_TRUE(c.hasLabels() && c.hasNormals() && c.hasOrientations() && c.hasConfidence());
  std::size_t count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_GE(c.labels[i], 0);
    ASSERT_LE(c.labels[i], 2);
    ++count[c.labels[i]];
    EXPECT_NEAR(c.normals[i].norm(), 1.f, 1e-4f);
    EXPECT_NEAR(c.orientations[i].norm(), 1.f, 1e-4f);
    EXPECT_GT(c.confidence[i], 0.f);
    EXPECT_LE(c.confidence[i], 1.f);
    if (c.labels[i] == 1) {
      // Skin points lie on the head (the icosphere is within 1.5 mm of the sphere), face a camera
      // and carry a tangent orientation.
      EXPECT_NEAR(c.positions[i].norm(), 100.f, 2.f);
      EXPECT_LT(std::abs(c.orientations[i].dot(c.positions[i].normalized())), 0.2f);
    }
    if (c.labels[i] == 0) {
      // Hair normals are perpendicular to the strand (up to the noise) and face a camera.
      EXPECT_LT(std::abs(c.normals[i].dot(scan.visibleTruth.orientations[scan.truthIndex[i]])), 0.5f);
      float facing = -1;
      for (const auto& cam : scan.cameras)
        facing = std::max(facing, c.normals[i].dot((cam.center().cast<float>() - c.positions[i]).normalized()));
      EXPECT_GT(facing, 0.f);
    }
  }
  EXPECT_GT(count[0], 1000u);
  EXPECT_GT(count[1], 200u);   // the bare face and the lower sphere
  EXPECT_GT(count[2], 100u);
  // Labels are not sorted.
  EXPECT_FALSE(std::is_sorted(c.labels.begin(), c.labels.end()));

  o.bodyPoints = false;
  const VirtualScan bare = synthesizeScan(hair, head, o, np);
  EXPECT_EQ(std::count(bare.cloud.labels.begin(), bare.cloud.labels.end(), 1), 0);
  EXPECT_GT(std::count(bare.cloud.labels.begin(), bare.cloud.labels.end(), 0), 1000);
}

TEST(VirtualScan, ThinningAndHoles) {
  const HeadModel& head = sphereHead();
  const Hairstyle& hair = sphereHair();
  NullProgress np;
  VirtualScanOptions o = quickOptions();
  o.outlierFraction = 0;
  o.holeFraction = 0;
  o.positionNoiseMm = 0;
  const VirtualScan full = synthesizeScan(hair, head, o, np);
  o.holeFraction = 0.3f;
  const VirtualScan holed = synthesizeScan(hair, head, o, np);
  EXPECT_NEAR(double(holed.cloud.size()) / full.cloud.size(), 0.7, 0.01);
  // Thinning: far fewer output points than visible truth samples, at most one per voxel.
  std::size_t hair0 = std::count(full.cloud.labels.begin(), full.cloud.labels.end(), 0);
  EXPECT_LT(hair0, full.visibleTruth.size());
  // Noise-free, the output holds at most one point per voxel of the point spacing.
  std::vector<Eigen::Vector3i> cells;
  for (const auto& p : full.cloud.positions) cells.push_back((p / o.pointSpacingMm).array().floor().cast<int>());
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  EXPECT_EQ(std::adjacent_find(cells.begin(), cells.end()), cells.end());
  o.pointSpacingMm = 3.f;
  o.holeFraction = 0;
  const VirtualScan coarse = synthesizeScan(hair, head, o, np);
  EXPECT_LT(coarse.cloud.size(), 0.75 * full.cloud.size());
}

TEST(VirtualScan, DeterministicPerSeedAndThreadCount) {
  const HeadModel& head = sphereHead();
  const Hairstyle hair = test::analyticHair(500, 150, 40);
  NullProgress np;
  VirtualScanOptions o = quickOptions();
  VirtualScan a, b, c;
  tbb::task_arena(1).execute([&] { a = synthesizeScan(hair, head, o, np); });
  tbb::task_arena(2).execute([&] { b = synthesizeScan(hair, head, o, np); });
  EXPECT_TRUE(sameCloud(a.cloud, b.cloud));
  EXPECT_TRUE(sameCloud(a.visibleTruth, b.visibleTruth));
  EXPECT_EQ(a.truthIndex, b.truthIndex);
  const VirtualScan again = synthesizeScan(hair, head, o, np);
  EXPECT_TRUE(sameCloud(a.cloud, again.cloud));
  o.seed = 2;
  c = synthesizeScan(hair, head, o, np);
  EXPECT_FALSE(sameCloud(a.cloud, c.cloud));
  EXPECT_TRUE(sameCloud(a.visibleTruth, c.visibleTruth));   // visibility does not depend on the seed
}

TEST(VirtualScan, RejectsBadOptionsAndCancels) {
  const HeadModel head = test::icosphereHead(100, 2);
  const Hairstyle hair = test::analyticHair(50, 100, 20);
  NullProgress np;
  auto bad = [&](auto edit) {
    VirtualScanOptions o = quickOptions();
    edit(o);
    EXPECT_THROW(synthesizeScan(hair, head, o, np), InputError);
  };
  bad([](auto& o) { o.cameras = 1; });
  bad([](auto& o) { o.outlierFraction = 1.f; });
  bad([](auto& o) { o.holeFraction = -0.1f; });
  bad([](auto& o) { o.pointSpacingMm = 0; });
  bad([](auto& o) { o.positionNoiseMm = -1; });
  bad([](auto& o) { o.minViews = 20; });
  Hairstyle nan = hair;
  nan.points()[3].x() = std::nanf("");
  EXPECT_THROW(synthesizeScan(nan, head, quickOptions(), np), InputError);
  CallbackProgress cancel;
  cancel.requestCancel();
  EXPECT_THROW(synthesizeScan(hair, head, quickOptions(), cancel), CancelledError);
  // No hair: skin and outliers only.
  const VirtualScan skinOnly = synthesizeScan(Hairstyle(), head, quickOptions(), np);
  EXPECT_TRUE(skinOnly.visibleTruth.empty());
  EXPECT_GT(std::count(skinOnly.cloud.labels.begin(), skinOnly.cloud.labels.end(), 1), 100);
}

// ---------------------------------------------------------------- the real default head + presets

TEST(VirtualScan, DefaultHeadAndPresets) {
  const HeadModel& head = defaultHead();
  ASSERT_TRUE(head.transform.isIdentity());
  NullProgress np;
  for (const char* preset : {"curly", "ponytail"}) {
    HairstyleSynthOptions ho;
    ho.preset = preset;
    ho.strands = 1500;
    ho.samplesPerStrand = 60;
    const Hairstyle hair = synthesizeHairstyle(head, ho, np);
    VirtualScanOptions o;
    o.imageSize = 480;
    const VirtualScan scan = synthesizeScan(hair, head, o, np);
    ASSERT_GT(scan.visibleTruth.size(), 5000u) << preset;
    // Nothing the cameras saw lies inside the head (the head hides what is behind or under it).
    std::size_t inside = 0;
    for (const auto& p : scan.visibleTruth.positions) inside += defaultHeadSdf(p) < -1.f;
    EXPECT_EQ(inside, 0u) << preset;
    std::size_t count[3] = {0, 0, 0}, face = 0;
    for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
      const auto& p = scan.cloud.positions[i];
      ++count[scan.cloud.labels[i]];
      if (scan.cloud.labels[i] == 1) {
        // Skin points lie on the head surface (noise 0.5 mm per axis).
        EXPECT_LT(std::abs(defaultHeadSdf(p)), 4.f);
        face += p.z() > 60 && p.y() > -110 && p.y() < 40;
      }
    }
    EXPECT_GT(count[0], 3000u) << preset;
    EXPECT_GT(face, 300u) << preset;   // the face is bare in every preset
    EXPECT_NEAR(double(count[2]) / scan.cloud.size(), o.outlierFraction, 0.02) << preset;
  }
}
