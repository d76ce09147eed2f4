// OrientationField: a dense 3-D direction field built from oriented samples (strand tangents, or
// point-cloud line orientations), used wherever the thesis grows strands through a field:
// 3.2 (baseline and cover-strand growth), 4.6 (1 mm field over the braid region), 5.2 (database
// styles "diffused into the whole volume") and 7.2 (flow volume).
//
// Samples are splatted trilinearly into the grid (weights summed into `density`); cells that
// received samples are held fixed and the rest are filled by solving the Laplace equation
// (Jacobi sweeps, coarse-to-fine over a grid pyramid so far cells converge in few sweeps).
// Undirected fields (point-cloud lines, sign ambiguous) align every contribution's sign with the
// value already accumulated before adding it; sampling aligns with a reference direction.
#pragma once

#include "model/Grid3.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <Eigen/Geometry>

#include <span>

namespace hairdig {

struct OrientationFieldOptions {
  float voxelMm = 4.f;          // cell size (mm); thesis 4.6 uses 1 mm over a braid region
  float paddingMm = 12.f;       // margin added around the samples' bounds when no box is given (mm)
  int sweepsPerLevel = 24;      // Jacobi sweeps per pyramid level (the coarsest level gets 4x)
  bool directed = true;         // strands are directed root->tip; cloud orientations are not
  bool diffuse = true;          // false: keep only the splatted cells (zero elsewhere)
};

struct OrientationField {
  VectorGrid direction;  // unit vectors (zero where nothing reached, e.g. diffuse = false)
  ScalarGrid density;    // summed sample weight per cell (0 = filled by diffusion)
  bool directed = true;

  bool empty() const { return direction.size() == 0; }
  // Unit direction at a world point (trilinear, renormalised); zero outside the grid or where the
  // field vanishes. For undirected fields pass `reference` (e.g. the previous growth step) and the
  // result is sign-aligned with it; the eight corner values are aligned before blending.
  Vec3f sample(const Vec3f& p, const Vec3f& reference = Vec3f::Zero()) const;
  // Trilinear density at a world point (0 outside).
  float densityAt(const Vec3f& p) const;
};

// From explicit samples; `weights` may be empty (all 1). `box` empty => samples' bounds + padding.
OrientationField buildOrientationField(std::span<const Vec3f> positions, std::span<const Vec3f> directions,
                                       std::span<const float> weights, const Eigen::AlignedBox3f& box,
                                       const OrientationFieldOptions& options, Progress& progress);

// From strands: each segment's tangent (root->tip) at its midpoint, weighted by segment length.
OrientationField buildOrientationFieldFromStrands(const Hairstyle& hair, const Eigen::AlignedBox3f& box,
                                                  const OrientationFieldOptions& options, Progress& progress);

}  // namespace hairdig
