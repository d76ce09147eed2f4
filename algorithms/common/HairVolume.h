// HairVolume: the volumetric hair representation of thesis 1.2.3 / 7.2: an occupancy field O
// (1 where a cell centre lies inside the outer hair surface, 0 elsewhere) and a flow field F (unit
// growth directions, root -> tip) on one regular grid, by default 128 x 192 x 128 cells over the
// standard head's hair box.
//
// Occupancy (the outer surface of Hu et al. 2017 [43], built from the strands' particles): every
// strand is sampled at half a voxel and its cells marked; a morphological closing with a ball of
// closingRadiusMm (dilation = exact Euclidean distance transform <= r, erosion = distance to the
// un-dilated cells > r - surfaceOffsetMm, so the surface sits surfaceOffsetMm outside the
// outermost strands) merges the strands into one solid, and enclosed cavities are filled (a 6-
// connected flood fill from the grid border marks what is outside).
// Flow: the strands' tangents are averaged per cell and diffused smoothly into the whole box
// (buildOrientationFieldFromStrands: trilinear splat + Laplace diffusion, after Paris et al. [73]
// and Wang et al. [96]), then kept in the occupied cells and a band of flowBandMm around them
// (zero elsewhere), which is all that regrowing needs and keeps the OpenVDB files sparse.
#pragma once

#include "model/Grid3.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <Eigen/Geometry>

namespace hairdig {

struct HairVolume {
  ScalarGrid occupancy;  // 0 or 1 per cell
  VectorGrid flow;       // unit vectors (root -> tip), zero outside the occupied band; same grid as occupancy
  bool empty() const { return occupancy.size() == 0; }
};

// The standard head's hair box (mm): x in [-224, 224], y in [-540, 132], z in [-260, 188], i.e.
// 128 x 192 x 128 cells of 3.5 mm around the default head (crown y ~ +110, long hair down to
// y ~ -520, shoulders at +-220).
Eigen::AlignedBox3f defaultHairBox();

struct HairVolumeOptions {
  Eigen::Vector3i resolution{128, 192, 128};  // cells along x, y, z (thesis 7.2: 128 x 192 x 128)
  // Box covered by the grid (mm); empty = defaultHairBox(). The voxel is cubic: the largest of
  // extent / resolution over the axes, the grid centred on the box.
  Eigen::AlignedBox3f box;
  float closingRadiusMm = 8.f;    // ball radius of the morphological closing (mm)
  float surfaceOffsetMm = 2.f;    // the surface lies this far outside the outermost strands (mm), < closingRadiusMm
  bool fillCavities = true;       // fill the cavities the closed shell encloses
  float flowBandMm = 8.f;         // the flow is kept this far outside the occupancy (mm)
  int diffusionSweeps = 24;       // Jacobi sweeps per pyramid level of the flow diffusion
};

// An empty grid (zeros) with the options' resolution, box and cubic voxel.
ScalarGrid makeVolumeGrid(const HairVolumeOptions& options);

// The occupancy field alone (see above) on `grid`'s geometry (its values are ignored).
ScalarGrid hairOccupancy(const Hairstyle& hair, const ScalarGrid& grid, const HairVolumeOptions& options,
                         Progress& progress);

// Distance (mm) from every cell to the nearest unoccupied cell (0 outside, > 0 inside): its
// negative gradient points to the closest point of the outer hair surface.
ScalarGrid insideDistance(const ScalarGrid& occupancy);

// Occupancy + flow. Throws InputError when the style has no segment or options are invalid;
// CancelledError when cancelled.
HairVolume buildHairVolume(const Hairstyle& hair, const HairVolumeOptions& options, Progress& progress);

}  // namespace hairdig
