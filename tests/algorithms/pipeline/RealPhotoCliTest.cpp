// End-to-end `hairdig single-view --align auto` on real photos (tests/data/photos/README.md): the
// NASA astronaut portrait with hand-drawn strokes and no mask runs through and writes a hair mask
// that matches the hand-drawn outline of her hair; a cat photo exits 2 at once, naming the file
// and pointing to --camera (the alignment runs before the database is loaded or built).
#include "TestPaths.h"
#include "algorithms/singleview/HairMask.h"
#include "io/ImageIO.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstring>
#include <fstream>
#include <string>

using namespace hairdig;

namespace {

std::string photoData(const std::string& file) { return std::string(HAIRDIG_TEST_DATA_DIR) + "/photos/" + file; }

class RealPhotoCli : public test::CliFixture {
 protected:
  RealPhotoCli() : CliFixture("hairdig-realphoto") {}
};

}  // namespace

TEST_F(RealPhotoCli, CatPhotoExitsTwoNamingTheFile) {
  const auto t0 = std::chrono::steady_clock::now();
  std::ofstream(path("s.json")) << R"({"format":"hairdig-strokes","version":1,"strokes":[{"kind":"guide","points":[[200,60],[210,120]]}]})";
  const test::CliResult r = run("single-view --photo '" + photoData("chelsea.jpg") +
                                "' --align auto --strokes s.json --cache cache --out o");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("chelsea.jpg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no frontal face found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--camera"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("cache"))) << "the database must not be built for a photo without a face";
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
}

TEST_F(RealPhotoCli, AstronautWithStrokesAndNoMask) {
  ASSERT_EQ(run("synth hairstyle --preset straight-short --strands 300 --samples 32 --seed 5 --out a.hair").code, 0);
  std::filesystem::create_directories(path("styles"));
  std::filesystem::rename(path("a.hair"), path("styles/a.hair"));
  const test::CliResult d = run("database --from styles --out db.hdb --regrow 300 --stored 300 --voxel 8");
  ASSERT_EQ(d.code, 0) << d.err;
  const test::CliResult r = run("single-view --photo '" + photoData("astronaut.jpg") + "' --align auto --strokes '" +
                                photoData("astronaut_strokes.json") +
                                "' --db db.hdb --strands 2000 --no-shapes --out o --report report.json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"strands.hair", "mask.png", "mask_trimap.png", "camera.json", "orientation_preview.png"})
    EXPECT_TRUE(std::filesystem::exists(path("o") / f)) << f;
  const nlohmann::json report = nlohmann::json::parse(test::slurp(path("report.json")));
  bool aligned = false;
  for (const auto& s : report["stages"])
    if (s["name"] == "alignment") aligned = s["eyes_detected"].get<bool>();
  EXPECT_TRUE(aligned);
  // The mask against the hand-drawn outline of her hair.
  std::ifstream f(photoData("astronaut_reference.json"));
  const nlohmann::json ref = nlohmann::json::parse(f);
  std::vector<cv::Point> poly;
  for (const auto& p : ref["hair_polygon"]) poly.emplace_back(p[0].get<int>(), p[1].get<int>());
  cv::Mat m = cv::Mat::zeros(512, 512, CV_8UC1);
  cv::fillPoly(m, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  Photo refMask = Photo::blank(512, 512, 1, 0);
  std::memcpy(refMask.pixels.data(), m.data, refMask.pixels.size());
  const Photo mask = readImageAnyChannels((path("o") / "mask.png").string());
  EXPECT_GT(maskIoU(mask, refMask), 0.8);
}
