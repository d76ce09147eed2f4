// DepthSilhouetteFit: brings hair forward in depth, in front of the body, where the photo's hair
// mask shows hair that the hairstyle hides behind the head or body. BEYOND the thesis (sec. 5.3
// grows the combined field inside the retrieved volumes; neither it nor the cut (5.3.3) changes
// depth): long hair of a database example often falls behind the shoulders where the photo shows it
// over the shoulders and chest, and the image-plane fit (SilhouetteVolumeFit) cannot fix that.
// - The "uncovered" pixels: mask pixels that the hairstyle's visible projection (segments whose
//   ends are not hidden behind the head, HeadDepthMap) does not reach (dilated by coverDilatePx).
// - A strand point is a target when it projects onto an uncovered pixel and is hidden; its required
//   forward move is its camera depth minus (the head's depth at its pixel - clearanceMm).
// - Every strand with targets (the largest required move at most maxMoveMm) is re-routed along the
//   view rays of its points (its projection does not change): from its first target on, each point
//   moves towards the camera by the running maximum of the required moves (hidden points) so far.
//   Before it, the first valid of two profiles: (A) where the strand passes behind the body's
//   outline (the hidden points right before the first target, back to the last visible one) every
//   point moves as far as it needs, and before that the move grows smoothly from 0 over rampMm of
//   arc length to the outline's move; A is used only if the root stays put and no hidden point
//   before the last target is brought forward outside the mask (it would show where the photo has
//   no hair, and the cut would end the strand there). (B) the move grows smoothly from 0 over
//   rampMm to the first target's move. Points beyond the image (after the first target), where the
//   head's depth map says nothing, go further forward until they are clearanceMm out of the body
//   (signed distance), and the points after them at least as far. A re-routed strand that would
//   enter the head (signed distance below -clearanceMm where the original point was outside) is not
//   used. Why A: with B alone, the running maximum takes the tips of long hair hidden behind the
//   shoulders below the frame into the chest.
// - Greedy cover, sequential and deterministic: candidates in ascending order of their mean
//   required move (strands closest to the body surface first, then strand index) are accepted when
//   they newly cover at least minGainPx uncovered pixels (their target segments rasterised
//   lineWidthPx wide); accepted strands mark their pixels covered.
// - With the photo's 2-D orientation map: a strand whose target segments run across the photo's
//   strands (confidence-weighted mean angle above maxOrientationErrorDeg) is not a candidate, so
//   hair from behind the head is not drawn as vertical scribbles over a fringe sweeping across.
// - The uncovered pixels form connected regions (8-neighbours); each accepted strand belongs to
//   the region where it covers most, and the strands of a region that they cover less than
//   minRegionCover of together are dropped: a few strands covering a small part of a region
//   (bare forehead and temples) read as scribbles on the skin, while regions of real hair over the
//   shoulders are covered almost completely.
// The cut (StrandCutter) then trims what the re-routed strands now show outside the mask.
// Parallel over strands, no randomness.
#pragma once

#include "algorithms/singleview/StandardHead.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/OrientationMap.h"
#include "model/Photo.h"

#include <cstddef>

namespace hairdig {

struct DepthSilhouetteFitOptions {
  float clearanceMm = 2.f;          // re-routed points lie this far in front of the head/body surface (mm, along the view ray)
  float occlusionMarginMm = 2.f;    // a point this far behind the head surface counts as hidden (mm, as the cut)
  float maxMoveMm = 160.f;          // strands needing a larger forward move at a target are not re-routed (mm)
  float rampMm = 30.f;              // arc length before the first target over which the move grows from 0 (mm)
  int coverDilatePx = 1;            // dilation of the visible projection before finding uncovered mask pixels (px)
  int lineWidthPx = 2;              // width of the rasterised strand segments (px)
  int minGainPx = 8;                // a strand is re-routed only if it newly covers this many uncovered pixels (px)
  float minRegionCover = 0.4f;      // strands re-routed into a connected region of uncovered pixels are kept only if
                                    // together they cover this share of it (stray lines over a bare region are not hair)
  float maxOrientationErrorDeg = 30.f;  // with an orientation map: a strand whose target segments run more than this
                                        // (confidence-weighted mean) across the photo's strands is not re-routed (deg; 0 = off)
};

struct DepthSilhouetteFitStats {
  std::size_t uncoveredPixels = 0;  // mask pixels the visible projection missed, before
  std::size_t coveredPixels = 0;    // of them covered by re-routed strands
  std::size_t candidates = 0;       // strands with targets whose re-routing is valid
  std::size_t rejectedByOrientation = 0;  // strands with targets that run across the photo's orientation
  std::size_t strandsMoved = 0;     // re-routed strands
  std::size_t strandsInSparseRegions = 0;  // accepted by the greedy cover, dropped: their region stayed mostly bare
  float meanMoveMm = 0;             // mean forward move of the re-routed strands' moved points (mm)
};

// mask: 1 channel of the camera's image size, non-zero = hair. headDepth: renderHeadDepth(head,
// camera). orientation: the photo's 2-D orientation map (camera's image size), nullptr = no check. Returns a style with the same strands and point counts. Throws InputError when the
// mask is empty or of the wrong size.
Hairstyle fitDepthToSilhouette(const Hairstyle& hair, const Photo& mask, const Camera& camera, const HeadModel& head,
                               const HeadDepthMap& headDepth, const DepthSilhouetteFitOptions& options,
                               DepthSilhouetteFitStats* stats = nullptr, const OrientationMap* orientation = nullptr);

}  // namespace hairdig
