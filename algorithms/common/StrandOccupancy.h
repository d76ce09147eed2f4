// StrandOccupancy: the cells of a grid that strands pass through, dilated (a binary hair volume).
// Each segment is sampled in steps of at most half a voxel and every sample marks its nearest cell
// (a cell only clipped at a corner can be missed; the dilation covers it); the marked cells are
// then dilated by a (2 dilation + 1)^3 cube. Used for the hair volumes of the
// single-view database (thesis sec. 5.2) and of the combination's compatibility test (Eq. 5.4).
#pragma once

#include "model/Grid3.h"
#include "model/Hairstyle.h"

namespace hairdig {

// Sets every cell of `grid` to 1 where a strand passes within `dilation` cells (Chebyshev), else 0.
void markStrandOccupancy(const Hairstyle& hair, ScalarGrid& grid, int dilation);

}  // namespace hairdig
