#include "algorithms/capture/ExampleDatabase.h"

#include "io/AtomicFile.h"
#include "model/Error.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

using namespace hairdig;
namespace fs = std::filesystem;

namespace {

// A reduced database for tests: 4 phi (3 simulated, 1 mirrored) x 2 short lengths.
ExampleDatabaseOptions smallOptions() {
  ExampleDatabaseOptions o;
  o.phiSamples = 4;
  o.lengthSamples = 2;
  o.lengthMin = 100;
  o.lengthMax = 120;
  o.pointsPerStrand = 30;
  return o;
}

const std::vector<ExampleDatabase>& smallDatabases() {
  static const std::vector<ExampleDatabase> dbs = [] {
    NullProgress np;
    return simulateExampleDatabases({{0.03, 1.0}, {0.06, 2.0}}, smallOptions(), np);
  }();
  return dbs;
}

double maxDistance(std::span<const Vec3f> a, std::span<const Vec3f> b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, double((a[i] - b[i]).norm()));
  return d;
}

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("hairdig_capture_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

bool sameDatabase(const ExampleDatabase& a, const ExampleDatabase& b) {
  if (a.hash != b.hash || a.params.kappa1Rest != b.params.kappa1Rest || a.params.stiffness != b.params.stiffness)
    return false;
  if (a.strands.points() != b.strands.points() || a.strands.offsets() != b.strands.offsets()) return false;
  if (a.info.size() != b.info.size()) return false;
  for (std::size_t i = 0; i < a.info.size(); ++i)
    if (a.info[i].phi != b.info[i].phi || a.info[i].length != b.info[i].length) return false;
  return true;
}

}  // namespace

TEST(ExampleDatabase, ThesisParametersAre18CurvatureStiffnessPairs) {
  const auto p = thesisDatabaseParameters();
  ASSERT_EQ(p.size(), 18u);
  for (int c = 0; c < 6; ++c)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(p[c * 3 + k].kappa1Rest, 0.01 * (c + 1), 1e-12);
      EXPECT_DOUBLE_EQ(p[c * 3 + k].stiffness, 1.0 + 0.5 * k);
    }
  const ExampleDatabaseOptions d;
  EXPECT_DOUBLE_EQ(d.rootAngle, 80.0);
  EXPECT_DOUBLE_EQ(d.lengthMin, 100.0);
  EXPECT_DOUBLE_EQ(d.lengthMax, 400.0);
  EXPECT_DOUBLE_EQ(d.simulation.twistWeight, 0.6);
  EXPECT_DOUBLE_EQ(d.simulation.gravityWeight, 4.1e-5);
  EXPECT_DOUBLE_EQ(d.simulation.collisionWeight, 0.1);
  EXPECT_EQ(exampleDatabaseFileName(p[4]), "examples_c0.02_k1.5.hdb");
}

namespace {
double meanCurvature(const std::vector<Eigen::Vector3d>& p) {
  double sum = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Eigen::Vector3d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    sum += std::atan2(a.cross(b).norm(), a.dot(b)) / (0.5 * (a.norm() + b.norm()));
  }
  return sum / double(p.size() - 2);
}
}  // namespace

// Beyond the thesis: databaseParametersUpTo(0.06) is the thesis set, 0.12 adds 18 tighter rest
// curvatures in the same order; only those carry curls as tight as the curly preset's (~0.106 /mm:
// helix radius 7 mm, period 26 mm), every thesis database stays below 0.07 /mm.
TEST(ExampleDatabase, ExtendedParametersReachTheCurlyPresetsCurvature) {
  const auto thesis = thesisDatabaseParameters();
  const auto same = databaseParametersUpTo(0.06), ext = databaseParametersUpTo(0.12);
  ASSERT_EQ(same.size(), 18u);
  ASSERT_EQ(ext.size(), 36u);
  for (std::size_t i = 0; i < 18; ++i) {
    EXPECT_DOUBLE_EQ(same[i].kappa1Rest, thesis[i].kappa1Rest);
    EXPECT_DOUBLE_EQ(ext[i].stiffness, thesis[i].stiffness);
    EXPECT_DOUBLE_EQ(ext[i].kappa1Rest, thesis[i].kappa1Rest);
  }
  EXPECT_NEAR(ext[35].kappa1Rest, 0.12, 1e-12);
  EXPECT_DOUBLE_EQ(ext[35].stiffness, 2.0);
  EXPECT_EQ(exampleDatabaseFileName(ext[30]), "examples_c0.11_k1.0.hdb");
  EXPECT_THROW(databaseParametersUpTo(0.5), InputError);
  EXPECT_THROW(databaseParametersUpTo(0.0), InputError);
  ExampleDatabaseOptions o;
  o.pointsPerStrand = 60;
  const double curly = 7.0 / (49.0 + std::pow(26.0 / (2 * std::numbers::pi), 2));
  for (double k : {1.0, 2.0}) {
    EXPECT_LT(meanCurvature(simulateExampleStrand({0.06, k}, o, 1.0, 150.0)), 0.07) << k;
    EXPECT_NEAR(meanCurvature(simulateExampleStrand(ext[30 + (k > 1.5 ? 2 : 0)], o, 1.0, 150.0)), curly, 0.1 * curly) << k;
  }
}

TEST(ExampleDatabase, RootFrameIsTheThesisSetup) {
  const ExampleDatabaseOptions o;
  for (double phi : {0.0, 1.0, 4.0}) {
    const Eigen::Matrix3d f = exampleRootFrame(o, phi);
    EXPECT_LT((f.transpose() * f - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(f.determinant(), 1.0, 1e-12);
    // theta = 80 deg between the top normal (+y) and t(0); t(0) goes backwards (-z).
    EXPECT_NEAR(std::acos(f.col(2).y()) * 180.0 / std::numbers::pi, 80.0, 1e-9);
    EXPECT_LT(f.col(2).z(), 0.0);
    EXPECT_NEAR(f.col(0).x(), std::sin(phi), 1e-12);
  }
  EXPECT_LT((exampleRoot(o) - Eigen::Vector3d(0, 90, 0)).norm(), 1e-12);
}

TEST(ExampleDatabase, CountsRangesAndRoots) {
  const auto o = smallOptions();
  for (const auto& db : smallDatabases()) {
    ASSERT_EQ(db.strands.strandCount(), 8u);
    ASSERT_EQ(db.info.size(), 8u);
    db.strands.checkInvariants();
    EXPECT_EQ(db.hash, exampleDatabaseHash(db.params, o));
    for (std::size_t i = 0; i < 8; ++i) {
      EXPECT_EQ(db.strands.strandSize(i), 30u);
      EXPECT_GE(db.info[i].phi, 0.f);
      EXPECT_LT(db.info[i].phi, 2 * std::numbers::pi_v<float>);
      EXPECT_FLOAT_EQ(db.info[i].phi, 2 * std::numbers::pi_v<float> * (i % 4) / 4);
      EXPECT_FLOAT_EQ(db.info[i].length, i < 4 ? 100.f : 120.f);
      EXPECT_NEAR(db.strands.strandLength(i), db.info[i].length, 0.05 * db.info[i].length);
      EXPECT_LT((db.strands.root(i) - Vec3f(0, 90, 0)).norm(), 1e-4);
      for (const Vec3f& p : db.strands.strand(i)) EXPECT_LT(o.boundary.penetration(p.cast<double>()), 0.5);
    }
  }
  EXPECT_NE(smallDatabases()[0].hash, smallDatabases()[1].hash);
}

TEST(ExampleDatabase, MirroredPhiStrandsAreExactMirrorsAndMatchDirectSimulation) {
  const auto o = smallOptions();
  const auto& db = smallDatabases()[0];
  // phi_2 = pi is the mirror (x -> -x) of phi_0 = 0; phi_1 = pi/2 and phi_3 = 3pi/2 are their own
  // mirrors, so those strands lie in the plane x = 0 although they were simulated in 3D.
  for (int iL = 0; iL < 2; ++iL) {
    const auto a = db.strands.strand(iL * 4 + 0), m = db.strands.strand(iL * 4 + 2);
    for (std::size_t j = 0; j < a.size(); ++j) {
      EXPECT_EQ(m[j].x(), -a[j].x());
      EXPECT_EQ(m[j].y(), a[j].y());
      EXPECT_EQ(m[j].z(), a[j].z());
    }
    for (int i : {1, 3})
      for (const Vec3f& p : db.strands.strand(iL * 4 + i)) EXPECT_LT(std::abs(p.x()), 1e-3);
  }
  const auto direct = simulateExampleStrand(db.params, o, std::numbers::pi, 100.0);
  std::vector<Vec3f> d;
  for (const auto& p : direct) d.push_back(p.cast<float>());
  EXPECT_LT(maxDistance(d, db.strands.strand(2)), 0.1);
  // The mirror pair is really different (phi matters) and leaves the plane.
  EXPECT_GT(maxDistance(db.strands.strand(0), db.strands.strand(2)), 1.0);
}

TEST(ExampleDatabase, RotationalSymmetryAboutTheVerticalAxis) {
  const auto o = smallOptions();
  const auto& db = smallDatabases()[1];
  const double az = 0.9;
  const Hairstyle rotated = exampleStrandsAtAzimuth(db, o, az);
  for (std::size_t i = 0; i < db.strands.strandCount(); ++i) {
    const auto a = db.strands.strand(i), b = rotated.strand(i);
    for (std::size_t j = 0; j < a.size(); ++j) {
      EXPECT_NEAR(a[j].y(), b[j].y(), 1e-4);
      EXPECT_NEAR(Vec2f(a[j].x(), a[j].z()).norm(), Vec2f(b[j].x(), b[j].z()).norm(), 1e-3);
    }
  }
  // Simulating directly at that azimuth gives the rotated strand (the setup is symmetric).
  const auto direct = simulateExampleStrand(db.params, o, db.info[2].phi, db.info[2].length, az);
  std::vector<Vec3f> d;
  for (const auto& p : direct) d.push_back(p.cast<float>());
  EXPECT_LT(maxDistance(d, rotated.strand(2)), 0.1);
}

TEST(ExampleDatabase, DeterministicAcrossThreadCounts) {
  NullProgress np;
  auto run = [&](int threads) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, threads);
    return simulateExampleDatabases({{0.03, 1.0}}, smallOptions(), np);
  };
  const auto a = run(1);
  EXPECT_TRUE(sameDatabase(a[0], smallDatabases()[0]));
  EXPECT_TRUE(sameDatabase(run(2)[0], a[0]));
}

TEST(ExampleDatabase, CacheRoundTripsExactlyAndRejectsCorruption) {
  const auto& db = smallDatabases()[0];
  const fs::path dir = tempDir("rt");
  fs::create_directories(dir);
  const std::string file = (dir / "db.hdb").string();
  writeExampleDatabase(file, db);
  EXPECT_TRUE(sameDatabase(readExampleDatabase(file, db.hash), db));
  EXPECT_THROW(readExampleDatabase(file, db.hash + 1), InputError);  // other parameters

  const std::string bytes = readWholeFile(file);
  for (std::size_t at : {std::size_t(0), std::size_t(20), bytes.size() / 2, bytes.size() - 1}) {
    std::string bad = bytes;
    bad[at] ^= 0x10;
    writeFileAtomically(file, bad);
    EXPECT_THROW(readExampleDatabase(file, db.hash), InputError) << "flipped byte " << at;
  }
  writeFileAtomically(file, bytes.substr(0, bytes.size() - 13));
  try {
    readExampleDatabase(file, db.hash);
    FAIL() << "truncated file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("byte offset"), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(ExampleDatabase, LoadOrSimulateUsesTheCacheAndRebuildsACorruptFile) {
  const auto o = smallOptions();
  const fs::path dir = tempDir("cache");
  NullProgress np;
  const std::vector<ExampleDatabaseParams> params{{0.03, 1.0}};
  ExampleCacheStats st;
  const auto first = loadOrSimulateExampleDatabases(dir.string(), params, o, np, &st);
  EXPECT_EQ(st.simulated, 1);
  EXPECT_EQ(st.loaded, 0);
  EXPECT_TRUE(sameDatabase(first[0], smallDatabases()[0]));
  const auto second = loadOrSimulateExampleDatabases(dir.string(), params, o, np, &st);
  EXPECT_EQ(st.loaded, 1);
  EXPECT_EQ(st.simulated, 0);
  EXPECT_TRUE(sameDatabase(second[0], first[0]));

  const std::string file = (dir / exampleDatabaseFileName(params[0])).string();
  std::string bytes = readWholeFile(file);
  bytes[bytes.size() / 3] ^= 0x5A;
  writeFileAtomically(file, bytes);
  const auto third = loadOrSimulateExampleDatabases(dir.string(), params, o, np, &st);
  EXPECT_EQ(st.rejected, 1);
  EXPECT_EQ(st.simulated, 1);
  EXPECT_TRUE(sameDatabase(third[0], first[0]));
  EXPECT_TRUE(sameDatabase(readExampleDatabase(file, first[0].hash), first[0]));  // rewritten

  // Changed simulation parameters invalidate the cache (hash in the header).
  auto o2 = o;
  o2.simulation.collisionWeight = 0.2;
  loadOrSimulateExampleDatabases(dir.string(), params, o2, np, &st);
  EXPECT_EQ(st.rejected, 1);
  EXPECT_EQ(st.simulated, 1);
  fs::remove_all(dir);
}

TEST(ExampleDatabase, CancellationStopsSimulation) {
  CallbackProgress cancelled;
  cancelled.requestCancel();
  EXPECT_THROW(simulateExampleDatabases({{0.03, 1.0}}, smallOptions(), cancelled), CancelledError);
}
