// BraidStrandSynthesizer: output strands for a captured braid (Hu 2019, section 4.6).
//  - Orientation fields (OrientationField.h, undirected): a coarse one over the whole hair from the
//    unbraided (uncovered) scan points and the tube centerline tangents, and the thesis' fine one
//    (braidVoxelMm = 1 mm) over the braid region (the tubes' bounds + padding) from the braid
//    points, the nearby unbraided points and the centerline tangents (weighted x3).
//  - Roots: area-uniform scalp samples (ScalpSampler) of the head, restricted to the region where
//    the scan has hair (a scan point within rootMaxDistanceMm): the "user-specified region".
//  - Growth (StrandGrower.h): from each root through the coarse field inside an occupancy grid
//    (cells within occupancyRadiusMm of a scan point) and outside the head (signed-distance grid);
//    where a strand enters the braid region it is continued in the fine field.
//  - Tubes (extended straight by startExtensionMm before their start and by up to endExtensionMm
//    beyond their end while the scan has hair there, so strands are led in from the braid's true
//    start and out to its end): once a strand comes within tubeEntryFraction x radius of a tube's centerline, its
//    cross-section coordinates at the entry (the offset from the centerline in the tube's
//    parallel-transport frame, divided by the radius: the barycentric coordinates of the entry
//    point w.r.t. the ring) are kept and every following point is the same coordinates along the
//    tube, to the tube's (braid's) end.
//  - Fuzziness (after [20]): a smooth per-strand offset perpendicular to the strand, two random
//    sinusoids of amplitude fuzzMm (braidFuzzMm inside tubes), faded in over the first 30 mm.
// Deterministic for a seed (itemRng per strand).
#pragma once

#include "algorithms/braid/BraidCurves.h"
#include "algorithms/common/StrandGrower.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hairdig {

struct BraidStrandOptions {
  std::size_t strands = 6000;       // roots sampled
  float coarseVoxelMm = 4.f;        // field over the whole hair (mm)
  float braidVoxelMm = 1.f;         // field over the braid region (thesis 4.6: 1 mm)
  float braidPaddingMm = 10.f;      // braid region = tube bounds + this (mm)
  float occupancyRadiusMm = 12.f;   // growth stays within this of a scan point (mm)
  float rootMaxDistanceMm = 25.f;   // roots need a scan point this close (mm)
  float tubeEntryFraction = 1.5f;   // a strand enters a tube within this x radius of its centerline
  float snapDistanceMm = 15.f;      // a strand ending this close to the first half of a tube is led into it
  float tubeRhoMax = 0.2f;          // cross-section coordinates are clamped to this radius fraction
  float startExtensionMm = 8.f;     // tubes are extended this far before their start (straight, mm)
  float endExtensionMm = 15.f;      // and at most this far beyond their end (straight, mm) while
  float extensionSupportMm = 6.f;   // a scan point lies within this of the extension (mm)
  float fuzzMm = 0.4f;              // fuzziness amplitude outside the tubes (mm)
  float braidFuzzMm = 0.15f;        // fuzziness amplitude inside the tubes (mm)
  StrandGrowerOptions grow = defaultGrow();
  // The head's signed distance: when `head` is defaultHead(), its analytic SDF (defaultHeadSdf, the
  // surface the mesh was built from) instead of the mesh distance (CGAL), ~30x cheaper.
  bool analyticDefaultHead = true;
  std::uint64_t seed = 1;

  static StrandGrowerOptions defaultGrow();   // 1 mm steps, 450 mm, 50 deg turns, raw steps
};

struct BraidStrandResult {
  Hairstyle strands;                 // world mm, root -> tip
  BraidCurveSet followed;            // the tubes the strands follow: the curves extended at both ends
  std::vector<int> strandTube;       // per strand: global centerline index (braid-major) it follows, -1 none
  std::vector<int> strandEntry;      // per strand: the vertex of that centerline where it entered, -1 none
  std::size_t enteredBraid = 0;      // strands that entered a tube
  double braidFieldSeconds = 0;      // time to build the fine field
  std::array<int, 3> braidFieldCells{0, 0, 0};
  // Seconds per step: coarse_field, fine_field, occupancy, head_distance, growth, tubes.
  std::map<std::string, double> stageSeconds;
};

BraidStrandResult synthesizeBraidStrands(const PointCloud& scan, const std::vector<char>& covered,
                                         const BraidCurveSet& curves, const HeadModel& head,
                                         const BraidStrandOptions& options, Progress& progress);

}  // namespace hairdig
