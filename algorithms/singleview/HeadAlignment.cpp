#include "algorithms/singleview/HeadAlignment.h"

#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace hairdig {

namespace {

constexpr double kPi = 3.14159265358979323846;

cv::CascadeClassifier loadCascade(const std::string& dir, const std::string& file) {
  const std::string path = (std::filesystem::path(dir) / file).string();
  cv::CascadeClassifier c;
  if (!std::filesystem::exists(path) || !c.load(path))
    throw InputError(path + ": cannot load the OpenCV face detector (install opencv-data, or give --camera)");
  return c;
}

}  // namespace

Camera cameraFromEyes(const Eigen::Vector2d& leftEye, const Eigen::Vector2d& rightEye, int width, int height,
                      const HeadAlignmentOptions& o) {
  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.fy = cam.fx = 0.5 * height / std::tan(0.5 * o.fovYDeg * kPi / 180.0);
  cam.cx = 0.5 * (width - 1);
  cam.cy = 0.5 * (height - 1);
  // Viewed from +z: image x = world x of the head's left side ... image left eye is the person's right.
  const Eigen::Vector2d d = rightEye - leftEye;
  const double roll = std::atan2(d.y(), d.x());
  const Eigen::Matrix3d R0 = Eigen::Vector3d(1, -1, -1).asDiagonal();
  Eigen::Matrix3d Rz;
  Rz << std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll), 0, 0, 0, 1;
  cam.R = Rz * R0;
  const double dist = std::max(d.norm(), 1.0);
  const double depth = cam.fx * o.eyeDistanceMm / dist;
  const Eigen::Vector2d mid = 0.5 * (leftEye + rightEye);
  const Eigen::Vector3d xc(depth * (mid.x() - cam.cx) / cam.fx, depth * (mid.y() - cam.cy) / cam.fy, depth);
  cam.t = xc - cam.R * o.eyeMidpointMm;
  return cam;
}

HeadAlignment alignHeadAutomatic(const Photo& photo, const HeadAlignmentOptions& o) {
  const std::string name = photo.path.empty() ? std::string("photo") : photo.path;
  if (photo.empty()) throwInputError(name, "the photo is empty");
  cv::CascadeClassifier faceDet = loadCascade(o.cascadeDir, "haarcascade_frontalface_default.xml");
  cv::CascadeClassifier faceDet2 = loadCascade(o.cascadeDir, "haarcascade_frontalface_alt2.xml");
  cv::CascadeClassifier eyeDet = loadCascade(o.cascadeDir, "haarcascade_eye.xml");
  const int type = photo.channels == 1 ? CV_8UC1 : (photo.channels == 3 ? CV_8UC3 : CV_8UC4);
  cv::Mat img(photo.height, photo.width, type, const_cast<std::uint8_t*>(photo.pixels.data()));
  cv::Mat grey;
  if (photo.channels == 1) grey = img.clone();
  else cv::cvtColor(img, grey, photo.channels == 3 ? cv::COLOR_RGB2GRAY : cv::COLOR_RGBA2GRAY);
  cv::equalizeHist(grey, grey);
  const int minSide = std::max(24, int(o.minFaceFraction * photo.height));
  std::vector<cv::Rect> faces;
  faceDet.detectMultiScale(grey, faces, 1.1, 4, 0, cv::Size(minSide, minSide));
  if (faces.empty()) faceDet2.detectMultiScale(grey, faces, 1.1, 3, 0, cv::Size(minSide, minSide));
  if (faces.empty())
    throwInputError(name, "no frontal face found; automatic head alignment works on frontal faces only, "
                          "give the camera with --camera cam.json for profiles and backs");
  const cv::Rect face = *std::max_element(faces.begin(), faces.end(),
                                          [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
  HeadAlignment a;
  a.face = Eigen::Vector4i(face.x, face.y, face.width, face.height);
  const cv::Rect upper(face.x, face.y, face.width, face.height * 6 / 10);
  std::vector<cv::Rect> eyes;
  eyeDet.detectMultiScale(grey(upper), eyes, 1.1, 3, 0, cv::Size(face.width / 10, face.width / 10),
                          cv::Size(face.width / 2, face.width / 2));
  // The two largest eyes on opposite halves of the face.
  std::vector<cv::Rect> left, right;
  for (const auto& e : eyes) (e.x + e.width / 2 < face.width / 2 ? left : right).push_back(e);
  auto largest = [](const std::vector<cv::Rect>& v) {
    return *std::max_element(v.begin(), v.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
  };
  if (!left.empty() && !right.empty()) {
    const cv::Rect l = largest(left), r = largest(right);
    a.leftEye = Eigen::Vector2d(upper.x + l.x + 0.5 * l.width, upper.y + l.y + 0.5 * l.height);
    a.rightEye = Eigen::Vector2d(upper.x + r.x + 0.5 * r.width, upper.y + r.y + 0.5 * r.height);
    a.eyesDetected = true;
  } else {
    a.leftEye = Eigen::Vector2d(face.x + 0.3 * face.width, face.y + 0.38 * face.height);
    a.rightEye = Eigen::Vector2d(face.x + 0.7 * face.width, face.y + 0.38 * face.height);
  }
  a.camera = cameraFromEyes(a.leftEye, a.rightEye, photo.width, photo.height, o);
  const Eigen::Vector2d d = a.rightEye - a.leftEye;
  a.rollDeg = std::atan2(d.y(), d.x()) * 180.0 / kPi;
  a.depthMm = (a.camera.R * o.eyeMidpointMm + a.camera.t).z();
  return a;
}

}  // namespace hairdig
