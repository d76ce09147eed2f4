// StrandGrower: grows strands through an OrientationField from seeds (scalp roots, or cloud
// points for bidirectional cover strands). Second-order (midpoint) integration with a fixed
// step; a strand stops when it leaves the occupancy (< threshold), when the field vanishes,
// when it would turn more than maxTurnDeg in one step, when it reaches maxLengthMm, or when it
// runs into the head (signed-distance grid < clearance: the step is projected back out once,
// then growth stops if still inside). Used by 3.2 (baseline, cover strands), 4.6, 5.2 and 7.2.
// Parallel over seeds with tbb; output order = seed order, independent of the thread count.
#pragma once

#include "algorithms/common/OrientationField.h"
#include "model/Grid3.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <span>
#include <vector>

namespace hairdig {

class MeshDistance;

struct GrowSeed {
  Vec3f position = Vec3f::Zero();
  Vec3f direction = Vec3f::Zero();  // initial direction (zero: take the field's at the seed)
};

struct StrandGrowerOptions {
  float stepMm = 1.f;               // integration step (mm)
  float maxLengthMm = 450.f;        // per direction (mm)
  float minLengthMm = 4.f;          // shorter results are dropped (mm)
  float maxTurnDeg = 40.f;          // stop when one step turns more than this (degrees)
  float occupancyThreshold = 0.5f;  // stop where occupancy (trilinear) falls below this
  float minFieldDensity = 0.f;      // stop where field density falls below this (0 = ignore)
  float headClearanceMm = 1.f;      // keep at least this far outside the head (mm)
  bool bidirectional = false;       // grow forward and backward from the seed and join the halves
  std::size_t resampleTo = 100;     // uniform samples per output strand (0 = keep the raw steps)
};

struct GrowInputs {
  const OrientationField* field = nullptr;   // required
  const ScalarGrid* occupancy = nullptr;     // optional: inside where >= occupancyThreshold
  const ScalarGrid* headSignedDistance = nullptr;  // optional: mm, negative inside the head
};

// One strand per seed that survives minLengthMm; `kept` (optional) receives the seed index of
// every output strand.
Hairstyle growStrands(const GrowInputs& inputs, std::span<const GrowSeed> seeds, const StrandGrowerOptions& options,
                      Progress& progress, std::vector<std::size_t>* kept = nullptr);

// Signed distance (mm, negative inside) of a closed mesh sampled on a grid, for fast head tests
// during growth. Parallel; deterministic.
ScalarGrid signedDistanceGrid(const MeshDistance& mesh, const Eigen::AlignedBox3f& box, float voxelMm,
                              Progress& progress);

}  // namespace hairdig
