// StrandSynthesis: final strands from the clusters of strand fitting (thesis Sec. 3.5).
// Per cluster (matched example S_e = T(S_e), member cover strands):
//  1. every member is oriented like the example (its samples' closest example indices increase)
//     and mapped to the example: segment [i_min, i_max] = min / max closest example index;
//  2. ribbons: greedily, the longest unassigned member is a ribbon centre and takes every
//     unassigned member whose mean distance to it is <= ribbonDistanceMm, whose mean direction
//     differs by <= ribbonAngleDeg and whose segment overlaps the centre's; width w = 2 x the
//     largest member offset (at least minWidthMm);
//  3. subsets: repeatedly a weighted interval schedule (non-overlapping segments of maximal total
//     length, ribbons not yet in a subset weighted up so every ribbon lands in one);
//  4. each ribbon's centre is resampled to i_max - i_min + 1 samples and fixes those example
//     indices; the unmatched segments solve Eq. 3.7 (WispConnection); one wisp per subset, as long
//     as the example strand;
//  5. a wisp starts on the scalp: at the last sample before its first matched one that lies
//     within rootSnapMm of the scalp (else the closest such sample); the root is the nearest scalp
//     point; wisps whose root gap exceeds maxRootGapMm are dropped;
//  6. output strands (Luo et al. 2013 style): strandCount strands spread over the wisps by width x
//     matched length, each offset across its wisp (u in the ribbon plane, v along the surface normal
//     within thicknessMm), rooted on the nearest scalp point, pushed out of the head, resampled.
// Deterministic (itemRng per wisp / strand; tbb over clusters and strands).
#pragma once

#include "algorithms/capture/ScalpSurface.h"
#include "algorithms/capture/StrandVoting.h"
#include "algorithms/capture/WispConnection.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <cstdint>
#include <vector>

namespace hairdig {

struct StrandSynthesisOptions {
  float ribbonDistanceMm = 5.f;   // members this close (mean) to a centre join its ribbon
  float ribbonAngleDeg = 25.f;    // ... and this parallel
  float minWidthMm = 2.f;         // ribbon / wisp width at least (mm)
  float maxWidthMm = 12.f;        // and at most (mm)
  float thicknessMm = 1.5f;       // wisp extent along the surface normal (mm)
  WispConnectionOptions connection;  // Eq. 3.7, alpha = 5
  int maxTipExtension = -1;       // unmatched example samples kept after the last matched one (-1 = all:
                                  // the wisp is as long as the example, thesis Sec. 3.5)
  float rootSnapMm = 8.f;         // a wisp sample this close to the scalp can be its root (mm)
  float maxRootGapMm = 30.f;      // wisps / strands whose first sample is farther from the scalp are dropped
  std::size_t strandCount = 30000;   // output strands
  std::size_t samplesPerStrand = 100;
  float headClearanceMm = 1.f;    // output points are pushed at least this far out of the head
  std::uint64_t seed = 1;
};

struct Ribbon {
  int cluster = 0;
  std::vector<int> covers;          // member cover strands, the centre first
  std::vector<Vec3f> centre;        // resampled centre, iMax - iMin + 1 samples, root -> tip
  int iMin = 0, iMax = 0;           // matched example segment
  float width = 0;                  // mm
  Vec3f span = Vec3f::Zero();       // unit direction across the ribbon
};

struct Wisp {
  int cluster = 0;
  std::vector<int> ribbons;             // indices into SynthesisResult::ribbons
  std::vector<Vec3f> centreline;        // as many samples as the example, world mm
  std::vector<std::uint8_t> matched;    // per sample: taken from a ribbon
  std::vector<Vec3f> span;              // per sample: unit vector across the wisp
  float width = 0;                      // mm
  int rootIndex = 0;                    // first sample of the output strands
  Vec3f root = Vec3f::Zero();           // scalp point the strands start from
  int matchedSamples = 0;
};

struct SynthesisResult {
  std::vector<Ribbon> ribbons;
  std::vector<Wisp> wisps;
  Hairstyle strands;
  std::size_t droppedWisps = 0, droppedStrands = 0;
};

// Approximate signed distance to a closed head mesh (world): nearest vertex v with normal n_v,
// d = (p - v) . n_v (exact enough within a few mm of the surface, where it is used).
class HeadProximity {
 public:
  explicit HeadProximity(const HeadModel& head);
  float signedDistance(const Vec3f& p, Vec3f* normal = nullptr) const;

 private:
  std::unique_ptr<KdTree3> tree_;
  std::vector<Vec3f> normals_;
};

SynthesisResult synthesizeFromClusters(const Hairstyle& cover, const VotingResult& voting, const ScalpSurface& scalp,
                                       const HeadProximity& head, const StrandSynthesisOptions& options,
                                       Progress& progress);

}  // namespace hairdig
