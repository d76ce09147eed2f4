#include "algorithms/common/HairVolume.h"

#include "algorithms/common/OrientationField.h"
#include "algorithms/common/DistanceTransform.h"
#include "model/Error.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace hairdig {

namespace {

void validate(const HairVolumeOptions& o) {
  for (int a = 0; a < 3; ++a)
    if (o.resolution[a] < 2 || o.resolution[a] > 1024)
      throw InputError("volume: resolution must be 2..1024 cells per axis, got " + std::to_string(o.resolution[a]));
  if (!(o.closingRadiusMm > 0)) throw InputError("volume: the closing radius must be > 0 mm");
  if (!(o.surfaceOffsetMm >= 0) || !(o.surfaceOffsetMm < o.closingRadiusMm))
    throw InputError("volume: the surface offset must be in [0, closing radius) mm");
  if (!(o.flowBandMm >= 0)) throw InputError("volume: the flow band must be >= 0 mm");
  if (o.diffusionSweeps < 1) throw InputError("volume: diffusion sweeps must be >= 1");
}

std::vector<std::uint8_t> threshold(const std::vector<float>& v, float t, bool above) {
  std::vector<std::uint8_t> m(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) m[i] = above ? (v[i] > t) : (v[i] <= t);
  return m;
}

}  // namespace

Eigen::AlignedBox3f defaultHairBox() {
  return Eigen::AlignedBox3f(Eigen::Vector3f(-224.f, -540.f, -260.f), Eigen::Vector3f(224.f, 132.f, 188.f));
}

ScalarGrid makeVolumeGrid(const HairVolumeOptions& options) {
  validate(options);
  const Eigen::AlignedBox3f box = options.box.isEmpty() ? defaultHairBox() : options.box;
  const Eigen::Vector3f ext = box.sizes();
  float voxel = 0;
  for (int a = 0; a < 3; ++a) voxel = std::max(voxel, ext[a] / float(options.resolution[a]));
  if (!(voxel > 0) || !std::isfinite(voxel)) throw InputError("volume: the box is degenerate");
  const Eigen::Vector3f n = options.resolution.cast<float>();
  const Eigen::Vector3f origin = box.center() - 0.5f * voxel * (n - Eigen::Vector3f::Ones());
  return ScalarGrid(options.resolution.x(), options.resolution.y(), options.resolution.z(), origin, voxel, 0.f);
}

ScalarGrid hairOccupancy(const Hairstyle& hair, const ScalarGrid& grid, const HairVolumeOptions& options,
                         Progress& progress) {
  validate(options);
  const int nx = grid.nx(), ny = grid.ny(), nz = grid.nz();
  const float voxel = grid.voxelSize();
  std::vector<std::uint8_t> mask(grid.size(), 0);
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const Vec3f a = pts[k], b = pts[k + 1];
      const int steps = std::max(1, int(std::ceil((b - a).norm() / (0.5f * voxel))));
      for (int i = 0; i <= steps; ++i) {
        int x, y, z;
        if (grid.cellOf(a + (b - a) * (float(i) / float(steps)), x, y, z)) mask[grid.index(x, y, z)] = 1;
      }
    }
  }
  progress.checkCancelled();
  progress.report(0.2, "closing: dilation");
  const std::vector<float> toHair = euclideanDistanceTransform(mask, nx, ny, nz);
  const float r = options.closingRadiusMm / voxel;
  const std::vector<std::uint8_t> outsideDilated = threshold(toHair, r, true);
  progress.checkCancelled();
  progress.report(0.5, "closing: erosion");
  const std::vector<float> toOutside = euclideanDistanceTransform(outsideDilated, nx, ny, nz);
  const float keep = (options.closingRadiusMm - options.surfaceOffsetMm) / voxel;
  std::vector<std::uint8_t> solid = threshold(toOutside, keep, true);
  progress.checkCancelled();
  if (options.fillCavities) {
    progress.report(0.8, "filling cavities");
    std::vector<std::uint8_t> outside(grid.size(), 0);
    std::vector<std::size_t> stack;
    auto push = [&](int x, int y, int z) {
      const std::size_t i = grid.index(x, y, z);
      if (!solid[i] && !outside[i]) {
        outside[i] = 1;
        stack.push_back(i);
      }
    };
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x)
          if (x == 0 || y == 0 || z == 0 || x == nx - 1 || y == ny - 1 || z == nz - 1) push(x, y, z);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int x = int(i % nx), y = int((i / nx) % ny), z = int(i / (std::size_t(nx) * ny));
      if (x > 0) push(x - 1, y, z);
      if (x + 1 < nx) push(x + 1, y, z);
      if (y > 0) push(x, y - 1, z);
      if (y + 1 < ny) push(x, y + 1, z);
      if (z > 0) push(x, y, z - 1);
      if (z + 1 < nz) push(x, y, z + 1);
    }
    for (std::size_t i = 0; i < solid.size(); ++i) solid[i] = !outside[i];
  }
  ScalarGrid occ(nx, ny, nz, grid.origin(), voxel, 0.f);
  for (std::size_t i = 0; i < solid.size(); ++i) occ.data()[i] = solid[i] ? 1.f : 0.f;
  progress.report(1.0, "occupancy");
  return occ;
}

ScalarGrid insideDistance(const ScalarGrid& occupancy) {
  std::vector<std::uint8_t> outside(occupancy.size());
  for (std::size_t i = 0; i < outside.size(); ++i) outside[i] = occupancy.data()[i] < 0.5f;
  std::vector<float> d = euclideanDistanceTransform(outside, occupancy.nx(), occupancy.ny(), occupancy.nz());
  ScalarGrid out(occupancy.nx(), occupancy.ny(), occupancy.nz(), occupancy.origin(), occupancy.voxelSize(), 0.f);
  const float big = occupancy.voxelSize() * float(occupancy.nx() + occupancy.ny() + occupancy.nz());
  for (std::size_t i = 0; i < d.size(); ++i)
    out.data()[i] = std::isfinite(d[i]) ? d[i] * occupancy.voxelSize() : big;
  return out;
}

HairVolume buildHairVolume(const Hairstyle& hair, const HairVolumeOptions& options, Progress& progress) {
  validate(options);
  bool anySegment = false;
  for (std::size_t s = 0; s < hair.strandCount() && !anySegment; ++s) anySegment = hair.strandSize(s) >= 2;
  if (!anySegment) throw InputError("volume: the hairstyle has no strand with two or more points");
  HairVolume vol;
  const ScalarGrid grid = makeVolumeGrid(options);
  {
    SubProgress sub(progress, 0.0, 0.35, "occupancy");
    vol.occupancy = hairOccupancy(hair, grid, options, sub);
  }
  OrientationField field;
  {
    SubProgress sub(progress, 0.35, 0.85, "flow");
    OrientationFieldOptions fo;
    fo.voxelMm = grid.voxelSize();
    fo.directed = true;
    fo.diffuse = true;
    fo.sweepsPerLevel = options.diffusionSweeps;
    // The box of the cell centres, so the field's cells coincide with the occupancy's.
    const Eigen::AlignedBox3f box(grid.cellCenter(0, 0, 0), grid.cellCenter(grid.nx() - 1, grid.ny() - 1, grid.nz() - 1));
    field = buildOrientationFieldFromStrands(hair, box, fo, sub);
  }
  progress.checkCancelled();
  progress.report(0.85, "flow: resampling into the occupied band");
  std::vector<std::uint8_t> occMask(grid.size());
  for (std::size_t i = 0; i < occMask.size(); ++i) occMask[i] = vol.occupancy.data()[i] >= 0.5f;
  const std::vector<float> toOcc = euclideanDistanceTransform(occMask, grid.nx(), grid.ny(), grid.nz());
  const float band = options.flowBandMm / grid.voxelSize();
  vol.flow = VectorGrid(grid.nx(), grid.ny(), grid.nz(), grid.origin(), grid.voxelSize(), Vec3f::Zero());
  const bool sameGrid = field.direction.nx() == grid.nx() && field.direction.ny() == grid.ny() &&
                        field.direction.nz() == grid.nz() &&
                        (field.direction.origin() - grid.origin()).norm() < 1e-3f * grid.voxelSize() &&
                        std::abs(field.direction.voxelSize() - grid.voxelSize()) < 1e-5f * grid.voxelSize();
  tbb::parallel_for(tbb::blocked_range<int>(0, grid.nz()), [&](const tbb::blocked_range<int>& r) {
    for (int z = r.begin(); z != r.end(); ++z)
      for (int y = 0; y < grid.ny(); ++y)
        for (int x = 0; x < grid.nx(); ++x) {
          const std::size_t i = grid.index(x, y, z);
          if (!(toOcc[i] <= band)) continue;
          Vec3f d = sameGrid ? field.direction.data()[i] : field.sample(grid.cellCenter(x, y, z));
          const float n = d.norm();
          vol.flow.data()[i] = n > 1e-6f ? Vec3f(d / n) : Vec3f::Zero();
        }
  });
  progress.report(1.0, "volume");
  return vol;
}

}  // namespace hairdig
