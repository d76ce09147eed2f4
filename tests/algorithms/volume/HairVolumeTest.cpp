// Volumetric representation (7.2): occupancy/flow construction, OpenVDB round trip, regrowing.
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/common/DistanceTransform.h"
#include "algorithms/common/HairVolume.h"
#include "algorithms/volume/Regrow.h"
#include "algorithms/volume/VolumeVdb.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace hairdig;

namespace {

double f1At4(const Hairstyle& pred, const Hairstyle& truth) {
  NullProgress np;
  EvalOptions eo;
  eo.thresholds = {{4.f, 40.f}};
  return evaluateStrands(pred, truth, eo, np).thresholds[0].f1;
}

RegrowOptions defaultRegrow(std::size_t n) {
  RegrowOptions r;
  r.strands = n;
  r.headSdf = [](const Vec3f& p) { return defaultHeadSdf(p); };
  return r;
}

class VolumeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hairdig-volume-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  fs::path dir_;
};

// A volume small enough for file tests: 24 x 20 x 16 cells with a blob of occupancy and a swirl.
HairVolume smallVolume() {
  HairVolume v;
  v.occupancy = ScalarGrid(24, 20, 16, Vec3f(-40.f, -30.5f, 7.25f), 2.5f, 0.f);
  v.flow = VectorGrid(24, 20, 16, v.occupancy.origin(), 2.5f, Vec3f::Zero());
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 24; ++x) {
        const Vec3f c(x - 12.f, y - 10.f, z - 8.f);
        if (c.norm() < 7.f) v.occupancy.at(x, y, z) = 1.f;
        if (c.norm() < 9.f) v.flow.at(x, y, z) = Vec3f(-c.y(), c.x(), 1.f).normalized();
      }
  return v;
}

}  // namespace

TEST(DistanceTransform, MatchesBruteForce) {
  const int nx = 13, ny = 9, nz = 7;
  std::vector<std::uint8_t> mask(nx * ny * nz, 0);
  std::mt19937 rng(5);
  for (int i = 0; i < 6; ++i) mask[rng() % mask.size()] = 1;
  const std::vector<float> d = euclideanDistanceTransform(mask, nx, ny, nz);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        float best = 1e9f;
        for (int w = 0; w < nz; ++w)
          for (int v = 0; v < ny; ++v)
            for (int u = 0; u < nx; ++u)
              if (mask[(w * ny + v) * nx + u])
                best = std::min(best, std::sqrt(float((u - x) * (u - x) + (v - y) * (v - y) + (w - z) * (w - z))));
        EXPECT_NEAR(d[(z * ny + y) * nx + x], best, 1e-4f);
      }
  EXPECT_TRUE(std::isinf(euclideanDistanceTransform(std::vector<std::uint8_t>(8, 0), 2, 2, 2)[3]));
}

TEST(HairVolume, OccupancyContainsStrandsAndIsClosed) {
  const Hairstyle truth = synthesizePreset("straight-short", 1500);
  NullProgress np;
  const HairVolume vol = buildHairVolume(truth, HairVolumeOptions{}, np);
  ASSERT_EQ(vol.occupancy.nx(), 128);
  ASSERT_EQ(vol.occupancy.ny(), 192);
  ASSERT_EQ(vol.occupancy.nz(), 128);
  EXPECT_NEAR(vol.occupancy.voxelSize(), 3.5f, 1e-5f);
  // Every strand point lies in the occupancy (trilinear >= 0.5, the grower's test) and has flow.
  std::size_t inside = 0, aligned = 0;
  const std::vector<Vec3f> tangents = strandTangents(truth);
  for (std::size_t i = 0; i < truth.pointCount(); ++i) {
    const Vec3f& p = truth.points()[i];
    inside += vol.occupancy.sample(p) >= 0.5f;
    aligned += vol.flow.sample(p).normalized().dot(tangents[i]) > 0.7f;
  }
  EXPECT_GE(double(inside) / truth.pointCount(), 0.995);
  EXPECT_GE(double(aligned) / truth.pointCount(), 0.9);
  // Far from the hair (the face, far below the chin) is empty; values are 0/1; flow is unit or 0.
  EXPECT_LT(vol.occupancy.sample(Vec3f(0, -200, 150)), 0.5f);
  for (std::size_t i = 0; i < vol.occupancy.size(); ++i) {
    const float o = vol.occupancy.data()[i];
    ASSERT_TRUE(o == 0.f || o == 1.f);
    const float n = vol.flow.data()[i].norm();
    ASSERT_TRUE(n == 0.f || std::abs(n - 1.f) < 1e-4f);
    if (o == 1.f) {
      ASSERT_GT(n, 0.f);
    }
  }
}

TEST(HairVolume, RejectsBadOptionsAndEmptyStyles) {
  NullProgress np;
  EXPECT_THROW(buildHairVolume(Hairstyle{}, HairVolumeOptions{}, np), InputError);
  HairVolumeOptions o;
  o.resolution = {0, 10, 10};
  EXPECT_THROW(buildHairVolume(synthesizePreset("straight-short", 10), o, np), InputError);
  o = HairVolumeOptions{};
  o.surfaceOffsetMm = o.closingRadiusMm;
  EXPECT_THROW(buildHairVolume(synthesizePreset("straight-short", 10), o, np), InputError);
}

TEST_F(VolumeFiles, VdbWriteReadIsIdentity) {
  const HairVolume v = smallVolume();
  writeHairVolumeVdb(path("v.vdb"), v);
  const HairVolume r = readHairVolumeVdb(path("v.vdb"));
  ASSERT_EQ(r.occupancy.nx(), 24);
  ASSERT_EQ(r.occupancy.ny(), 20);
  ASSERT_EQ(r.occupancy.nz(), 16);
  EXPECT_EQ(r.occupancy.origin(), v.occupancy.origin());
  EXPECT_EQ(r.occupancy.voxelSize(), v.occupancy.voxelSize());
  EXPECT_EQ(r.flow.origin(), v.flow.origin());
  EXPECT_EQ(r.occupancy.data(), v.occupancy.data());
  EXPECT_EQ(r.flow.data(), v.flow.data());
  for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().filename(), "v.vdb");  // no temporary left
}

TEST_F(VolumeFiles, VdbReaderRejectsBadFiles) {
  auto expectError = [&](const std::string& file, const std::string& what) {
    try {
      readHairVolumeVdb(file);
      ADD_FAILURE() << "no error for " << file;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectError(path("missing.vdb"), "cannot open");
  { std::ofstream(path("text.vdb")) << "hello, this is not a volume"; }
  expectError(path("text.vdb"), "not an OpenVDB file");
  { std::ofstream(path("short.vdb")) << "VDB"; }
  expectError(path("short.vdb"), "truncated");
  writeHairVolumeVdb(path("good.vdb"), smallVolume());
  const std::string bytes = [&] {
    std::ifstream in(path("good.vdb"), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  // Every truncation is an InputError, never a crash or a silently short volume.
  for (std::size_t cut : {std::size_t(8), std::size_t(20), std::size_t(64), bytes.size() / 3, bytes.size() / 2,
                          bytes.size() - 10, bytes.size() - 1}) {
    {
      std::ofstream out(path("cut.vdb"), std::ios::binary);
      out.write(bytes.data(), std::streamsize(cut));
    }
    EXPECT_THROW(readHairVolumeVdb(path("cut.vdb")), InputError) << "cut at " << cut;
  }
}

TEST(Regrow, RoundTripF1OnPresets) {
  // strands -> volume -> regrown strands, at the default 128 x 192 x 128 (thesis 7.2).
  for (const std::string p : {"wavy", "bob-bangs"}) {
    const Hairstyle truth = synthesizePreset(p, 1500);
    NullProgress np;
    const HairVolume vol = buildHairVolume(truth, HairVolumeOptions{}, np);
    const Hairstyle grown = regrowStrands(vol, defaultHead(), defaultRegrow(1500), np);
    EXPECT_GE(grown.strandCount(), 1400u) << p;
    EXPECT_GE(f1At4(grown, truth), 0.8) << p;
  }
}

TEST(Regrow, AnyNumberOfStrandsDeterministic) {
  const Hairstyle truth = synthesizePreset("straight-short", 800);
  NullProgress np;
  HairVolumeOptions o;
  o.resolution = {64, 96, 64};
  const HairVolume vol = buildHairVolume(truth, o, np);
  const Hairstyle a = regrowStrands(vol, defaultHead(), defaultRegrow(300), np);
  const Hairstyle b = regrowStrands(vol, defaultHead(), defaultRegrow(300), np);
  const Hairstyle c = regrowStrands(vol, defaultHead(), defaultRegrow(2000), np);
  EXPECT_EQ(a.points(), b.points());
  EXPECT_GE(a.strandCount(), 280u);
  EXPECT_GE(c.strandCount(), 1900u);
  // Regrown strands stay inside the occupancy and outside the head.
  std::size_t bad = 0;
  for (const Vec3f& p : c.points()) bad += vol.occupancy.sample(p) < 0.5f || defaultHeadSdf(p) < 0.f;
  EXPECT_LE(double(bad) / c.pointCount(), 0.002);
}

TEST_F(VolumeFiles, RegrowFromFileEqualsRegrowInMemory) {
  const Hairstyle truth = synthesizePreset("bob-bangs", 600);
  NullProgress np;
  HairVolumeOptions o;
  o.resolution = {64, 96, 64};
  const HairVolume vol = buildHairVolume(truth, o, np);
  writeHairVolumeVdb(path("h.vdb"), vol);
  const HairVolume back = readHairVolumeVdb(path("h.vdb"));
  EXPECT_EQ(regrowStrands(back, defaultHead(), defaultRegrow(200), np).points(),
            regrowStrands(vol, defaultHead(), defaultRegrow(200), np).points());
}

TEST(VolumeExperiment, RoundTripAllPresets) {
  if (!std::getenv("HAIRDIG_VOLUME_EXPERIMENT")) GTEST_SKIP();
  const std::size_t n = std::getenv("N") ? std::atoi(std::getenv("N")) : 3000;
  for (const std::string& p : hairstylePresetNames()) {
    const Hairstyle truth = synthesizePreset(p, n);
    NullProgress np;
    auto t0 = std::chrono::steady_clock::now();
    HairVolume vol = buildHairVolume(truth, HairVolumeOptions{}, np);
    auto t1 = std::chrono::steady_clock::now();
    Hairstyle grown = regrowStrands(vol, defaultHead(), defaultRegrow(n), np);
    auto t2 = std::chrono::steady_clock::now();
    double occ = 0;
    for (float v : vol.occupancy.data()) occ += v;
    std::printf("%-15s F1@4 %.3f  strands %zu/%zu  occ %.0f  volume %.2fs regrow %.2fs\n", p.c_str(),
                f1At4(grown, truth), grown.strandCount(), n, occ, std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count());
  }
}

TEST(VolumeExperiment, Timing) {
  if (!std::getenv("HAIRDIG_VOLUME_EXPERIMENT")) GTEST_SKIP();
  const Hairstyle truth = synthesizePreset("wavy", 10000);
  NullProgress np;
  HairVolumeOptions o;
  auto t0 = std::chrono::steady_clock::now();
  ScalarGrid g = makeVolumeGrid(o);
  ScalarGrid occ = hairOccupancy(truth, g, o, np);
  auto t1 = std::chrono::steady_clock::now();
  OrientationFieldOptions fo;
  fo.voxelMm = g.voxelSize();
  const Eigen::AlignedBox3f box(g.origin(), g.cellCenter(g.nx() - 1, g.ny() - 1, g.nz() - 1));
  OrientationField f = buildOrientationFieldFromStrands(truth, box, fo, np);
  auto t2 = std::chrono::steady_clock::now();
  HairVolume v = buildHairVolume(truth, o, np);
  auto t3 = std::chrono::steady_clock::now();
  std::printf("occ %.2f field %.2f (dims %d %d %d) total %.2f\n", std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count(), f.direction.nx(), f.direction.ny(), f.direction.nz(),
              std::chrono::duration<double>(t3 - t2).count());
}
