// End-to-end checks of the `hairdig` executable: the commands a TD or a regression script runs,
// their exit codes, messages and JSON outputs.
#include "algorithms/scene/DefaultHead.h"
#include "io/HeadIO.h"
#include "io/ImageIO.h"
#include "io/MeshIO.h"
#include "io/OrientationMapIO.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/json/CameraJson.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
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

class Cli : public test::CliFixture {
 protected:
  Cli() : CliFixture("hairdig-cli") {}
  // Writes a small ground truth once per test.
  void synthTruth(const std::string& name, const std::string& preset = "wavy", int strands = 400) {
    synthHairstyle(name, preset, strands);
  }
};

double f1At(const nlohmann::json& j, int i) { return j["thresholds"][i]["f1"].get<double>(); }

}  // namespace

TEST_F(Cli, SynthHairstyleGivesRootedStrandsOfHundredSamples) {
  synthTruth("t.hair", "wavy", 500);
  Hairstyle h = loadHairstyle(path("t.hair").string());
  ASSERT_EQ(h.strandCount(), 500u);
  for (std::size_t i = 0; i < h.strandCount(); ++i) ASSERT_EQ(h.strandSize(i), 100u);
  Result r = run("eval --pred t.hair --truth t.hair");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["rooted_fraction"].get<double>(), 1.0);
  EXPECT_LT(j["inside_head_fraction"].get<double>(), 0.001);
  EXPECT_EQ(j["strands"].get<int>(), 500);
  EXPECT_EQ(j["points"].get<int>(), 50000);
}

TEST_F(Cli, EvalOfItselfIsPerfectAndOfAShiftedCopyIsNot) {
  synthTruth("t.hair");
  Hairstyle h = loadHairstyle(path("t.hair").string());
  h.transform(1.f, Vec3f(3.f, 0.f, 0.f));
  saveHairstyle(path("shifted.hair").string(), h);

  Result self = run("eval --pred t.hair --truth t.hair");
  ASSERT_EQ(self.code, 0) << self.err;
  auto js = nlohmann::json::parse(self.out);
  ASSERT_EQ(js["thresholds"].size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(f1At(js, i), 1.0);
  EXPECT_TRUE(js["thresholds"][0]["recall_visible"].is_null());
  EXPECT_EQ(js["thresholds"][0]["distance_mm"].get<double>(), 2.0);
  EXPECT_EQ(js["thresholds"][2]["angle_deg"].get<double>(), 40.0);

  Result sh = run("eval --pred shifted.hair --truth t.hair");
  ASSERT_EQ(sh.code, 0) << sh.err;
  auto jh = nlohmann::json::parse(sh.out);
  EXPECT_LT(f1At(jh, 0), 0.5);
  EXPECT_GT(f1At(jh, 2), 0.9);
}

TEST_F(Cli, DataHairDataRoundTripIsExact) {
  synthTruth("t.hair", "straight-long", 200);
  ASSERT_EQ(run("convert t.hair a.data").code, 0);
  Result r1 = run("convert a.data b.hair");
  ASSERT_EQ(r1.code, 0) << r1.err;
  Result r2 = run("convert b.hair c.data");
  ASSERT_EQ(r2.code, 0) << r2.err;
  const std::string a = test::slurp(path("a.data")), c = test::slurp(path("c.data"));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == c) << "the .data -> .hair -> .data round trip changed bytes";
  // And the metres were read as metres: the hairstyle is head-sized in mm.
  Hairstyle h = loadHairstyle(path("a.data").string());
  Vec3f lo, hi;
  ASSERT_TRUE(h.bounds(lo, hi));
  EXPECT_GT((hi - lo).maxCoeff(), 100.f);
  EXPECT_LT((hi - lo).maxCoeff(), 1000.f);
}

TEST_F(Cli, TruncatedAndGarbageFilesExitTwoNamingTheFile) {
  synthTruth("t.hair");
  const std::string bytes = test::slurp(path("t.hair"));
  {
    std::ofstream(path("cut.hair"), std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 2));
    std::ofstream(path("garbage.data"), std::ios::binary) << "this is not a hairstyle at all, just text\n";
  }
  Result r = run("eval --pred cut.hair --truth t.hair");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cut.hair"), std::string::npos) << r.err;
  Result g = run("convert garbage.data out.hair");
  EXPECT_EQ(g.code, 2);
  EXPECT_NE(g.err.find("garbage.data"), std::string::npos) << g.err;
  EXPECT_FALSE(fs::exists(path("out.hair"))) << "no half-written output";
}

TEST_F(Cli, BadArgumentsAndUnknownCommandsExitTwo) {
  EXPECT_EQ(run("no-such-command").code, 2);
  EXPECT_EQ(run("synth hairstyle --preset no-such-preset --out x.hair").code, 2);
  EXPECT_EQ(run("synth hairstyle --strands -5 --out x.hair").code, 2);
  EXPECT_EQ(run("eval --pred missing.hair --truth missing.hair").code, 2);
  EXPECT_EQ(run("capture").code, 2);
  for (const char* c : {"demo", "synth", "synth hairstyle", "synth scan", "synth photo", "eval", "convert", "run"})
    EXPECT_EQ(run(std::string(c) + " --help").code, 0) << c;
}

TEST_F(Cli, ReportListsStagesWithTimings) {
  Result r = run("--report r.json synth hairstyle --preset curly --strands 100 --out t.hair");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(test::slurp(path("r.json")));
  EXPECT_EQ(j["command"], "synth");
  ASSERT_FALSE(j["stages"].empty());
  EXPECT_EQ(j["stages"][0]["name"], "synthesize hairstyle");
  EXPECT_EQ(j["stages"][0]["strands"], 100);
  EXPECT_GE(j["total_seconds"].get<double>(), j["stages"][0]["seconds"].get<double>());
}

TEST_F(Cli, RunReplaysAPipelineAndStopsAtTheFirstFailure) {
  fs::create_directories(path("job"));
  {
    std::ofstream(path("job/p.json")) << R"({"format": "hairdig-pipeline", "version": 1, "steps": [
      {"command": "synth", "args": ["hairstyle", "--preset", "bob-bangs", "--strands", "150", "--out", "t.hair"]},
      {"command": "convert", "args": ["t.hair", "t.usda"]}]})";
    std::ofstream(path("job/bad.json")) << R"({"format": "hairdig-pipeline", "version": 1, "steps": [
      {"command": "convert", "args": ["nothing.hair", "x.usda"]},
      {"command": "synth", "args": ["hairstyle", "--out", "never.hair"]}]})";
  }
  Result r = run("--report rep.json run job/p.json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("job/t.hair")));
  EXPECT_TRUE(fs::exists(path("job/t.usda")));
  auto j = nlohmann::json::parse(test::slurp(path("rep.json")));
  EXPECT_EQ(j["stages"].size(), 3u);   // synthesize, write, convert
  Result b = run("run job/bad.json");
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("step 1"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(path("job/never.hair")));
}

TEST_F(Cli, SynthScanAndPhotoWriteConsistentCaptures) {
  synthTruth("t.hair", "straight-long", 1500);
  Result s = run("synth scan --hairstyle t.hair --out scan.ply --visible-out vis.ply --cameras-out cams.json "
                 "--outliers 0.2 --seed 5");
  ASSERT_EQ(s.code, 0) << s.err;
  const PointCloud scan = readPointCloudPly(path("scan.ply").string());
  ASSERT_TRUE(scan.hasOrientations());
  ASSERT_TRUE(scan.hasLabels());
  std::size_t outliers = 0, body = 0;
  for (int l : scan.labels) outliers += l == 2, body += l == 1;
  EXPECT_NEAR(double(outliers) / scan.size(), 0.2, 0.02);
  EXPECT_GT(body, 0u);
  EXPECT_GT(readPointCloudPly(path("vis.ply").string()).size(), 1000u);
  EXPECT_EQ(readCamerasJson(path("cams.json").string()).size(), 12u);
  // The visible truth is sampled every 1 mm along the truth strands (whose points are ~4 mm
  // apart), so the truth recalls all of it at 4 mm and nearly all at 2 mm.
  Result e = run("eval --pred t.hair --truth t.hair --visible vis.ply");
  ASSERT_EQ(e.code, 0) << e.err;
  const auto ej = nlohmann::json::parse(e.out);
  EXPECT_GT(ej["thresholds"][0]["recall_visible"].get<double>(), 0.95);
  EXPECT_DOUBLE_EQ(ej["thresholds"][2]["recall_visible"].get<double>(), 1.0);

  Result p = run("synth photo --hairstyle t.hair --size 256 --out p.png --mask-out m.png "
                 "--orientation-out o.png --orientation-preview op.png --camera-out c.json");
  ASSERT_EQ(p.code, 0) << p.err;
  const Photo img = readPhoto(path("p.png").string());
  const Photo mask = readImageAnyChannels(path("m.png").string());
  const OrientationMap orient = readOrientationMap(path("o.png").string());
  EXPECT_EQ(img.width, 256);
  ASSERT_EQ(mask.channels, 1);
  ASSERT_EQ(orient.width, 256);
  std::size_t hair = 0, agree = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      const bool m = mask.row(y)[x] > 127;
      hair += m;
      agree += m == (orient.confidence[orient.index(x, y)] > 0.5f);
    }
  EXPECT_GT(hair, 256u * 256u / 20u);
  EXPECT_EQ(agree, 256u * 256u);
  EXPECT_EQ(readCamerasJson(path("c.json").string()).size(), 1u);
}

TEST_F(Cli, SynthPhotoRandomizeKeepsTheMaskAndReportsTheStyle) {
  synthTruth("t.hair", "bob-bangs", 600);
  ASSERT_EQ(run("synth photo --hairstyle t.hair --size 160 --out p0.png --mask-out m0.png").code, 0);
  Result r = run("synth photo --hairstyle t.hair --size 160 --randomize 5 --out p1.png --mask-out m1.png --report r1.json");
  ASSERT_EQ(r.code, 0) << r.err;
  // (Same seed = same bytes and the draws' ranges: tests/algorithms/synth/PhotoStyleTest.cpp.)
  EXPECT_FALSE(test::slurp(path("p1.png")) == test::slurp(path("p0.png")));
  // Colours, lights, backdrop and degradation change the photo, never the ground-truth mask.
  EXPECT_TRUE(test::slurp(path("m1.png")) == test::slurp(path("m0.png")));
  const auto j = nlohmann::json::parse(test::slurp(path("r1.json")));
  const auto& style = j["stages"][1]["style"];
  ASSERT_TRUE(style.is_object()) << j.dump();
  EXPECT_EQ(style["size"].get<int>(), 160);
  EXPECT_TRUE(style.contains("hair_color") && style.contains("background") && style.contains("jpeg_quality"));
  Result bad = run("synth photo --hairstyle t.hair --size 64 --background wallpaper --out b.png");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--background"), std::string::npos) << bad.err;
}

TEST_F(Cli, AUserHeadWithScalpMaskReplacesTheDefault) {
  // The default head moved 100 mm up and written out as a user's mesh plus scalp vertex list.
  HeadModel head = defaultHead();
  for (auto& v : head.mesh.vertices) v.y() += 100.f;
  head.mesh.normals.clear();
  writeMesh(path("user.obj").string(), head.mesh);
  writeScalpVertexList(path("user_scalp.txt").string(), head);
  Result r = run("synth hairstyle --preset straight-short --strands 300 --head user.obj --scalp user_scalp.txt --out u.hair");
  ASSERT_EQ(r.code, 0) << r.err;
  Hairstyle h = loadHairstyle(path("u.hair").string());
  ASSERT_EQ(h.strandCount(), 300u);
  Vec3f lo, hi;
  ASSERT_TRUE(h.bounds(lo, hi));
  EXPECT_GT(lo.y(), 0.f) << "short hair on the raised head stays above y = 0";
  Result e = run("eval --pred u.hair --truth u.hair --head user.obj --scalp user_scalp.txt");
  ASSERT_EQ(e.code, 0) << e.err;
  const auto j = nlohmann::json::parse(e.out);
  EXPECT_DOUBLE_EQ(j["rooted_fraction"].get<double>(), 1.0);   // against the user head's scalp
  EXPECT_LT(j["inside_head_fraction"].get<double>(), 0.001);
  // Without --scalp a scalp is derived (a hairline from height) and written beside the output.
  Result d = run("synth hairstyle --preset straight-short --strands 300 --head user.obj --out x.hair");
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_NE(d.err.find("x.scalp.txt"), std::string::npos) << d.err;
  EXPECT_GT(readHeadModel(path("user.obj").string(), path("x.scalp.txt").string()).scalpWeight.size(), 0u);
}

TEST_F(Cli, OutputsDoNotDependOnTheThreadCount) {
  for (const char* t : {"1", "2"}) {
    const std::string s(t);
    ASSERT_EQ(run("--threads " + s + " synth hairstyle --preset curly --strands 300 --seed 9 --out h" + s + ".hair").code, 0);
    ASSERT_EQ(run("--threads " + s + " synth scan --hairstyle h" + s + ".hair --out s" + s + ".ply --cameras 4 --seed 9").code, 0);
    ASSERT_EQ(run("--threads " + s + " synth photo --hairstyle h" + s + ".hair --size 128 --out p" + s + ".png").code, 0);
  }
  EXPECT_TRUE(test::slurp(path("h1.hair")) == test::slurp(path("h2.hair")));
  EXPECT_TRUE(test::slurp(path("s1.ply")) == test::slurp(path("s2.ply")));
  EXPECT_TRUE(test::slurp(path("p1.png")) == test::slurp(path("p2.png")));
}

TEST_F(Cli, SimulateDbCachesTheEighteenDatabases) {
  const std::string small = " --phi-samples 4 --length-samples 2 --cache cache";
  Result first = run("simulate-db" + small + " --export exported");
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_NE(first.out.find("18 example databases"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("18 simulated"), std::string::npos) << first.out;
  int files = 0;
  for (const auto& e : fs::directory_iterator(path("exported"))) files += e.path().extension() == ".hair";
  EXPECT_EQ(files, 18);
  Hairstyle db = loadHairstyle(path("exported/examples_c0.03_k1.5.hair").string());
  EXPECT_EQ(db.strandCount(), 8u);   // 4 root directions x 2 lengths

  // Damage one cached file: it is rejected and rebuilt, the other 17 load.
  fs::path victim;
  for (const auto& e : fs::directory_iterator(path("cache"))) victim = e.path();
  ASSERT_FALSE(victim.empty());
  { std::ofstream(victim, std::ios::binary | std::ios::trunc) << "damaged"; }
  Result second = run("simulate-db" + small);
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_NE(second.out.find("17 loaded from the cache, 1 simulated"), std::string::npos) << second.out;
  EXPECT_EQ(run("simulate-db --phi-samples 3 --cache cache").code, 2);
}
