// End-to-end checks of `hairdig volume`, `hairdig regrow`, `hairdig polystrips` and
// `hairdig interpolate`: exit codes, messages, outputs that other tools read back.
#include "algorithms/volume/VolumeVdb.h"
#include "io/StrandIO.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;
using namespace hairdig;

namespace {

using Result = test::CliResult;

class VolumeCli : public test::CliFixture {
 protected:
  VolumeCli() : CliFixture("hairdig-volcli") {}
};

}  // namespace

TEST_F(VolumeCli, VolumeRegrowEvalRoundTrip) {
  synthHairstyle("truth.data", "wavy", 1200);
  Result r = run("volume --in truth.data --out hair.vdb --report vol.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const HairVolume v = readHairVolumeVdb(path("hair.vdb").string());
  EXPECT_EQ(v.occupancy.nx(), 128);
  EXPECT_EQ(v.occupancy.ny(), 192);
  EXPECT_EQ(v.occupancy.nz(), 128);
  const auto rep = nlohmann::json::parse(test::slurp(path("vol.json")));
  EXPECT_EQ(rep["command"], "volume");
  r = run("regrow --in hair.vdb --strands 1200 --out grown.hair");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("eval --pred grown.hair --truth truth.data");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j["thresholds"][2]["f1"].get<double>(), 0.8);
  EXPECT_GE(j["strands"].get<int>(), 1100);
}

TEST_F(VolumeCli, ResolutionOptionAndBadInput) {
  synthHairstyle("truth.data", "straight-short", 300);
  Result r = run("volume --in truth.data --out small.vdb --res 32,48,32");
  ASSERT_EQ(r.code, 0) << r.err;
  const HairVolume v = readHairVolumeVdb(path("small.vdb").string());
  EXPECT_EQ(v.occupancy.nx(), 32);
  EXPECT_EQ(v.occupancy.ny(), 48);
  EXPECT_EQ(v.occupancy.nz(), 32);
  r = run("volume --in truth.data --out x.vdb --res 32,48");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--res"), std::string::npos) << r.err;
  { std::ofstream(path("junk.vdb")) << "not a volume at all"; }
  r = run("regrow --in junk.vdb --strands 10 --out g.hair");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("junk.vdb"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not an OpenVDB file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("g.hair")));
}

TEST_F(VolumeCli, PolystripsWriteObjAndAtlas) {
  synthHairstyle("truth.data", "straight-short", 500);
  Result r = run("polystrips --in truth.data --out strips.obj --views 8 --image-size 96 --report ps.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto atlas = nlohmann::json::parse(test::slurp(path("strips.json")));
  const std::string obj = test::slurp(path("strips.obj"));
  std::size_t faces = 0, pos = 0;
  while ((pos = obj.find("\nf ", pos)) != std::string::npos) ++faces, ++pos;
  EXPECT_EQ(atlas["triangles"].get<std::size_t>(), faces);
  EXPECT_GE(atlas["scalp_coverage"]["after"].get<double>(), atlas["scalp_coverage"]["before"].get<double>());
  EXPECT_GE(atlas["scalp_coverage"]["after"].get<double>(), 0.95);
  for (const auto& s : atlas["strips"]) {
    EXPECT_GE(s["width_category"].get<int>(), 0);
    EXPECT_LE(s["width_category"].get<int>(), 2);
  }
  r = run("polystrips --in truth.data --out strips.ply");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(".obj"), std::string::npos) << r.err;
}

TEST_F(VolumeCli, InterpolateThroughSavedSpaceAndDirect) {
  synthHairstyle("A.data", "straight-long", 400, 2);
  synthHairstyle("B.data", "bob-bangs", 400, 2);
  Result r = run("interpolate A.data B.data --t 0.5 --out C.data --synthetic-seeds 0 --save-space space.bin --report ip.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GE(loadHairstyle(path("C.data").string()).strandCount(), 300u);
  // t = 0 through the saved space regrows A.
  r = run("interpolate A.data B.data --t 0 --out C0.hair --space space.bin");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("eval --pred C0.hair --truth A.data");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GE(nlohmann::json::parse(r.out)["thresholds"][2]["f1"].get<double>(), 0.7);
  // The direct strand baseline at t = 0 is A itself.
  r = run("interpolate A.data B.data --t 0 --method strands --out D0.data");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(loadHairstyle(path("D0.data").string()).points(), loadHairstyle(path("A.data").string()).points());
  { std::ofstream(path("bad.bin")) << "definitely not a space"; }
  r = run("interpolate A.data B.data --out E.data --space bad.bin");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.bin"), std::string::npos) << r.err;
}
