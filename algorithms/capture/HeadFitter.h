// HeadFitter: places the head model in a capture cloud (thesis 3.2: "the scalp model itself is
// obtained by fitting a 3D head model to the input point cloud"), as a robust trimmed ICP with a
// uniform scale (similarity ICP; each step is Umeyama's closed-form least-squares similarity,
// Eigen::umeyama, between the kept pairs).
//
// Robustness to the hair, outliers, missing data and an unknown placement of an unprocessed MVS
// cloud (the face, ears, neck and shoulders constrain the head; the hair covers the scalp from
// outside, so hair points may only say "the head is not here" when they fall inside it):
// 1. Global initialisation. The head's signed distance and a skin flag (face with mean vertex
//    scalpWeight <= skinMaxScalpWeight) are tabulated on a local grid (sdfVoxelMm). A placement is
//    scored on a subsample of the cloud by a truncated one-sided inlier score: a point whose
//    closest surface is skin and lies within tau of it scores 1 - (d / tau)^2 (Epanechnikov), a
//    point deeper than tau inside the head (skin or scalp) scores -insidePenalty, every other
//    point (hair outside the scalp, far outliers) 0. Two base placements are tried, the head's
//    own transform and that transform moved so that the crown sits hairAboveCrownMm below the
//    cloud's robust top (99th percentile of y) centred on the cloud's upper part; around each an
//    exhaustive grid of translations (+-searchTranslationMm, step searchStepMm), scales
//    (searchScales x searchScaleStep) and yaw/pitch rotations (searchAngles x searchAngleStepDeg)
//    about the head's centre is scored at tau = searchTauMm.
// 2. The best searchKeep distinct candidates are refined by a compass (pattern) search over the
//    seven similarity parameters (translation, yaw, pitch, roll, scale) while tau shrinks to
//    refineTauMm; ranked by that score.
// 3. The best refinedStarts of them are refined by trimmed similarity ICP (each step Umeyama's
//    closed-form least-squares similarity, Eigen::umeyama, between the kept pairs; Chetverikov's
//    trimmed ICP): pairs are cloud point -> closest head-surface point; skin pairs within a
//    distance cap (shrinking geometrically from icpInitialPairDistanceMm to finalPairDistanceMm),
//    the worst trimFraction dropped, then balanced (skin points straddle the surface while hair
//    on the neck and shoulders lies only outside it, so every inside skin pair is kept but only
//    the closest balanceRatio x as many outside ones); plus the one-sided hair term: a point whose
//    closest surface is scalp and lies inside the head (within the cap) pulls the scalp past it.
//    The ICP result replaces the searched one only if its fine score is not lower.
// The head surface is sampled area-uniformly (surfaceSpacingMm) into a KD-tree (FLANN); the closest
// point of a cloud point is its nearest sample moved within that sample's tangent plane (by at most
// one spacing), which is the exact closest point on smooth parts of the mesh. The cloud is
// subsampled with a fixed stride (deterministic); candidates and queries run in parallel with
// oneTBB, every reduction in a fixed order, so the result does not depend on the thread count.
//
// Quality (assessHeadFit, also run at the end of every fit): a fit can converge on a head that is
// not the scan's (another shape, another person) and still find its minPairs; the quality measures
// say how well the placed head explains the cloud, and HeadFitQualityOptions' thresholds turn them
// into problems that callers report (the CLI warns, `capture --strict` refuses, the GUI's Head
// panel offers manual placement).
#pragma once

#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <cstddef>
#include <string>
#include <vector>

namespace hairdig {

// Thresholds of a trustworthy head fit. The defaults sit between what the default head scores on
// scans of itself (every preset, 0-60 % outliers) and what it scores on scans of other head shapes
// (tests/algorithms/capture/HeadFitterTest.cpp measures both).
struct HeadFitQualityOptions {
  float faceBandMm = 10.f;        // cloud points within this of the placed head's skin are its face/neck points
  float inlierMm = 3.f;           // a face/neck point within this of the skin is an inlier
  float minInlierShare = 0.6f;    // fewer inliers: the skin does not have the scan's shape (good fits: 0.79-0.97,
                                  // the default head on an ellipsoid or a real bust: 0.29-0.58)
  float maxRmsMm = 1.3f;          // larger inlier RMS: the inliers only graze the skin (good: 0.53-0.83 mm at
                                  // 0.5 mm noise, wrong heads 1.46-1.73 mm)
  float scaleBoundMargin = 0.02f; // a scale within this relative margin of minScale/maxScale ran into its bounds
  float scalpBandMm = 25.f;       // points within this of the scalp (inside or out) are the hair the share counts
  float insideDepthMm = 5.f;      // a hair point deeper than this inside the head is swallowed by it
  float maxInsideShare = 0.1f;    // more swallowed hair: the head is too big or misplaced (good: 0.003-0.014)
  std::size_t points = 20000;     // cloud points assessed (deterministic stride subsample; 0 = all)
};

struct HeadFitQuality {
  std::size_t assessedPoints = 0;  // cloud points looked at
  std::size_t facePoints = 0;      // of them within faceBandMm of the skin
  std::size_t inliers = 0;         // of those within inlierMm
  float inlierShare = 0.f;         // inliers / facePoints (0 without face points)
  float rmsMm = 0.f;               // RMS skin distance of the inliers (mm)
  float scale = 1.f, minScale = 0.f, maxScale = 0.f;  // the head's scale and the fit's bounds
  std::size_t scalpPoints = 0;     // points within scalpBandMm of the scalp
  std::size_t insidePoints = 0;    // of them deeper than insideDepthMm inside the head
  float insideShare = 0.f;         // insidePoints / scalpPoints
  std::vector<std::string> problems;  // one sentence per threshold missed; empty = trustworthy
  bool ok() const { return problems.empty(); }
  // "inliers 92 % of 8412 face/neck points, RMS 0.61 mm, scale 1.000 (bounds 0.60-1.60), hair inside 0.4 %"
  std::string summary() const;
};

struct HeadFitOptions {
  float skinMaxScalpWeight = 0.3f;     // faces with a larger mean scalpWeight are scalp (one-sided)
  float surfaceSpacingMm = 1.5f;       // spacing of the head-surface samples matched against (local mm)
  bool estimateScale = true;           // false: rigid (no scale search, rigid ICP)
  float minScale = 0.6f, maxScale = 1.6f;  // a fit whose scale leaves this range is rejected
  std::size_t minPairs = 100;          // fewer skin pairs => InputError (the head is not in the cloud)
  // 1. Global search (set searchTranslationMm = 0 and searchAngles = searchScales = 0 for none).
  float sdfVoxelMm = 4.f;              // voxel of the tabulated local signed distance (local mm)
  float sdfMarginMm = 40.f;            // the table extends this far beyond the head's box (local mm)
  std::size_t searchPoints = 500;      // cloud points scored per grid candidate
  float insidePenalty = 1.f;           // score of a point deeper than tau inside the head
  float hairAboveCrownMm = 10.f;       // top-aligned base: assumed hair thickness above the crown (mm)
  float searchTranslationMm = 30.f;    // +- translation range around each base (world mm)
  float searchStepMm = 10.f;           // translation grid step (world mm)
  int searchAngles = 2;                // yaw and pitch in {-n..n} x searchAngleStepDeg
  float searchAngleStepDeg = 10.f;     // (degrees)
  int searchScales = 1;                // scale in 1 + {-n..n} x searchScaleStep
  float searchScaleStep = 0.08f;
  float searchTauMm = 10.f;            // score truncation of the grid search (world mm)
  // 2. Short ICP from each kept candidate.
  int searchKeep = 8;                  // distinct grid candidates refined
  std::size_t refinePoints = 3000;     // cloud points of this ICP and of the fine score
  int coarseIterations = 25;           // ICP iterations per candidate (cap searchTauMm -> finalPairDistanceMm)
  float refineTauMm = 3.f;             // truncation of the fine score that ranks the candidates (world mm)
  float compassTauMm = 3.f;            // first truncation of the compass search (halving to refineTauMm)
  float refineMinStepMm = 0.25f;       // compass search stops below this translation step (world mm)
  // 3. Trimmed ICP with scale.
  int refinedStarts = 2;               // best pattern-search results refined by ICP
  float trimFraction = 0.3f;           // worst fraction of the capped skin pairs dropped per iteration
  std::size_t samplePoints = 20000;    // cloud points used (0 = all)
  int iterations = 40;                 // maximum ICP iterations
  float icpInitialPairDistanceMm = 8.f;  // pair distance cap at the first ICP iteration (world mm)
  float finalPairDistanceMm = 3.f;     // cap reached after capShrinkIterations (world mm)
  int capShrinkIterations = 10;        // iterations over which the cap shrinks geometrically
  float balanceRatio = 1.f;            // outside skin pairs kept per inside skin pair (0 = off)
  float icpScoreTolerance = 0.02f;    // the ICP result is kept unless its fine score is this much lower
  bool oneSidedHair = true;            // scalp pairs inside the head join the ICP
  float convergenceMm = 0.005f;        // stop when no corner of the head's box moves more than this (mm)
  HeadFitQualityOptions quality;       // thresholds of HeadFitResult::quality
};

struct HeadFitResult {
  SimilarityTransform transform;   // local -> world (replaces head.transform)
  HeadModel fitted;                // the input head with `transform`
  float rmsMm = 0.f;               // RMS distance of the inlier pairs (world mm)
  float inlierFraction = 0.f;      // inlier pairs / sampled cloud points
  int iterations = 0;              // iterations of the winning start
  std::size_t inliers = 0;         // skin pairs within finalPairDistanceMm after the fit
  int starts = 0;                  // grid-search candidates scored
  float score = 0.f;               // fine robust score (refineTauMm) of the result
  bool icpAccepted = false;        // the ICP refinement improved the fine score
  HeadFitQuality quality;          // how well the fitted head explains the cloud (assessHeadFit)
};

// cloud: world mm (any attributes ignored). head: mesh in local mm with scalpWeight (without a
// scalp every face is matched) and an initial transform (identity for the default scene).
// Throws InputError when the cloud or head is empty or the fit finds too few skin pairs or an
// absurd scale (likely cause: cloud in the wrong units or far from the head); CancelledError.
HeadFitResult fitHeadToCloud(const PointCloud& cloud, const HeadModel& head, const HeadFitOptions& options,
                             Progress& progress);

// The quality measures of `head` as placed (its transform) against the cloud (world mm): the
// share of the face/neck points (within faceBandMm of the skin, i.e. faces with mean scalpWeight
// <= options.skinMaxScalpWeight; every face without a scalp) that lie within inlierMm, their RMS,
// the scale against [minScale, maxScale], and the share of the points around the scalp that lie
// deeper than insideDepthMm inside the head; problems lists every threshold missed. Works for any
// placement (a fit, a --head taken as placed, a manual placement).
HeadFitQuality assessHeadFit(const PointCloud& cloud, const HeadModel& head, const HeadFitOptions& options);

}  // namespace hairdig
