// Regrow: strands from the volumetric representation (1.2.3 / 7.2): "grown from hair roots on a
// fixed scalp ... following the local orientation of the flow field F until hitting the surface
// boundary defined by the volume O". Roots are stratified area-uniform scalp samples
// (sampleScalp), lifted rootLiftMm along the scalp normal; growStrands integrates the flow
// (midpoint rule) inside the occupancy (>= 0.5) and outside the head (signed-distance grid), so
// any number of strands can be regrown from one volume. Deterministic per seed, independent of
// the thread count.
#pragma once

#include "algorithms/common/StrandGrower.h"
#include "algorithms/common/HairVolume.h"
#include "model/HeadModel.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace hairdig {

struct RegrowOptions {
  std::size_t strands = 10000;  // roots sampled on the scalp (strands whose root lies outside O are dropped)
  std::uint64_t seed = 1;       // scalp sampling seed
  float rootLiftMm = 1.5f;      // the growth starts this far outside the scalp along its normal (mm)
  float headVoxelMm = 4.f;      // cell size of the head signed-distance grid (mm)
  bool avoidHead = true;        // stop strands at the head (signed-distance grid)
  // World-space signed distance of the head (mm, negative inside), e.g. the default head's
  // analytic defaultHeadSdf; empty = computed from the head mesh (CGAL AABB tree, slower).
  std::function<float(const Vec3f&)> headSdf;
  StrandGrowerOptions grower;   // step 1 mm, 100 samples per strand, ... (see StrandGrower.h)
};

// The strands; `roots` (optional) receives the scalp sample index of every output strand.
// Throws InputError when the volume is empty or the head has no scalp; CancelledError.
Hairstyle regrowStrands(const HairVolume& volume, const HeadModel& head, const RegrowOptions& options,
                        Progress& progress, std::vector<std::size_t>* roots = nullptr);

}  // namespace hairdig
