// HairstyleSpace: a linear latent space of hairstyles over the volumetric representation (7.2 /
// 7.4: "the latent space of 3D hairstyles can be well-approximated in a low-rank linear space ...
// PCA embedding"). Each style is its occupancy + flow volume at a coarse resolution (default
// 32 x 48 x 32 over the standard hair box), flattened to x = [O, w * F] (4 values per cell);
// principal components come from the exact SVD of the centred data matrix (Gram matrix
// eigen-decomposition, N styles << dimensions). encode/decode map a volume to its code and back
// (occupancy thresholded at 0.5, flow renormalised); interpolation blends codes and regrows strands
// from the decoded volume (Fig. 7.10). interpolateStrandsDirect is the strand-level baseline it is
// compared with (strands paired by nearest root, points blended), after Weng et al. [101].
#pragma once

#include "algorithms/common/HairVolume.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hairdig {

struct HairstyleSpaceOptions {
  Eigen::Vector3i resolution{32, 48, 32};  // volume cells per style (over defaultHairBox())
  float flowWeight = 1.f;                  // weight of the flow channels against occupancy
};

struct HairstyleSpace {
  Eigen::Vector3i resolution{0, 0, 0};
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  float voxelMm = 0;
  float flowWeight = 1.f;
  Eigen::VectorXf mean;        // D = 4 * cells
  Eigen::MatrixXf components;  // D x K, orthonormal columns, by decreasing singular value
  Eigen::VectorXf singular;    // K singular values
  Eigen::MatrixXf codes;       // K x N codes of the styles the space was built from
  std::vector<std::string> names;  // N style names

  int dimension() const { return int(components.cols()); }
};

// The coarse volume of a style for the space (buildHairVolume at options.resolution).
HairVolume spaceVolume(const Hairstyle& hair, const HairstyleSpaceOptions& options, Progress& progress);

// Needs >= 2 volumes of identical geometry. Throws InputError otherwise.
HairstyleSpace buildHairstyleSpace(const std::vector<HairVolume>& volumes, const std::vector<std::string>& names,
                                   const HairstyleSpaceOptions& options, Progress& progress);

Eigen::VectorXf volumeFeatures(const HairVolume& volume, float flowWeight);
// Code of a volume (of the space's geometry) on the first `components` axes (-1 = all).
Eigen::VectorXf encodeVolume(const HairstyleSpace& space, const HairVolume& volume, int components = -1);
// Raw reconstruction (no thresholding) of a code (its length may be < dimension()).
Eigen::VectorXf reconstructFeatures(const HairstyleSpace& space, const Eigen::VectorXf& code);
// Volume of a code: occupancy thresholded at 0.5 (0/1), flow renormalised.
HairVolume decodeVolume(const HairstyleSpace& space, const Eigen::VectorXf& code);

// Binary file "HDSPACE1" + geometry + matrices (little-endian float32); atomic write. The reader
// throws InputError "path: reason (byte offset N)" on a bad magic, absurd sizes, truncation, NaN.
void writeHairstyleSpace(const std::string& path, const HairstyleSpace& space);
HairstyleSpace readHairstyleSpace(const std::string& path);

// Strand-level interpolation baseline: every strand of A is paired with the strand of B whose root
// is nearest, both are resampled to `samples` points, and the points are blended (1 - t) a + t b.
Hairstyle interpolateStrandsDirect(const Hairstyle& a, const Hairstyle& b, float t, std::size_t samples = 100);

}  // namespace hairdig
