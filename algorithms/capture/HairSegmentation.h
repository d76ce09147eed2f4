// HairSegmentation: separates the hair points of an unprocessed capture cloud from the body
// (face, neck, shoulders) and the outliers (thesis 3.2: "we first remove the outliers and the
// body points ... using the fitted head model", the cloud of an MVS capture as in 3.1).
//
// A point is hair when all of these hold:
// 1. head distance: its signed distance to the fitted head (nearest head vertex, distance along
//    that vertex's normal, world mm) lies in [minHeadDistanceMm, maxHeadDistanceMm]; points on
//    the skin (within the band of the surface) and inside the head are body points;
// 2. density: at least minNeighbours other points within neighbourRadiusMm (uniform outliers are
//    sparse; the hair's outer layer is a dense sheet);
// 3. support: its connected component (points linked within linkRadiusMm, among the points that
//    passed 1 and 2) holds at least minComponentPoints points (floater clusters and stray outlier
//    blobs are small and detached from the hair surface);
// 4. when the cloud has orientations and useOrientationCoherence: the confidence-free mean
//    |cos| between its orientation and its neighbours' is at least minCoherence (a hair point
//    agrees with the strands around it; random outlier directions do not), or the mean |cos| over
//    the neighbours that lie along its orientation (within axialConeDeg of its line, at least
//    minAxialNeighbours of them) is at least minAxialCoherence: on curls the neighbours along the
//    same strand agree while those across the curl do not, so the plain mean of a curly sheet is
//    near random; a random direction's axial neighbours are hair of unrelated direction.
// Sparse clouds: with scaleToSpacing the three radii (density, link, coherence) grow with the
// cloud's point spacing, estimated as the spacingQuantile quantile of the nearest-neighbour
// distances of the head-distance candidates (a low quantile: the dense hair sheet, not the sparse
// outliers), by max(1, spacing / nominalSpacingMm); so a 100 000-point scan (about 3.3 mm
// spacing) segments like a 300 000-point one (1.5 mm).
// Neighbour queries use a KdTree3 (FLANN) in parallel (oneTBB); components by union-find in index
// order, so the result is independent of the thread count.
#pragma once

#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hairdig {

struct HairSegmentationOptions {
  float minHeadDistanceMm = 2.f;       // skin band: closer to the head surface = body (mm)
  float maxHeadDistanceMm = 160.f;     // farther from the head = outlier (mm; long hair hangs far)
  float neighbourRadiusMm = 3.f;       // density test radius (mm)
  int minNeighbours = 4;               // other points needed within neighbourRadiusMm
  float linkRadiusMm = 2.5f;           // connected-component link distance (mm)
  std::size_t minComponentPoints = 100;  // smaller components are dropped (floaters have <= ~40)
  bool useOrientationCoherence = true; // test 4 (only when the cloud has usable orientations)
  float coherenceRadiusMm = 4.f;       // neighbours of the coherence test (mm)
  float minCoherence = 0.6f;           // mean |cos| to the neighbours' orientations (random: 0.5)
  float axialConeDeg = 30.f;           // or: neighbours within this angle of the point's line ... (degrees)
  int minAxialNeighbours = 2;          // ... at least this many ...
  float minAxialCoherence = 0.6f;      // ... agree this much (mean |cos|; keeps curly hair, whose
                                       // neighbours turn away, at equal precision)
  bool scaleToSpacing = true;          // scale the radii with the cloud's point spacing (above)
  float nominalSpacingMm = 0.9f;         // the spacing the radii are meant for: nearest-neighbour
                                       // quantile of a `synth scan` at its default 1.5 mm spacing (mm)
  float spacingQuantile = 0.25f;       // quantile of the nearest-neighbour distances taken
};

struct HairSegmentationResult {
  std::vector<std::uint8_t> isHair;    // per cloud point, 1 = hair
  std::size_t hair = 0;                // points kept
  std::size_t body = 0;                // rejected by the head distance (skin band or inside)
  std::size_t far = 0;                 // rejected as farther than maxHeadDistanceMm
  std::size_t sparse = 0;              // rejected by the density test
  std::size_t detached = 0;            // rejected as part of a small component
  std::size_t incoherent = 0;          // rejected by the orientation coherence test
  float spacingMm = 0;                 // estimated point spacing (0 when not estimated)
  float radiusScale = 1;               // factor the radii were scaled by
};

// cloud: world mm (orientations optional). head: fitted (world placement by its transform).
// Non-finite points are never hair. Polls progress for cancellation.
HairSegmentationResult segmentHair(const PointCloud& cloud, const HeadModel& head,
                                   const HairSegmentationOptions& options, Progress& progress);

}  // namespace hairdig
