// MaskCoverage (beyond the thesis): how much of the photo's hair mask an example's projected
// strands cover, and how far they spill beyond it. Retrieval (Eq. 5.1-5.2) looks at the strokes
// only, so a few strokes that two styles explain about equally (long wavy strokes down the back lie
// on strands of a voluminous curly style too) can hand the photo to an example far wider than the
// visible hair, or one that leaves part of it empty; the mask shows it at once. The mask is read
// on cells of cellPx x cellPx pixels: hair cells (at least half their pixels hair), empty cells
// (none) and border cells (the rest, which count for neither). An example covers a hair cell when
// one of its projected strand segments passes through it (segments walked in steps of half a
// cell); its coverage is the covered share of the hair cells, its spill the number of empty cells
// its visible segments (both ends in front of the head, HeadDepthMap) pass through, per hair cell.
// Parallel over examples; deterministic.
#pragma once

#include "algorithms/singleview/StandardHead.h"
#include "algorithms/singleview/StrokeRetrieval.h"
#include "model/Photo.h"

#include <span>
#include <vector>

namespace hairdig {

struct MaskCells {
  int cellPx = 8, nx = 0, ny = 0;
  std::vector<std::uint8_t> hair;   // ny * nx: 2 = hair cell, 0 = empty cell, 1 = border cell
  std::size_t hairCells = 0;
};

// The hair cells of a 1-channel mask (non-zero = hair). Throws InputError for an empty mask or cellPx < 1.
MaskCells maskCells(const Photo& mask, int cellPx);

struct MaskCoverage {
  double coverage = 0;   // share of the hair cells covered, [0, 1]
  double spill = 0;      // visible empty cells per hair cell, >= 0
};

// Per given example (index into projected.database), against the mask's hair cells (all zero when
// the mask has no hair cell). headDepth: the head in projected.camera (renderHeadDepth); nullptr =
// every segment counts as visible.
std::vector<MaskCoverage> examplesMaskCoverage(const ProjectedDatabase& projected, std::span<const int> examples,
                                               const MaskCells& cells, const HeadDepthMap* headDepth = nullptr);

}  // namespace hairdig
