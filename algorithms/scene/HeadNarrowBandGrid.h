// HeadNarrowBandGrid: the head signed distance (mm, negative inside) as a narrow band around a
// mesh, the collision field the hairstyle generator keeps its strands off the head and body with.
// Exact point-triangle distances within `band` of the surface (each cell's nearest triangle found
// by scanning every triangle's padded bounding box, cheap for a band of a few voxels), the sign
// from the interpolated vertex normal at the closest point, +-band elsewhere with the sign from a
// flood fill of the outside. The same quantity as HeadDistanceField's grids, built for a narrow
// band and queried with its gradient (the push-out direction). Node layout as ScalarGrid: cell
// (0,0,0) at the box minimum, which is the mesh's bounds padded by band + 2 voxels.
#pragma once

#include "model/Grid3.h"
#include "model/TriangleMesh.h"

#include <Eigen/Core>

#include <memory>

namespace hairdig {

struct HeadNarrowBandGrid {
  ScalarGrid distance;  // mm; +-band away from the surface
  float band = 1.f;

  // Trilinear value at p (clamped to the grid, plus the distance to the grid box outside it) and,
  // optionally, the normalised gradient (the outward direction).
  float sample(const Eigen::Vector3f& p, Eigen::Vector3f* gradient = nullptr) const;
};

// Throws std::invalid_argument on an empty mesh, a voxel <= 0 or a band <= 0. Parallel over
// triangles, merged in a fixed order: the values do not depend on the thread count.
HeadNarrowBandGrid headNarrowBandGrid(const TriangleMesh& mesh, float voxelMm, float bandMm);

// headNarrowBandGrid of the most recently used meshes and parameters (keyed by a hash of the mesh
// and the parameters), so repeated generations on one head do not rebuild it. Thread-safe.
std::shared_ptr<const HeadNarrowBandGrid> cachedHeadNarrowBandGrid(const TriangleMesh& mesh, float voxelMm,
                                                                   float bandMm);

}  // namespace hairdig
