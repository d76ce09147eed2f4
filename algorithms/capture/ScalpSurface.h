// ScalpSurface: the scalp of a (fitted) head as a dense set of surface samples with normals in
// world coordinates (mm), indexed by a KdTree3, for the root constraints of chapter 3.4 (RANSAC
// root candidates within 20 mm of a cover strand) and 3.5 (final strands rooted on the scalp).
// The closest scalp point is the nearest sample: its error is about half the sample spacing
// (sqrt(scalp area / samples) ~ 1.5 mm for the default head and 20 000 samples).
#pragma once

#include "algorithms/common/KdTree.h"
#include "model/HeadModel.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace hairdig {

struct ScalpSurfaceOptions {
  std::size_t samples = 20000;  // stratified area-uniform scalp samples (ScalpSampler)
  std::uint64_t seed = 7;
};

class ScalpSurface {
 public:
  // Throws InputError when the head has no scalp face.
  ScalpSurface(const HeadModel& head, const ScalpSurfaceOptions& options = {});

  std::size_t size() const { return positions_.size(); }
  const std::vector<Eigen::Vector3f>& positions() const { return positions_; }
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }
  const KdTree3& tree() const { return *tree_; }
  // Index of the scalp sample closest to p; *dist in mm.
  int nearest(const Eigen::Vector3f& p, float* dist = nullptr) const { return tree_->nearest(p, dist); }
  // Centre of the scalp samples' bounding sphere centre projected to the head's vertical axis:
  // the world position of the head transform's origin (the pivot of the example rotations).
  const Eigen::Vector3f& headCentre() const { return headCentre_; }
  // Highest scalp point along the head's up axis (world), used to place the canonical examples.
  const Eigen::Vector3f& top() const { return top_; }
  const Eigen::Vector3f& up() const { return up_; }

 private:
  std::vector<Eigen::Vector3f> positions_, normals_;
  std::unique_ptr<KdTree3> tree_;
  Eigen::Vector3f headCentre_, top_, up_;
};

}  // namespace hairdig
