// End-to-end checks of `hairdig database` and `hairdig single-view`: a tiny database built from a
// folder, a synthetic photo with strokes traced from its truth, the outputs the command writes,
// and clear exit-2 messages for bad input (no face, strokes outside the photo, empty mask,
// incompatible database).
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/scene/DefaultHead.h"
#include "io/ImageIO.h"
#include "io/StrandIO.h"
#include "io/json/CameraJson.h"
#include "io/json/StrokesJson.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace hairdig;

namespace {

using Result = test::CliResult;

class SingleViewCli : public ::testing::Test {
 protected:
  static fs::path dir() {
    static const fs::path d = fs::temp_directory_path() / ("hairdig-svcli-" + std::to_string(::getpid()));
    return d;
  }
  static Result run(const std::string& args) { return test::runHairdigIn(dir(), args); }
  // One scene for all tests: two styles in a database folder, a truth, its photo, mask, camera, strokes.
  static void SetUpTestSuite() {
    fs::remove_all(dir());
    fs::create_directories(dir() / "styles");
    ASSERT_EQ(run("synth hairstyle --preset straight-short --strands 300 --samples 32 --seed 5 --out styles/a.hair").code, 0);
    ASSERT_EQ(run("synth hairstyle --preset straight-long --strands 300 --samples 32 --seed 6 --out styles/b.hair").code, 0);
    Result d = run("database --from styles --out db.hdb --regrow 300 --stored 300 --voxel 8");
    ASSERT_EQ(d.code, 0) << d.err;
    ASSERT_EQ(run("synth hairstyle --preset straight-long --strands 600 --samples 48 --seed 9 --out truth.hair").code, 0);
    Result p = run("synth photo --hairstyle truth.hair --size 256 --out photo.png --mask-out mask.png --camera-out cam.json");
    ASSERT_EQ(p.code, 0) << p.err;
    const Hairstyle truth = loadHairstyle((dir() / "truth.hair").string());
    const Camera cam = readCameraJson((dir() / "cam.json").string());
    const auto strokes = traceStrokesFromTruth(truth, cam, 3, 1, &defaultHead(), 20.f);
    ASSERT_EQ(strokes.size(), 3u);
    writeStrokesJson((dir() / "strokes.json").string(), strokes, 256, 256);
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }
};

}  // namespace

TEST_F(SingleViewCli, WritesStrandsRetrievalLabelsAndMaps) {
  Result r = run("single-view --photo photo.png --strokes strokes.json --camera cam.json --mask mask.png --db db.hdb "
                 "--strands 800 --out out --report report.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Hairstyle h = loadHairstyle((dir() / "out/strands.hair").string());
  EXPECT_GT(h.strandCount(), 300u);
  EXPECT_LE(h.strandCount(), 800u);
  EXPECT_TRUE(fs::exists(dir() / "out/combined.hair"));
  const auto ret = nlohmann::json::parse(test::slurp(dir() / "out/retrieved.json"));
  ASSERT_EQ(ret["matches"].size(), 3u);
  for (const auto& m : ret["matches"]) {
    EXPECT_TRUE(fs::exists(dir() / "out" / m["strands_file"].get<std::string>()));
    EXPECT_LT(m["mean_distance_px"].get<double>(), 30.0);
  }
  const auto labels = nlohmann::json::parse(test::slurp(dir() / "out/labels.json"));
  const auto size = labels["size"];
  EXPECT_EQ(labels["labels"].size(), size[0].get<std::size_t>() * size[1].get<std::size_t>() * size[2].get<std::size_t>());
  for (const auto& l : labels["labels"]) ASSERT_TRUE(l.get<int>() >= 0 && l.get<int>() < 3);
  EXPECT_EQ(readPhoto((dir() / "out/orientation_preview.png").string()).width, 256);
  EXPECT_TRUE(fs::exists(dir() / "out/orientation.png"));
  const auto rep = nlohmann::json::parse(test::slurp(dir() / "report.json"));
  bool sawCombination = false, sawDepthFit = false, sawFrontAlignment = false;
  for (const auto& s : rep["stages"]) {
    sawCombination |= s["name"] == "combination";
    if (s["name"] == "front alignment") {
      sawFrontAlignment = true;
      EXPECT_GT(s["aligned"].get<std::size_t>(), 0u);
      EXPECT_LE(s["aligned"].get<std::size_t>(), 800u);
    }
    if (s["name"] == "depth fit") {
      sawDepthFit = true;
      EXPECT_LE(s["covered_px"].get<std::size_t>(), s["uncovered_px"].get<std::size_t>());
    }
  }
  EXPECT_TRUE(sawCombination);
  EXPECT_TRUE(sawDepthFit);
  EXPECT_TRUE(sawFrontAlignment);
}

TEST_F(SingleViewCli, NoDepthFitAndNoFrontAlignSkipTheirStages) {
  Result r = run("single-view --photo photo.png --strokes strokes.json --camera cam.json --mask mask.png --db db.hdb "
                 "--strands 300 --no-depth-fit --no-shapes --no-front-align --out out_nodepth --report report_nodepth.json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rep = nlohmann::json::parse(test::slurp(dir() / "report_nodepth.json"));
  for (const auto& s : rep["stages"]) {
    EXPECT_NE(s["name"], "depth fit");
    EXPECT_NE(s["name"], "final depth fit");
    EXPECT_NE(s["name"], "front alignment");
  }
}

TEST_F(SingleViewCli, TruthScoresTheResultAndTheBaseline) {
  Result r = run("single-view --photo photo.png --strokes strokes.json --camera cam.json --mask mask.png --db db.hdb "
                 "--strands 300 --no-shapes --truth truth.hair --out out_scored");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t at = r.out.find("{\"silhouette_iou\"");
  ASSERT_NE(at, std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(at));
  // A straight-long truth modelled from a database that holds a straight-long style.
  EXPECT_GT(j["silhouette_iou"].get<double>(), 0.6);
  EXPECT_GT(j["f1_4mm_40deg"].get<double>(), 0.3);
  for (const auto* key : {"orientation_error_deg", "orientation_error_filtered_deg"}) {
    EXPECT_GE(j[key].get<double>(), 0.0) << key;
    EXPECT_LT(j[key].get<double>(), 30.0) << key;
    EXPECT_GE(j["baseline"][key].get<double>(), 0.0) << key;
    EXPECT_LE(j["baseline"][key].get<double>(), 90.0) << key;
  }
  // Smoothing both renders at the filter scale removes per-pixel crossings, it does not add error.
  EXPECT_LE(j["orientation_error_filtered_deg"].get<double>(), j["orientation_error_deg"].get<double>() + 1.0);
}

TEST_F(SingleViewCli, BadInputExitsTwoWithAClearMessage) {
  // A photo without a face and automatic alignment.
  {
    Photo blank = Photo::blank(256, 256, 3, 140);
    writePhoto((dir() / "wall.png").string(), blank);
    Result r = run("single-view --photo wall.png --strokes strokes.json --align auto --db db.hdb --out o1");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no frontal face"), std::string::npos) << r.err;
  }
  // Strokes outside the photo.
  {
    Stroke2D s;
    s.points = {{10, 10}, {900, 20}};
    writeStrokesJson((dir() / "far.json").string(), {s});
    Result r = run("single-view --photo photo.png --strokes far.json --camera cam.json --db db.hdb --out o2");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("outside"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("far.json"), std::string::npos) << r.err;
  }
  // A mask of another size than the photo.
  {
    writePhoto((dir() / "small_mask.png").string(), Photo::blank(128, 100, 1, 255));
    Result r = run("single-view --photo photo.png --strokes strokes.json --camera cam.json --mask small_mask.png --db db.hdb --out o6");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("small_mask.png"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("128x100"), std::string::npos) << r.err;
  }
  // An empty mask.
  {
    writePhoto((dir() / "black.png").string(), Photo::blank(256, 256, 1, 0));
    Result r = run("single-view --photo photo.png --strokes strokes.json --camera cam.json --mask black.png --db db.hdb --out o3");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("empty"), std::string::npos) << r.err;
  }
  // Something that is not a database.
  {
    std::ofstream(dir() / "bad.hdb") << "definitely not a database";
    Result r = run("single-view --photo photo.png --strokes strokes.json --camera cam.json --db bad.hdb --out o4");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("not a hairdig hairstyle database"), std::string::npos) << r.err;
  }
  // A camera for another image size.
  {
    Camera c = readCameraJson((dir() / "cam.json").string());
    c.width = 512;
    writeCameraJson((dir() / "cam512.json").string(), c);
    Result r = run("single-view --photo photo.png --strokes strokes.json --camera cam512.json --db db.hdb --out o5");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("512"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("cam512.json"), std::string::npos) << r.err;
  }
  // database without a source.
  EXPECT_EQ(run("database --out x.hdb").code, 2);
}
