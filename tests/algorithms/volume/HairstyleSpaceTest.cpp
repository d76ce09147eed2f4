// The PCA hairstyle space over volumes (7.4 / 7.7): reconstruction, codes, files, interpolation.
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/volume/HairstyleSpace.h"
#include "algorithms/volume/Regrow.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace hairdig;

namespace {

struct Styles {
  std::vector<Hairstyle> hair;
  std::vector<HairVolume> volumes;
  std::vector<std::string> names;
};

const Styles& styles() {
  static const Styles s = [] {
    Styles s;
    NullProgress np;
    for (const std::string& p : hairstylePresetNames()) {
      s.hair.push_back(synthesizePreset(p, 400));
      s.volumes.push_back(spaceVolume(s.hair.back(), HairstyleSpaceOptions{}, np));
      s.names.push_back(p);
    }
    return s;
  }();
  return s;
}

const HairstyleSpace& space() {
  static const HairstyleSpace s = [] {
    NullProgress np;
    return buildHairstyleSpace(styles().volumes, styles().names, HairstyleSpaceOptions{}, np);
  }();
  return s;
}

}  // namespace

TEST(HairstyleSpace, ReconstructionErrorDecreasesWithComponents) {
  const HairstyleSpace& s = space();
  ASSERT_EQ(s.dimension(), int(styles().volumes.size()) - 1);  // centred data of N styles has rank N - 1
  for (std::size_t i = 0; i < styles().volumes.size(); ++i) {
    const Eigen::VectorXf x = volumeFeatures(styles().volumes[i], s.flowWeight);
    double prev = 1e300;
    for (int k = 0; k <= s.dimension(); ++k) {
      const double err = (reconstructFeatures(s, encodeVolume(s, styles().volumes[i], k)) - x).norm();
      EXPECT_LE(err, prev + 1e-3) << "style " << i << " k " << k;
      prev = err;
    }
    EXPECT_LT(prev, 1e-3 * x.norm()) << "all components reconstruct a training style";
    // The stored codes are the encodings of the training styles.
    EXPECT_LT((encodeVolume(s, styles().volumes[i]) - s.codes.col(Eigen::Index(i))).norm(), 1e-2f);
  }
  // Components are orthonormal; singular values decrease.
  EXPECT_LT((s.components.transpose() * s.components - Eigen::MatrixXf::Identity(s.dimension(), s.dimension()))
                .cwiseAbs()
                .maxCoeff(),
            1e-4f);
  for (int k = 1; k < s.dimension(); ++k) EXPECT_LE(s.singular[k], s.singular[k - 1]);
}

TEST(HairstyleSpace, InterpolationAtZeroReproducesA) {
  const HairstyleSpace& s = space();
  const HairVolume& A = styles().volumes[1];
  const HairVolume& B = styles().volumes[3];
  const Eigen::VectorXf ca = encodeVolume(s, A), cb = encodeVolume(s, B);
  const HairVolume d = decodeVolume(s, ca + 0.f * (cb - ca));
  EXPECT_EQ(d.occupancy.data(), A.occupancy.data());
  for (std::size_t i = 0; i < A.flow.size(); ++i)
    if (A.flow.data()[i] != Vec3f::Zero()) {
      ASSERT_GT(d.flow.data()[i].dot(A.flow.data()[i]), 0.999f);
    }
  NullProgress np;
  RegrowOptions ro;
  ro.strands = 200;
  ro.headSdf = [](const Vec3f& p) { return defaultHeadSdf(p); };
  const Hairstyle ga = regrowStrands(A, defaultHead(), ro, np), gd = regrowStrands(d, defaultHead(), ro, np);
  ASSERT_EQ(ga.strandCount(), gd.strandCount());
  float maxDev = 0;
  for (std::size_t i = 0; i < ga.pointCount(); ++i) maxDev = std::max(maxDev, (ga.points()[i] - gd.points()[i]).norm());
  EXPECT_LT(maxDev, 0.5f);
  // Direct strand interpolation at t = 0 is A itself; at t = 1 every strand is one of B's.
  const Hairstyle& hA = styles().hair[1];
  const Hairstyle direct = interpolateStrandsDirect(hA, styles().hair[3], 0.f);
  ASSERT_EQ(direct.strandCount(), hA.strandCount());
  for (std::size_t i = 0; i < hA.pointCount(); ++i) ASSERT_EQ(direct.points()[i], hA.points()[i]);
  // Halfway the decoded occupancy lies between the two (no cell that neither style occupies
  // dominates): at least 70% of its occupied cells are occupied by A or by B.
  const HairVolume mid = decodeVolume(s, 0.5f * (ca + cb));
  std::size_t occ = 0, either = 0;
  for (std::size_t i = 0; i < mid.occupancy.size(); ++i)
    if (mid.occupancy.data()[i] > 0.5f) {
      ++occ;
      either += A.occupancy.data()[i] > 0.5f || B.occupancy.data()[i] > 0.5f;
    }
  ASSERT_GT(occ, 0u);
  EXPECT_GE(double(either) / double(occ), 0.7);
}

TEST(HairstyleSpace, FileRoundTripAndBadFiles) {
  const fs::path dir = fs::temp_directory_path() / ("hairdig-space-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string p = (dir / "space.bin").string();
  writeHairstyleSpace(p, space());
  const HairstyleSpace r = readHairstyleSpace(p);
  EXPECT_EQ(r.resolution, space().resolution);
  EXPECT_EQ(r.mean, space().mean);
  EXPECT_EQ(r.components, space().components);
  EXPECT_EQ(r.codes, space().codes);
  EXPECT_EQ(r.names, space().names);
  std::string bytes;
  {
    std::ifstream in(p, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  for (std::size_t cut : {std::size_t(3), std::size_t(20), bytes.size() / 2, bytes.size() - 1}) {
    std::ofstream(dir / "cut.bin", std::ios::binary).write(bytes.data(), std::streamsize(cut));
    EXPECT_THROW(readHairstyleSpace((dir / "cut.bin").string()), InputError) << cut;
  }
  std::string bad = bytes;
  bad[0] = 'X';
  std::ofstream(dir / "bad.bin", std::ios::binary).write(bad.data(), std::streamsize(bad.size()));
  try {
    readHairstyleSpace((dir / "bad.bin").string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad magic"), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(HairstyleSpace, RejectsTooFewOrMismatchedStyles) {
  NullProgress np;
  EXPECT_THROW(buildHairstyleSpace({styles().volumes[0]}, {"a"}, HairstyleSpaceOptions{}, np), InputError);
  HairVolume other = styles().volumes[0];
  other.occupancy = ScalarGrid(8, 8, 8, Vec3f::Zero(), 1.f);
  other.flow = VectorGrid(8, 8, 8, Vec3f::Zero(), 1.f);
  EXPECT_THROW(buildHairstyleSpace({styles().volumes[0], other}, {"a", "b"}, HairstyleSpaceOptions{}, np), InputError);
}
