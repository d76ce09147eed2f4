// HairstyleCombination: combining the retrieved examples into one large-scale structure
// (thesis sec. 5.3.2, Eq. 5.3-5.5). Each label l is one retrieved example E_l with its best
// matching strand S_l. On a grid over the standard hair volume every cell g gets one label by
// minimising
//   E = sum_g E_d(g, l_g) + sum_{g ~ h} E_s(g, h, l_g, l_h)                         (Eq. 5.3)
// (g over the cells near some example's hair volume, activeMarginCells)
//   E_d(g, l) = dataWeight * min_{s in S_l} |p(g) - p(s)|                            (Eq. 5.4, mm)
//   E_s = 0 if l_g = l_h; compatibleCost (5) if F_lg(g) . F_lh(h) > tau (0.7);
//         incompatibleCost (100) otherwise                                           (Eq. 5.5)
// over the 6-neighbourhood, with alpha-expansion on max-flow (AlphaExpansion). F_l is the directed
// 3-D orientation field of E_l's strands, diffused into the whole grid (common/OrientationField).
// Outputs: the label grid, the combined field F_c (the assigned label's direction per cell) and the
// combined hair volume (the assigned example's volume per cell, its strands' cells dilated by one,
// where enough of the retrieved examples agree, occupancyVote).
// growCombinedHairstyle grows strands from uniform scalp roots through F_c inside that volume: the
// combined hairstyle H_c.
#pragma once

#include "algorithms/common/OrientationField.h"
#include "algorithms/common/StrandGrower.h"
#include "model/Grid3.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <span>
#include <vector>

namespace hairdig {

struct CombinationLabel {
  const Hairstyle* example = nullptr;   // the retrieved example's strands (standard-head frame)
  int bestStrand = -1;                  // S_l, index into example
  // How well the example explains ALL strokes (exampleConsensusCosts: mean px per stroke sample;
  // 0 = unknown, every label alike). Only its differences between labels matter (consensusWeight).
  double consensusCostPx = 0;
};

struct HairstyleCombinationOptions {
  float voxelMm = 8.f;            // combination grid cell (mm)
  float tau = 0.7f;               // compatibility threshold of Eq. 5.5 (dot product)
  double compatibleCost = 5;      // Eq. 5.5
  double incompatibleCost = 100;  // Eq. 5.5
  // Weight of Eq. 5.4 per mm of distance. (Per 8 mm cell, as before, the 100 of an incompatible
  // neighbour outweighed the data of a small region, and the bangs of a bob lost their label.)
  double dataWeight = 1;
  // Volume agreement added to the data term: volumeWeight * |occ_l(g) - v(g)|, occ_l = 1 inside
  // label l's hair volume, v(g) = the fraction of all labels' volumes holding g (0 = Eq. 5.4 alone).
  // Far from every stroke Eq. 5.4 hands whole regions (the bangs over the forehead) to whichever
  // best strand happens to be nearest, even when that example has no hair there and most of
  // the retrieved examples do.
  double volumeWeight = 0;
  // Consensus data term (beyond the thesis; dataCapMm = infinity and consensusWeight = 0 give
  // Eq. 5.4 alone): E_d(g, l) = dataWeight * min(Eq. 5.4 distance, dataCapMm)
  //                              + consensusWeight * (consensusCostPx_l - min_k consensusCostPx_k).
  // Eq. 5.4 alone hands the cells no stroke informs (far from every best strand) to whichever best
  // strand happens to be nearest, so a region of the head far from the strokes grows from an
  // example retrieved for one stroke it barely matched (a 29 px match among 7 px ones), and the
  // combination came out worse in 3-D than the single example that explains all strokes. Capped,
  // every label costs the same there and the example that explains all strokes together (the
  // smallest consensus cost, the baseline's choice) owns those cells; near a stroke its own label
  // still wins unless its example explains the strokes much worse than the consensus.
  float dataCapMm = 40.f;         // mm
  double consensusWeight = 1;     // data cost (mm-equivalent) per px of consensus cost above the best label's
  // The consensus cost caps each stroke's excess over the best label's cost here (px per stroke
  // sample; exampleConsensusCosts), so one stroke no example explains cannot pick the consensus.
  float consensusExcessCapPx = 10.f;
  // Strokes are obeyed (beyond the thesis, which relies on Eq. 5.4 alone): the consensus term is
  // weighed by how far the cell is from every stroke's best strand, 0 within consensusNearMm,
  // rising linearly to 1 at dataCapMm, so near the strokes the nearest stroke's example wins by
  // Eq. 5.4 and a region drawn with several strokes (a fringe drawn with four) goes to their
  // examples. And a stroke owns the hair it passes through: within ownershipMm of a label's best
  // strand, every label of another example that does not own the cell too pays ownershipCost
  // (more than a region boundary of incompatible cells costs, Eq. 5.5).
  float consensusNearMm = 24.f;   // mm
  float ownershipMm = 12.f;       // mm
  double ownershipCost = 1000;    // mm-equivalent data cost
  int occupancyDilation = 1;      // cells added around each example's strands for its hair volume
  int maxCycles = 6;              // alpha-expansion passes
  // The MRF covers the cells within this many cells of some label's hair volume; the others (no
  // hair in any example, so no hair in the combination) keep their Eq. 5.4 arg-min label.
  int activeMarginCells = 1;
  // The combined hair volume keeps a cell of the assigned label's volume only if at least this
  // fraction of all labels' volumes hold it too (0 = off: the assigned label's volume alone). A
  // single long example retrieved among short ones otherwise lends its volume to every cell it
  // wins far from the strokes and the grown hair overflows the photo's silhouette. Off by default
  // since the consensus term gives those cells to the example that explains all strokes: the vote
  // counts labels, not examples, so four strokes retrieving one example out-voted the consensus
  // example's own volume where it owned the cells, and H_c lost hair the baseline keeps (wavy
  // front 501: F1 .925 -> .932 with the vote off, bob back .972 -> .971).
  float occupancyVote = 0.f;
  Eigen::AlignedBox3f box;        // empty = hairBox(head)
};

struct CombinationResult {
  LabelGrid labels;               // label per cell (index into the labels given)
  OrientationField combined;      // F_c (direction per cell) with density = assigned volume
  ScalarGrid occupancy;           // 1 inside the combined hair volume, 0 outside
  std::vector<OrientationField> fields;   // F_l per label
  std::vector<ScalarGrid> volumes;        // hair volume of each label's example (1 inside)
  std::vector<int> exampleGroup;          // per label: the first label with the same example (labels sharing one)
  ScalarGrid vote;                        // 1 where at least occupancyVote of the labels' volumes hold the cell
  double initialEnergy = 0, energy = 0;   // before (per-cell data arg-min) / after alpha-expansion
  int cycles = 0;
  std::vector<std::size_t> cellsPerLabel;
};

// Throws InputError without labels or with a label whose example or best strand is invalid.
CombinationResult combineExamples(std::span<const CombinationLabel> labels, const HeadModel& head,
                                  const HairstyleCombinationOptions& options, Progress& progress);

struct CombinedGrowthOptions {
  std::size_t strands = 10000;   // roots on the scalp (uniform by area)
  std::uint64_t seed = 7;
  StrandGrowerOptions grower;    // resampleTo = 100 points by default
  // Label-consistent growth (an extension, false = through F_c): from every root one strand is
  // grown through each retrieved example's own field F_l, inside its volume where the labels' vote
  // keeps hair, and the root keeps the strand with the largest fraction of points in cells labelled
  // with that example (ties: the longer, then the first label). Growing through F_c instead
  // follows the label of the root's cells: a bob's bangs labelled bob in front of the forehead but
  // another example at the hairline roots (combed back there) are never reached by any strand.
  bool labelConsistent = true;
};

// H_c: strands grown from the scalp through the combination (label-consistent, or through F_c
// inside the combined volume), off the head.
Hairstyle growCombinedHairstyle(const CombinationResult& combination, const HeadModel& head,
                                const CombinedGrowthOptions& options, Progress& progress);

// Grows strands through one example's field (the baseline "single best retrieved example").
Hairstyle growFromField(const OrientationField& field, const ScalarGrid* occupancy, const HeadModel& head,
                        const CombinedGrowthOptions& options, Progress& progress);

}  // namespace hairdig
