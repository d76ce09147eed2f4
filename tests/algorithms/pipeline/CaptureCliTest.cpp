// End-to-end checks of `hairdig capture`: bad input exits 2 with a clear message before any
// database work; a sketched-example capture (thesis 3.6, no simulation needed) writes strands,
// the votes file, the inspection folder and the report.
#include "algorithms/scene/CaptureRig.h"
#include "io/AlembicCurves.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/json/CameraJson.h"
#include "io/json/StrokesJson.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace fs = std::filesystem;
using namespace hairdig;

namespace {

class CaptureCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hairdig-capcli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int run(const std::string& args, std::string* err = nullptr) {
    const std::string cmd = "cd '" + dir_.string() + "' && HOME='" + dir_.string() + "' '" + test::hairdigBinary() + "' --quiet " +
                            args + " >out.txt 2>err.txt";
    const int status = std::system(cmd.c_str());
    if (err) *err = test::slurp(dir_ / "err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(CaptureCli, BadCloudsExitTwoWithAReason) {
  PointCloud empty;
  writePointCloudPly((dir_ / "empty.ply").string(), empty);
  std::string err;
  EXPECT_EQ(run("capture --cloud empty.ply --out o.data", &err), 2);
  EXPECT_NE(err.find("empty.ply"), std::string::npos) << err;
  // Metres: a head-sized cloud 1000 x too small.
  PointCloud m;
  for (int i = 0; i < 3000; ++i) {
    const float a = 0.01f * i;
    m.positions.emplace_back(0.1f * std::cos(a), 0.1f * std::sin(0.7f * a), 0.1f * std::sin(a));
    m.orientations.emplace_back(0.f, 1.f, 0.f);
  }
  writePointCloudPly((dir_ / "metres.ply").string(), m);
  EXPECT_EQ(run("capture --cloud metres.ply --out o.data", &err), 2);
  EXPECT_NE(err.find("units"), std::string::npos) << err;
  // A bad --db value (clouds without orientations are captured with estimated ones; all-NaN
  // orientations and clouds without hair are CaptureFrontCliTest's).
  for (auto& p : m.positions) p *= 1000.f;
  writePointCloudPly((dir_ / "mm.ply").string(), m);
  EXPECT_EQ(run("capture --cloud mm.ply --out o.data --no-head-fit --db nonsense", &err), 2);
  EXPECT_NE(err.find("nonsense"), std::string::npos) << err;
  // --tune: a wrong key lists the keys of its section (TuneCliTest has more); a bool is accepted.
  EXPECT_EQ(run("capture --cloud mm.ply --out o.data --no-head-fit --tune synthesis.helical.nonsense=1 --db nonsense", &err), 2);
  EXPECT_NE(err.find("synthesis.helical.minObservedShare"), std::string::npos) << err;
  EXPECT_NE(err.find("synthesis.helical.trimUnobservedTips"), std::string::npos) << err;
  EXPECT_EQ(run("capture --cloud mm.ply --out o.data --no-head-fit --tune synthesis.helical.trimUnobservedTips=0 --db nonsense", &err), 2);
  EXPECT_NE(err.find("nonsense"), std::string::npos) << err;
  EXPECT_EQ(err.find("--tune"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "o.data"));
}

TEST_F(CaptureCli, SketchedExamplesCaptureWritesStrandsVotesAndInspection) {
  ASSERT_EQ(run("synth hairstyle --preset straight-long --strands 1500 --out truth.data"), 0);
  ASSERT_EQ(run("synth scan --hairstyle truth.data --out scan.ply --outliers 0.3"), 0);
  // Strokes: a few truth strands projected into a back camera.
  const Hairstyle truth = loadHairstyle((dir_ / "truth.data").string());
  const Camera cam = Camera::lookAt({0, 0, -700}, {0, -60, 0}, {0, 1, 0}, 45.0, 800, 800);
  writeCamerasJson((dir_ / "cams.json").string(), {cam});
  std::vector<Stroke2D> strokes;
  for (std::size_t s = 0; s < truth.strandCount() && strokes.size() < 12; s += 97) {
    if (truth.root(s).z() > -20.f) continue;  // visible from the back
    Stroke2D st;
    st.kind = StrokeKind::Example;
    for (const auto& p : truth.strand(s)) {
      Eigen::Vector2d px;
      if (cam.project(p.cast<double>(), px)) st.points.push_back(px.cast<float>());
    }
    if (st.points.size() >= 2) strokes.push_back(st);
  }
  ASSERT_GE(strokes.size(), 3u);
  writeStrokesJson((dir_ / "strokes.json").string(), strokes);
  std::string err;
  // Written as an Unreal groom: the strands, then one simulation guide per wisp (groom_guide = 1).
  ASSERT_EQ(run("--report rep.json capture --cloud scan.ply --out out.abc --db sketch:strokes.json --camera cams.json "
                "--votes votes.json --inspect insp --strands 2000",
                &err),
            0)
      << err;
  const AlembicCurvesFile abc = parseAlembicCurves(test::slurp(dir_ / "out.abc"), "out.abc");
  const Hairstyle out = loadHairstyle((dir_ / "insp" / "strands.data").string());
  EXPECT_GT(out.strandCount(), 1000u);
  ASSERT_EQ(abc.groom.guide.size(), abc.strands.hairstyle.strandCount());
  const std::size_t guides = std::size_t(std::count(abc.groom.guide.begin(), abc.groom.guide.end(), 1));
  EXPECT_EQ(abc.strands.hairstyle.strandCount(), out.strandCount() + guides);
  EXPECT_TRUE(std::all_of(abc.groom.guide.begin(), abc.groom.guide.begin() + std::ptrdiff_t(out.strandCount()),
                          [](std::int32_t g) { return g == 0; }));
  EXPECT_EQ(abc.strands.units, LengthUnit::Centimetre);
  const auto votes = nlohmann::json::parse(test::slurp(dir_ / "votes.json"));
  EXPECT_EQ(votes["format"], "hairdig-capture-votes");
  EXPECT_FALSE(votes["examples"].empty());
  const auto index = nlohmann::json::parse(test::slurp(dir_ / "insp" / "index.json"));
  EXPECT_GT(guides, 0u);
  EXPECT_EQ(guides, index["wisps"].size());
  for (const auto& [k, f] : index["files"].items()) EXPECT_TRUE(fs::exists(dir_ / "insp" / f.get<std::string>())) << k;
  const auto rep = nlohmann::json::parse(test::slurp(dir_ / "rep.json"));
  bool voting = false;
  for (const auto& s : rep["stages"]) voting = voting || s["name"] == "voting";
  EXPECT_TRUE(voting);
}
