// Chapter 5 on the real portraits of tests/data/photos (README.md there: sources, licences, how the
// outlines were drawn), each as a user would run it: hand-drawn guide strokes, no mask, and either
// the automatic alignment (a frontal face: Grace Hopper under her cap) or a camera given by the user
// (the cameraman in profile, `camera_camera.json`). Asserts, against the hand outline of the hair
// (`<photo>_reference.json`, "hair_polygons"): the automatic hair mask's IoU, the rendered result's
// silhouette IoU, and for a photo with a hat ("cap_polygon") that neither the mask nor the result
// covers the cap. Thresholds sit just below what the tiny test database reaches (measured values in
// the comments; docs/experiments.md has the default database's). HAIRDIG_PHOTO_DEBUG_DIR=<dir> writes
// overlays of the mask and the result; HAIRDIG_PHOTO_DEFAULT_DB=<cache dir> measures with the default
// database and 10 000 strands instead (as RealPhotoTest.cpp; the thresholds are the tiny database's,
// docs/experiments.md "real portraits" has both).
#include "TestPaths.h"
#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "io/ImageIO.h"
#include "io/json/CameraJson.h"
#include "io/json/StrokesJson.h"

#include "SingleViewFixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace hairdig;

namespace {

std::string dataPath(const std::string& file) { return std::string(HAIRDIG_TEST_DATA_DIR) + "/photos/" + file; }

using Polygons = std::vector<std::vector<cv::Point>>;

Polygons polygonsOf(const nlohmann::json& list) {
  Polygons out;
  for (const auto& poly : list) {
    out.emplace_back();
    for (const auto& p : poly) out.back().emplace_back(p[0].get<int>(), p[1].get<int>());
  }
  return out;
}

Photo rasterise(const Polygons& polys, int width, int height) {
  cv::Mat mat = cv::Mat::zeros(height, width, CV_8UC1);
  if (!polys.empty()) cv::fillPoly(mat, polys, cv::Scalar(255));
  Photo m = Photo::blank(width, height, 1, 0);
  std::memcpy(m.pixels.data(), mat.data, m.pixels.size());
  return m;
}

// Fraction of the pixels of `region` that `mask` marks as hair.
double coveredFraction(const Photo& mask, const Photo& region) {
  std::size_t in = 0, covered = 0;
  for (std::size_t i = 0; i < region.pixels.size(); ++i)
    if (region.pixels[i]) ++in, covered += mask.pixels[i] != 0;
  return in ? double(covered) / double(in) : 0.0;
}

struct PortraitRun {
  Photo photo, outline, cap;   // cap: empty without "cap_polygon"
  SingleViewResult result;
  Photo silhouette;            // the final strands rendered in the result's camera
  double maskIoU = 0, resultIoU = 0, capMask = 0, capResult = 0, seconds = 0;
};

void writeDebug(const std::string& name, const PortraitRun& r) {
  const char* dir = std::getenv("HAIRDIG_PHOTO_DEBUG_DIR");
  if (!dir) return;
  cv::Mat src(r.photo.height, r.photo.width, r.photo.channels == 1 ? CV_8UC1 : CV_8UC3,
              const_cast<std::uint8_t*>(r.photo.pixels.data()));
  cv::Mat img;
  cv::cvtColor(src, img, r.photo.channels == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_RGB2BGR);
  // Outline green, cap yellow, automatic mask red, result silhouette magenta.
  const std::pair<const Photo*, cv::Scalar> layers[] = {{&r.outline, {0, 255, 0}}, {&r.cap, {0, 255, 255}},
                                                        {&r.result.hairMask, {0, 0, 255}}, {&r.silhouette, {255, 0, 255}}};
  for (const auto& [mask, colour] : layers) {
    if (mask->empty()) continue;
    cv::Mat m(mask->height, mask->width, CV_8UC1, const_cast<std::uint8_t*>(mask->pixels.data()));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(m.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    cv::drawContours(img, contours, -1, colour, 1);
  }
  std::filesystem::create_directories(dir);
  Photo out = Photo::blank(img.cols, img.rows, 3, 0);
  cv::Mat rgb(img.rows, img.cols, CV_8UC3, out.pixels.data());
  cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
  writePhoto((std::filesystem::path(dir) / (name + "_result.png")).string(), out);
}

// Runs single view on tests/data/photos/<name>.jpg with <name>_strokes.json, the camera in
// <name>_camera.json when it exists (else automatic alignment), no mask; scores it against
// <name>_reference.json.
PortraitRun runPortrait(const std::string& name) {
  PortraitRun run;
  run.photo = readPhoto(dataPath(name + ".jpg"));
  run.photo.path = dataPath(name + ".jpg");
  std::ifstream f(dataPath(name + "_reference.json"));
  const nlohmann::json ref = nlohmann::json::parse(f);
  run.outline = rasterise(polygonsOf(ref["hair_polygons"]), run.photo.width, run.photo.height);
  if (ref.contains("cap_polygon"))
    run.cap = rasterise(polygonsOf(nlohmann::json::array({ref["cap_polygon"]})), run.photo.width, run.photo.height);

  SingleViewInputs in;
  in.photo = run.photo;
  in.strokesName = dataPath(name + "_strokes.json");
  in.strokes = readStrokesDocument(in.strokesName).strokes;
  if (std::filesystem::exists(dataPath(name + "_camera.json"))) in.camera = readCameraJson(dataPath(name + "_camera.json"));
  in.database = &test::tinyDatabase();
  SingleViewOptions o;
  o.strands = 3000;
  NullProgress np;
  static HairstyleDatabase defaultDb;
  if (const char* cache = std::getenv("HAIRDIG_PHOTO_DEFAULT_DB")) {
    if (defaultDb.empty()) defaultDb = loadOrBuildDefaultDatabase(cache, np);
    in.database = &defaultDb;
    o.strands = 10000;
  }
  const auto t0 = std::chrono::steady_clock::now();
  run.result = runSingleView(in, o, np);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  PhotoRenderOptions ro;
  ro.camera = run.result.camera;
  ro.supersample = 1;
  run.silhouette = renderPhoto(run.result.strands, defaultHead(), ro, np).hairMask;
  run.maskIoU = maskIoU(run.result.hairMask, run.outline);
  run.resultIoU = maskIoU(run.silhouette, run.outline);
  if (!run.cap.empty()) {
    run.capMask = coveredFraction(run.result.hairMask, run.cap);
    run.capResult = coveredFraction(run.silhouette, run.cap);
  }
  std::printf("%s: %.1f s, %zu strands; automatic mask IoU %.3f, result silhouette IoU %.3f (pipeline's own mask IoU %.3f)",
              name.c_str(), run.seconds, run.result.strands.strandCount(), run.maskIoU, run.resultIoU, run.result.maskIoU);
  if (!run.cap.empty()) std::printf("; cap covered by the mask %.3f, by the result %.3f", run.capMask, run.capResult);
  std::printf("\n");
  if (std::getenv("HAIRDIG_PHOTO_DEBUG_DIR"))
    for (const auto& [stage, hair] : {std::pair{"combined", &run.result.combined}, std::pair{"fitted", &run.result.fitted},
                                      std::pair{"cut", &run.result.cut}, std::pair{"deformed", &run.result.deformed}}) {
      const Photo sil = renderPhoto(*hair, defaultHead(), ro, np).hairMask;
      std::printf("  %s: silhouette IoU %.3f, covering %.3f of the outline\n", stage, maskIoU(sil, run.outline),
                  coveredFraction(sil, run.outline));
    }
  writeDebug(name, run);
  return run;
}

}  // namespace

TEST(RealPortrait, GraceHopperUnderHerCap) {
  const PortraitRun r = runPortrait("grace_hopper");
  ASSERT_TRUE(r.result.alignment.has_value());
  ASSERT_FALSE(r.result.strands.empty());
  // Measured (tiny database, 3000 strands): mask IoU 0.578, result IoU 0.355; the mask covers 0.001
  // of the cap, the result 0.002. Without the stroke colours (mask.strokeColourBinSize=0) the cap
  // was taken for hair, as the standard head's scalp lies under it: mask IoU 0.090, result 0.092,
  // cap covered 0.789 by the mask, 0.442 by the result.
  EXPECT_GT(r.maskIoU, 0.56);
  EXPECT_GT(r.resultIoU, 0.34);
  EXPECT_LT(r.capMask, 0.02);
  EXPECT_LT(r.capResult, 0.02);
}

TEST(RealPortrait, CameramanWithAGivenCamera) {
  const PortraitRun r = runPortrait("camera");
  ASSERT_FALSE(r.result.alignment.has_value());
  ASSERT_FALSE(r.result.strands.empty());
  // Measured (tiny database, 3000 strands): mask IoU 0.790 (it runs on into his black coat collar
  // behind the neck), result IoU 0.529.
  EXPECT_GT(r.maskIoU, 0.77);
  EXPECT_GT(r.resultIoU, 0.51);
}
