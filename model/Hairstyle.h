// Hairstyle: a set of strands in flat structure-of-arrays storage.
// points: all strand vertices, root -> tip, strand after strand (millimetres, y up).
// offsets: strandCount()+1 indices into points; strand i is points[offsets[i] .. offsets[i+1]).
// Optional per-point attributes (thickness in mm, colour RGB in [0,1]) are either empty or have
// one entry per point. Strands with a single point are kept (the .data format uses them to mean
// "no hair here") and are skipped by algorithms that need segments.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hairdig {

using Vec3f = Eigen::Vector3f;
using Vec2f = Eigen::Vector2f;

class Hairstyle {
 public:
  Hairstyle() : offsets_{0} {}

  std::size_t strandCount() const { return offsets_.size() - 1; }
  std::size_t pointCount() const { return points_.size(); }
  bool empty() const { return strandCount() == 0; }

  std::size_t strandBegin(std::size_t i) const { return offsets_[i]; }
  std::size_t strandEnd(std::size_t i) const { return offsets_[i + 1]; }
  std::size_t strandSize(std::size_t i) const { return offsets_[i + 1] - offsets_[i]; }
  std::span<const Vec3f> strand(std::size_t i) const {
    return {points_.data() + offsets_[i], strandSize(i)};
  }
  std::span<Vec3f> strand(std::size_t i) { return {points_.data() + offsets_[i], strandSize(i)}; }
  const Vec3f& root(std::size_t i) const { return points_[offsets_[i]]; }
  const Vec3f& tip(std::size_t i) const { return points_[offsets_[i + 1] - 1]; }

  // Appends one strand (root first). Attributes, if present on the style, must be given too.
  void addStrand(std::span<const Vec3f> pts, std::span<const float> thickness = {},
                 std::span<const Vec3f> colors = {});
  void reserve(std::size_t strands, std::size_t points);
  void clear();

  const std::vector<Vec3f>& points() const { return points_; }
  std::vector<Vec3f>& points() { return points_; }
  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  // Replaces the whole storage; validates monotone offsets ending at points.size().
  void assign(std::vector<Vec3f> points, std::vector<std::uint32_t> offsets);

  bool hasThickness() const { return !thickness_.empty(); }
  bool hasColors() const { return !colors_.empty(); }
  const std::vector<float>& thickness() const { return thickness_; }
  std::vector<float>& thickness() { return thickness_; }
  const std::vector<Vec3f>& colors() const { return colors_; }
  std::vector<Vec3f>& colors() { return colors_; }

  // Length of strand i in mm (sum of segment lengths).
  float strandLength(std::size_t i) const;
  // Axis-aligned bounds of all points; returns false for an empty style.
  bool bounds(Vec3f& lo, Vec3f& hi) const;
  // Applies p -> s * p + t to every point.
  void transform(float scale, const Vec3f& translation);
  // Resamples every strand with >= 2 points to n points evenly spaced by arc length.
  void resample(std::size_t n);
  // A new style with the strands whose indices are given, in that order.
  Hairstyle subset(std::span<const std::size_t> strandIndices) const;
  // Throws std::logic_error if offsets/attributes are inconsistent.
  void checkInvariants() const;

 private:
  std::vector<Vec3f> points_;
  std::vector<std::uint32_t> offsets_;
  std::vector<float> thickness_;
  std::vector<Vec3f> colors_;
};

// Resamples a polyline to n points evenly spaced by arc length (n >= 2, input >= 2 points).
std::vector<Vec3f> resamplePolyline(std::span<const Vec3f> pts, std::size_t n);

}  // namespace hairdig
