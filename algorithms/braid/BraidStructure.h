// BraidStructure: structure analysis of the fitted patches (Hu 2019, section 4.5, Eq. 4.3-4.5,
// Fig. 4.6).
//  1. Coverage: a fitted patch covers scan point v when the Eq. 4.2 distance to its nearest patch
//     vertex, |dp|^2 + alpha |do|^2, is <= coverThreshold (thesis: 100). C_b = points covered by
//     at least one candidate (the braided part); the others are the unbraided part.
//  2. Labelling (Eq. 4.3): one candidate label per point of C_b minimising
//     sum_i E_d(v_i, l_i) + sum_(i,j) E_s: E_d (Eq. 4.4) = the candidate's fitting error (Eq. 4.2,
//     mean per sample) + pointWeight x the point's own distance term when covered, else
//     uncoveredCost (100); E_s (Eq. 4.5) = smoothCost (100) for different labels on neighbours
//     (k nearest within neighborRadiusMm whose orientations agree within neighborMaxAngleDeg).
//     Minimised by alpha-expansion over maxflow (common/AlphaExpansion.h).
//  3. Selected patches: labels used by >= minLabelPoints points, minus duplicates (a patch centred
//     within duplicateFraction periods of one owning more points).
//  4. Connection: selected patches touching in the labelling (>= minAdjacentEdges label edges, or
//     centres closer than one scaled period with parallel axes) are adjacent; every connected
//     component is one braid, ordered along the longest path of its centre-distance spanning tree
//     starting at the end nearest the unbraided hair (the head). For consecutive patches the
//     centerlines are matched by the assignment (all permutations) of least average distance
//     between corresponding points in their overlap; pieces are cut at the plane midway between
//     the patch centres, concatenated, trimmed where no covered point lies within trim distance,
//     resampled to 1 mm and smoothed.
//  5. Tubes: radius per vertex = half the distance to the nearest other centerline (grown until
//     the tubes touch, as for the database), windowed minimum, clamped to the patches' radius;
//     then non-rigid ICP of the tube set to C_b, tubeIcpIterations times: the radial residuals of
//     every tube's ring vertices to their closest braid points (inliers within one radius, agreeing
//     orientation, and closest to this tube's centerline) are samples of one displacement field
//     for the whole braid, Gaussian-smoothed in space (tubeIcpSmoothingMm), so neighbouring tubes
//     move together and keep their crossings.
#pragma once

#include "algorithms/common/AlphaExpansion.h"
#include "algorithms/braid/BraidCurves.h"
#include "algorithms/braid/BraidPatch.h"
#include "algorithms/braid/BraidPatchFitter.h"
#include "model/PointCloud.h"
#include "model/Progress.h"
#include "model/TriangleMesh.h"

#include <vector>

namespace hairdig {

struct BraidStructureOptions {
  float alpha = 100.f;              // orientation weight of the Eq. 4.2 distance
  float coverThreshold = 50.f;      // Eq. 4.2 distance (mm^2) under which a patch covers a point (the thesis
                                    // uses 100 for its Kinect meshes; 50 keeps nearby unbraided hair out at 1-2 mm noise)
  float uncoveredCost = 100.f;      // E_d of a label that does not cover the point (Eq. 4.4: 100)
  float smoothCost = 100.f;         // E_s for different labels (Eq. 4.5: 100)
  float pointWeight = 0.2f;         // weight of the point's own distance term in E_d
  int neighbors = 8;                // k nearest neighbours for E_s
  float neighborRadiusMm = 3.f;     // neighbours farther apart get no E_s term (mm)
  float neighborMaxAngleDeg = 30.f; // neighbours whose orientations differ more get no E_s term
  int minLabelPoints = 40;          // a label must own this many points to select its patch
  float duplicateFraction = 0.3f;   // of two selected patches with centres closer than this x their period,
                                    // the one owning fewer points is dropped
  int minAdjacentEdges = 3;         // label edges making two selected patches adjacent
  float chainErrorRatio = 1.4f;     // braids whose mean patch error exceeds ratio x the best braid's are dropped
  float trimDistanceMm = 6.f;       // centerline ends without a covered point this close are trimmed (mm)
  int smoothingPasses = 6;          // Laplacian passes on the connected centerlines
  int tubeSides = 12;               // ring vertices of the output tubes
  int tubeIcpIterations = 30;       // non-rigid ICP iterations of the tube surface (0 = off)
  float tubeIcpSmoothingMm = 6.f;   // Gaussian sigma (in space) of the tube ICP displacement field (mm)
  MrfExpansionOptions expansion{5};   // passes of alpha-expansion over all labels
};

struct BraidCandidate {
  FittedPatch fit;
  FittedGeometry geometry;
  BraidType type = BraidType::Custom;
  std::string name;
  float period = 0.f;      // scaled world period (mm)
  BraidPatchFitter::Evidence evidence;   // orientation terms of the fit and of straight hair
};

struct BraidStructureResult {
  std::vector<int> pointLabel;         // per scan point: candidate index, -1 = unbraided
  std::vector<char> covered;           // per scan point: in C_b
  std::vector<int> selected;           // candidate indices owning >= minLabelPoints points
  std::vector<std::vector<int>> chains;  // per braid: the ordered candidate indices used for its centerlines
  BraidCurveSet curves;                // connected centerlines + radius, root -> tip
  TriangleMesh tubes;                  // braidTubeMesh(curves)
  double energy = 0;                   // Eq. 4.3 at the optimum
  std::size_t braidPoints = 0;         // |C_b|
};

// Step 5's non-rigid ICP on its own: moves the centerlines of one braid (radius kept) toward the
// braid points (positions, unit orientations), tubeIcpIterations times (see the header comment).
void alignBraidTubes(BraidCurves& curves, const std::vector<Eigen::Vector3f>& braidPoints,
                     const std::vector<Eigen::Vector3f>& braidOrientations, const BraidStructureOptions& options);

// Throws InputError("<name>: no braid found ...") when no candidate covers any point or no
// label keeps enough points. Deterministic.
BraidStructureResult analyzeBraidStructure(const PointCloud& scan, const std::vector<BraidCandidate>& candidates,
                                           const BraidStructureOptions& options, Progress& progress,
                                           const std::string& nameForErrors = "scan");

}  // namespace hairdig
