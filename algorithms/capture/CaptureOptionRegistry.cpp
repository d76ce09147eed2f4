#include "algorithms/capture/CaptureOptionRegistry.h"

#include "algorithms/capture/CapturePipeline.h"
#include "algorithms/common/OptionRegistry.h"
#include "algorithms/common/OrientationMapOptionRegistry.h"

namespace hairdig {
namespace {

using R = OptionRange;
using Section = OptionRegistry::Section;

void registerSubsampling(OptionRegistry& r, ExampleSubsampling& o) {
  r.add("phiStride", o.phiStride, R::between(1, 1000), "keep every phiStride-th phi of a database (1 = all)");
  r.add("lengthStride", o.lengthStride, R::between(1, 1000),
        "keep every lengthStride-th length (1 = all; the longest is always kept)");
  r.add("samples", o.samples, R::between(2, 65535), "samples per example strand (arc-length resampling)");
}

void registerSelection(OptionRegistry& r, DatabaseSelectionOptions& o) {
  Section s(r, "selection");
  r.add("minDatabases", o.minDatabases, R::between(1, 1000), "--db auto selects at least this many databases");
  r.add("maxDatabases", o.maxDatabases, R::between(1, 1000), "... and at most this many (thesis: 1-5)");
  r.add("sampleCovers", o.sampleCovers, R::atLeast(1), "cover strands fitted per database");
  r.add("rootCandidates", o.rootCandidates, R::between(1, 1000), "RANSAC roots per cover strand during selection");
  r.add("icpIterations", o.icpIterations, R::between(0, 10000), "ICP iterations of the selection fits");
  r.add("screenKeep", o.screenKeep, R::between(1, 100000), "examples per cover strand fitted fully");
  {
    Section t(r, "thinning");
    registerSubsampling(r, o.thinning);
  }
  r.add("capFactor", o.capFactor, R::positive(), "score cap, in units of T_E");
  r.add("minImprovement", o.minImprovement, R::nonNegative(), "relative improvement needed to add another database");
}

void registerVoting(OptionRegistry& r, StrandVotingOptions& o) {
  Section s(r, "voting");
  r.add("rootCandidates", o.rootCandidates, R::between(1, 1000), "RANSAC root candidates per cover strand (thesis: 5)");
  r.add("rootRadiusMm", o.rootRadiusMm, R::positive(), "root candidates lie within this of the nearest scalp point (mm)");
  r.add("icpIterations", o.icpIterations, R::between(0, 10000), "ICP iterations per cover/example/root triple (thesis: 30)");
  r.add("errorThreshold", o.errorThreshold, R::positive(), "T_E of Eq. 3.4: mean matching error of a vote (mm; --error-threshold)");
  r.add("memberThreshold", o.memberThreshold, R::positive(),
        "T_E when a mode reveals its cover strands (mm; --member-threshold)");
  r.add("rotationScale", o.rotationScale, R::positive(), "Euler angles (radians) x this in the vote space (thesis: 10)");
  r.add("indexScale", o.indexScale, R::positive(), "example index x this in the vote space (thesis: 100)");
  r.add("bandwidth", o.bandwidth, R::positive(), "mean-shift sigma of Eq. 3.5 (thesis: 5)");
  r.add("coverSpacingMm", o.coverSpacingMm, R::positive(), "cover strands are resampled to this spacing for fitting (mm)");
  r.add("coverMinSamples", o.coverMinSamples, R::between(2, 10000), "at least this many fitting samples per cover strand");
  r.add("coverMaxSamples", o.coverMaxSamples, R::between(2, 10000), "at most this many fitting samples per cover strand");
  r.add("minCoverLengthMm", o.minCoverLengthMm, R::nonNegative(), "shorter cover strands neither vote nor join clusters (mm)");
  r.add("maxVotingCovers", o.maxVotingCovers, R::atLeast(1), "cover strands that vote (spread subset; --voting-covers)");
  r.add("votingVoxelMm", o.votingVoxelMm, R::positive(), "one voting cover strand per voxel of this size and round (mm)");
  r.add("screenIterations", o.screenIterations, R::between(0, 10000), "ICP iterations of the screening pass");
  r.add("screenKeep", o.screenKeep, R::between(1, 100000), "examples per cover strand that get the full RANSAC fit");
  r.add("maxSeedsPerExample", o.maxSeedsPerExample, R::between(1, 10000000), "mean-shift seeds per example");
  r.add("maxClusters", o.maxClusters, R::between(1, 10000000), "stop after this many clusters");
  r.add("minClusterCovers", o.minClusterCovers, R::between(1, 100000), "member cover strands a mode needs to be a cluster");
  r.add("memberSearchMm", o.memberSearchMm, R::positive(), "cover strands with a sample this close to T(S_e) are tested (mm)");
  r.add("seed", o.seed, R::any(), "voting seed (--seed)");
}

void registerHelical(OptionRegistry& r, HelicalDetailOptions& o) {
  Section s(r, "helical");
  r.add("enabled", o.enabled, "continue the covers' curls into the unobserved parts (false: field-grown shapes)");
  r.add("minCoverLengthMm", o.minCoverLengthMm, R::nonNegative(), "shorter cover strands are not fitted (mm)");
  r.add("maxFitRmsMm", o.maxFitRmsMm, R::positive(), "helix fits with a larger rms residual are rejected (mm)");
  r.add("minRadiusMm", o.minRadiusMm, R::nonNegative(), "fitted radii below this are rejected (mm)");
  r.add("maxRadiusMm", o.maxRadiusMm, R::positive(), "fitted radii above this are rejected (mm)");
  r.add("minSpanRad", o.minSpanRad, R::nonNegative(), "fits over less than this unwrapped angle are rejected (rad)");
  r.add("minFittedShare", o.minFittedShare, R::fraction(), "curly when at least this share of the long covers fit ...");
  r.add("minHandedness", o.minHandedness, R::fraction(), "... and at least this share of the fits turn the same way ...");
  r.add("minCurlRadiusMm", o.minCurlRadiusMm, R::nonNegative(), "... and the median radius is at least this (mm)");
  r.add("radiusScale", o.radiusScale, R::positive(), "applied radius = median fitted radius x this");
  r.add("periodScale", o.periodScale, R::positive(), "applied period = median fitted period x this");
  r.add("observedMm", o.observedMm, R::positive(), "a strand sample this close to a cover sample is observed ... (mm)");
  r.add("observedMaxDeg", o.observedMaxDeg, R::between(0, 90), "... when its tangent is within this of the cover's (degrees)");
  r.add("trimUnobservedTips", o.trimUnobservedTips, "curly strands end at their last observed sample");
  r.add("minObservedShare", o.minObservedShare, R::fraction(),
        "scalp-grown curly strands observed less than this are replaced by strands from other roots");
  r.add("phaseSamples", o.phaseSamples, R::between(1, 10000), "observed samples a short run's phase is averaged from");
  r.add("coverPull", o.coverPull, R::fraction(), "observed samples move this fraction towards their nearest cover sample");
  r.add("rampMm", o.rampMm, R::nonNegative(), "the curl radius ramps in over this arc length from the root (mm)");
  r.add("junctionFadeTurns", o.junctionFadeTurns, R::nonNegative(),
        "an unobserved run's helix meets the observed samples fading over this many turns (0 = off)");
  r.add("axisVoxelMm", o.axisVoxelMm, R::nonNegative(), "cell of the wisp-axis field of curly hair (mm; 0 = off)");
  r.add("axisTurnDeg", o.axisTurnDeg, R::between(0, 90), "the hair points' lean off the axis (degrees; 0 = atan(4 r / P))");
  r.add("axisMaxDensity", o.axisMaxDensity, R::nonNegative(),
        "curl-field cells up to this sample weight take the axis field");
}

void registerSynthesis(OptionRegistry& r, StrandSynthesisOptions& o) {
  Section s(r, "synthesis");
  r.add("ribbonDistanceMm", o.ribbonDistanceMm, R::positive(), "members this close (mean) to a centre join its ribbon (mm)");
  r.add("ribbonAngleDeg", o.ribbonAngleDeg, R::between(0, 180), "... and this parallel (degrees)");
  r.add("minWidthMm", o.minWidthMm, R::nonNegative(), "ribbon / wisp width at least (mm)");
  r.add("maxWidthMm", o.maxWidthMm, R::nonNegative(), "ribbon / wisp width at most (mm; --wisp-max-width)");
  r.add("thicknessMm", o.thicknessMm, R::nonNegative(), "wisp extent along the surface normal (mm)");
  r.add("connection.alpha", o.connection.alpha, R::nonNegative(), "smoothness weight of Eq. 3.7 (thesis: 5)");
  r.add("connection.positionWeight", o.connection.positionWeight, R::nonNegative(),
        "beta of the positional term (0 = plain Eq. 3.7)");
  r.add("maxTipExtension", o.maxTipExtension, R::atLeast(-1),
        "unmatched example samples kept after the last matched one (-1 = all; --tip-extension)");
  r.add("rootSnapMm", o.rootSnapMm, R::nonNegative(), "a wisp sample this close to the scalp can be its root (mm)");
  r.add("maxRootGapMm", o.maxRootGapMm, R::nonNegative(), "wisps / strands starting farther from the scalp are dropped (mm)");
  r.add("strandCount", o.strandCount, R::between(1, 2000000), "output strands (--strands)");
  r.addEnum("finalStrands", o.finalStrands,
            {{"from-scalp", FinalStrands::FromScalp}, {"across-wisps", FinalStrands::AcrossWisps}},
            "step 6: strands grown from the scalp through the flow field, or spread across the wisps");
  r.add("fieldVoxelMm", o.fieldVoxelMm, R::positive(), "from-scalp: flow field / hair volume cell (mm)");
  r.add("wispFieldWeight", o.wispFieldWeight, R::nonNegative(), "from-scalp: weight of wisp samples in the field ...");
  r.add("wispGapMm", o.wispGapMm, R::nonNegative(), "... where no captured sample lies this close (mm)");
  r.add("unclusteredFieldWeight", o.unclusteredFieldWeight, R::nonNegative(),
        "from-scalp: field weight of cover strands of no cluster");
  r.add("pointFieldWeight", o.pointFieldWeight, R::nonNegative(), "from-scalp: field weight of a captured hair point");
  r.add("headVoxelMm", o.headVoxelMm, R::positive(), "from-scalp: head signed-distance grid cell (mm)");
  r.add("orientReachMm", o.orientReachMm, R::nonNegative(),
        "from-scalp: unclustered covers take the sign of oriented samples this close (mm)");
  r.add("volumeRadiusMm", o.volumeRadiusMm, R::positive(), "from-scalp: hair volume = within this of a sample (mm) ...");
  r.add("fillDepthMm", o.fillDepthMm, R::nonNegative(), "... and up to this far beneath it towards the head centre (mm)");
  r.add("fillTowardsAxis", o.fillTowardsAxis, "below the head centre fill towards the vertical head axis");
  r.add("useHairVolume", o.useHairVolume, "strands stop at the hair volume (false: only at the length cap / the grid)");
  r.add("rootLiftMm", o.rootLiftMm, R::nonNegative(), "from-scalp: growth starts this far above the scalp (mm)");
  r.add("growStepMm", o.growStepMm, R::positive(), "from-scalp: integration step (mm)");
  r.add("maxStrandLengthMm", o.maxStrandLengthMm, R::positive(), "from-scalp: length cap (mm)");
  r.add("maxTurnDeg", o.maxTurnDeg, R::between(0, 180), "from-scalp: growth stops at a sharper turn per step (degrees)");
  r.add("minStrandLengthMm", o.minStrandLengthMm, R::nonNegative(), "from-scalp: shorter strands are dropped (mm)");
  r.add("samplesPerStrand", o.samplesPerStrand, R::between(2, 65535), "output samples per strand, at least ...");
  r.add("outputSpacingMm", o.outputSpacingMm, R::nonNegative(),
        "... and at most this far apart (mm; 0 = exactly samplesPerStrand)");
  r.add("coverStrandShare", o.coverStrandShare, R::fraction(), "from-scalp: up to this share of strands are cover-anchored");
  r.add("coverExtendTips", o.coverExtendTips, "cover-anchored: continue through the field beyond the cover's tip");
  r.add("coverExtendUncurledTips", o.coverExtendUncurledTips, "... straight / wavy hair always");
  r.add("coverJoinMm", o.coverJoinMm, R::nonNegative(),
        "cover-anchored strands not reaching the scalp join a rooted strand passing this close (mm) ...");
  r.add("coverJoinDeg", o.coverJoinDeg, R::between(0, 180), "... in about its direction (degrees)");
  r.add("headClearanceMm", o.headClearanceMm, R::nonNegative(), "output points are pushed at least this far out of the head (mm)");
  registerHelical(r, o.helical);
  r.add("rootEmergenceMm", o.rootEmergenceMm, R::nonNegative(),
        "from-scalp: the flow field this close to the scalp turns towards its normal (mm; 0 = off) ...");
  r.add("rootEmergenceWeight", o.rootEmergenceWeight, R::nonNegative(), "... by this weight at the scalp");
  r.add("observeUncurled", o.observeUncurled,
        "straight / wavy hair: curly hair's observation rule (tips end at the last observed sample)");
  r.add("seed", o.seed, R::any(), "synthesis seed (--seed)");
}

void registerSketch(OptionRegistry& r, SketchedExampleOptions& o) {
  Section s(r, "sketch");
  r.add("searchRadiusPx", o.searchRadiusPx, R::nonNegative(), "pixels around a stroke sample searched for cloud points");
  r.add("strokeStepPx", o.strokeStepPx, R::positive(), "strokes are resampled every this many pixels");
  r.add("smoothing.alpha", o.smoothing.alpha, R::nonNegative(), "smoothness weight of Eq. 3.7");
  r.add("smoothing.positionWeight", o.smoothing.positionWeight, R::nonNegative(), "positional weight beta");
  r.add("samples", o.samples, R::between(2, 65535), "samples per sketched example strand");
}

void registerSegmentation(OptionRegistry& r, HairSegmentationOptions& o) {
  Section s(r, "segmentation");
  r.add("minHeadDistanceMm", o.minHeadDistanceMm, R::nonNegative(), "skin band: closer to the head surface = body (mm)");
  r.add("maxHeadDistanceMm", o.maxHeadDistanceMm, R::positive(), "farther from the head = outlier (mm)");
  r.add("neighbourRadiusMm", o.neighbourRadiusMm, R::positive(), "density test radius (mm)");
  r.add("minNeighbours", o.minNeighbours, R::nonNegative(), "other points needed within neighbourRadiusMm");
  r.add("linkRadiusMm", o.linkRadiusMm, R::positive(), "connected-component link distance (mm)");
  r.add("minComponentPoints", o.minComponentPoints, R::nonNegative(), "smaller components are dropped");
  r.add("useOrientationCoherence", o.useOrientationCoherence, "test 4: orientation coherence (clouds with orientations)");
  r.add("coherenceRadiusMm", o.coherenceRadiusMm, R::positive(), "neighbours of the coherence test (mm)");
  r.add("minCoherence", o.minCoherence, R::fraction(), "mean |cos| to the neighbours' orientations (random: 0.5)");
  r.add("axialConeDeg", o.axialConeDeg, R::between(0, 90), "or: neighbours within this angle of the point's line ... (degrees)");
  r.add("minAxialNeighbours", o.minAxialNeighbours, R::nonNegative(), "... at least this many ...");
  r.add("minAxialCoherence", o.minAxialCoherence, R::fraction(), "... agree this much (mean |cos|)");
  r.add("scaleToSpacing", o.scaleToSpacing, "scale the radii with the cloud's point spacing");
  r.add("nominalSpacingMm", o.nominalSpacingMm, R::positive(), "the spacing the radii are meant for (mm)");
  r.add("spacingQuantile", o.spacingQuantile, R::fraction(), "quantile of the nearest-neighbour distances taken");
}

void registerOrientation(OptionRegistry& r, PointOrientationOptions& o) {
  Section s(r, "orientation");
  r.add("lineRadiusMm", o.lineRadiusMm, R::positive(), "neighbourhood radius of the PCA and the line fit (mm)");
  r.add("lineWidthMm", o.lineWidthMm, R::positive(), "Gaussian width of the line-fit score (mm)");
  r.add("lineBins", o.lineBins, R::between(2, 3600), "candidate directions over [0, pi)");
  {
    Section m(r, "map");
    registerOrientationMapOptions(r, o.map);
  }
  r.add("visibilityMm", o.visibilityMm, R::nonNegative(), "a point is seen when within this depth of the z-buffer (mm)");
  r.add("splatRadiusMm", o.splatRadiusMm, R::positive(), "footprint of a point / head vertex in the z-buffer (mm)");
  r.add("zBufferCellMm", o.zBufferCellMm, R::positive(), "z-buffer cell at the cloud's median depth (mm)");
  r.add("normalWeight", o.normalWeight, R::nonNegative(), "weight of 'perpendicular to the normal' (0 = off)");
  r.add("minMapConfidence", o.minMapConfidence, R::nonNegative(), "2-D confidences below this are ignored");
  r.add("smoothingIterations", o.smoothingIterations, R::between(0, 1000), "neighbour tensor smoothing passes (0 = off)");
  r.add("smoothingRadiusMm", o.smoothingRadiusMm, R::positive(), "radius of the tensor smoothing (mm)");
}

void registerCover(OptionRegistry& r, CoverStrandOptions& o) {
  Section s(r, "cover");
  r.add("fieldVoxelMm", o.fieldVoxelMm, R::positive(), "occupancy / head-distance / splatted field cell (mm)");
  r.add("pointFieldVoxelMm", o.pointFieldVoxelMm, R::nonNegative(), "cell of the point-based fine field (mm; 0 = splatted field)");
  r.add("pointFieldSigmaMm", o.pointFieldSigmaMm, R::positive(), "Gaussian width of the point-based field (mm)");
  r.add("occupancyRadiusMm", o.occupancyRadiusMm, R::positive(), "growth stays within this distance of a hair point (mm)");
  r.add("seedSpacingMm", o.seedSpacingMm, R::positive(), "one seed per cube of this size (mm)");
  r.add("stepMm", o.stepMm, R::positive(), "growth step (mm)");
  r.add("maxLengthMm", o.maxLengthMm, R::positive(), "length cap per growth direction (mm)");
  r.add("minLengthMm", o.minLengthMm, R::nonNegative(), "shorter strands are dropped (mm)");
  r.add("maxTurnDeg", o.maxTurnDeg, R::between(0, 180), "per-step turn limit (degrees)");
  r.add("headClearanceMm", o.headClearanceMm, R::nonNegative(), "keep this far outside the head (mm)");
  r.add("headBandMm", o.headBandMm, R::positive(), "head distance is resolved within this band of the head (mm)");
  r.add("diffuseField", o.diffuseField, "Laplace-fill the field between the points (slower)");
  r.add("maxMeanDistanceMm", o.maxMeanDistanceMm, R::positive(), "mean sample-to-nearest-hair-point distance limit (mm)");
  r.add("resampleTo", o.resampleTo, R::between(0, 65535), "samples per cover strand (0 = keep the steps)");
}

}  // namespace

void registerHeadFitOptions(OptionRegistry& r, HeadFitOptions& o) {
  r.add("skinMaxScalpWeight", o.skinMaxScalpWeight, R::fraction(), "faces with a larger mean scalp weight are scalp");
  r.add("surfaceSpacingMm", o.surfaceSpacingMm, R::positive(), "spacing of the head-surface samples (local mm)");
  r.add("estimateScale", o.estimateScale, "search and fit the head's scale (false: rigid)");
  r.add("minScale", o.minScale, R::positive(), "a fit whose scale is below this is rejected");
  r.add("maxScale", o.maxScale, R::positive(), "a fit whose scale is above this is rejected");
  r.add("minPairs", o.minPairs, R::atLeast(1), "fewer skin pairs: the head is not in the cloud (error)");
  r.add("sdfVoxelMm", o.sdfVoxelMm, R::positive(), "voxel of the tabulated local signed distance (local mm)");
  r.add("sdfMarginMm", o.sdfMarginMm, R::nonNegative(), "the table extends this far beyond the head's box (local mm)");
  r.add("searchPoints", o.searchPoints, R::atLeast(1), "cloud points scored per grid candidate");
  r.add("insidePenalty", o.insidePenalty, R::nonNegative(), "score of a point deeper than tau inside the head");
  r.add("hairAboveCrownMm", o.hairAboveCrownMm, R::nonNegative(), "top-aligned base: assumed hair thickness above the crown (mm)");
  r.add("searchTranslationMm", o.searchTranslationMm, R::nonNegative(), "+- translation range around each base (mm)");
  r.add("searchStepMm", o.searchStepMm, R::positive(), "translation grid step (mm)");
  r.add("searchAngles", o.searchAngles, R::between(0, 100), "yaw and pitch in {-n..n} x searchAngleStepDeg");
  r.add("searchAngleStepDeg", o.searchAngleStepDeg, R::nonNegative(), "angle grid step (degrees)");
  r.add("searchScales", o.searchScales, R::between(0, 100), "scale in 1 + {-n..n} x searchScaleStep");
  r.add("searchScaleStep", o.searchScaleStep, R::nonNegative(), "scale grid step");
  r.add("searchTauMm", o.searchTauMm, R::positive(), "score truncation of the grid search (mm)");
  r.add("searchKeep", o.searchKeep, R::between(1, 10000), "distinct grid candidates refined");
  r.add("refinePoints", o.refinePoints, R::atLeast(1), "cloud points of the short ICP and of the fine score");
  r.add("coarseIterations", o.coarseIterations, R::between(0, 10000), "ICP iterations per candidate");
  r.add("refineTauMm", o.refineTauMm, R::positive(), "truncation of the fine score that ranks the candidates (mm)");
  r.add("compassTauMm", o.compassTauMm, R::positive(), "first truncation of the compass search (mm)");
  r.add("refineMinStepMm", o.refineMinStepMm, R::positive(), "the compass search stops below this step (mm)");
  r.add("refinedStarts", o.refinedStarts, R::between(0, 1000), "best pattern-search results refined by ICP");
  r.add("trimFraction", o.trimFraction, R::between(0, 0.99), "worst share of the capped skin pairs dropped per iteration");
  r.add("samplePoints", o.samplePoints, R::nonNegative(), "cloud points used (0 = all)");
  r.add("iterations", o.iterations, R::between(0, 10000), "maximum ICP iterations");
  r.add("icpInitialPairDistanceMm", o.icpInitialPairDistanceMm, R::positive(), "pair distance cap at the first ICP iteration (mm)");
  r.add("finalPairDistanceMm", o.finalPairDistanceMm, R::positive(), "pair distance cap reached after capShrinkIterations (mm)");
  r.add("capShrinkIterations", o.capShrinkIterations, R::between(0, 10000), "iterations over which the cap shrinks");
  r.add("balanceRatio", o.balanceRatio, R::nonNegative(), "outside skin pairs kept per inside skin pair (0 = off)");
  r.add("icpScoreTolerance", o.icpScoreTolerance, R::fraction(), "the ICP result is kept unless its fine score is this much lower");
  r.add("oneSidedHair", o.oneSidedHair, "scalp pairs inside the head join the ICP");
  r.add("convergenceMm", o.convergenceMm, R::nonNegative(), "stop when no corner of the head's box moves more (mm)");
}

void registerCaptureOptions(OptionRegistry& r, CaptureOptions& o) {
  r.add("seed", o.seed, R::any(), "capture seed (--seed)");
  r.add("sketchReplaces", o.sketchReplaces, "sketched examples replace the databases (false: join; --sketch-joins)");
  {
    Section s(r, "voteExamples");
    registerSubsampling(r, o.voteExamples);
  }
  registerSelection(r, o.selection);
  registerVoting(r, o.voting);
  registerSynthesis(r, o.synthesis);
  registerSketch(r, o.sketch);
  {
    Section s(r, "headFit");
    registerHeadFitOptions(r, o.headFit);
  }
  registerSegmentation(r, o.segmentation);
  registerOrientation(r, o.orientation);
  registerCover(r, o.cover);
}

}  // namespace hairdig
