// StrandResample: every strand to the same point count, so the next tool gets what it expects
// (GaussianHaircut, HAAR and Neural Haircut use 100 points per strand; Unreal's groom importer any).
// Points are placed at equal arc-length steps s_j = L * j / (n - 1), j = 0..n-1, along the input
// polyline (cumulative lengths in double precision), so the root (j = 0) and the tip (j = n - 1)
// are the input's bit for bit and the length of the result never exceeds the input's (chords of
// the same polyline; equal for straight strands). Thickness and colour, when present, are
// interpolated linearly at the same arc-length parameter. Strands with fewer than 2 points are
// copied unchanged (.data uses 1-point strands for "no hair here"); zero-length strands become n
// copies of their root. Units: whatever the input's (the construction is scale invariant).
#pragma once

#include "model/Hairstyle.h"

#include <cstddef>

namespace hairdig {

// Throws std::invalid_argument for points < 2.
Hairstyle resampleStrands(const Hairstyle& hair, std::size_t points);

}  // namespace hairdig
