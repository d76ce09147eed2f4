// HeadFitter: places the head model in a capture cloud (thesis 3.2: "the scalp model itself is
// obtained by fitting a 3D head model to the input point cloud"), as a robust trimmed ICP with a
// uniform scale (similarity ICP; each step is Umeyama's closed-form least-squares similarity,
// Eigen::umeyama, between the kept pairs).
//
// Robustness to the hair, outliers and missing data of an unprocessed MVS cloud:
// - pairs are cloud point -> closest point of the (current) head surface, and only pairs whose
//   closest face is skin (mean vertex scalpWeight <= skinMaxScalpWeight: face, ears, neck,
//   shoulders) are used, since hair covers the scalp by up to several cm;
// - pairs farther than a distance cap are dropped; the cap shrinks geometrically from
//   initialPairDistanceMm to finalPairDistanceMm, so far-away outliers and hair lying on the
//   shoulders stop pulling once the fit is close;
// - of the remaining pairs the worst trimFraction are dropped (trimmed ICP, Chetverikov 2002);
// - balanced trimming in the fine stage: skin points straddle the surface while hair lies only
//   outside it, so every pair inside the surface is kept but only the closest balanceRatio x as
//   many outside pairs (removes the outward bias of hair lying on the neck and shoulders, which
//   otherwise inflates the scale);
// - several starts: the head's own transform and that transform moved so that the crown sits
//   hairAboveCrownMm below the cloud's robust top (99th percentile of y) and centred on the cloud
//   near the top, each also yawed (+-startYawDeg), pitched (+-startPitchDeg) and scaled
//   (1 +- startScaleStep) about the head's centre; each runs a short coarse ICP on coarsePoints
//   points, ranked by skin pairs within coarsePairDistanceMm; the best refinedStarts are refined on
//   samplePoints points and the one with the most inliers (then the lowest RMS) wins.
// The head surface is sampled area-uniformly (surfaceSpacingMm) into a KD-tree (FLANN); the closest
// point of a cloud point is its nearest sample moved within that sample's tangent plane (by at most
// one spacing), which is the exact closest point on smooth parts of the mesh. The cloud is
// subsampled to samplePoints (a fixed stride, deterministic); queries run in parallel with oneTBB,
// reductions in a fixed order.
#pragma once

#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <cstddef>

namespace hairdig {

struct HeadFitOptions {
  float trimFraction = 0.3f;           // worst fraction of the capped skin pairs dropped per iteration
  float skinMaxScalpWeight = 0.3f;     // faces with a larger mean scalpWeight are not matched
  float surfaceSpacingMm = 1.5f;       // spacing of the head-surface samples matched against (local mm)
  bool estimateScale = true;           // false: rigid ICP
  float minScale = 0.6f, maxScale = 1.6f;  // a fit whose scale leaves this range is rejected
  float convergenceMm = 0.005f;        // stop when no corner of the head's box moves more than this (mm)
  std::size_t minPairs = 100;          // fewer skin pairs => InputError (the head is not in the cloud)
  // Coarse stage: every start, on a small subsample.
  bool multiStart = true;              // try the rotated / scaled / top-aligned starts (see above)
  float startYawDeg = 15.f;            // +- yaw (about y) of the extra starts (degrees)
  float startPitchDeg = 12.f;          // +- pitch (about x) of the extra starts (degrees)
  float startScaleStep = 0.1f;         // starts at scale x (1 -+ this)
  float hairAboveCrownMm = 10.f;       // top-aligned start: assumed hair thickness above the crown (mm)
  std::size_t coarsePoints = 3000;     // cloud points used by the coarse stage
  int coarseIterations = 30;           // ICP iterations per start
  float initialPairDistanceMm = 40.f;  // pair distance cap at the first coarse iteration (world mm)
  float coarsePairDistanceMm = 6.f;    // cap at the end of the coarse stage; starts are ranked by the
                                       // skin pairs within it
  // Fine stage: the best refinedStarts starts on the full subsample.
  int refinedStarts = 2;
  std::size_t samplePoints = 20000;    // cloud points used (0 = all)
  int iterations = 60;                 // maximum ICP iterations of the fine stage
  float finalPairDistanceMm = 3.f;     // cap reached after capShrinkIterations (world mm)
  int capShrinkIterations = 15;        // fine iterations over which the cap shrinks geometrically
  float balanceRatio = 1.f;            // fine stage: outside pairs kept per inside pair (0 = off)
};

struct HeadFitResult {
  SimilarityTransform transform;   // local -> world (replaces head.transform)
  HeadModel fitted;                // the input head with `transform`
  float rmsMm = 0.f;               // RMS distance of the inlier pairs (world mm)
  float inlierFraction = 0.f;      // inlier pairs / sampled cloud points
  int iterations = 0;              // iterations of the winning start
  std::size_t inliers = 0;         // skin pairs within finalPairDistanceMm after the fit
  int starts = 0;                  // starts tried
};

// cloud: world mm (any attributes ignored). head: mesh in local mm with scalpWeight (without a
// scalp every face is matched) and an initial transform (identity for the default scene).
// Throws InputError when the cloud or head is empty or the fit finds too few skin pairs or an
// absurd scale (likely cause: cloud in the wrong units or far from the head); CancelledError.
HeadFitResult fitHeadToCloud(const PointCloud& cloud, const HeadModel& head, const HeadFitOptions& options,
                             Progress& progress);

}  // namespace hairdig
