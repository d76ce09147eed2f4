// DerivedScalp: a scalp mask for a head that came without one (a user's --head with no --scalp),
// from the best evidence at hand:
// - strand roots (the hairstyle grown on this head): a vertex is scalp when a root lies within
//   the root radius of it (rootRadiusMm, or 1.5 x the median root spacing for sparse guide grooms),
//   and so are the faces around each root's nearest vertices (every root on scalp faces);
// - hair points of a scan: a vertex is scalp when scan points lie outside it along its normal, at
//   hairMinDepthMm..hairMaxDepthMm (skin points lie on the surface, within the scan noise) within
//   hairRadiusMm of the normal line, and it lies above the generous hairline (the hairline below
//   plus hairlineSlackMm), so hair falling over the face or the shoulders does not make them scalp;
// - neither: a hairline from height: depth below the head's top hairlineFrontMm at the face,
//   hairlineBackMm at the nape, blended with (1 - cos theta) / 2 of the angle theta about the
//   cranium's vertical axis from the face direction (+z).
// The head is in hairdig's frame (y up, face toward +z; HeadIO converts); points are world mm and
// are mapped into the head by its transform. Output: scalpWeight, 0 or 1 per vertex.
#pragma once

#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"

#include <string>
#include <vector>

namespace hairdig {

struct DerivedScalpOptions {
  float rootRadiusMm = 10.f;       // smallest root radius (mm; the default head's roots lie ~3 mm apart)
  float rootSpacingFactor = 1.5f;  // root radius at least this x the median root-to-root spacing
  int rootRingVertices = 3;        // the faces around a root's this many nearest vertices are scalp
  float rootRingMaxMm = 30.f;      // ... when within this of the root (roots off the head mark nothing)
  float hairMinDepthMm = 2.f;      // scan points closer to the surface are skin (4 sigma of 0.5 mm noise)
  float hairMaxDepthMm = 25.f;     // hair farther out does not tell which vertex it grows from
  float hairRadiusMm = 6.f;        // lateral radius around a vertex's normal line (mm)
  std::size_t minHairPoints = 2;   // points needed over a vertex
  float hairlineFrontMm = 45.f;    // hairline depth below the top at the forehead (default head: ~40)
  float hairlineBackMm = 150.f;    // at the nape (default head: ~150)
  float hairlineSlackMm = 25.f;    // hair-point scalp may reach this far below that hairline
  float craniumDepthMm = 100.f;    // the vertices this far below the top give the cranium's axis
};

enum class ScalpEvidence { Roots, HairPoints, Hairline };
const char* scalpEvidenceName(ScalpEvidence e);   // "strand roots", "scan hair points", "a hairline from height"

struct DerivedScalp {
  std::vector<float> scalpWeight;  // per head vertex, 0 or 1
  ScalpEvidence evidence = ScalpEvidence::Hairline;
  std::size_t scalpVertices = 0;
  float medianRootDistanceMm = 0;  // roots only: their median distance to the head (a frame check)
};

DerivedScalp scalpFromRoots(const HeadModel& head, const Hairstyle& strands, const DerivedScalpOptions& options = {});
DerivedScalp scalpFromHairPoints(const HeadModel& head, const PointCloud& cloud, const DerivedScalpOptions& options = {});
DerivedScalp scalpFromHairline(const HeadModel& head, const DerivedScalpOptions& options = {});

}  // namespace hairdig
