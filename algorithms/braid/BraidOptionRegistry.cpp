#include "algorithms/braid/BraidOptionRegistry.h"

#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/common/OptionRegistry.h"
#include "algorithms/common/StrandGrowerOptionRegistry.h"

namespace hairdig {
namespace {

using R = OptionRange;
using Section = OptionRegistry::Section;

void registerScaleCheck(OptionRegistry& r, ScaleLineCheckOptions& o) {
  Section s(r, "scaleCheck");
  r.add("minLengthMm", o.minLengthMm, R::nonNegative(), "shorter scale lines count as zero length (mm)");
  r.add("maxSurfaceDistanceMm", o.maxSurfaceDistanceMm, R::positive(), "line endpoints must lie within this of a scan point (mm)");
  r.add("maxAbsCos", o.maxAbsCos, R::fraction(), "|cos| between line directions above this is rejected");
}

void registerFit(OptionRegistry& r, PatchFitOptions& o) {
  Section s(r, "fit");
  r.add("starts", o.starts, R::between(1, 10000), "random starts per patch (thesis: 100; --starts)");
  r.add("rigidIterations", o.rigidIterations, R::between(0, 10000), "rigid ICP iterations (thesis: 30)");
  r.add("nonRigidIterations", o.nonRigidIterations, R::between(0, 10000), "non-rigid ICP iterations (thesis: 30)");
  r.add("alpha", o.alpha, R::nonNegative(), "orientation weight of Eq. 4.2 (thesis: 100)");
  r.add("startAxisConeDeg", o.startAxisConeDeg, R::between(0, 180),
        "start quaternions put the patch's y axis within this of the hair orientation (>= 90 = any)");
  r.add("maxStartDraws", o.maxStartDraws, R::between(1, 100000), "redraws before the last drawn quaternion is taken");
  r.add("scaleJitter", o.scaleJitter, R::between(0, 0.99), "initial scale in [1 - j, 1 + j] x the estimate");
  r.add("trimDistanceMm", o.trimDistanceMm, R::positive(), "correspondences farther than this are rejected (mm)");
  r.add("samplePoints", o.samplePoints, R::between(1, 1000000), "patch surface samples used by ICP");
  r.add("matchNeighbors", o.matchNeighbors, R::between(1, 1000),
        "of this many closest scan points, the one of least Eq. 4.2 distance (1 = the closest)");
  r.add("normalMinCos", o.normalMinCos, R::between(-2, 1),
        "with scan normals, a correspondence needs cos(scan normal, patch normal) >= this (< -1 = off)");
  r.add("deformationNodes", o.deformationNodes, R::between(2, 1000), "non-rigid: affine nodes along the patch's y axis");
  r.add("smoothWeight", o.smoothWeight, R::nonNegative(), "non-rigid: ED smoothness weight (relative)");
  r.add("rigidityWeight", o.rigidityWeight, R::nonNegative(), "non-rigid: weight keeping node affines near the identity");
  r.add("keepCandidates", o.keepCandidates, R::between(1, 100000), "best distinct fits kept per patch");
  r.add("distinctFraction", o.distinctFraction, R::nonNegative(), "fits closer than this x scaled period are duplicates");
  r.add("maxCandidateError", o.maxCandidateError, R::positive(), "fits with a larger error are never candidates (mm^2)");
  r.add("candidateErrorRatio", o.candidateErrorRatio, R::atLeast(1), "candidates need error <= ratio x the best error");
  r.add("tailCandidateErrorRatio", o.tailCandidateErrorRatio, R::atLeast(1), "the same for tail patches");
  r.add("typeErrorRatio", o.typeErrorRatio, R::atLeast(1), "types whose best error is <= ratio x the best compete");
  r.add("propagationRounds", o.propagationRounds, R::between(0, 1000), "rounds of shifted restarts from good fits (0 = off)");
  r.add("propagationFrontier", o.propagationFrontier, R::between(1, 100000), "at most this many fits restart per round");
  r.add("propagationShift", o.propagationShift, R::nonNegative(), "shift along the fitted axis, in scaled periods");
  r.add("propagationScaleStep", o.propagationScaleStep, R::between(0, 0.99),
        "shifted restarts also try the cross-section scale x (1 -+ step) (0 = off)");
}

void registerStructure(OptionRegistry& r, BraidStructureOptions& o) {
  Section s(r, "structure");
  r.add("alpha", o.alpha, R::nonNegative(), "orientation weight of the Eq. 4.2 distance");
  r.add("coverThreshold", o.coverThreshold, R::positive(), "Eq. 4.2 distance under which a patch covers a point (mm^2)");
  r.add("uncoveredCost", o.uncoveredCost, R::nonNegative(), "E_d of a label that does not cover the point (Eq. 4.4: 100)");
  r.add("smoothCost", o.smoothCost, R::nonNegative(), "E_s for different labels (Eq. 4.5: 100)");
  r.add("pointWeight", o.pointWeight, R::nonNegative(), "weight of the point's own distance term in E_d");
  r.add("neighbors", o.neighbors, R::between(1, 1000), "k nearest neighbours for E_s");
  r.add("neighborRadiusMm", o.neighborRadiusMm, R::positive(), "neighbours farther apart get no E_s term (mm)");
  r.add("neighborMaxAngleDeg", o.neighborMaxAngleDeg, R::between(0, 180),
        "neighbours whose orientations differ more get no E_s term (degrees)");
  r.add("minLabelPoints", o.minLabelPoints, R::nonNegative(), "a label must own this many points to select its patch");
  r.add("duplicateFraction", o.duplicateFraction, R::nonNegative(),
        "of two selected patches closer than this x their period, the smaller is dropped");
  r.add("minAdjacentEdges", o.minAdjacentEdges, R::between(1, 1000000), "label edges making two selected patches adjacent");
  r.add("chainErrorRatio", o.chainErrorRatio, R::atLeast(1), "braids whose mean patch error exceeds ratio x the best are dropped");
  r.add("trimDistanceMm", o.trimDistanceMm, R::nonNegative(), "centerline ends without a covered point this close are trimmed (mm)");
  r.add("smoothingPasses", o.smoothingPasses, R::between(0, 10000), "Laplacian passes on the connected centerlines");
  r.add("tubeSides", o.tubeSides, R::between(3, 1000), "ring vertices of the output tubes");
  r.add("tubeIcpIterations", o.tubeIcpIterations, R::between(0, 10000), "non-rigid ICP iterations of the tube surface (0 = off)");
  r.add("tubeIcpSmoothingMm", o.tubeIcpSmoothingMm, R::positive(), "Gaussian sigma of the tube ICP displacement field (mm)");
  r.add("expansion.maxCycles", o.expansion.maxCycles, R::between(1, 1000), "passes of alpha-expansion over all labels");
}

void registerStrands(OptionRegistry& r, BraidStrandOptions& o) {
  Section s(r, "strands");
  r.add("strands", o.strands, R::between(1, 1000000), "roots sampled (--strands)");
  r.add("coarseVoxelMm", o.coarseVoxelMm, R::positive(), "cell of the field over the whole hair (mm)");
  r.add("braidVoxelMm", o.braidVoxelMm, R::positive(), "cell of the field over the braid region (thesis 4.6: 1 mm)");
  r.add("braidPaddingMm", o.braidPaddingMm, R::nonNegative(), "braid region = tube bounds + this (mm)");
  r.add("occupancyRadiusMm", o.occupancyRadiusMm, R::positive(), "growth stays within this of a scan point (mm)");
  r.add("rootMaxDistanceMm", o.rootMaxDistanceMm, R::positive(), "roots need a scan point this close (mm)");
  r.add("tubeEntryFraction", o.tubeEntryFraction, R::positive(), "a strand enters a tube within this x radius of its centerline");
  r.add("snapDistanceMm", o.snapDistanceMm, R::nonNegative(), "a strand ending this close to a tube's first half is led into it (mm)");
  r.add("tubeRhoMax", o.tubeRhoMax, R::fraction(), "cross-section coordinates are clamped to this radius fraction");
  r.add("startExtensionMm", o.startExtensionMm, R::nonNegative(), "tubes are extended this far before their start (mm)");
  r.add("endExtensionMm", o.endExtensionMm, R::nonNegative(), "and at most this far beyond their end (mm) while ...");
  r.add("extensionSupportMm", o.extensionSupportMm, R::positive(), "... a scan point lies within this of the extension (mm)");
  r.add("fuzzMm", o.fuzzMm, R::nonNegative(), "fuzziness amplitude outside the tubes (mm)");
  r.add("braidFuzzMm", o.braidFuzzMm, R::nonNegative(), "fuzziness amplitude inside the tubes (mm)");
  {
    Section g(r, "grow");
    registerStrandGrowerOptions(r, o.grow);
  }
  r.add("analyticDefaultHead", o.analyticDefaultHead, "the default head's analytic SDF instead of the mesh distance");
}

}  // namespace

void registerBraidOptions(OptionRegistry& r, BraidOptions& o) {
  r.add("seed", o.seed, R::any(), "random seed of the fits and the strands (--seed)");
  r.add("tailPatches", o.tailPatches, "add a tail patch per patch, section 4.4 (--no-tails)");
  r.add("scaleFactor", o.scaleFactor, R::between(0.2, 5), "multiplies the scale-line estimate (--scale-factor)");
  r.add("braidEvidenceRatio", o.braidEvidenceRatio, R::positive(),
        "braid test: patch orientation term <= this x the straight-hair term");
  r.add("singleType", o.singleType, "only the best-fitting braid type enters the structure analysis");
  r.add("polishRounds", o.polishRounds, R::between(0, 100), "ICP restarts of every candidate from its own pose");
  r.add("polishScaleStep", o.polishScaleStep, R::between(0, 0.99), "polish rounds also try the cross-section scale x (1 -+ step)");
  r.add("calibrateScale", o.calibrateScale, "calibrate the scale per type by refitting with the calibration factors");
  r.add("calibrationFits", o.calibrationFits, R::between(1, 1000), "best distinct fits per type that probe the scale");
  r.add("calibrationErrorRatio", o.calibrationErrorRatio, R::atLeast(1),
        "only fits within this ratio of the type's best error probe the scale");
  registerScaleCheck(r, o.scaleCheck);
  registerFit(r, o.fit);
  registerStructure(r, o.structure);
  registerStrands(r, o.strands);
  r.add("synthesizeStrands", o.synthesizeStrands, "synthesise strands after the structure analysis (--no-strands)");
}

}  // namespace hairdig
