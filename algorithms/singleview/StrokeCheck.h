// StrokeCheck: does the result follow the user's strokes? (beyond the thesis; issue "Single view
// that holds on real portraits".) A guide stroke says "the hair runs like this here"; after the
// combined hairstyle is grown (and again on the final strands) every stroke is compared with the
// strands that show in the photo around it:
//   for each of `samples` points spaced evenly along the stroke (root -> tip), the nearest
//   projected segment of a strand point not hidden by the standard head, within searchRadiusPx;
//   distancePx = mean distance of the samples that found one, angleDeg = mean angle between the
//   stroke's tangent and that segment (undirected, 0-90 deg), coverage = share of samples that
//   found one.
// A stroke is followed when coverage >= minCoverage, distancePx <= maxDistancePx and
// angleDeg <= maxAngleDeg; one that is not is reported (CLI warning, --report, the GUI's Strokes
// panel marks it red).
#pragma once

#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/Stroke2D.h"

#include <span>
#include <string>
#include <vector>

namespace hairdig {

struct HeadDepthMap;

struct StrokeCheckOptions {
  int samples = 24;              // points per stroke
  float searchRadiusPx = 24.f;   // a strand farther than this from a sample does not count (px)
  float maxDistancePx = 8.f;     // mean distance of a followed stroke (px)
  float maxAngleDeg = 25.f;      // mean angle of a followed stroke (deg)
  float minCoverage = 0.7f;      // share of the samples with a strand within searchRadiusPx
};

struct StrokeCheck {
  double distancePx = 0;   // mean over the samples that found a strand
  double angleDeg = 90;    // mean over the samples that found a strand
  double coverage = 0;     // share of the samples that found a strand
  bool followed = false;
};

// One check per stroke, in order. headDepth (nullptr = none) hides strand points behind the head.
std::vector<StrokeCheck> checkStrokes(const Hairstyle& strands, const Camera& camera, const HeadDepthMap* headDepth,
                                      std::span<const Stroke2D> strokes, const StrokeCheckOptions& options = {});

// "stroke 3 is not followed: the result's strands run 41 deg off it, 12 px away (60 % of it covered)".
std::string describeStrokeCheck(std::size_t strokeIndex, const StrokeCheck& check);

}  // namespace hairdig
