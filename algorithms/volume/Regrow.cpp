#include "algorithms/volume/Regrow.h"

#include "algorithms/common/MeshDistance.h"
#include "algorithms/common/OrientationField.h"
#include "algorithms/common/ScalpSampler.h"
#include "model/Error.h"

#include <tbb/parallel_for.h>

#include <cmath>

namespace hairdig {

namespace {

// The head's signed distance on a grid over the volume's box (plus the clearance margin).
ScalarGrid headDistanceGrid(const HairVolume& volume, const HeadModel& head, const RegrowOptions& o,
                            Progress& progress) {
  const ScalarGrid& occ = volume.occupancy;
  const float voxel = std::max(o.headVoxelMm, occ.voxelSize());
  const Vec3f lo = occ.origin() - Vec3f::Constant(occ.voxelSize());
  const Vec3f hi = occ.cellCenter(occ.nx() - 1, occ.ny() - 1, occ.nz() - 1) + Vec3f::Constant(occ.voxelSize());
  if (!o.headSdf) {
    const MeshDistance mesh(head.worldMesh());
    return signedDistanceGrid(mesh, Eigen::AlignedBox3f(lo, hi), voxel, progress);
  }
  const Eigen::Vector3i n = ((hi - lo) / voxel).array().ceil().cast<int>() + 1;
  ScalarGrid g(n.x(), n.y(), n.z(), lo, voxel, 0.f);
  tbb::parallel_for(tbb::blocked_range<int>(0, n.z()), [&](const tbb::blocked_range<int>& r) {
    for (int z = r.begin(); z != r.end(); ++z)
      for (int y = 0; y < n.y(); ++y)
        for (int x = 0; x < n.x(); ++x) g.at(x, y, z) = o.headSdf(g.cellCenter(x, y, z));
  });
  return g;
}

}  // namespace

Hairstyle regrowStrands(const HairVolume& volume, const HeadModel& head, const RegrowOptions& options,
                        Progress& progress, std::vector<std::size_t>* roots) {
  if (volume.empty()) throw InputError("regrow: the volume is empty");
  if (volume.flow.size() != volume.occupancy.size())
    throw InputError("regrow: occupancy and flow grids differ in size");
  progress.report(0.0, "sampling the scalp");
  const std::vector<ScalpSample> scalp = sampleScalp(head, options.strands, options.seed);
  OrientationField field;
  field.direction = volume.flow;
  field.directed = true;
  field.density = ScalarGrid(volume.occupancy.nx(), volume.occupancy.ny(), volume.occupancy.nz(),
                             volume.occupancy.origin(), volume.occupancy.voxelSize(), 0.f);
  for (std::size_t i = 0; i < field.density.size(); ++i)
    field.density.data()[i] = volume.flow.data()[i] != Vec3f::Zero() ? 1.f : 0.f;
  ScalarGrid headSdf;
  if (options.avoidHead) {
    SubProgress sub(progress, 0.02, 0.2, "head distance");
    headSdf = headDistanceGrid(volume, head, options, sub);
  }
  std::vector<GrowSeed> seeds(scalp.size());
  for (std::size_t i = 0; i < scalp.size(); ++i) {
    seeds[i].position = scalp[i].position + options.rootLiftMm * scalp[i].normal;
    seeds[i].direction = Vec3f::Zero();
  }
  GrowInputs in;
  in.field = &field;
  in.occupancy = &volume.occupancy;
  in.headSignedDistance = options.avoidHead ? &headSdf : nullptr;
  SubProgress sub(progress, 0.2, 1.0, "growing");
  return growStrands(in, seeds, options.grower, sub, roots);
}

}  // namespace hairdig
