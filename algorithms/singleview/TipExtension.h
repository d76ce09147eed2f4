// TipExtension: strands end where the hair in the photo ends (beyond the thesis, whose cutting
// tool, 5.3.3, only shortens). After the cut, a strand whose tip shows in the photo (not hidden by
// the standard head) well inside the hair mask (at least marginPx from its outline) is grown on from
// its tip in steps of stepMm: each step keeps the camera depth rate of the last segment and turns
// its image direction to the photo's 2-D orientation at the tip (where its confidence is at least
// minConfidence; the orientation's sign is the one nearer the strand's own direction), and stops
// at the mask's outline, after a turn sharper than maxTurnDeg, inside the head, or after
// maxExtensionMm. The deformation (Eq. 5.6) that follows aligns the new parts with the rest.
#pragma once

#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/OrientationMap.h"
#include "model/Photo.h"

#include <cstddef>

namespace hairdig {

struct HeadDepthMap;

struct TipExtensionOptions {
  float stepMm = 2.f;             // length of one added segment (mm)
  float maxExtensionMm = 120.f;   // most a strand grows (mm)
  float marginPx = 4.f;           // a tip closer than this to the mask's outline is not extended (px)
  float minConfidence = 0.05f;    // orientation confidence below which the strand keeps its direction
  float maxTurnDeg = 35.f;        // per step, between the strand's direction and the photo's (deg)
};

struct TipExtensionStats {
  std::size_t strandsExtended = 0;
  double meanExtensionMm = 0;     // over the extended strands
};

// mask: 1 channel 0/255 of the camera's size; orientation: the photo's map (may be empty: the
// strands then grow straight on).
Hairstyle extendTipsToMask(const Hairstyle& hair, const Photo& mask, const OrientationMap& orientation, const Camera& camera,
                           const HeadModel& head, const HeadDepthMap* headDepth, const TipExtensionOptions& options,
                           TipExtensionStats* stats = nullptr);

}  // namespace hairdig
