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
//  6. output strands, "synthesized from the wisps" (Luo et al. 2013): tens of thousands of roots
//     sampled uniformly on the scalp grow through a DIRECTED flow field of the hair volume:
//       - samples: the member cover strands of every cluster, oriented root -> tip by their
//         example (weight 1); the cover strands of no cluster and the captured hair points
//         (optional), signed like the nearest oriented samples (weights unclusteredFieldWeight,
//         pointFieldWeight); the wisps from their scalp root on, only in the data's gaps
//         (farther than wispGapMm from any of those; weight wispFieldWeight): they bridge the
//         holes between ribbons and connect them to the scalp. Wisp samples everywhere would
//         replace the data by the examples' shapes (wisp precision is lower than the covers');
//       - field: splatted on a fieldVoxelMm grid and diffused (OrientationField, directed), so
//         the hidden inner layers take the directions of the captured outer ones;
//       - hair volume: cells within volumeRadiusMm of a sample, filled from there towards the
//         head centre down to the scalp (at most fillDepthMm): the captured outer layer covers
//         the inner ones; strands stop where they leave it (StrandGrower, head SDF grid);
//       - cover-anchored strands (up to coverStrandShare x strandCount, before the scalp roots):
//         the strands are synthesised from the captured wisps themselves, as the thesis does:
//         every oriented cover strand is extended backwards through the reversed field until it
//         stops at the head; within rootSnapMm of the scalp it is rooted on the nearest scalp
//         point, else it joins the rooted strand passing within coverJoinMm of its start in its
//         direction (that strand's prefix, then the cover); its tip continues through the field.
//         Straight and wavy hair extend the tips only when the rooted covers take the whole budget
//         (coverStrandShare x strandCount): then no strand grows from the scalp through the hidden
//         hair below the covers' tips, and the extensions are the only recall there; otherwise the
//         scalp-grown strands cover it more precisely.
//         A gridded field averages curls whose phase differs between neighbouring wisps; the
//         cover strands keep them, which is why they come first; the remaining strands grow from
//         scalp roots;
//       - curly hair (HelicalDetail: the covers fit helices of one handedness): every sample
//         farther than helical.observedMm from a cover sample becomes a helix of the covers' radius /
//         period about the strand's moving-average axis, in phase with the adjacent observed curl
//         (the diffused field averages the curls into their axes);
//       - curly hair: the cells of the field that no sample reached (density <= helical.axisMaxDensity)
//         take a second field of the wisp AXES: the hair points' orientations turned back by the curl's
//         lean (HelicalDetail turnToWispAxes), on helical.axisVoxelMm cells, diffused; the diffused
//         curl field alone leads the hidden parts off the wisp axes;
//       - curly hair, beyond the thesis: a sample is observed only when it lies near a cover sample AND
//         runs along it (HelicalDetail CoverObservation, helical.observedMm 2.5, observedMaxDeg 30: a
//         field-grown path crossing a captured curl is re-curled, not kept); every strand ends at its
//         last observed sample (helical.trimUnobservedTips: the grown tips beyond the captured hair run
//         through the hidden interior, precision ~0.5 there); scalp-grown strands with less than
//         helical.minObservedShare (0.4) of their samples observed are replaced by strands from further
//         roots (the rounds below), so fewer strands fill the interior where no capture constrains them;
//       - every hair, beyond the thesis (observeUncurled): the same observation rule bounds straight
//         and wavy strands by the evidence: they end at their last observed sample and observed
//         samples are pulled towards the covers (without it the strands of artist-made grooms ran
//         on twice the truth's length); minObservedShare stays curly-only (on straight hair it drops
//         the hidden inner layers);
//       - every hair, beyond the thesis (rootEmergenceMm): within a few mm of the scalp the field is
//         turned towards the scalp normal, so strands leave the scalp steeply as real hair does
//         (the scan never sees it there; the diffused field of the outer layer runs along the scalp);
//     then pushed out of the head and resampled (FinalStrands::FromScalp, the default).
//     FinalStrands::AcrossWisps (the earlier variant) spreads strandCount strands over the wisps by
//     width x matched length instead, each offset across its wisp (u in the ribbon plane, v along
//     the surface normal within thicknessMm): only the captured surface is filled.
// Deterministic (itemRng per wisp / strand; tbb over clusters and strands; fixed-order splats).
#pragma once

#include "algorithms/capture/HelicalDetail.h"
#include "algorithms/capture/ScalpSurface.h"
#include "algorithms/capture/StrandVoting.h"
#include "algorithms/capture/WispConnection.h"
#include "algorithms/scene/HeadDistanceField.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <cstdint>
#include <span>
#include <vector>

namespace hairdig {

enum class FinalStrands { FromScalp, AcrossWisps };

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
  FinalStrands finalStrands = FinalStrands::FromScalp;  // step 6 variant (see above)
  float fieldVoxelMm = 3.f;          // FromScalp: flow field / hair volume cell (mm)
  float wispFieldWeight = 0.f;       // FromScalp: weight of wisp samples in the field (member covers: 1) ...
  float wispGapMm = 8.f;             // ... where no captured sample lies this close (the data's gaps).
                                     // 0 by default: wisp samples replace the data by the examples'
                                     // less precise shapes
  float unclusteredFieldWeight = 0.5f;  // FromScalp: weight of cover strands of no cluster
  float pointFieldWeight = 1.f;      // FromScalp: weight of a captured hair point (when given)
  float headVoxelMm = 4.f;           // FromScalp: head signed-distance grid cell (mm)
  float orientReachMm = 20.f;        // FromScalp: unclustered covers take the sign of oriented samples this close
  float volumeRadiusMm = 4.5f;       // FromScalp: hair volume = within this of a sample (mm) ...
  float fillDepthMm = 40.f;          // ... and up to this far beneath it towards the head centre (mm)
  bool fillTowardsAxis = true;       // below the head centre fill towards the vertical head axis instead
  bool useHairVolume = true;         // false: strands stop only at maxStrandLengthMm / the field's grid
  float rootLiftMm = 2.f;            // FromScalp: growth starts this far above the scalp (mm)
  float growStepMm = 1.5f;           // FromScalp: integration step (mm)
  float maxStrandLengthMm = 600.f;   // FromScalp: length cap (mm)
  float maxTurnDeg = 45.f;           // FromScalp: growth stops at a sharper turn per step (degrees)
  float minStrandLengthMm = 10.f;    // FromScalp: shorter strands are dropped (mm)
  std::size_t samplesPerStrand = 100;  // output samples per strand, at least ...
  float outputSpacingMm = 2.f;       // ... and FromScalp: at most this far apart (mm; 0 = exactly
                                     // samplesPerStrand). Point-wise recall needs a predicted point
                                     // within 3 mm: 100 samples on a 400 mm strand are 4 mm apart
  float coverStrandShare = 1.f;   // FromScalp: up to this fraction of strandCount are cover-anchored
                                  // strands (oriented cover strands joined to the scalp backwards
                                  // through the flow field); the rest grow from scalp roots
  bool coverExtendTips = true;    // cover-anchored: continue through the field beyond the cover's tip;
                                  // curly hair always (then cut at its last observed sample, helical),
                                  // straight / wavy hair only when the rooted covers fill the budget
  bool coverExtendUncurledTips = false;  // ... straight / wavy hair always (see the header)
  float coverJoinMm = 6.f;        // cover-anchored: one whose backward extension stops farther from the
                                  // scalp joins the rooted strand passing this close to its start (mm) ...
  float coverJoinDeg = 45.f;      // ... in about its direction (degrees)
  float headClearanceMm = 1.f;    // output points are pushed at least this far out of the head
  HelicalDetailOptions helical;   // FromScalp: curls of the covers continued into the unobserved parts
  // FromScalp, beyond the thesis: real hair leaves the scalp steeply and the scan never sees it
  // there, so the flow field within rootEmergenceMm of the scalp is turned towards the scalp normal
  // (direction + rootEmergenceWeight x (1 - d / rootEmergenceMm) x normal, renormalised; 0 = off).
  float rootEmergenceMm = 6.f;
  float rootEmergenceWeight = 1.f;
  bool observeUncurled = true;    // FromScalp: straight / wavy hair too take curly hair's observation rule
                                  // (helical.observedMm / observedMaxDeg / trimUnobservedTips / coverPull;
                                  // no re-curl, no minObservedShare): tips end at their last observed
                                  // sample; lengths bounded by the evidence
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
  std::vector<std::int8_t> coverDirection;  // per cover strand: +1 stored root -> tip, -1 reversed, 0 unknown
  std::size_t droppedWisps = 0, droppedStrands = 0;
  std::size_t rootsTried = 0;               // FromScalp: scalp roots grown (kept + dropped)
  std::size_t coverAnchored = 0;            // FromScalp: output strands that contain a cover strand
  HelixShape helix;                         // FromScalp: the covers' curl (curly: unobserved parts re-curled)
};

// hairPoints / hairOrientations (optional, same size): the captured hair points with their
// sign-ambiguous orientations; FromScalp adds them to the flow field and the hair volume, signed
// like the nearest oriented cluster sample (weight pointFieldWeight).
SynthesisResult synthesizeFromClusters(const Hairstyle& cover, const VotingResult& voting, const ScalpSurface& scalp,
                                       const HeadDistance& head, const StrandSynthesisOptions& options,
                                       Progress& progress, std::span<const Vec3f> hairPoints = {},
                                       std::span<const Vec3f> hairOrientations = {});

}  // namespace hairdig
