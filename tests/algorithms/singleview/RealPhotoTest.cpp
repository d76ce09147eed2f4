// Chapter 5 on real photographs (tests/data/photos/README.md: sources and licences): the NASA
// portrait of Eileen Collins (frontal, short swept hair) with six hand-drawn guide strokes and a
// hand-annotated reference (eye centres, hair/face extents, hair outline polygon), a cat (no human
// face) and the greyscale "cameraman" (a three-quarter profile). Asserts: automatic alignment puts
// the standard head's eyes and outline where hers are; the automatic hair mask (no --mask)
// matches the reference outline and keeps off her face, and a rough ellipse around her head is
// refined with the head and the strokes far better than alone; strands are rooted on the scalp; the
// rendered result covers her hair and follows the photo's orientation map; no face = a clear
// message naming the file. HAIRDIG_PHOTO_DEBUG_DIR=<dir> writes overlays (alignment, masks,
// orientation map, result) to look at.
#include "TestPaths.h"
#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/HeadAlignment.h"
#include "algorithms/common/OrientationMap2D.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "io/ImageIO.h"
#include "io/json/StrokesJson.h"
#include "model/Error.h"

#include "SingleViewFixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace hairdig;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string dataPath(const std::string& file) { return std::string(HAIRDIG_TEST_DATA_DIR) + "/photos/" + file; }

struct Reference {
  Eigen::Vector2d leftEye, rightEye;
  double hairTop = 0, hairLeft = 0, hairRight = 0, faceLeft = 0, faceRight = 0, chin = 0, fringe = 0;
  std::vector<cv::Point> polygon;
};

const Reference& reference() {
  static const Reference r = [] {
    std::ifstream f(dataPath("astronaut_reference.json"));
    const nlohmann::json j = nlohmann::json::parse(f);
    Reference r;
    r.leftEye = {j["left_eye"][0].get<double>(), j["left_eye"][1].get<double>()};
    r.rightEye = {j["right_eye"][0].get<double>(), j["right_eye"][1].get<double>()};
    r.hairTop = j["hair_top_y"];
    r.hairLeft = j["hair_left_x"];
    r.hairRight = j["hair_right_x"];
    r.faceLeft = j["face_left_x"];
    r.faceRight = j["face_right_x"];
    r.chin = j["chin_y"];
    r.fringe = j["fringe_bottom_y"];
    for (const auto& p : j["hair_polygon"]) r.polygon.emplace_back(p[0].get<int>(), p[1].get<int>());
    return r;
  }();
  return r;
}

const Photo& astronaut() {
  static const Photo p = [] {
    Photo p = readPhoto(dataPath("astronaut.jpg"));
    p.path = dataPath("astronaut.jpg");
    return p;
  }();
  return p;
}

const std::vector<Stroke2D>& strokes() {
  static const std::vector<Stroke2D> s = readStrokesDocument(dataPath("astronaut_strokes.json")).strokes;
  return s;
}

const Photo& referenceMask() {
  static const Photo m = [] {
    cv::Mat mat = cv::Mat::zeros(512, 512, CV_8UC1);
    cv::fillPoly(mat, std::vector<std::vector<cv::Point>>{reference().polygon}, cv::Scalar(255));
    Photo m = Photo::blank(512, 512, 1, 0);
    std::memcpy(m.pixels.data(), mat.data, m.pixels.size());
    return m;
  }();
  return m;
}

cv::Mat toBgr(const Photo& p) {
  cv::Mat m(p.height, p.width, p.channels == 1 ? CV_8UC1 : CV_8UC3, const_cast<std::uint8_t*>(p.pixels.data()));
  cv::Mat out;
  cv::cvtColor(m, out, p.channels == 1 ? cv::COLOR_GRAY2BGR : cv::COLOR_RGB2BGR);
  return out;
}

void writeDebug(const std::string& name, const cv::Mat& bgr) {
  const char* dir = std::getenv("HAIRDIG_PHOTO_DEBUG_DIR");
  if (!dir) return;
  std::filesystem::create_directories(dir);
  Photo p = Photo::blank(bgr.cols, bgr.rows, 3, 0);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, p.pixels.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  writePhoto((std::filesystem::path(dir) / name).string(), p);
}

// Image extents of the standard head placed by `camera`: the crown's top, the cranium's sides
// (head-local y in [-10, 60] mm, behind the face: the silhouette the hair sits on), the face's
// sides at the cheeks (y in [-60, -30], z > 40) and the chin (lowest point with z > 50, y > -140).
struct HeadExtents {
  double top = 1e9, left = 1e9, right = -1e9, faceLeft = 1e9, faceRight = -1e9, chin = -1e9;
};

HeadExtents headExtents(const Camera& cam) {
  HeadExtents e;
  for (const auto& v : defaultHead().mesh.vertices) {
    Eigen::Vector2d px;
    if (!cam.project(v.cast<double>(), px)) continue;
    if (v.y() > -100) e.top = std::min(e.top, px.y());
    if (v.y() > -10 && v.y() < 60) e.left = std::min(e.left, px.x()), e.right = std::max(e.right, px.x());
    if (v.y() > -60 && v.y() < -30 && v.z() > 40)
      e.faceLeft = std::min(e.faceLeft, px.x()), e.faceRight = std::max(e.faceRight, px.x());
    if (v.z() > 50 && v.y() > -140) e.chin = std::max(e.chin, px.y());
  }
  return e;
}

// One run of the whole pipeline on the astronaut (tiny database, 3000 strands).
struct PipelineRun {
  SingleViewResult result;
  double seconds = 0;
  RenderedPhoto render;   // the final strands rendered in the aligned camera
};

const PipelineRun& pipelineRun() {
  static const PipelineRun run = [] {
    SingleViewInputs in;
    in.photo = astronaut();
    in.strokes = strokes();
    in.strokesName = dataPath("astronaut_strokes.json");
    in.database = &test::tinyDatabase();
    SingleViewOptions o;
    o.strands = 3000;
    NullProgress np;
    // HAIRDIG_PHOTO_DEFAULT_DB=<cache dir>: measure with the default database and 10 000 strands instead.
    static HairstyleDatabase defaultDb;
    if (const char* cache = std::getenv("HAIRDIG_PHOTO_DEFAULT_DB")) {
      defaultDb = loadOrBuildDefaultDatabase(cache, np);
      in.database = &defaultDb;
      o.strands = 10000;
    }
    PipelineRun run;
    const auto t0 = std::chrono::steady_clock::now();
    run.result = runSingleView(in, o, np);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    PhotoRenderOptions ro;
    ro.camera = run.result.camera;
    ro.supersample = 1;
    run.render = renderPhoto(run.result.strands, defaultHead(), ro, np);
    return run;
  }();
  return run;
}

// Confidence-weighted mean angle (degrees) between the photo's orientation map and the rendered
// 2-D orientation of `hair`, over the pixels that both the automatic mask and the render call hair.
double orientationError(const Hairstyle& hair, const SingleViewResult& r, Photo* silhouette = nullptr) {
  PhotoRenderOptions ro;
  ro.camera = r.camera;
  ro.supersample = 1;
  NullProgress np;
  const RenderedPhoto rp = renderPhoto(hair, defaultHead(), ro, np);
  double e = 0, w = 0;
  for (std::size_t i = 0; i < rp.orientation.angle.size(); ++i)
    if (r.hairMask.pixels[i] && rp.hairMask.pixels[i]) {
      e += r.orientation.confidence[i] * orientationAngleDifference(rp.orientation.angle[i], r.orientation.angle[i]);
      w += r.orientation.confidence[i];
    }
  if (silhouette) *silhouette = rp.hairMask;
  return w > 0 ? e / w * 180 / kPi : 90.0;
}

cv::Mat maskOverlay(const Photo& photo, const Photo& mask, const cv::Scalar& colour) {
  cv::Mat img = toBgr(photo);
  cv::Mat m(mask.height, mask.width, CV_8UC1, const_cast<std::uint8_t*>(mask.pixels.data()));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(m.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  cv::drawContours(img, contours, -1, colour, 1);
  cv::polylines(img, std::vector<std::vector<cv::Point>>{reference().polygon}, true, cv::Scalar(0, 255, 0), 1);
  return img;
}

}  // namespace

TEST(RealPhoto, AutomaticAlignmentFindsHerEyesAndHead) {
  const HeadAlignment a = alignHeadAutomatic(astronaut(), HeadAlignmentOptions{});
  const Reference& ref = reference();
  ASSERT_TRUE(a.eyesDetected);
  const double el = (a.leftEye - ref.leftEye).norm(), er = (a.rightEye - ref.rightEye).norm();
  const HeadExtents e = headExtents(a.camera);
  std::printf("eyes (%.1f, %.1f) (%.1f, %.1f): errors %.1f / %.1f px; roll %.1f deg, depth %.0f mm; face box %d %d %d %d\n",
              a.leftEye.x(), a.leftEye.y(), a.rightEye.x(), a.rightEye.y(), el, er, a.rollDeg, a.depthMm, a.face[0],
              a.face[1], a.face[2], a.face[3]);
  std::printf("head: top %.0f (hair top %.0f, fringe %.0f), cranium %.0f..%.0f (hair %.0f..%.0f), face %.0f..%.0f "
              "(%.0f..%.0f), chin %.0f (%.0f)\n",
              e.top, ref.hairTop, ref.fringe, e.left, e.right, ref.hairLeft, ref.hairRight, e.faceLeft, e.faceRight,
              ref.faceLeft, ref.faceRight, e.chin, ref.chin);
  {
    // The standard head's silhouette (cyan), its hairline (scalp boundary, yellow), the eyes used
    // (red) and the hand-measured ones (green), the detected face box (red).
    cv::Mat img = toBgr(astronaut());
    const HeadDepthMap depth = renderHeadDepth(defaultHead(), a.camera);
    cv::Mat sil(512, 512, CV_8UC1, cv::Scalar(0)), scalp(512, 512, CV_8UC1, cv::Scalar(0));
    for (int y = 0; y < 512; ++y)
      for (int x = 0; x < 512; ++x) sil.at<std::uint8_t>(y, x) = std::isfinite(depth.at(x, y)) ? 255 : 0;
    const TriangleMesh& mesh = defaultHead().mesh;
    for (const auto& f : mesh.faces) {
      if (!defaultHead().isScalpFace(int(&f - mesh.faces.data()))) continue;
      std::vector<cv::Point> tri;
      bool visible = true;
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector2d px;
        visible = visible && a.camera.project(mesh.vertices[f[k]].cast<double>(), px) &&
                  !depth.occluded(a.camera, mesh.vertices[f[k]], 2.f);
        tri.emplace_back(int(std::lround(px.x())), int(std::lround(px.y())));
      }
      if (visible) cv::fillConvexPoly(scalp, tri, cv::Scalar(255));
    }
    for (const auto& [m, colour] : {std::pair{sil, cv::Scalar(255, 255, 0)}, std::pair{scalp, cv::Scalar(0, 255, 255)}}) {
      std::vector<std::vector<cv::Point>> contours;
      cv::findContours(m.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
      cv::drawContours(img, contours, -1, colour, 1, cv::LINE_AA);
    }
    for (const auto& eye : {a.leftEye, a.rightEye}) cv::circle(img, cv::Point2d(eye.x(), eye.y()), 3, cv::Scalar(0, 0, 255), -1);
    for (const auto& eye : {ref.leftEye, ref.rightEye}) cv::circle(img, cv::Point2d(eye.x(), eye.y()), 2, cv::Scalar(0, 255, 0), -1);
    cv::rectangle(img, cv::Rect(a.face[0], a.face[1], a.face[2], a.face[3]), cv::Scalar(0, 0, 255), 1);
    writeDebug("alignment.png", img);
  }
  // Measured: errors 1.1 / 1.4 px (the eye distance is 43 px).
  EXPECT_LT(el, 4.0);
  EXPECT_LT(er, 4.0);
  EXPECT_LT(std::abs(a.rollDeg - std::atan2(ref.rightEye.y() - ref.leftEye.y(), ref.rightEye.x() - ref.leftEye.x()) * 180 / kPi), 4.0);
  // The standard head's outline where hers is: the crown under her hair (between the top of her
  // hair and the fringe), the cranium inside her hair's sides, the face at her cheeks, the chin at hers.
  EXPECT_GT(e.top, ref.hairTop);
  EXPECT_LT(e.top, ref.fringe);
  EXPECT_GT(e.left, ref.hairLeft);
  EXPECT_LT(e.right, ref.hairRight);
  EXPECT_LT(std::abs(e.faceLeft - ref.faceLeft), 12.0);
  EXPECT_LT(std::abs(e.faceRight - ref.faceRight), 12.0);
  EXPECT_LT(std::abs(e.chin - ref.chin), 12.0);
}

TEST(RealPhoto, PhotoWithoutAFaceNamesTheFile) {
  Photo cat = readPhoto(dataPath("chelsea.jpg"));
  cat.path = dataPath("chelsea.jpg");
  try {
    alignHeadAutomatic(cat, HeadAlignmentOptions{});
    FAIL() << "a face was found in the cat";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("chelsea.jpg"), std::string::npos) << what;
    EXPECT_NE(what.find("no frontal face found"), std::string::npos) << what;
    EXPECT_NE(what.find("--camera"), std::string::npos) << what;
  }
  // The same through the pipeline, before any long stage.
  SingleViewInputs in;
  in.photo = cat;
  Stroke2D s;
  s.points = {{200, 60}, {210, 120}};
  in.strokes = {s};
  in.database = &test::tinyDatabase();
  NullProgress np;
  EXPECT_THROW(runSingleView(in, {}, np), InputError);
}

TEST(RealPhoto, GreyscalePhotoAlignsOrSaysWhyNot) {
  Photo grey = readImageAnyChannels(dataPath("camera.jpg"));
  grey.path = dataPath("camera.jpg");
  ASSERT_EQ(grey.channels, 1);
  // A three-quarter profile: the frontal detector must either align or say it found no face; a
  // grey photo must not crash any stage that takes it.
  try {
    const HeadAlignment a = alignHeadAutomatic(grey, HeadAlignmentOptions{});
    EXPECT_TRUE(std::isfinite(a.depthMm));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera.jpg"), std::string::npos) << e.what();
  }
  NullProgress np;
  const OrientationMap m = computeOrientationMap(grey, nullptr, OrientationMap2DOptions{}, np);
  EXPECT_EQ(m.width, grey.width);
  Photo rough = Photo::blank(grey.width, grey.height, 1, 0);
  for (int y = 60; y < 140; ++y)
    for (int x = 160; x < 270; ++x) rough.row(y)[x] = 255;
  const Photo mask = refineHairMask(grey, rough, HairMaskOptions{});
  EXPECT_GT(maskCoverage(mask), 0.0);
}

TEST(RealPhoto, OrientationConfidenceIsHighOnHairLowOnSkinAndBackdrop) {
  NullProgress np;
  const auto t0 = std::chrono::steady_clock::now();
  const OrientationMap m = computeOrientationMap(astronaut(), nullptr, OrientationMap2DOptions{}, np);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Reference& rf = reference();
  const Photo& ref = referenceMask();
  // Median confidence over: her hair (reference polygon), her face (between the eyes' columns, from
  // the eyes down to above the chin) and the backdrop above and beside her head.
  auto median = [](std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  std::vector<float> hair, skin, backdrop;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const float c = m.confidence[m.index(x, y)];
      if (ref.row(y)[x]) hair.push_back(c);
      if (y > rf.leftEye.y() + 8 && y < rf.chin - 10 && x > rf.leftEye.x() && x < rf.rightEye.x()) skin.push_back(c);
      if (y < 60 && (x < rf.hairLeft - 30 || x > rf.hairRight + 30) && x > 100 && x < 360) backdrop.push_back(c);
    }
  const float ch = median(hair), cs = median(skin), cb = median(backdrop);
  std::printf("orientation map 512 px without mask: %.2f s; median confidence hair %.4f, skin %.4f, backdrop %.4f\n",
              seconds, ch, cs, cb);
  // Measured: hair 0.279, skin 0.130 (eye, nose and mouth edges and skin texture also respond),
  // backdrop 0.009. Inside the pipeline the automatic mask zeroes the skin's confidence.
  EXPECT_GT(ch, 1.6f * cs);
  EXPECT_GT(ch, 10.f * cb);
  // With the mask the pipeline uses (the reference here): zero outside it.
  const OrientationMap masked = computeOrientationMap(astronaut(), &ref, OrientationMap2DOptions{}, np);
  for (std::size_t i = 0; i < masked.confidence.size(); ++i)
    if (!ref.pixels[i]) {
      ASSERT_EQ(masked.confidence[i], 0.f);
    }
}

TEST(RealPhoto, RoughMaskIsRefinedWithTheHeadAndTheStrokes) {
  // A quick rough mask a user might paint: an ellipse around her whole head, face included.
  cv::Mat roughMat = cv::Mat::zeros(512, 512, CV_8UC1);
  cv::ellipse(roughMat, cv::Point(228, 78), cv::Size(88, 72), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  Photo rough = Photo::blank(512, 512, 1, 0);
  std::memcpy(rough.pixels.data(), roughMat.data, rough.pixels.size());
  rough.path = "rough.png";
  const HeadAlignment a = alignHeadAutomatic(astronaut(), HeadAlignmentOptions{});
  const Photo before = refineHairMask(astronaut(), rough, HairMaskOptions{});
  HairMaskPriors priors;
  priors.camera = &a.camera;
  priors.head = &defaultHead();
  priors.roughMask = &rough;
  priors.strokes = strokes();
  priors.eyes = {a.leftEye, a.rightEye};
  priors.faceBox = a.face;
  Photo trimap;
  const Photo after = automaticHairMask(astronaut(), priors, HairMaskOptions{}, &trimap);
  const double iouBefore = maskIoU(before, referenceMask()), iouAfter = maskIoU(after, referenceMask());
  std::printf("rough ellipse: GrabCut of the rough mask alone IoU %.3f, with head and strokes %.3f\n", iouBefore, iouAfter);
  if (std::getenv("HAIRDIG_PHOTO_DEBUG_DIR")) {
    writeDebug("rough_before.png", maskOverlay(astronaut(), before, cv::Scalar(0, 0, 255)));
    writeDebug("rough_after.png", maskOverlay(astronaut(), after, cv::Scalar(0, 0, 255)));
  }
  // Every trimap label is a GrabCut label; strokes are definite hair, the eyes definite background.
  for (std::uint8_t v : trimap.pixels) ASSERT_LE(v, 3);
  for (const Stroke2D& st : strokes())
    for (const auto& p : st.points)
      EXPECT_EQ(trimap.row(int(std::lround(p.y())))[int(std::lround(p.x()))], std::uint8_t(TrimapLabel::Hair));
  EXPECT_EQ(trimap.row(int(a.leftEye.y()))[int(a.leftEye.x())], std::uint8_t(TrimapLabel::Background));
  EXPECT_GT(iouAfter, iouBefore + 0.1);
  EXPECT_GT(iouAfter, 0.8);
}

TEST(RealPhoto, WholePipelineOnTheAstronaut) {
  const PipelineRun& run = pipelineRun();
  const SingleViewResult& r = run.result;
  const Photo& ref = referenceMask();
  ASSERT_TRUE(r.alignment.has_value());
  ASSERT_FALSE(r.strands.empty());

  // The automatic mask against the hand-drawn outline, and against the old default (GrabCut of
  // H_c's whole projection alone).
  const double maskIoU_ = maskIoU(r.hairMask, ref);
  const Photo oldMask = refineHairMask(astronaut(), projectedHairMask(r.combined, r.camera, 6), HairMaskOptions{});
  const double oldIoU = maskIoU(oldMask, ref);
  // Face core (below the eyes, between them and the chin) must not be hair.
  const Reference& rf = reference();
  std::size_t faceHair = 0, facePixels = 0;
  for (int y = int(rf.leftEye.y()); y < int(rf.chin) - 10; ++y)
    for (int x = int(rf.leftEye.x()); x <= int(rf.rightEye.x()); ++x, ++facePixels) faceHair += r.hairMask.row(y)[x] != 0;

  // Strands rooted on the scalp.
  const auto sdf = headSignedDistance(defaultHead());
  std::size_t rooted = 0;
  for (std::size_t s = 0; s < r.strands.strandCount(); ++s)
    rooted += std::abs(sdf->sample(r.strands.root(s))) < 5.f && defaultHeadScalpWeight(r.strands.root(s)) > 0.3f;
  const double rootedFraction = double(rooted) / double(r.strands.strandCount());

  // The rendered result's silhouette and orientation against the photo.
  const double resultIoU = maskIoU(run.render.hairMask, ref);
  std::size_t rendered = 0, renderedInside = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      if (run.render.hairMask.row(y)[x]) ++rendered, renderedInside += ref.row(y)[x] != 0;
  const double resultPrecision = rendered ? double(renderedInside) / double(rendered) : 0.0;
  double agree = 0, weight = 0, agreeUnweighted = 0;
  std::size_t n = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const std::size_t i = r.orientation.index(x, y);
      if (!r.hairMask.row(y)[x] || !run.render.hairMask.row(y)[x]) continue;
      const double d = orientationAngleDifference(run.render.orientation.angle[i], r.orientation.angle[i]) * 180 / kPi;
      agree += r.orientation.confidence[i] * d;
      weight += r.orientation.confidence[i];
      agreeUnweighted += d;
      ++n;
    }
  const double orientationErr = weight > 0 ? agree / weight : 90, orientationErrU = n ? agreeUnweighted / double(n) : 90;
  const double combinedErr = orientationError(r.combined, r), cutErr = orientationError(r.cut, r);
  std::printf("pipeline %.1f s; mask IoU %.3f (old default %.3f), face pixels marked hair %.3f; rooted %.3f; "
              "result IoU %.3f, inside the reference %.3f; orientation error %.1f deg (confidence-weighted; H_c %.1f, cut %.1f), %.1f deg (plain) over %zu px\n",
              run.seconds, maskIoU_, oldIoU, double(faceHair) / double(facePixels), rootedFraction, resultIoU, resultPrecision,
              orientationErr, combinedErr, cutErr, orientationErrU, n);
  for (const auto& st : r.stages) std::printf("  %s %.2f s\n", st.name.c_str(), st.seconds);

  if (std::getenv("HAIRDIG_PHOTO_DEBUG_DIR")) {
    // Silhouette and orientation of each stage's strands.
    for (const auto& [name, hair] : {std::pair{"combined", &r.combined}, std::pair{"fitted", &r.fitted}, std::pair{"cut", &r.cut},
                                     std::pair{"deformed", &r.deformed}, std::pair{"final", &r.strands}}) {
      Photo sil;
      const double e = orientationError(*hair, r, &sil);
      std::printf("  %s: silhouette IoU %.3f, orientation error %.1f deg\n", name, maskIoU(sil, ref), e);
    }
    writeDebug("mask.png", maskOverlay(astronaut(), r.hairMask, cv::Scalar(0, 0, 255)));
    writeDebug("mask_old.png", maskOverlay(astronaut(), oldMask, cv::Scalar(0, 0, 255)));
    writeDebug("result_silhouette.png", maskOverlay(astronaut(), run.render.hairMask, cv::Scalar(255, 0, 255)));
    writeDebug("result_render.png", toBgr(run.render.image));
    cv::Mat tri(512, 512, CV_8UC1, const_cast<std::uint8_t*>(r.maskTrimap.pixels.data()));
    cv::Mat triView;
    tri.convertTo(triView, CV_8UC1, 80);
    cv::cvtColor(triView, triView, cv::COLOR_GRAY2BGR);
    writeDebug("trimap.png", triView);
    cv::Mat img = toBgr(astronaut()) * 0.5;
    for (int y = 4; y < 512; y += 6)
      for (int x = 4; x < 512; x += 6) {
        const std::size_t i = r.orientation.index(x, y);
        if (r.orientation.confidence[i] <= 0) continue;
        const float a = r.orientation.angle[i], c = std::min(1.f, r.orientation.confidence[i] / 0.05f);
        const cv::Point2f d(3.f * std::cos(a), 3.f * std::sin(a));
        cv::line(img, cv::Point2f(float(x), float(y)) - d, cv::Point2f(float(x), float(y)) + d,
                 cv::Scalar(0, 255 * c, 255 * (1 - c)), 1, cv::LINE_AA);
      }
    writeDebug("orientation.png", img);
    // Photo map (green) and the rendered result's orientation (magenta) where both are hair.
    img = toBgr(astronaut()) * 0.5;
    for (int y = 4; y < 512; y += 6)
      for (int x = 4; x < 512; x += 6) {
        const std::size_t i = r.orientation.index(x, y);
        if (!r.hairMask.row(y)[x] || !run.render.hairMask.row(y)[x]) continue;
        for (const auto& [a, colour] : {std::pair{r.orientation.angle[i], cv::Scalar(0, 255, 0)},
                                        std::pair{run.render.orientation.angle[i], cv::Scalar(255, 0, 255)}}) {
          const cv::Point2f d(2.5f * std::cos(a), 2.5f * std::sin(a));
          cv::line(img, cv::Point2f(float(x), float(y)) - d, cv::Point2f(float(x), float(y)) + d, colour, 1, cv::LINE_AA);
        }
      }
    writeDebug("orientation_result.png", img);
  }

  // Measured (tiny database, 3000 strands): mask IoU 0.874 against 0.505 for the old default (which
  // covered her face and neck); no face pixel marked hair; every root on the scalp.
  EXPECT_GT(maskIoU_, 0.8);
  EXPECT_GT(maskIoU_, oldIoU + 0.25);
  EXPECT_LT(double(faceHair) / double(facePixels), 0.02);
  EXPECT_GT(rootedFraction, 0.95);
  // The result stays inside her hair. Without the volume fit (SilhouetteVolumeFit, --no-volume-fit)
  // it covered only part of it: IoU 0.33 (0.42 with the default database and 10 000 strands), 0.977
  // inside, as no database style has her volume (her hair stands ~30 mm off the standard scalp).
  // Moving H_c outward to the mask's silhouette before the cut: IoU 0.579 (0.606 with the default
  // database), 0.988 inside (0.975). What is left is mostly the fringe over her forehead (inside the
  // outline, which moving outward cannot reach), so IoU >= 0.75 is still out of reach here.
  EXPECT_GT(resultPrecision, 0.93);
  EXPECT_GT(resultIoU, 0.52);
  // Orientation: 33.9 deg confidence-weighted error against the photo's map (36.6 for the fitted
  // and cut H_c before the deformation of Eq. 5.6, 38.1 for H_c itself; a random field scores 45). The deformation must move toward the photo.
  EXPECT_LT(orientationErr, 38.5);
  EXPECT_LT(orientationErr, cutErr - 1.0);
}
