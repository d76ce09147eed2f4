// SilhouetteVolumeFit: fits the volume of a hairstyle to a photo's hair mask before cutting.
// This goes BEYOND the thesis (sec. 5.3): there the volume comes from a large database that holds
// a style close to the photo's, and cutting (5.3.3) only removes hair. On real photos the hair
// often stands further off the scalp than any database style (the NASA portrait's hair ~30 mm),
// so the cut result covers only part of the mask. Here, where the mask extends beyond the
// projected hairstyle, strand points are moved outward:
// - Only the hair around the cranium is fitted (within maxRadiusMm of the head centre): long hair
//   below the head is shaped by the database and the cut.
// - Around the projected head centre (the head frame's origin, the cranium centre of the default
//   head), the image is split into angular sectors. In each sector the outer radius (a high
//   quantile of pixel radii) of the mask and of the hairstyle's rasterised projection are compared;
//   the shortfall (minus a margin, never negative) becomes an outward offset in mm at the head
//   centre's depth, smoothed over neighbouring sectors (circular Gaussian) and accumulated over a
//   few iterations (each re-measures the moved hairstyle). Sectors whose mask or projection touches
//   the image border (extent unknown) or that hold too little of either are left alone.
// - Every point moves along its 3-D direction from the head centre by offset(sector of its
//   original projection, interpolated between sectors) x a smooth ramp of its arc length from the
//   root (0 at the root, 1 beyond rampMm) x (its projected radius / the sector's original outer
//   radius)^radialPower (the outline moves, the inner edge of the hair beside the face stays):
//   roots stay on the scalp, neighbouring strands move alike, nothing moves inward.
// - A moved point that would come closer to the head than clearanceMm is pushed back out along the
//   head's normal (or keeps its place); strands are re-sampled to their original point count and
//   arc length (preserveLength), so lengths are kept.
// The existing cut (StrandCutter) then trims what now leaves the mask. Deterministic, parallel
// over strands (no randomness).
#pragma once

#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Photo.h"

#include <cstddef>
#include <vector>

namespace hairdig {

struct SilhouetteVolumeFitOptions {
  int sectors = 120;              // angular sectors around the projected head centre
  float smoothingDeg = 9.f;       // Gaussian sigma of the offsets over sectors (degrees)
  float quantile = 0.97f;         // a sector's outer radius: this quantile of its pixels' radii (mask / projection)
  float marginPx = 1.f;           // the target radius stays this far inside the mask's (px; the cut tolerates 3 px)
  float minShortfallPx = 3.f;     // sectors short of the target by less than this are left alone (px; retrieval noise)
  float maxOffsetMm = 45.f;       // largest total outward offset (mm)
  float rampMm = 25.f;            // the offset grows smoothly from 0 at the root to full at this arc length (mm)
  float radialPower = 4.f;        // a point moves by (its projected radius / its sector's outer radius)^radialPower
                                  // of the offset: the outline moves fully, hair inside it (at the face) hardly
  float maxRadiusMm = 160.f;      // only the hair around the cranium is fitted: pixels farther than this from the
                                  // projected centre (at its depth) are not measured, and points farther than this
                                  // from the 3-D centre move less, not at all beyond maxRadiusMm + falloffMm (mm)
  float falloffMm = 30.f;
  int iterations = 3;             // measure / move rounds
  int minPixels = 30;             // a sector needs this many mask and projection pixels (px)
  int borderPx = 2;               // sectors whose mask or projection come this close to the image border are skipped (px)
  float clearanceMm = 1.f;        // moved points keep at least this distance outside the head (mm)
  int lineWidthPx = 2;            // width of the rasterised strand segments (px)
  bool preserveLength = true;     // re-sample each moved strand to its original arc length and point count
};

struct SilhouetteVolumeFitStats {
  std::size_t sectorsExpanded = 0;    // sectors with a positive final offset
  float meanOffsetMm = 0;             // mean over the expanded sectors (mm)
  float maxOffsetMm = 0;              // largest sector offset (mm)
  std::size_t movedPoints = 0;        // points displaced by more than 0.1 mm
  std::size_t pushedOut = 0;          // moved points pushed back out of the head's clearance
  double silhouetteIoUBefore = 0;     // IoU of the rasterised projection (hidden hair included) with the mask, before / after
  double silhouetteIoUAfter = 0;
  std::vector<float> sectorOffsetMm;  // final offset per sector (mm), sector k covers angles [k, k+1) * 360/sectors deg
};

// mask: 1 channel of the camera's image size, non-zero = hair. head: the standard head the hair
// is rooted on (its analytic SDF for the default head, else headSignedDistance). Returns a style
// with the same strands and point counts (attributes kept). Throws InputError when the mask is
// empty or of the wrong size.
Hairstyle fitVolumeToSilhouette(const Hairstyle& hair, const Photo& mask, const Camera& camera, const HeadModel& head,
                                const SilhouetteVolumeFitOptions& options, SilhouetteVolumeFitStats* stats = nullptr);

}  // namespace hairdig
