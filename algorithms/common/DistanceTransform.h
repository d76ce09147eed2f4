// DistanceTransform: exact Euclidean distance transform of a binary voxel mask (Felzenszwalb &
// Huttenlocher, "Distance Transforms of Sampled Functions", 2012: the lower envelope of parabolas,
// one separable 1-D pass per axis). Used by the volumetric hair representation (7.2) for the
// morphological closing of the strand samples and by the polystrips (6.3) for the distance to the
// outer hair surface. Parallel over grid rows with oneTBB; exact, so independent of the thread count.
#pragma once

#include <cstdint>
#include <vector>

namespace hairdig {

// mask: nx * ny * nz bytes, x fastest (Grid3 order); non-zero = feature cell. Returns, per cell,
// the Euclidean distance to the nearest feature cell in voxel units (0 on features, +inf when the
// mask has no feature at all).
std::vector<float> euclideanDistanceTransform(const std::vector<std::uint8_t>& mask, int nx, int ny, int nz);

}  // namespace hairdig
