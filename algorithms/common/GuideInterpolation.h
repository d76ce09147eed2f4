// GuideInterpolation: child strands interpolated from guide strands, the way grooming tools turn
// a guide-level groom (a few hundred to a few thousand guides, as artists and TressFX ship them)
// into render-density hair. Each child gets a root, its k nearest guides by root distance, and
// the inverse-square-distance blend of their root-relative shapes:
//   c(s) = r + sum_i w_i (g_i(s) - g_i(0)),  w_i ~ 1 / (|r - g_i(0)|^2 + eps^2),  sum_i w_i = 1,
// eps a quarter of the median guide root spacing, every guide resampled to the same point count
// (s runs over equal arc-length fractions).
// Roots: on the head's scalp (uniform by area, ScalpSampler) within rootReachMm of a guide root
// when a head with a scalp is given, else random points of the triangles a guide root forms with
// its two nearest neighbours (for guides without a head). The guides themselves are kept first.
// Deterministic per seed, whatever the thread count.
#pragma once

#include "model/Hairstyle.h"
#include "model/HeadModel.h"

#include <cstddef>
#include <cstdint>

namespace hairdig {

struct GuideInterpolationOptions {
  std::size_t strands = 10000;  // output strands, guides included (fewer than the guides: the guides only)
  std::size_t points = 0;       // points per output strand (0 = the most a guide has)
  int neighbours = 3;           // guides blended per child
  float rootReachMm = 0;        // children root within this of a guide root (0 = 2 x the median guide spacing, >= 1 mm)
  std::uint64_t seed = 1;
};

struct GuideInterpolationResult {
  Hairstyle strands;            // the guides (resampled) then the children
  std::size_t guides = 0;
  float medianGuideSpacingMm = 0;
  bool rootsOnScalp = false;    // roots sampled on the head's scalp (else between guide roots)
};

// Throws InputError when there are fewer than 2 guides of >= 2 points, or when a head is given
// whose scalp lies nowhere near the guide roots (the guides are in another frame).
GuideInterpolationResult interpolateGuides(const Hairstyle& guides, const HeadModel* head,
                                           const GuideInterpolationOptions& options);

}  // namespace hairdig
