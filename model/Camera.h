// Pinhole camera: x_image = K (R X + t), with K = [fx 0 cx; 0 fy cy; 0 0 1] in pixels,
// (R, t) world -> camera, camera looking down +z_cam, image y pointing down (OpenCV convention).
// World units are mm; image size in pixels.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hairdig {

struct Camera {
  int width = 1024, height = 1024;
  double fx = 1500, fy = 1500, cx = 512, cy = 512;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  Eigen::Matrix3d K() const;
  Eigen::Vector3d center() const { return -R.transpose() * t; }   // camera centre in world mm
  Eigen::Vector3d toCamera(const Eigen::Vector3d& world) const { return R * world + t; }
  // Projects to pixels; returns false when the point is behind the camera.
  bool project(const Eigen::Vector3d& world, Eigen::Vector2d& pixel, double* depth = nullptr) const;
  // Unit ray direction in world coordinates through a pixel.
  Eigen::Vector3d rayDirection(const Eigen::Vector2d& pixel) const;

  // A camera at `eye` looking at `target` with `up` roughly up in the image; fov is vertical, degrees.
  static Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
                       double fovYDeg, int width, int height);
};

}  // namespace hairdig
