// ScalpGrowthBaseline: the comparison method of chapter 3's evaluation — strands grown from the
// scalp through the 3-D orientation field of the captured hair points, without examples, votes
// or wisps. Hair-point orientations (sign ambiguous) are splatted into an undirected
// OrientationField and diffused into the volume under the outer layer; roots are sampled
// uniformly on the scalp and each strand starts along the field, sign-aligned with "away from the
// scalp and down", then follows it (StrandGrower) until it leaves the field's grid, turns too
// sharply or reaches maxLengthMm, kept outside the head by its signed-distance grid.
#pragma once

#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <cstdint>
#include <vector>

namespace hairdig {

struct ScalpBaselineOptions {
  std::size_t strands = 10000;     // roots sampled on the scalp
  float fieldVoxelMm = 4.f;        // orientation field cell (mm)
  float headVoxelMm = 4.f;         // head signed-distance grid cell (mm)
  float rootLiftMm = 2.f;          // roots start this far above the scalp (mm)
  float maxLengthMm = 400.f;       // strand length cap (mm)
  float stepMm = 2.f;              // growth step (mm)
  std::uint64_t seed = 1;
};

// isHair: per cloud point, non-zero = a hair point (e.g. CaptureResult::isHair). Points without a
// usable orientation are skipped. Throws InputError when no hair point has an orientation.
Hairstyle growBaselineFromScalp(const PointCloud& cloud, const std::vector<std::uint8_t>& isHair,
                                const HeadModel& head, const ScalpBaselineOptions& options, Progress& progress);

}  // namespace hairdig
