// HeadDistanceField: the signed distance to a head (mm, negative inside), sampled on a grid, the
// field the strand growers keep hair off the head with (common/StrandGrower's
// headSignedDistance). Two sources of the same quantity: the analytic defaultHeadSdf of the
// built-in head (evaluated in the head's local frame, scaled by its similarity transform: exact
// for that head and fast), or the exact distance to any mesh (common/MeshDistance: CGAL AABB tree
// + inside test; a closed mesh is assumed). The grid has ceil(extent / voxel) + 1 cell centres per
// axis from the box's minimum. Parallel over slices; the values do not depend on the thread count.
// HeadDistance answers the same field point by point (exact, against the head's world mesh) with
// the outward direction, for pushing points out of the head. The generators' narrow-band
// collision grid of the same quantity is scene/HeadNarrowBandGrid.
#pragma once

#include "model/Grid3.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <Eigen/Geometry>

#include <memory>

namespace hairdig {

enum class HeadDistanceSource {
  DefaultHeadAnalytic,   // defaultHeadSdf; only meaningful when `head` carries the default head's mesh
  Mesh,                  // exact distance to head.worldMesh()
};

// Throws std::invalid_argument on an empty box or a voxel <= 0; CancelledError when cancelled
// (Mesh source).
ScalarGrid headDistanceGrid(const HeadModel& head, const Eigen::AlignedBox3f& box, float voxelMm,
                            HeadDistanceSource source, Progress& progress);

class MeshDistance;

// Exact signed distance to a head's world mesh (closed mesh assumed), point by point.
class HeadDistance {
 public:
  explicit HeadDistance(const HeadModel& head);
  const HeadModel& head() const { return head_; }  // the head it was built from (world placement)
  // mm, negative inside; `outward` (optional) receives the unit direction that moves p away from
  // the surface to the outside (the face normal when p lies on the surface). +inf for an empty mesh.
  float signedDistance(const Eigen::Vector3f& p, Eigen::Vector3f* outward = nullptr) const;

 private:
  HeadModel head_;
  std::shared_ptr<const MeshDistance> mesh_;
};

}  // namespace hairdig
