// End-to-end checks of the peers' strand .ply (convert, eval --pred, resample, convert --points)
// and of `hairdig polystrips` output that DCC tools import (finite, bounded).
#include "io/StrandIO.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <tuple>

using namespace hairdig;

namespace {

class StrandPlyCli : public test::CliFixture {
 protected:
  StrandPlyCli() : CliFixture("hairdig-plycli") {}

  // truth.hair (resampled to n points per strand) written as a GaussianHaircut-style binary PLY
  // (x y z nx ny nz, strand after strand), coordinates in mm * scale.
  Hairstyle writePeerPly(const std::string& name, const Hairstyle& mm, std::size_t n, float scale) {
    Hairstyle h = mm;
    h.resample(n);
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(h.pointCount()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\n"
                    "property float nz\nend_header\n";
    for (const Vec3f& p : h.points())
      for (float f : {p.x() * scale, p.y() * scale, p.z() * scale, 0.f, 0.f, 0.f}) {
        char b[4];
        std::memcpy(b, &f, 4);
        s.append(b, 4);
      }
    std::ofstream(path(name), std::ios::binary) << s;
    return h;
  }
};

}  // namespace

TEST_F(StrandPlyCli, ConvertEvalAndResamplePeerPly) {
  synthHairstyle("truth.hair", "straight-long", 400);
  const Hairstyle truth = loadHairstyle(path("truth.hair").string());
  writePeerPly("peer.ply", truth, 100, 0.001f);  // metres
  writePeerPly("peer_mm.ply", truth, 100, 1.f);
  ASSERT_NE(truth.strandCount() % 3, 0u);
  const std::string vertices = std::to_string(100 * truth.strandCount());
  // Without --points-per-strand the file is refused (exit 2) with a message saying what to pass.
  test::CliResult r = run("convert peer.ply out.hair --units m");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("peer.ply: a PLY of " + vertices + " points with neither a strand index property"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--points-per-strand"), std::string::npos);
  r = run("convert peer.ply out.hair --units m --points-per-strand 100");
  ASSERT_EQ(r.code, 0) << r.err;
  const Hairstyle back = loadHairstyle(path("out.hair").string());
  ASSERT_EQ(back.strandCount(), truth.strandCount());
  for (std::size_t i = 0; i < back.strandCount(); ++i) {
    ASSERT_EQ(back.strandSize(i), 100u);
    EXPECT_LT((back.root(i) - truth.root(i)).norm(), 0.01f);
    EXPECT_LT((back.tip(i) - truth.tip(i)).norm(), 0.01f);
  }
  // eval --pred reads it directly and finds it equal to the truth it came from.
  r = run("eval --pred peer_mm.ply --points-per-strand 100 --truth truth.hair");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["thresholds"][0]["f1"].get<double>(), 0.97);
  EXPECT_EQ(j["strands"].get<int>(), int(truth.strandCount()));
  // 300 does not divide the vertex count: exit 2, the file and the counts named.
  r = run("convert peer.ply out2.hair --points-per-strand 300");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("peer.ply: " + vertices + " vertices do not divide into strands of 300 points"), std::string::npos) << r.err;
  // resample and convert --points: N points each, roots and tips kept, lengths within 1 %.
  r = run("resample --in out.hair --out r32.data --points 32 --report rep.json");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("convert peer.ply r16.hair --points-per-strand 100 --units m --points 16");
  ASSERT_EQ(r.code, 0) << r.err;
  // Chords of the input: never longer, shorter by what the coarser sampling cuts off the bends.
  for (const auto& [file, n, tolerance] : {std::tuple{"r32.data", 32u, 0.01f}, std::tuple{"r16.hair", 16u, 0.03f}}) {
    const Hairstyle rs = loadHairstyle(path(file).string());
    ASSERT_EQ(rs.strandCount(), back.strandCount()) << file;
    float worst = 0;
    for (std::size_t i = 0; i < rs.strandCount(); ++i) {
      ASSERT_EQ(rs.strandSize(i), n);
      EXPECT_LT((rs.root(i) - back.root(i)).norm(), 1e-3f);
      EXPECT_LT((rs.tip(i) - back.tip(i)).norm(), 1e-3f);
      const float loss = 1.f - rs.strandLength(i) / back.strandLength(i);
      EXPECT_GT(loss, -1e-4f) << file << " strand " << i;
      worst = std::max(worst, loss);
    }
    EXPECT_LT(worst, tolerance) << file;
    std::fprintf(stderr, "%s: %u points per strand, largest length loss %.2f %%\n", file, n, 100.f * worst);
  }
  const auto rep = nlohmann::json::parse(test::slurp(path("rep.json")));
  EXPECT_EQ(rep["stages"][0]["points_out"].get<int>(), 32 * int(truth.strandCount()));
  r = run("resample --in out.hair --out r1.hair --points 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(std::filesystem::exists(path("r1.hair")));
}

TEST_F(StrandPlyCli, PolystripsObjIsFiniteAndBounded) {
  synthHairstyle("truth.hair", "curly", 200);
  const test::CliResult r = run("polystrips --in truth.hair --out strips.obj --image-size 64 --views 4");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream obj(test::slurp(path("strips.obj")));
  std::string line;
  std::size_t vertices = 0;
  double farthest = 0;
  while (std::getline(obj, line)) {
    EXPECT_EQ(line.find("inf"), std::string::npos) << line;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    if (line.rfind("v ", 0) != 0) continue;
    ++vertices;
    double x, y, z;
    ASSERT_EQ(std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z), 3);
    farthest = std::max(farthest, std::sqrt(x * x + y * y + z * z));
  }
  EXPECT_GT(vertices, 100u);
  EXPECT_LT(farthest, 1000.0);  // the head is centred near the origin
}
