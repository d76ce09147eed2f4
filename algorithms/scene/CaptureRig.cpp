#include "algorithms/scene/CaptureRig.h"

#include "model/Error.h"

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::vector<Camera> captureRing(int count, double radiusMm, double heightMm, const Eigen::Vector3d& target,
                                int width, int height, double fovDeg) {
  if (count < 1) throwInputError("capture rig", "camera count must be at least 1");
  if (!(radiusMm > 0) || !std::isfinite(radiusMm)) throwInputError("capture rig", "camera radius must be > 0 mm");
  if (!std::isfinite(heightMm)) throwInputError("capture rig", "camera height must be finite");
  if (width < 1 || height < 1) throwInputError("capture rig", "image size must be at least 1x1 pixel");
  if (!(fovDeg > 0 && fovDeg < 180)) throwInputError("capture rig", "field of view must be in (0, 180) degrees");

  const int rings = count <= 6 ? 1 : (count <= 16 ? 2 : 3);
  const double baseElevation = std::atan2(heightMm - target.y(), radiusMm);
  const double extra[3] = {0.0, 40.0 * kPi / 180.0, 70.0 * kPi / 180.0};
  std::vector<double> elevation(rings), weight(rings);
  double weightSum = 0;
  for (int r = 0; r < rings; ++r) {
    elevation[r] = std::min(baseElevation + extra[r], 85.0 * kPi / 180.0);
    weight[r] = std::cos(elevation[r]);
    weightSum += weight[r];
  }
  // Largest-remainder share of the cameras among the rings, every ring getting at least one.
  std::vector<int> perRing(rings, 1);
  int left = count - rings;
  std::vector<double> remainder(rings);
  int assigned = 0;
  for (int r = 0; r < rings; ++r) {
    const double exact = left * weight[r] / weightSum;
    const int whole = static_cast<int>(std::floor(exact));
    perRing[r] += whole;
    assigned += whole;
    remainder[r] = exact - whole;
  }
  for (int k = 0; k < left - assigned; ++k) {
    const int best = static_cast<int>(std::max_element(remainder.begin(), remainder.end()) - remainder.begin());
    ++perRing[best];
    remainder[best] = -1;
  }

  std::vector<Camera> cams;
  cams.reserve(count);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  for (int r = 0; r < rings; ++r) {
    const int n = perRing[r];
    const double stagger = r % 2 == 1 ? 0.5 : (r == 2 ? 0.25 : 0.0);
    for (int i = 0; i < n; ++i) {
      const double az = 2 * kPi * (i + stagger) / n;
      Eigen::Vector3d eye;
      if (r == 0) {
        eye = Eigen::Vector3d(target.x() + radiusMm * std::sin(az), heightMm, target.z() + radiusMm * std::cos(az));
      } else {
        const double h = radiusMm * std::cos(elevation[r]);
        eye = target + Eigen::Vector3d(h * std::sin(az), radiusMm * std::sin(elevation[r]), h * std::cos(az));
      }
      cams.push_back(Camera::lookAt(eye, target, up, fovDeg, width, height));
    }
  }
  return cams;
}

const std::vector<std::string>& viewCameraNames() {
  static const std::vector<std::string> names{"front", "side", "back", "left", "right", "three-quarter"};
  return names;
}

Camera viewCamera(const std::string& view, int width, int height) {
  if (width < 1 || height < 1) throwInputError("view " + view, "image size must be at least 1x1 pixel");
  double az;  // azimuth of the eye around the y axis, 0 = +z (front), 90 deg = +x (person's left)
  if (view == "front") az = 0;
  else if (view == "back") az = 180;
  else if (view == "left") az = 90;
  else if (view == "right" || view == "side") az = -90;
  else if (view == "three-quarter") az = -45;
  else
    throwInputError("view " + view, "unknown view (expected front, side, back, left, right or three-quarter)");
  const double a = az * kPi / 180.0;
  const double distance = 800.0;
  const Eigen::Vector3d target(0, -45, 0);
  const Eigen::Vector3d eye = target + distance * Eigen::Vector3d(std::sin(a), 0, std::cos(a));
  return Camera::lookAt(eye, target, Eigen::Vector3d::UnitY(), 32.0, width, height);
}

}  // namespace hairdig
