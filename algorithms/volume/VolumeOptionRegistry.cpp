#include "algorithms/volume/VolumeOptionRegistry.h"

#include "algorithms/common/OptionRegistry.h"
#include "algorithms/common/StrandGrowerOptionRegistry.h"
#include "algorithms/common/HairVolume.h"
#include "algorithms/volume/Regrow.h"

namespace hairdig {

using R = OptionRange;

void registerHairVolumeOptions(OptionRegistry& r, HairVolumeOptions& o) {
  r.add("resolution.x", o.resolution.x(), R::between(2, 4096), "cells along x (thesis 7.2: 128; --res)");
  r.add("resolution.y", o.resolution.y(), R::between(2, 4096), "cells along y (thesis 7.2: 192; --res)");
  r.add("resolution.z", o.resolution.z(), R::between(2, 4096), "cells along z (thesis 7.2: 128; --res)");
  r.add("closingRadiusMm", o.closingRadiusMm, R::positive(),
        "ball radius of the morphological closing of the strands (mm; --closing-radius)");
  r.add("surfaceOffsetMm", o.surfaceOffsetMm, R::nonNegative(),
        "the surface lies this far outside the outermost strands (mm, < closingRadiusMm; --surface-offset)");
  r.add("fillCavities", o.fillCavities, "fill the cavities the closed shell encloses");
  r.add("flowBandMm", o.flowBandMm, R::nonNegative(), "the flow is kept this far outside the occupancy (mm)");
  r.add("diffusionSweeps", o.diffusionSweeps, R::between(0, 100000), "Jacobi sweeps per pyramid level of the flow diffusion");
}

void registerRegrowOptions(OptionRegistry& r, RegrowOptions& o) {
  r.add("strands", o.strands, R::between(1, 2000000), "roots sampled on the scalp (--strands)");
  r.add("seed", o.seed, R::any(), "scalp sampling seed (--seed)");
  r.add("rootLiftMm", o.rootLiftMm, R::nonNegative(), "growth starts this far outside the scalp along its normal (mm)");
  r.add("headVoxelMm", o.headVoxelMm, R::positive(), "cell of the head signed-distance grid (mm)");
  r.add("avoidHead", o.avoidHead, "stop strands at the head (signed-distance grid)");
  OptionRegistry::Section s(r, "grower");
  registerStrandGrowerOptions(r, o.grower);
}

}  // namespace hairdig
