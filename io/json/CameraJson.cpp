#include "io/json/CameraJson.h"

#include "io/json/JsonSchema.h"
#include "model/Error.h"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace hairdig {

namespace {
constexpr const char* kFormat = "hairdig-cameras";
constexpr int kVersion = 1;
constexpr double kRotationTolerance = 1e-4;
constexpr long long kMaxImageSize = 1 << 16;

// Empty when R is a rotation within the tolerance.
std::string rotationProblem(const Eigen::Matrix3d& R) {
  if (!R.allFinite()) return "R has non-finite entries";
  const double orth = (R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > kRotationTolerance)
    return "R is not orthonormal (|R R^T - I| = " + std::to_string(orth) + " > 1e-4)";
  const double det = R.determinant();
  if (std::abs(det - 1.0) > kRotationTolerance) return "R is not a rotation (det R = " + std::to_string(det) + ")";
  return {};
}
}  // namespace

std::string cameraProblem(const Camera& c) {
  if (c.width < 1 || c.width > kMaxImageSize || c.height < 1 || c.height > kMaxImageSize)
    return "image size out of range [1, 65536]";
  if (!std::isfinite(c.fx) || !std::isfinite(c.fy) || !(c.fx > 0) || !(c.fy > 0))
    return "focal lengths must be positive and finite";
  if (!std::isfinite(c.cx) || !std::isfinite(c.cy)) return "principal point must be finite";
  if (!c.t.allFinite()) return "t must be finite";
  return rotationProblem(c.R);
}

nlohmann::ordered_json cameraToJson(const Camera& c) {
  const std::string problem = cameraProblem(c);
  if (!problem.empty()) throw std::invalid_argument("camera: " + problem);
  nlohmann::ordered_json o;
  o["width"] = c.width;
  o["height"] = c.height;
  o["fx"] = c.fx;
  o["fy"] = c.fy;
  o["cx"] = c.cx;
  o["cy"] = c.cy;
  nlohmann::ordered_json R = nlohmann::ordered_json::array(), t = nlohmann::ordered_json::array();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) R.push_back(c.R(r, k));
  for (int k = 0; k < 3; ++k) t.push_back(c.t(k));
  o["R"] = std::move(R);
  o["t"] = std::move(t);
  return o;
}

Camera cameraFromJson(const JsonCursor& o) {
  o.allowOnly({"width", "height", "fx", "fy", "cx", "cy", "R", "t"});
  Camera c;
  c.width = int(o["width"].integer(1, kMaxImageSize));
  c.height = int(o["height"].integer(1, kMaxImageSize));
  c.fx = o["fx"].number();
  c.fy = o["fy"].number();
  if (!(c.fx > 0)) o["fx"].fail("focal length must be > 0");
  if (!(c.fy > 0)) o["fy"].fail("focal length must be > 0");
  c.cx = o["cx"].number();
  c.cy = o["cy"].number();
  const JsonCursor R = o["R"];
  R.requireSize(9);
  for (int i = 0; i < 9; ++i) c.R(i / 3, i % 3) = R[std::size_t(i)].number();
  const std::string problem = rotationProblem(c.R);
  if (!problem.empty()) R.fail(problem);
  const JsonCursor t = o["t"];
  t.requireSize(3);
  for (int i = 0; i < 3; ++i) c.t(i) = t[std::size_t(i)].number();
  return c;
}

std::vector<Camera> readCamerasJson(const std::string& path) {
  const nlohmann::json doc = readJsonFile(path);
  const JsonCursor root(doc, path);
  root.allowOnly({"format", "version", "cameras"});
  root.requireFormat(kFormat, kVersion);
  const JsonCursor list = root["cameras"];
  std::vector<Camera> out;
  for (std::size_t i = 0, n = list.size(); i < n; ++i) out.push_back(cameraFromJson(list[i]));
  return out;
}

Camera readCameraJson(const std::string& path) {
  std::vector<Camera> all = readCamerasJson(path);
  if (all.size() != 1)
    throw InputError(path + ": /cameras: expected exactly one camera, got " + std::to_string(all.size()));
  return all.front();
}

void writeCamerasJson(const std::string& path, const std::vector<Camera>& cameras) {
  nlohmann::ordered_json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  try {
    for (const auto& c : cameras) list.push_back(cameraToJson(c));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  doc["cameras"] = std::move(list);
  writeJsonFile(path, doc);
}

void writeCameraJson(const std::string& path, const Camera& camera) { writeCamerasJson(path, {camera}); }

}  // namespace hairdig
