// StrandShapeRefinement: 3-D strand shapes (thesis sec. 5.4.2-5.4.3).
// 1. k-means (clusters = 300) on a feature of root position and shape: each strand resampled to
//    featurePoints points, concatenated (mm); k-means++ seeding from itemRng(seed), Lloyd
//    iterations with parallel assignment. The centre strand S_c of a cluster is its member
//    closest to the centroid.
// 2. S_c's projection is fitted with a piecewise helix S_f (PiecewiseHelix, Ceres), anchored at
//    S_c's root.
// 3. S_f is aligned with S_c by icpIterations (40) of non-rigid ICP (after Li et al. 2008): each
//    iteration pairs every point of the deforming curve x with its closest point c on S_c and
//    solves min sum |x_i - c_i|^2 + icpSmoothness |Lx - L S_f|^2 (+ root pinned), a sparse solve
//    that keeps S_f's local (Laplacian) detail while following S_c's overall course: S_d.
// 4. The deformation S_c -> S_d is transferred to the cluster's strands by linear blend skinning:
//    every segment of S_c / S_d is a bone with a twist-free (parallel-transport) frame; a bone's
//    transform maps S_c's frame at the bone onto S_d's; a sample of another strand blends the
//    transforms of its skinningBones (4) closest bones with weights 1 / (distance + 1 mm)^2. The
//    displacement is faded in over the first rootFadePoints samples so roots stay on the scalp.
// 5. Strands flagged in keepProjection (the visible ones, which Eq. 5.6 has just matched to the
//    photo's orientation map) keep their 2-D projection: every skinned sample is moved along its
//    camera ray back onto the ray of its position before this stage, so only its depth changes.
//    Without this, the skinning's rotations (amplified with the distance from the centre strand)
//    and the helix fit's reprojection residual undo part of the 2-D match and move strands off
//    the silhouette.
#pragma once

#include "algorithms/singleview/PiecewiseHelix.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <cstdint>
#include <vector>

namespace hairdig {

struct StrandShapeOptions {
  int clusters = 300;            // k-means clusters (thesis: 300)
  int kmeansIterations = 12;     // Lloyd iterations
  int featurePoints = 8;         // samples per strand in the clustering feature
  // The depth prior 10x the helix default: the photo cannot tell depth, so the helix may bend in
  // depth only where the 2-D shape asks for it (the helix default lets it swing centimetres away
  // from the combined hairstyle's depth).
  PiecewiseHelixOptions helix{.depthWeight = 0.5};
  int icpIterations = 40;        // non-rigid ICP iterations (thesis: 40)
  double icpSmoothness = 4;      // weight of the Laplacian detail term in the ICP solve
  int skinningBones = 4;         // closest bones blended per sample (thesis: 4)
  int rootFadePoints = 6;        // samples over which the displacement fades in from the root
  std::uint64_t seed = 5;
};

struct StrandShapeStats {
  int clusters = 0;
  double meanHelixRmsPx = 0;
  double meanDisplacementMm = 0;
};

// k-means labels (one per strand, in [0, k)) and the centre strand index of every cluster.
void clusterStrands(const Hairstyle& hair, const StrandShapeOptions& options, std::vector<int>& labels,
                    std::vector<int>& centres);

// Non-rigid ICP of `source` onto `target` (both >= 2 points), root pinned to source[0].
std::vector<Vec3f> nonRigidIcp(const std::vector<Vec3f>& source, std::span<const Vec3f> target, int iterations,
                               double smoothness);

// Linear blend skinning of `points` from rest polyline S_c to deformed polyline S_d (same size).
void skinToCurve(std::span<const Vec3f> rest, std::span<const Vec3f> deformed, std::span<Vec3f> points, int bones,
                 int rootFadePoints);

// keepProjection: nullptr or one flag per strand (see 5. above).
Hairstyle refineStrandShapes(const Hairstyle& hair, const Camera& camera, const StrandShapeOptions& options,
                             Progress& progress, StrandShapeStats* stats = nullptr,
                             const std::vector<std::uint8_t>* keepProjection = nullptr);

}  // namespace hairdig
