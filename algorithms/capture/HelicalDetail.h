// HelicalDetail: curls of the captured hair carried into the parts of the final strands that no
// capture saw. The thesis' examples are piecewise helical rods (Super-Helices, Sec. 3.3) and its
// strands are synthesised from the matched examples, so hidden parts inherit the curls; the final
// strands here grow through a gridded, diffused flow field (StrandSynthesis step 6), which averages
// curls of different phase into their axis, so a field-grown hidden part runs far off the true
// tangents of curly hair.
//  1. estimateHelixShape: a helix (axis = least-variance direction of the tangents, Kasa circle fit
//     across it, axial advance linear in the unwrapped angle) is fitted to every cover strand; the
//     hair is curly when enough of them fit with one handedness; radius and period are medians.
//  2. recurlStrand: observed samples (near the captured data) keep their positions; the axis of
//     each observed / unobserved run is its own moving average over one helix turn (shrunk
//     symmetrically at the run's ends); a frame is parallel-transported along the all-sample
//     moving average; an observed sample's phase is the angle of its offset from the axis in that
//     frame; every unobserved run becomes axis + helix of the estimated radius / period /
//     handedness, its phase continued from the adjacent observed run (the tip side first, so the
//     hidden part towards the root continues the visible curl; samples half a turn to a turn from
//     the junction), a random phase when the strand has no observed sample; the radius ramps in from
//     the root (the root stays on the scalp). Junction blend (junctionFadeTurns): a run's axis ends on
//     the grown path (its window shrinks to nothing there), so the helix would start up to a radius
//     from the observed sample next to it; the offset between that sample and the helix continued to
//     it fades over a turn from each end.
//  3. turnToWispAxes (used by StrandSynthesis for the flow field of the hidden parts): a scan sees
//     the outer half of every turn, whose tangents lean off the wisp axis about the outward normal
//     by atan(2 pi r / P |sin theta|), atan(4 r / P) on average, against the handedness; turned
//     back, the hair points' orientations estimate the wisp axes, which the diffused curl field
//     would otherwise steer the hidden parts away from.
//  4. CoverObservation (beyond the thesis): a strand sample is observed when it lies within
//     observedMm of a cover sample and runs along that cover (observedMaxDeg); StrandSynthesis cuts
//     curly strands after their last observed sample (trimUnobservedTips) and replaces scalp-grown
//     ones with less than minObservedShare observed (fewer strands where no capture constrains them).
//     Why: the hidden interior is where the output is least precise, and the matched examples'
//     wisps give no better interior axes there than the covers do.
// Limits: the period is the covers' (longer than the truth's: the scan sees short pieces of each
// curl and a cover joins several across the hidden half-turns, see CoverStrandGrower). The hidden
// parts' axes matter more than their phase. Measurements behind these choices and the defaults:
// docs/experiments.md (HelicalDetail; probes CurlyOracleProbe.* of the experiments program).
#pragma once

#include "algorithms/common/KdTree.h"
#include "model/Hairstyle.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace hairdig {

struct HelicalDetailOptions {
  bool enabled = true;            // false: final strands keep their field-grown shape
  float minCoverLengthMm = 30.f;  // cover strands shorter than this are not fitted (mm)
  float maxFitRmsMm = 1.5f;       // a helix fit with larger rms residual is rejected (mm)
  float minRadiusMm = 2.f;        // fitted radii outside [min, max] are rejected (mm) ...
  float maxRadiusMm = 20.f;
  float minSpanRad = 3.14159f;    // ... and fits over less than this unwrapped angle (rad)
  float minFittedShare = 0.05f;   // curly when at least this share of the long covers fit ... (curly
                                  // scans fit well above it, wavy and straight hair well below)
  float minHandedness = 0.7f;     // ... and at least this share of the fits turn the same way (random helices
                                  // split about evenly; curly scans with many outliers stay above 0.7)
  float minCurlRadiusMm = 3.f;    // and the median radius is at least this (mm)
  float radiusScale = 1.f;        // applied radius = median fitted radius x this
  float periodScale = 1.f;        // applied period = median fitted period x this
  float observedMm = 2.5f;        // a strand sample this close to a cover sample ... (mm)
  float observedMaxDeg = 30.f;    // ... and whose tangent is within this of the cover's is observed (degrees;
                                  // 90 = any: a field-grown path crossing a captured curl near it is not that
                                  // curl)
  bool trimUnobservedTips = true; // StrandSynthesis: curly strands end at their last observed sample
  float minObservedShare = 0.4f;  // StrandSynthesis: scalp-grown curly strands with a smaller observed share are
                                  // replaced by strands from other roots (see StrandSynthesis step 6); higher
                                  // trades total recall for precision (fewer hidden points)
  int phaseSamples = 6;           // observed samples next to a run its phase is averaged from when the
                                  // run is shorter than a turn
  float coverPull = 0.5f;         // StrandSynthesis: observed samples move this fraction of the way to their
                                  // nearest cover sample before the re-curl (CoverObservation::pullTowardsCovers)
  float rampMm = 30.f;            // the curl radius ramps in over this arc length from the root (mm)
  float junctionFadeTurns = 1.f;  // an unobserved run's helix meets the observed samples at its ends, the
                                  // offset fading over this many turns (0 = off; see recurlStrand)
  // StrandSynthesis (curly hair): flow-field cells with at most axisMaxDensity sample weight take the
  // field of the wisp axes estimated from the hair points (see StrandSynthesis step 6).
  float axisVoxelMm = 6.f;        // cell of that axis field (mm; 0 = off: the diffused curl field)
  float axisTurnDeg = 0.f;        // the hair points' lean off the axis (degrees; 0 = atan(4 r / P))
  float axisMaxDensity = 0.f;     // cells of the curl field up to this sample weight take the axis field
};

struct HelixShape {
  bool curly = false;
  float radiusMm = 0, periodMm = 0;  // median radius, median axial advance per turn (mm)
  int handedness = 0;                // +1 right-handed, -1 left-handed
  std::size_t tried = 0, fitted = 0; // long covers, of them fitted
  float handednessShare = 0;         // of the fits, the share that turns the majority's way
};

// The helix shape the cover strands share (curly = false for straight or planar-wavy hair).
HelixShape estimateHelixShape(const Hairstyle& covers, const HelicalDetailOptions& options);

// Wisp-axis directions of curly hair seen from outside (orientations in `dirs`, outward normals in
// `normals`, same size): a scan sees the outer half of each turn, whose tangents lean off the
// wisp axis about the normal, against the handedness, by atan(2 pi r / P |sin theta|), on
// average turnDeg = atan(4 r / P). Each direction is turned back by that angle about its normal
// (directed stays directed: the turn commutes with the sign). turnDeg <= 0: atan(4 r / P) of the
// shape. Returns dirs unchanged unless shape.curly; a zero normal leaves its direction as it is.
std::vector<Vec3f> turnToWispAxes(std::span<const Vec3f> dirs, std::span<const Vec3f> normals, const HelixShape& shape,
                                  float turnDeg = 0.f);

// The lean of turnToWispAxes in degrees: turnDeg when > 0, else atan(4 r / P) of the shape.
float wispAxisTurnDeg(const HelixShape& shape, float turnDeg = 0.f);

// Which samples of a strand the capture saw (observed): within options.observedMm of a cover sample and
// parallel to that cover within options.observedMaxDeg (sign-agnostic). A path that only crosses a
// captured curl is not observed there, so HelicalDetail re-curls it.
class CoverObservation {
 public:
  explicit CoverObservation(const Hairstyle& covers);
  std::vector<std::uint8_t> observed(std::span<const Vec3f> pts, const HelicalDetailOptions& options) const;
  bool empty() const { return tangents_.empty(); }
  // Moves every observed sample but the root the fraction `weight` of the way to its nearest cover
  // sample (0 = no change). An observed sample may lie observedMm off a cover and observedMaxDeg
  // off its direction, while the covers are the most precise hair there is; halfway keeps the
  // strands apart.
  void pullTowardsCovers(std::vector<Vec3f>& pts, std::span<const std::uint8_t> observed, float weight) const;

 private:
  std::vector<Vec3f> tangents_;
  std::unique_ptr<KdTree3> tree_;
};

// One past the last observed sample (0 when none is observed).
std::size_t observedEnd(std::span<const std::uint8_t> observed);

// Re-curls the unobserved samples of one strand (root first) in place; observed[i] != 0 keeps
// sample i. randomPhase (rad) is used when no sample is observed. No-op unless shape.curly.
void recurlStrand(std::vector<Vec3f>& pts, std::span<const std::uint8_t> observed, const HelixShape& shape,
                  const HelicalDetailOptions& options, float randomPhase);

}  // namespace hairdig
