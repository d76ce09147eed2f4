// PointCloud: positions (mm) with optional per-point attributes, each either empty or of size().
// normals: unit surface normals; orientations: sign-ambiguous unit hair directions;
// colors: RGB in [0,1]; confidence: >= 0 (orientation confidence); labels: integer class per point.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace hairdig {

class PointCloud {
 public:
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector3f> orientations;
  std::vector<Eigen::Vector3f> colors;
  std::vector<float> confidence;
  std::vector<std::int32_t> labels;

  std::size_t size() const { return positions.size(); }
  bool empty() const { return positions.empty(); }
  bool hasNormals() const { return !normals.empty(); }
  bool hasOrientations() const { return !orientations.empty(); }
  bool hasColors() const { return !colors.empty(); }
  bool hasConfidence() const { return !confidence.empty(); }
  bool hasLabels() const { return !labels.empty(); }

  // Throws std::logic_error when an attribute is neither empty nor of size().
  void checkInvariants() const;
  // Keeps the points whose indices are given (attributes follow).
  PointCloud subset(const std::vector<std::size_t>& indices) const;
  // Appends another cloud; attributes missing on one side are filled with zeros.
  void append(const PointCloud& other);
  void transform(float scale, const Eigen::Vector3f& translation);
};

}  // namespace hairdig
