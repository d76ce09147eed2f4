#include "io/json/CameraJson.h"
#include "io/json/JsonSchema.h"
#include "io/json/PipelineJson.h"
#include "model/Error.h"

#include "IoTestUtil.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace hairdig;
using hairdig::test::tempDir;
using hairdig::test::writeBytes;
using hairdig::test::RemoveAll;
using hairdig::test::inputErrorOf;

namespace {

Camera oddCamera() {
  Camera c = Camera::lookAt(Eigen::Vector3d(123.456, 78.9, 612.3), Eigen::Vector3d(0.1, 20, -3),
                            Eigen::Vector3d(0, 1, 0), 31.7, 1280, 960);
  c.cx = 641.123456789;
  c.fy = c.fx * 1.0000001;
  return c;
}

std::string cameraDoc(const std::string& R, const std::string& extra = "") {
  return R"({"format": "hairdig-cameras", "version": 1, "cameras": [{"width": 100, "height": 80,
    "fx": 90, "fy": 90, "cx": 50, "cy": 40, "R": )" + R + R"(, "t": [0, 0, 500])" + extra + "}]}";
}

}  // namespace

TEST(JsonCamera, RoundTripIsBitExact) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string p = (dir / "cams.json").string();
  const Camera a = oddCamera();
  Camera b;
  b.R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  b.t = Eigen::Vector3d(1e-9, -3.3, 1e4);
  writeCamerasJson(p, {a, b});
  const auto back = readCamerasJson(p);
  ASSERT_EQ(back.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const Camera& x = i == 0 ? a : b;
    const Camera& y = back[i];
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.height, y.height);
    EXPECT_EQ(x.fx, y.fx);
    EXPECT_EQ(x.fy, y.fy);
    EXPECT_EQ(x.cx, y.cx);
    EXPECT_EQ(x.cy, y.cy);
    EXPECT_EQ(x.R, y.R);
    EXPECT_EQ(x.t, y.t);
  }
  EXPECT_EQ(inputErrorOf([&] { readCameraJson(p); }), p + ": /cameras: expected exactly one camera, got 2");
  writeCameraJson(p, a);
  EXPECT_EQ(readCameraJson(p).R, a.R);
  // Row-major R in the file.
  const nlohmann::json j = readJsonFile(p);
  EXPECT_EQ(j["cameras"][0]["R"][1].get<double>(), a.R(0, 1));
  EXPECT_EQ(j["cameras"][0]["R"][3].get<double>(), a.R(1, 0));
}

TEST(JsonCamera, RejectsNonRotationsAndBadIntrinsics) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string p = (dir / "cams.json").string();
  auto err = [&](const std::string& text) {
    writeBytes(p, text);
    return inputErrorOf([&] { readCamerasJson(p); });
  };
  EXPECT_EQ(err(cameraDoc("[1, 0, 0, 0, 1, 0, 0, 0, 1]")), "<no error>");
  // Within 1e-4 is accepted, beyond it is not.
  EXPECT_EQ(err(cameraDoc("[1.00004, 0, 0, 0, 1, 0, 0, 0, 1]")), "<no error>");
  EXPECT_NE(err(cameraDoc("[1.001, 0, 0, 0, 1, 0, 0, 0, 1]")).find(p + ": /cameras/0/R: R is not orthonormal"),
            std::string::npos);
  EXPECT_NE(err(cameraDoc("[2, 0, 0, 0, 2, 0, 0, 0, 2]")).find("/cameras/0/R: R is not orthonormal"), std::string::npos);
  EXPECT_NE(err(cameraDoc("[-1, 0, 0, 0, 1, 0, 0, 0, 1]")).find("/cameras/0/R: R is not a rotation (det R = -1"),
            std::string::npos);
  EXPECT_EQ(err(cameraDoc("[1, 0, 0, 0, 1, 0, 0, 0]")), p + ": /cameras/0/R: expected an array of 9 elements, got 8");
  EXPECT_EQ(err(cameraDoc("[1, 0, 0, 0, 1, 0, 0, 0, 1]", R"(, "k1": 0.1)")), p + ": unknown key /cameras/0/k1");
  std::string noFx = cameraDoc("[1, 0, 0, 0, 1, 0, 0, 0, 1]");
  noFx.replace(noFx.find("\"fx\": 90"), 8, "\"fx\": -9");
  EXPECT_EQ(err(noFx), p + ": /cameras/0/fx: focal length must be > 0");
  std::string badW = cameraDoc("[1, 0, 0, 0, 1, 0, 0, 0, 1]");
  badW.replace(badW.find("\"width\": 100"), 12, "\"width\": 0");
  EXPECT_EQ(err(badW), p + ": /cameras/0/width: value 0 out of range [1, 65536]");
  EXPECT_EQ(err(R"({"format": "hairdig-cameras", "version": 1, "cameras": [{"width": 100}]})"),
            p + ": missing key /cameras/0/height");
  // The writer refuses a camera it could not read back.
  Camera c;
  c.R(0, 0) = 2;
  EXPECT_THROW(writeCameraJson((dir / "w.json").string(), c), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "w.json"));
  EXPECT_TRUE(cameraProblem(Camera{}).empty());
}

TEST(JsonPipeline, RoundTripAndValidation) {
  const auto dir = tempDir();
  const RemoveAll cleanup{dir};
  const std::string p = (dir / "pipeline.json").string();
  const std::vector<PipelineStep> steps = {
      {"synth", {"hairstyle", "--preset", "wavy", "--out", "a b.hair"}},
      {"capture", {"--cloud", "scan.ply", "--seed", "7", "--label", "\"quoted\" \\ \xc3\xa9"}},
      {"eval", {}}};
  writePipelineJson(p, steps);
  const auto back = readPipelineJson(p);
  ASSERT_EQ(back.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(back[i].command, steps[i].command);
    EXPECT_EQ(back[i].args, steps[i].args);
  }
  const nlohmann::json j = readJsonFile(p);
  EXPECT_EQ(j["format"], "hairdig-pipeline");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["steps"][0]["args"][0], "hairstyle");

  auto err = [&](const std::string& text) {
    writeBytes(p, text);
    return inputErrorOf([&] { readPipelineJson(p); });
  };
  EXPECT_EQ(err(R"({"format": "hairdig-pipeline", "version": 1, "steps": [{"command": "synth", "args": ["a", 3]}]})"),
            p + ": /steps/0/args/1: expected a string, got number");
  EXPECT_EQ(err(R"({"format": "hairdig-pipeline", "version": 1, "steps": [{"command": "", "args": []}]})"),
            p + ": /steps/0/command: the command must not be empty");
  EXPECT_EQ(err(R"({"format": "hairdig-pipeline", "version": 1, "steps": [{"command": "x", "args": [], "cwd": "/"}]})"),
            p + ": unknown key /steps/0/cwd");
  EXPECT_EQ(err(R"({"format": "hairdig-pipeline", "version": 1, "steps": [{"args": []}]})"),
            p + ": missing key /steps/0/command");
  EXPECT_THROW(writePipelineJson(p, {{"", {}}}), std::invalid_argument);
}
