#include "algorithms/scene/HeadDistanceField.h"

#include "algorithms/common/MeshDistance.h"
#include "algorithms/common/StrandGrower.h"
#include "algorithms/scene/DefaultHead.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hairdig {

HeadDistance::HeadDistance(const HeadModel& head)
    : head_(head), mesh_(std::make_shared<const MeshDistance>(head.worldMesh())) {}

float HeadDistance::signedDistance(const Eigen::Vector3f& p, Eigen::Vector3f* outward) const {
  if (mesh_->empty()) {
    if (outward) *outward = Eigen::Vector3f::UnitY();
    return std::numeric_limits<float>::infinity();
  }
  Eigen::Vector3f faceNormal;
  const Eigen::Vector3f q = mesh_->closestPoint(p, &faceNormal);
  const float d = (p - q).norm();
  const bool in = mesh_->inside(p);
  if (outward) *outward = d > 1e-6f ? Eigen::Vector3f((in ? q - p : p - q) / d) : faceNormal;
  return in ? -d : d;
}

ScalarGrid headDistanceGrid(const HeadModel& head, const Eigen::AlignedBox3f& box, float voxelMm,
                            HeadDistanceSource source, Progress& progress) {
  if (source == HeadDistanceSource::Mesh) {
    const MeshDistance mesh(head.worldMesh());
    return signedDistanceGrid(mesh, box, voxelMm, progress);
  }
  if (box.isEmpty() || !(voxelMm > 0.f)) throw std::invalid_argument("headDistanceGrid: empty box or bad voxel");
  const Eigen::Vector3f ext = box.sizes();
  ScalarGrid g(int(std::ceil(ext.x() / voxelMm)) + 1, int(std::ceil(ext.y() / voxelMm)) + 1,
               int(std::ceil(ext.z() / voxelMm)) + 1, box.min(), voxelMm, 0.f);
  const SimilarityTransform& T = head.transform;
  tbb::parallel_for(tbb::blocked_range<int>(0, g.nz()), [&](const tbb::blocked_range<int>& r) {
    for (int z = r.begin(); z < r.end(); ++z)
      for (int y = 0; y < g.ny(); ++y)
        for (int x = 0; x < g.nx(); ++x) g.at(x, y, z) = defaultHeadSdf(T.applyInverse(g.cellCenter(x, y, z))) * T.scale;
  });
  progress.checkCancelled();
  return g;
}

}  // namespace hairdig
