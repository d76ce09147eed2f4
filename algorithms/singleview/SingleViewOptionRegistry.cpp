#include "algorithms/singleview/SingleViewOptionRegistry.h"

#include "algorithms/common/OptionRegistry.h"
#include "algorithms/common/StrandGrowerOptionRegistry.h"
#include "algorithms/common/OrientationMapOptionRegistry.h"
#include "algorithms/singleview/SingleViewPipeline.h"

namespace hairdig {
namespace {

using R = OptionRange;
using Section = OptionRegistry::Section;

void registerAlignment(OptionRegistry& r, HeadAlignmentOptions& o) {
  Section s(r, "alignment");
  r.add("fovYDeg", o.fovYDeg, R::between(1, 170), "assumed vertical field of view of the photo (degrees)");
  r.add("eyeMidpointMm.x", o.eyeMidpointMm.x(), R::any(), "standard head: midpoint of the eye centres, x (mm)");
  r.add("eyeMidpointMm.y", o.eyeMidpointMm.y(), R::any(), "standard head: midpoint of the eye centres, y (mm)");
  r.add("eyeMidpointMm.z", o.eyeMidpointMm.z(), R::any(), "standard head: midpoint of the eye centres, z (mm)");
  r.add("eyeDistanceMm", o.eyeDistanceMm, R::positive(), "standard head: distance between the eye centres (mm)");
  r.add("minFaceFraction", o.minFaceFraction, R::between(0.01, 1),
        "smallest face searched, as a fraction of the image height");
}

void registerRetrieval(OptionRegistry& r, StrokeRetrievalOptions& o) {
  Section s(r, "retrieval");
  r.add("strokeSamples", o.strokeSamples, R::between(2, 1000), "samples of a stroke in Eq. 5.1");
  r.add("pointToSegment", o.pointToSegment, "distance to the projected polyline (true) or to its vertices");
  r.add("reverseWeight", o.reverseWeight, R::nonNegative(), "weight of the strand-to-stroke sum (0 = Eq. 5.1 alone)");
  r.add("reverseInsideImage", o.reverseInsideImage,
        "the reverse sum runs over strand vertices projecting inside the photo only");
  r.add("orientationWeightPx", o.orientationWeightPx, R::nonNegative(),
        "px added per stroke sample times (1 - |cos|) to the nearest segment (0 = off)");
  r.add("prePassStep", o.prePassStep, R::any(), "sparse pre-pass over every n-th strand for the pruning bound (<= 1 = off)");
  r.add("consistencyWeight", o.consistencyWeight, R::nonNegative(),
        "weight of the other strokes' mean normalised cost (0 = every stroke on its own)");
  r.add("candidateSlack", o.candidateSlack, R::nonNegative(), "candidates: normalised cost <= 1 + slack");
  r.add("consistencyCap", o.consistencyCap, R::positive(), "normalised costs are truncated here");
  r.add("consistencyFloorPx", o.consistencyFloorPx, R::nonNegative(), "px per sample added to costs before normalising");
  r.add("coverageWeight", o.coverageWeight, R::nonNegative(),
        "weight of the mask coverage term (empty hair cells + spill; 0 = strokes alone)");
  r.add("coverageCellPx", o.coverageCellPx, R::between(1, 4096), "mask cell of the coverage term (px)");
  r.add("visibleStrandsOnly", o.visibleStrandsOnly, "strokes match only strand parts in front of the head");
  r.add("occlusionMarginMm", o.occlusionMarginMm, R::nonNegative(),
        "visibleStrandsOnly: points this far behind the head's surface are hidden (mm)");
}

void registerCombination(OptionRegistry& r, HairstyleCombinationOptions& o) {
  Section s(r, "combination");
  r.add("voxelMm", o.voxelMm, R::positive(), "combination grid cell (mm)");
  r.add("tau", o.tau, R::between(-1, 1), "compatibility threshold of Eq. 5.5 (dot product)");
  r.add("compatibleCost", o.compatibleCost, R::nonNegative(), "Eq. 5.5 cost of compatible neighbouring labels");
  r.add("incompatibleCost", o.incompatibleCost, R::nonNegative(), "Eq. 5.5 cost of incompatible neighbouring labels");
  r.add("dataWeight", o.dataWeight, R::nonNegative(), "weight of Eq. 5.4 per mm of distance");
  r.add("volumeWeight", o.volumeWeight, R::nonNegative(), "weight of the volume agreement in the data term (0 = off)");
  r.add("dataCapMm", o.dataCapMm, R::positive(), "Eq. 5.4 distance cap of the consensus data term (mm)");
  r.add("consensusWeight", o.consensusWeight, R::nonNegative(),
        "data cost per px of consensus cost above the best label's (0 = Eq. 5.4 alone)");
  r.add("consensusExcessCapPx", o.consensusExcessCapPx, R::nonNegative(),
        "cap of one stroke's excess over the best label's cost (px per stroke sample)");
  r.add("consensusNearMm", o.consensusNearMm, R::nonNegative(),
        "the consensus term is off within this distance of every stroke's best strand (mm)");
  r.add("ownershipMm", o.ownershipMm, R::nonNegative(), "a stroke owns the cells within this distance of its best strand (mm)");
  r.add("ownershipCost", o.ownershipCost, R::nonNegative(),
        "data cost of another example's label in a cell a stroke owns (0 = no ownership)");
  r.add("occupancyDilation", o.occupancyDilation, R::between(0, 64), "cells added around each example's strands");
  r.add("maxCycles", o.maxCycles, R::between(1, 1000), "alpha-expansion passes");
  r.add("activeMarginCells", o.activeMarginCells, R::between(0, 1000),
        "the MRF covers cells within this many cells of some label's hair volume");
  r.add("occupancyVote", o.occupancyVote, R::fraction(),
        "keep a cell of the label's volume only if this share of all labels' volumes hold it (0 = off)");
}

void registerMask(OptionRegistry& r, HairMaskOptions& o) {
  Section s(r, "mask");
  r.add("iterations", o.iterations, R::between(1, 100), "GrabCut iterations");
  r.add("bandPx", o.bandPx, R::between(0, 1000), "uncertain band on each side of the probable hair (px)");
  r.add("hairSplatPx", o.hairSplatPx, R::between(0, 1000), "closing radius of H_c's projected segments (px)");
  r.add("strokeWidthPx", o.strokeWidthPx, R::nonNegative(), "definite-hair line under each guide stroke (px)");
  r.add("faceCoreTopMm", o.faceCoreTopMm, R::any(), "face core: below this head-local y (mm)");
  r.add("faceCoreBottomMm", o.faceCoreBottomMm, R::any(), "face core: above this head-local y (mm)");
  r.add("faceCoreHalfWidthMm", o.faceCoreHalfWidthMm, R::nonNegative(), "face core: within this head-local |x| (mm)");
  r.add("faceCoreFrontMm", o.faceCoreFrontMm, R::any(), "face core: in front of this head-local z (mm)");
  r.add("faceCoreMinFacing", o.faceCoreMinFacing, R::between(-1, 1),
        "face core: cos(normal, direction to the camera) above this");
  r.add("eyeRadiusFraction", o.eyeRadiusFraction, R::nonNegative(),
        "detected eyes: background disc radius x eye distance");
  r.add("strokeColourBinSize", o.strokeColourBinSize, R::between(0, 256),
        "probable hair in Lab colours no stroke shows becomes probable background: bin size (0 = off)");
  r.add("strokeColourBinRadius", o.strokeColourBinRadius, R::between(0, 256), "... colour bins around each stroke colour kept");
  r.add("strokeColourMinShare", o.strokeColourMinShare, R::fraction(),
        "... a stroke colour is a bin with at least this share of the pixels under the strokes");
  r.add("minStrokeColourPixels", o.minStrokeColourPixels, R::between(0, 100000),
        "... applied only with at least this many pixels under the strokes");
}

void registerVolumeFit(OptionRegistry& r, SilhouetteVolumeFitOptions& o) {
  Section s(r, "volume");
  r.add("sectors", o.sectors, R::between(3, 10000), "angular sectors around the projected head centre");
  r.add("smoothingDeg", o.smoothingDeg, R::nonNegative(), "Gaussian sigma of the offsets over sectors (degrees)");
  r.add("quantile", o.quantile, R::fraction(), "a sector's outer radius: this quantile of its pixels' radii");
  r.add("marginPx", o.marginPx, R::nonNegative(), "the target radius stays this far inside the mask's (px)");
  r.add("minShortfallPx", o.minShortfallPx, R::nonNegative(), "sectors short of the target by less are left alone (px)");
  r.add("maxOffsetMm", o.maxOffsetMm, R::nonNegative(), "largest total outward offset (mm)");
  r.add("rampMm", o.rampMm, R::nonNegative(), "the offset grows from 0 at the root to full at this arc length (mm)");
  r.add("radialPower", o.radialPower, R::nonNegative(),
        "a point moves by (its radius / its sector's outer radius)^radialPower of the offset");
  r.add("maxRadiusMm", o.maxRadiusMm, R::positive(), "only hair within this of the head centre is fitted (mm)");
  r.add("falloffMm", o.falloffMm, R::nonNegative(), "the move fades out over this beyond maxRadiusMm (mm)");
  r.add("iterations", o.iterations, R::between(0, 100), "measure / move rounds");
  r.add("minPixels", o.minPixels, R::nonNegative(), "a sector needs this many mask and projection pixels");
  r.add("borderPx", o.borderPx, R::nonNegative(), "sectors this close to the image border are skipped (px)");
  r.add("clearanceMm", o.clearanceMm, R::nonNegative(), "moved points keep this far outside the head (mm)");
  r.add("lineWidthPx", o.lineWidthPx, R::between(1, 100), "width of the rasterised strand segments (px)");
  r.add("preserveLength", o.preserveLength, "re-sample moved strands to their original arc length and point count");
}

void registerDepthFit(OptionRegistry& r, DepthSilhouetteFitOptions& o) {
  Section s(r, "depth");
  r.add("clearanceMm", o.clearanceMm, R::nonNegative(), "re-routed points lie this far in front of the head/body (mm)");
  r.add("occlusionMarginMm", o.occlusionMarginMm, R::nonNegative(),
        "a point this far behind the head surface counts as hidden (mm)");
  r.add("maxMoveMm", o.maxMoveMm, R::nonNegative(), "strands needing a larger forward move are not re-routed (mm)");
  r.add("rampMm", o.rampMm, R::nonNegative(), "arc length before the first target over which the move grows (mm)");
  r.add("coverDilatePx", o.coverDilatePx, R::between(0, 100), "dilation of the visible projection (px)");
  r.add("lineWidthPx", o.lineWidthPx, R::between(1, 100), "width of the rasterised strand segments (px)");
  r.add("minGainPx", o.minGainPx, R::nonNegative(), "a strand is re-routed only if it newly covers this many pixels");
  r.add("minRegionCover", o.minRegionCover, R::fraction(),
        "re-routed strands must together cover this share of their uncovered region");
  r.add("maxOrientationErrorDeg", o.maxOrientationErrorDeg, R::between(0, 90),
        "strands whose targets run more than this across the photo's strands stay (degrees; 0 = off)");
}

void registerCutting(OptionRegistry& r, StrandCutterOptions& o) {
  Section s(r, "cutting");
  r.add("tolerancePx", o.tolerancePx, R::between(0, 1000), "mask dilation before the test (px)");
  r.add("outsideRun", o.outsideRun, R::between(1, 1000), "consecutive outside points that make a cut");
  r.add("lengthVariation", o.lengthVariation, R::fraction(),
        "a cut strand keeps (1 - u * this) of its inside part, u ~ U[0,1)");
  r.add("minLengthMm", o.minLengthMm, R::nonNegative(), "shorter strands are removed (mm)");
  r.add("removeOutsideRoots", o.removeOutsideRoots,
        "strands rooted outside the mask are removed (false: cut from their first inside point)");
  r.add("keepOutsideImage", o.keepOutsideImage, "points projecting beyond the image border count as inside");
  r.add("occlusionMarginMm", o.occlusionMarginMm, R::nonNegative(),
        "a point this far behind the head surface counts as hidden (mm)");
  r.add("seed", o.seed, R::any(), "seed of the length variation");
}

void registerShapes(OptionRegistry& r, StrandShapeOptions& o) {
  Section s(r, "shapes");
  r.add("clusters", o.clusters, R::between(1, 100000), "k-means clusters (thesis: 300)");
  r.add("kmeansIterations", o.kmeansIterations, R::between(0, 1000), "Lloyd iterations");
  r.add("featurePoints", o.featurePoints, R::between(2, 1000), "samples per strand in the clustering feature");
  {
    Section h(r, "helix");
    r.add("segments", o.helix.segments, R::between(1, 100), "helical pieces of the piecewise helix");
    r.add("maxIterations", o.helix.maxIterations, R::between(0, 10000), "Levenberg-Marquardt iterations");
    r.add("depthWeight", o.helix.depthWeight, R::nonNegative(), "px per mm of depth deviation from the input strand");
    r.add("curvatureWeight", o.helix.curvatureWeight, R::nonNegative(),
          "px per (1/mm) of curvature / torsion (regulariser)");
  }
  r.add("icpIterations", o.icpIterations, R::between(0, 10000), "non-rigid ICP iterations (thesis: 40)");
  r.add("icpSmoothness", o.icpSmoothness, R::nonNegative(), "weight of the Laplacian detail term in the ICP solve");
  r.add("skinningBones", o.skinningBones, R::between(1, 64), "closest bones blended per sample (thesis: 4)");
  r.add("rootFadePoints", o.rootFadePoints, R::nonNegative(), "samples over which the displacement fades in from the root");
  r.add("seed", o.seed, R::any(), "k-means seed");
}

void registerStrokeCheck(OptionRegistry& r, StrokeCheckOptions& o) {
  Section s(r, "strokeCheck");
  r.add("samples", o.samples, R::between(2, 1000), "points per guide stroke checked against the strands");
  r.add("searchRadiusPx", o.searchRadiusPx, R::positive(), "a strand farther than this from a sample does not count (px)");
  r.add("maxDistancePx", o.maxDistancePx, R::nonNegative(), "mean distance of a followed stroke at most (px)");
  r.add("maxAngleDeg", o.maxAngleDeg, R::between(0, 90), "mean angle of a followed stroke at most (degrees)");
  r.add("minCoverage", o.minCoverage, R::fraction(), "share of the samples with a strand within searchRadiusPx at least");
}

}  // namespace

void registerStrandDeformationOptions(OptionRegistry& r, StrandDeformationOptions& o) {
  r.add("alpha1", o.alpha1, R::nonNegative(), "orientation weight of Eq. 5.6");
  r.add("alpha2", o.alpha2, R::nonNegative(), "curvature weight of Eq. 5.6");
  r.add("iterations", o.iterations, R::between(0, 100000), "gradual deformation steps (thesis: 100)");
  r.add("rootWeight", o.rootWeight, R::nonNegative(), "weight holding the root's projection in place");
  r.add("positionWeight", o.positionWeight, R::nonNegative(), "weight of the position term |p_i - pbar_i|^2 (Eq. 5.6: 1)");
  r.add("anchorToInitial", o.anchorToInitial, "pbar = positions before the deformation (false: before each step)");
  r.add("minConfidence", o.minConfidence, R::fraction(), "map pixels below this confidence give no orientation pull");
}

void registerSingleViewOptions(OptionRegistry& r, SingleViewOptions& o) {
  r.add("strands", o.strands, R::between(1, 200000), "strands grown from the scalp for H_c (--strands)");
  r.add("seed", o.seed, R::any(), "random seed (--seed)");
  registerAlignment(r, o.alignment);
  registerRetrieval(r, o.retrieval);
  registerCombination(r, o.combination);
  {
    Section s(r, "growth");
    registerStrandGrowerOptions(r, o.growth);
  }
  registerMask(r, o.mask);
  {
    Section s(r, "orientation");
    registerOrientationMapOptions(r, o.orientation);
  }
  r.add("volumeFit", o.volumeFit, "move H_c outward to the mask's silhouette before cutting (--no-volume-fit)");
  registerVolumeFit(r, o.volume);
  r.add("depthFit", o.depthFit, "re-route hidden strands in front of the body where the mask shows hair (--no-depth-fit)");
  registerDepthFit(r, o.depth);
  r.add("cut", o.cut, "5.3.3 cutting to the mask (--no-cut)");
  registerCutting(r, o.cutting);
  r.add("extendTips", o.extendTips, "grow strands whose tips end inside the mask on to its outline (--no-tip-extension)");
  {
    Section s(r, "tipExtension");
    TipExtensionOptions& t = o.tipExtension;
    r.add("stepMm", t.stepMm, R::positive(), "length of one added segment (mm)");
    r.add("maxExtensionMm", t.maxExtensionMm, R::nonNegative(), "most a strand grows (mm)");
    r.add("marginPx", t.marginPx, R::nonNegative(), "tips closer than this to the mask's outline stay (px)");
    r.add("minConfidence", t.minConfidence, R::fraction(), "orientation confidence below which a strand keeps its direction");
    r.add("maxTurnDeg", t.maxTurnDeg, R::between(0, 90), "sharpest turn per step towards the photo's orientation (deg)");
  }
  r.add("deform", o.deform, "5.4.1 orientation deformation, Eq. 5.6 (--no-deform)");
  r.add("deformHiddenRoots", o.deformHiddenRoots, "also deform strands whose root is hidden");
  {
    Section s(r, "deformation");
    registerStrandDeformationOptions(r, o.deformation);
  }
  r.add("refineShapes", o.refineShapes, "5.4.2-5.4.3 helix fitting, ICP and skinning (--no-shapes)");
  registerShapes(r, o.shapes);
  r.add("keepVisibleProjection", o.keepVisibleProjection, "the shape stage changes only the depth of visible strands");
  r.add("refineHiddenRoots", o.refineHiddenRoots, "strands whose root is hidden go through the shape stage too");
  r.add("shapeMaxMoveMm", o.shapeMaxMoveMm, R::nonNegative(),
        "the shape stage moves no point further than this (mm, 0 = unlimited)");
  r.add("alignFront", o.alignFront, "deform the strands in view once more towards the photo's map (--no-front-align)");
  r.add("frontMinPixels", o.frontMinPixels, R::nonNegative(), "front strands are front-most at >= this many pixels");
  {
    Section s(r, "frontAlignment");
    registerStrandDeformationOptions(r, o.frontAlignment);
  }
  r.add("frontFineMap", o.frontFineMap, "front alignment uses the finer frontOrientation map (false: orientation's)");
  {
    Section s(r, "frontOrientation");
    registerOrientationMapOptions(r, o.frontOrientation);
  }
  r.add("recutFinal", o.recutFinal, "apply the cut once more to the final strands");
  r.add("depthFitFinal", o.depthFitFinal, "apply the depth fit once more to the final strands, before the re-cut");
  registerStrokeCheck(r, o.strokeCheck);
}

}  // namespace hairdig
