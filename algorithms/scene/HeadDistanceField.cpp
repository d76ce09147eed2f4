#include "algorithms/scene/HeadDistanceField.h"

#include "algorithms/common/MeshDistance.h"
#include "algorithms/common/StrandGrower.h"
#include "algorithms/scene/DefaultHead.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>

namespace hairdig {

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
