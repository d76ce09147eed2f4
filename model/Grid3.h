// Grid3<T>: a dense 3-D grid of values with a world transform (axis-aligned: origin of cell
// (0,0,0)'s centre in mm and a uniform voxel size in mm). Index order x fastest, then y, then z.
// ScalarGrid (occupancy, distance), VectorGrid (orientation/flow field), LabelGrid (MRF labels).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace hairdig {

template <typename T>
class Grid3 {
 public:
  Grid3() = default;
  // The zero of T: 0 for numbers, T::Zero() for Eigen vectors (whose T{} is uninitialised).
  static T zero() {
    if constexpr (std::is_arithmetic_v<T>)
      return T(0);
    else
      return T::Zero();
  }

  Grid3(int nx, int ny, int nz, Eigen::Vector3f origin, float voxelSize, T fill = zero())
      : nx_(nx), ny_(ny), nz_(nz), origin_(origin), voxel_(voxelSize) {
    if (nx < 0 || ny < 0 || nz < 0 || !(voxelSize > 0)) throw std::invalid_argument("Grid3: bad dimensions");
    data_.assign(static_cast<std::size_t>(nx) * ny * nz, fill);
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  std::size_t size() const { return data_.size(); }
  const Eigen::Vector3f& origin() const { return origin_; }
  float voxelSize() const { return voxel_; }

  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * ny_ + y) * nx_ + x;
  }
  bool inside(int x, int y, int z) const { return x >= 0 && y >= 0 && z >= 0 && x < nx_ && y < ny_ && z < nz_; }
  T& at(int x, int y, int z) { return data_[index(x, y, z)]; }
  const T& at(int x, int y, int z) const { return data_[index(x, y, z)]; }
  std::vector<T>& data() { return data_; }
  const std::vector<T>& data() const { return data_; }

  // World position (mm) of a cell centre, and the continuous cell coordinate of a world point.
  Eigen::Vector3f cellCenter(int x, int y, int z) const {
    return origin_ + voxel_ * Eigen::Vector3f(float(x), float(y), float(z));
  }
  Eigen::Vector3f toGrid(const Eigen::Vector3f& world) const { return (world - origin_) / voxel_; }
  // Nearest cell of a world point; false when outside.
  bool cellOf(const Eigen::Vector3f& world, int& x, int& y, int& z) const {
    Eigen::Vector3f g = toGrid(world);
    x = int(std::lround(g.x()));
    y = int(std::lround(g.y()));
    z = int(std::lround(g.z()));
    return inside(x, y, z);
  }
  // Trilinear interpolation at a world point (clamped to the grid); T must support T*float and +.
  T sample(const Eigen::Vector3f& world) const {
    Eigen::Vector3f g = toGrid(world);
    g = g.cwiseMax(Eigen::Vector3f::Zero()).cwiseMin(Eigen::Vector3f(float(nx_ - 1), float(ny_ - 1), float(nz_ - 1)));
    const int x0 = std::min(int(g.x()), std::max(nx_ - 2, 0)), y0 = std::min(int(g.y()), std::max(ny_ - 2, 0)),
              z0 = std::min(int(g.z()), std::max(nz_ - 2, 0));
    const int x1 = std::min(x0 + 1, nx_ - 1), y1 = std::min(y0 + 1, ny_ - 1), z1 = std::min(z0 + 1, nz_ - 1);
    const float fx = g.x() - x0, fy = g.y() - y0, fz = g.z() - z0;
    auto lerp = [](const T& a, const T& b, float t) -> T { return a * (1 - t) + b * t; };
    T c00 = lerp(at(x0, y0, z0), at(x1, y0, z0), fx), c10 = lerp(at(x0, y1, z0), at(x1, y1, z0), fx);
    T c01 = lerp(at(x0, y0, z1), at(x1, y0, z1), fx), c11 = lerp(at(x0, y1, z1), at(x1, y1, z1), fx);
    return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
  }

 private:
  int nx_ = 0, ny_ = 0, nz_ = 0;
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  float voxel_ = 1.f;
  std::vector<T> data_;
};

using ScalarGrid = Grid3<float>;
using VectorGrid = Grid3<Eigen::Vector3f>;
using LabelGrid = Grid3<std::int32_t>;

}  // namespace hairdig
