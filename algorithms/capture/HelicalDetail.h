// HelicalDetail: curls of the captured hair carried into the parts of the final strands that no
// capture saw. The thesis' examples are piecewise helical rods (Super-Helices, Sec. 3.3) and its
// strands are synthesised from the matched examples, so hidden parts inherit the curls; the final
// strands here grow through a gridded, diffused flow field (StrandSynthesis step 6), which averages
// curls of different phase into their axis: on a curly scan (helices of radius ~7 mm, period
// ~26 mm) a field-grown hidden part runs ~60 degrees off the true tangents.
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
//     it fades over a turn from each end (curly, 30 % outliers, s7 / s11: P .700 / .698 -> .720 /
//     .725, visible recall .812 / .763 -> .803 / .752, F1 .623 / .586 -> .622 / .585; half a turn
//     s7 .724 / .796 / .615, a quarter .723 / .792 / .614; where precision was lost, measured by
//     DISABLED_PredictionAxisErrorByDepth: output points within 3 mm of the visible truth .786 ->
//     .808 precise; hidden runs shorter than 15 mm between observed ones stay the least precise, .37).
//  3. turnToWispAxes (used by StrandSynthesis for the flow field of the hidden parts): a scan sees
//     the outer half of every turn, whose tangents lean off the wisp axis about the outward normal
//     by atan(2 pi r / P |sin theta|), atan(4 r / P) on average, against the handedness; turned
//     back, the hair points' orientations estimate the wisp axes (curly scans, 15 mm neighbourhoods:
//     mean 43 -> 16 degrees off the truth's axes), where the diffused curl field had steered the
//     hidden parts ~30 degrees off them.
//  4. CoverObservation (beyond the thesis): a strand sample is observed when it lies within
//     observedMm of a cover sample and runs along that cover (observedMaxDeg); StrandSynthesis cuts
//     curly strands after their last observed sample (trimUnobservedTips) and replaces scalp-grown
//     ones with less than minObservedShare observed (fewer strands where no capture constrains them).
//     Why (DISABLED_PredictionAxisErrorByDepth, curly s7, 30 % outliers, before): 55 % of the output
//     points lie within 3 mm of the visible truth at precision 0.77, the rest at 0.46 (3-6 mm deep),
//     0.57 (6-10), 0.61 (10-20); the output's wisp axes there are 25-29 degrees off the truth's (the
//     probe's floor, measured on the truth itself, is 7). The cover strands are 0.92 precise; the
//     matched examples' wisps are 0.23 in the hidden parts (axis 36-54 degrees off), so they give no
//     better interior axes. P / visible recall / F1 at (3 mm, 30 deg), 3000-strand truth, 0.5 mm noise:
//       before  s7:  0 % .656/.647/.541   30 % .659/.798/.623   60 % .624/.780/.592
//               s11: 0 % .639/.749/.618   30 % .615/.756/.588   60 % .632/.743/.614
//       then    s7:  0 % .723/.659/.527   30 % .700/.812/.623   60 % .657/.798/.581
//               s11: 0 % .725/.692/.588   30 % .698/.763/.586   60 % .656/.771/.600
//       junction blend of recurlStrand
//               s7:  0 % .747/.646/.523   30 % .720/.803/.622   60 % .675/.785/.575
//               s11: 0 % .750/.686/.590   30 % .725/.752/.585   60 % .676/.757/.598
//       now (observed samples pulled halfway towards the covers, coverPull 0.5)
//               s7:  0 % .760/.652/.527   30 % .726/.811/.625   60 % .676/.794/.577
//               s11: 0 % .760/.691/.594   30 % .732/.760/.590   60 % .676/.767/.602
//     (coverPull on s7 30 %: 0 / 0.5 / 0.7 / 1 -> P .720 / .726 / .723 / .713, visible recall .803 /
//     .811 / .814 / .821, F1 .622 / .625 / .624 / .622.)
//     Tried and dropped (s7, 30 %): the axis field propagated only outside the head (layered from the
//     samples, then smoothed with the head cells excluded) .642/.733/.531; the axis field for all
//     growth .518/.713/.530 (with observedMaxDeg 30 still .532/.740/.543); for the cover strands'
//     extensions only .609/.755/.594; scalp-grown strands re-curled in full (random phase)
//     .623/.827/.622; no tip extensions at all (coverExtendTips off) .672/.770/.611; minObservedShare
//     0.5 (with trimmed tips, near-only observation) .691/.788/.602. Before the junction blend:
//     radiusScale 0.6 / 0.8 / 1.25 .714/.789/.581, .708/.802/.607, .686/.823/.632. With it (then
//     .720/.803/.622): the hidden runs' axes moved towards the head centre by 3 / 6 / -3 mm .705 /
//     .684 / .711 precise; the short gaps (< P / 4, kept as grown) as Hermite curves between their
//     observed ends .720/.803/.622, no gap rule .717/.804/.621. With coverPull too (.726/.811/.625):
//     each observed run pulled onto one cover's polyline (its samples' majority) at 0.5 / 1
//     .727/.810/.626, .722/.818/.625; unobserved samples kept within 1 / 3 mm outside the nearest
//     cover sample (radially) no change; observedMm 3.5 / 2 .723/.805/.624, .725/.815/.623;
//     observedMaxDeg 40 .725/.810/.624; minObservedShare 0.5 .734/.808/.613. Session 12: joined
//     cover-anchored strands (the least precise group, .683) kept only with an observed share >= 0.4 /
//     0.55 / 0.7 .731/.802/.615, .744/.767/.590, .752/.700/.559; short unobserved gaps (< 0.25 / 0.6 /
//     1.5 periods) moved with their ends' pull .728/.810/.625, .728/.809/.625, .729/.809/.625 (with
//     coverPull 1 .721/.819/.623, 0.75 .727/.813/.624).
// The tables above use a 3000-strand truth (the probes'); the default synth commands (10 000-strand
// truth, its denser interior matches more hidden output) give, at (3 mm, 30 deg), P / visible recall:
// s7 0 / 30 / 60 % outliers .812/.838, .817/.832, .790/.846 (minHandedness 0.7), s11 30 % .798/.865;
// there minObservedShare 0.5 lowers precision (s7 .810, s11 .795).
// Limits: the period is the covers' (35-37 mm on a 26 mm truth: the scan sees short pieces of each
// curl and a cover joins several across the hidden half-turns, see CoverStrandGrower); with the
// axis field the truth's period still does not raise precision (periodScale 0.75, curly s7 30 %
// outliers: 0.666 -> 0.659). Oracle bounds (tests/algorithms/capture/CurlyOracleProbeTest.cpp,
// curly truth with its hidden parts replaced): a random phase about the true axis keeps precision
// 0.83, the axis rotated by 10 / 20 / 30 degrees 0.86 / 0.76 / 0.66, the straight axis 0.53: the
// hidden parts' axes matter more than their phase.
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
                                  // scans 14-20 %, 60 % outliers included; wavy 1.2 %, straight-long 0.4 %)
  float minHandedness = 0.7f;     // ... and at least this share of the fits turn the same way (random helices
                                  // split about evenly; curly, default synth commands (10 000-strand truth), 60 %
                                  // outliers s7: 0.79, so 0.8 missed it: P .630 -> .790 at 0.7)
  float minCurlRadiusMm = 3.f;    // and the median radius is at least this (mm)
  float radiusScale = 1.f;        // applied radius = median fitted radius x this
  float periodScale = 1.f;        // applied period = median fitted period x this
  float observedMm = 2.5f;        // a strand sample this close to a cover sample ... (mm; curly s7, 30 %
                                  // outliers, before observedMaxDeg: 2 mm P .541 / F1 .571, 3 mm .527 with
                                  // periodScale .7, 4 mm .557 / .568; with the axis field and trimmed tips
                                  // 2.5 mm: P .670 / Rvis .809 / F1 .629, 4 mm .670 / .793 / .622)
  float observedMaxDeg = 30.f;    // ... and whose tangent is within this of the cover's is observed (degrees;
                                  // 90 = any: a field-grown path crossing a captured curl near it is not that
                                  // curl; curly s7 30 %: 90 -> 30 Rvis .809 -> .817, F1 .629 -> .638; 20: .824 /
                                  // .640 but P -.005)
  bool trimUnobservedTips = true; // StrandSynthesis: curly strands end at their last observed sample
  float minObservedShare = 0.4f;  // StrandSynthesis: scalp-grown curly strands with a smaller observed share are
                                  // replaced by strands from other roots (see StrandSynthesis step 6). Chosen on
                                  // curly s7 30 % (also a check scene; s11 and 0 / 60 % not looked at): 0 / 0.25 /
                                  // 0.4 / 0.55: P .670 / .693 / .700 / .711, Rvis .817 / .815 / .812 / .809,
                                  // F1 .638 / .629 / .623 / .609 (fewer hidden points, less total recall)
  int phaseSamples = 6;           // observed samples next to a run its phase is averaged from when the
                                  // run is shorter than a turn
  float coverPull = 0.5f;         // StrandSynthesis: observed samples move this fraction of the way to their
                                  // nearest cover sample before the re-curl (CoverObservation::pullTowardsCovers)
  float rampMm = 30.f;            // the curl radius ramps in over this arc length from the root (mm)
  float junctionFadeTurns = 1.f;  // an unobserved run's helix meets the observed samples at its ends, the
                                  // offset fading over this many turns (0 = off; see recurlStrand)
  // StrandSynthesis (curly hair): flow-field cells with at most axisMaxDensity sample weight take the
  // field of the wisp axes estimated from the hair points (see StrandSynthesis step 6).
  // Curly s7 30 % outliers, precision / F1 at 3 mm: defaults 0.659 / 0.623 (off: 0.555 / 0.588);
  // axisVoxelMm 9: 0.665 / 0.606; axisTurnDeg 45: 0.662 / 0.608; axisMaxDensity 1 / 3 / 10: 0.666 /
  // 0.629, 0.648, 0.598.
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
  // off its direction, while the covers are the most precise hair there is (0.88 at 3 mm, 30 deg
  // on the curly scans); halfway keeps the strands apart.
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
