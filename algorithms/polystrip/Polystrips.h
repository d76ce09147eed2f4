// Polystrips: hair strands grouped into polygonal strips (thesis 6.3.1, after Luo et al. [65]).
// A strip is a (samples x 3) grid of vertices R_i^j: the centre isocurve R^1 follows a centre
// strand (root -> tip, resampled to `samples` points) and R^0 / R^2 are offset along the binormal
// b_i = t_i x n_i by the strip's left / right half widths, where n_i is the normal of the closest
// point of the outer hair surface (minus the gradient of the distance to the outside of the hair
// occupancy of HairVolume.h, a closed surface built from the strand particles).
// Greedy grouping: start from the longest remaining strand; a strand is covered when at least
// coverFraction of its points lie in the strip's slab (within depthToleranceMm of the strip
// plane along n, beside a centre vertex along t, tangent within maxAngleDeg) and inside the
// current widths; the strip widens on the side (binormal or its opposite) that covers more new
// strands, by widthStepMm, until no more strands are covered (or maxHalfWidthMm). Covered strands
// are removed and the process restarts from the longest remaining strand until none is left.
// Deterministic (serial greedy order, ties by strand index).
#pragma once

#include "algorithms/common/HairVolume.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <cstddef>
#include <vector>

namespace hairdig {

struct Polystrip {
  std::vector<Vec3f> center;    // centre isocurve, root -> tip (mm)
  std::vector<Vec3f> binormal;  // unit, per centre vertex
  std::vector<Vec3f> normal;    // unit hair-surface normal, per centre vertex
  float leftWidthMm = 1.f;      // extent along -binormal (mm)
  float rightWidthMm = 1.f;     // extent along +binormal (mm)
  bool patch = false;           // added by scalp-coverage patching (6.3.5)
  std::size_t strands = 0;      // strands this strip covers (0 for patches)

  float widthMm() const { return leftWidthMm + rightWidthMm; }
  float lengthMm() const;
  // Vertex j (0 = left, 1 = centre, 2 = right) of row i.
  Vec3f vertex(std::size_t i, int j) const;
};

struct PolystripOptions {
  std::size_t samples = 16;          // vertices along a strip (rows)
  std::size_t strandSamples = 12;    // points per strand used for the coverage test
  float initialHalfWidthMm = 1.f;    // half width of a new strip on each side (mm)
  float widthStepMm = 1.f;           // expansion step per side (mm)
  float maxHalfWidthMm = 15.f;       // cap of each side (mm)
  float depthToleranceMm = 6.f;      // distance from the strip plane along the normal (mm)
  float maxAngleDeg = 30.f;          // tangent deviation from the strip's (degrees)
  float coverFraction = 0.5f;        // fraction of a strand's points that must lie on the strip
  Eigen::Vector3i surfaceResolution{64, 96, 64};  // occupancy grid of the outer hair surface
};

// Throws InputError when the style has no strand with 2+ points or options are invalid.
std::vector<Polystrip> buildPolystrips(const Hairstyle& hair, const PolystripOptions& options, Progress& progress);

// Linear blend of two strips (resampled to the same row count): the patch of 6.3.5.
Polystrip averagePolystrips(const Polystrip& a, const Polystrip& b, std::size_t samples);

}  // namespace hairdig
