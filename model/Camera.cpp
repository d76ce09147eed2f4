#include "model/Camera.h"

#include <cmath>

namespace hairdig {

Eigen::Matrix3d Camera::K() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

bool Camera::project(const Eigen::Vector3d& world, Eigen::Vector2d& pixel, double* depth) const {
  const Eigen::Vector3d c = toCamera(world);
  if (depth) *depth = c.z();
  if (c.z() <= 1e-9) return false;
  pixel = Eigen::Vector2d(fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy);
  return true;
}

Eigen::Vector3d Camera::rayDirection(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d d((pixel.x() - cx) / fx, (pixel.y() - cy) / fy, 1.0);
  return (R.transpose() * d).normalized();
}

Camera Camera::lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
                      double fovYDeg, int width, int height) {
  Camera cam;
  cam.width = width;
  cam.height = height;
  const double f = 0.5 * height / std::tan(0.5 * fovYDeg * M_PI / 180.0);
  cam.fx = cam.fy = f;
  cam.cx = 0.5 * width;
  cam.cy = 0.5 * height;
  // Rows of R are the camera axes in world coordinates: x right, y down (image convention),
  // z forward. y = z cross x keeps the frame right-handed; x is chosen so that y opposes `up`.
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d xr = up.cross(z);
  if (xr.norm() < 1e-9) xr = Eigen::Vector3d::UnitX().cross(z);
  xr.normalize();
  Eigen::Vector3d yr = z.cross(xr).normalized();
  if (yr.dot(up) > 0) {
    xr = -xr;
    yr = z.cross(xr).normalized();
  }
  cam.R.row(0) = xr.transpose();
  cam.R.row(1) = yr.transpose();
  cam.R.row(2) = z.transpose();
  cam.t = -cam.R * eye;
  return cam;
}

}  // namespace hairdig
