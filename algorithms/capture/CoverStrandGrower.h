// CoverStrandGrower: the cover strands of thesis 3.2 ("we compute a 3D orientation field from the
// hair points and grow cover strands bidirectionally from the points"): short unrooted strands
// that follow the visible hair surface, the input of the example voting (3.4).
//
// 1. Field: the hair points' (sign-ambiguous) orientations, weighted by their confidence, are
//    splatted trilinearly into an undirected OrientationField (fieldVoxelMm), optionally
//    Laplace-diffused (diffuseField). Option (pointFieldVoxelMm > 0): a finer grid whose cells hold
//    the Gaussian-weighted (pointFieldSigmaMm), sign-aligned mean orientation of the points within
//    2.5 sigma, the splatted field's direction where no point reaches (so covers still bridge gaps).
//    Off by default: curly covers come out stretched (longer period and radius than the truth's)
//    mostly because the scan sees only short pieces of each curl, so a cover joins pieces of several
//    turns across the hidden inner half-turns; the finer field makes the covers more precise but
//    hardly changes the final strands.
// 2. Occupancy: a grid of the same cells that is 1 within occupancyRadiusMm of a hair point, so
//    growth follows the captured surface and stops at holes wider than about twice that radius
//    and at the hair's edge (a diffused field alone would carry strands into empty space).
// 3. Seeds: one hair point per seedSpacingMm cube (the most confident one, ties by index), started
//    along its own orientation.
// 4. Growth: StrandGrower, forward and backward from the seed (bidirectional), stepMm steps,
//    maxLengthMm per direction, stopping on turns above maxTurnDeg, outside the occupancy, or at
//    the head (signed distance of the fitted head on the field's cells: nearest head vertex,
//    distance along its normal, resolved within headBandMm; headClearanceMm).
// 5. Filter: strands shorter than minLengthMm, or whose samples lie on average farther than
//    maxMeanDistanceMm from the hair points, are dropped.
// Deterministic: seeds in a fixed order, growth parallel per seed.
#pragma once

#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hairdig {

struct CoverStrandOptions {
  float fieldVoxelMm = 2.5f;        // occupancy / head-distance cell, and the splatted field's (mm)
  float pointFieldVoxelMm = 0.f;    // cell of the point-based fine field (mm, e.g. 1.5); 0 = splatted field
  float pointFieldSigmaMm = 1.f;    // Gaussian width of the point-based field (mm)
  float occupancyRadiusMm = 4.f;    // growth stays within this distance of a hair point (mm)
  float seedSpacingMm = 5.f;        // one seed per cube of this size (mm)
  float stepMm = 1.f;               // growth step (mm)
  float maxLengthMm = 80.f;         // per growth direction (mm)
  float minLengthMm = 10.f;         // shorter strands are dropped (mm)
  float maxTurnDeg = 30.f;          // per-step turn limit (degrees)
  float headClearanceMm = 1.f;      // keep this far outside the head (mm)
  float headBandMm = 20.f;          // head distance is resolved within this band of the head (mm)
  bool diffuseField = false;        // true: Laplace-fill the field between the points (slower;
                                    // the occupancy already limits growth to the points' vicinity)
  float maxMeanDistanceMm = 2.5f;   // mean sample-to-nearest-hair-point distance limit (mm)
  std::size_t resampleTo = 0;       // samples per output strand (0 = keep the stepMm steps)
};

struct CoverStrandInputs {
  const PointCloud* cloud = nullptr;                     // world mm (positions)
  const std::vector<std::uint8_t>* isHair = nullptr;     // per point (nullptr = all points)
  const std::vector<Eigen::Vector3f>* orientations = nullptr;  // per point (nullptr = cloud's own)
  const std::vector<float>* confidence = nullptr;        // per point weight (nullptr = all 1)
  const HeadModel* head = nullptr;                       // fitted head (nullptr = no head test)
};

// Cover strands (world mm, unrooted, sign of each strand arbitrary). Points without a finite,
// non-zero orientation are skipped. Empty when fewer than 10 usable hair points exist.
Hairstyle growCoverStrands(const CoverStrandInputs& inputs, const CoverStrandOptions& options, Progress& progress);

}  // namespace hairdig
