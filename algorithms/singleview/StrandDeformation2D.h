// StrandDeformation2D: matching visible strands to the photo's 2-D orientation map (thesis sec.
// 5.4.1, Eq. 5.6). A strand is visible iff its root is (not hidden behind the head, inside the
// image). Each visible strand is deformed gradually over `iterations` steps; in every step it is
// projected, and its 2-D sample positions p minimise
//   sum_i |p_i - pbar_i|^2 + alpha1 |p_{i+1} - p_i - M(s_i) delta|^2
//         + alpha2 |p_{i-1} - 2 p_i + p_{i+1}|^2                                   (Eq. 5.6)
// with pbar "the initial position of sample s_i before the deformation" (anchorToInitial; the
// steps are then fixed-point iterations of the non-linear problem, the map being looked up at the
// current positions, and a strand cannot drift further than the position term allows; without it
// pbar is the position at the start of each step and 100 steps let strands wander off the
// hair), M(s_i) the unit orientation of the map at
// sample i (sign chosen along the current segment; where the map has no confidence the current
// segment direction is used, i.e. no pull), and delta the strand's mean projected segment
// length. The normal equations (I + alpha1 D^T D + alpha2 L^T L) p = b are the same for x and y and
// for every strand of n points, so each n is factorised once (Eigen SimplicialLDLT) and each step
// is one sparse solve. The root is held in place (weight rootWeight). The deformed 2-D positions
// are lifted back to 3-D at each sample's camera depth. Parallel over strands, deterministic.
#pragma once

#include "algorithms/singleview/StandardHead.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/OrientationMap.h"
#include "model/Progress.h"

#include <cstdint>
#include <vector>

namespace hairdig {

struct StrandDeformationOptions {
  double alpha1 = 10;          // orientation weight of Eq. 5.6
  double alpha2 = 10;          // curvature weight of Eq. 5.6
  int iterations = 100;        // gradual deformation steps (thesis: 100)
  double rootWeight = 1e4;     // weight holding the root's projection in place
  double positionWeight = 1;   // weight of the position term |p_i - pbar_i|^2 (Eq. 5.6: 1)
  bool anchorToInitial = true; // pbar = positions before the deformation (false: before each step)
  float minConfidence = 0.02f; // map pixels below this confidence give no orientation pull
};

// 1 per strand whose root is visible in the camera (inside the image, not behind the head).
std::vector<std::uint8_t> visibleRoots(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* headDepth);

// The front-most strand per pixel of the projected segments (sampled every 0.25 px, camera depth),
// -1 where none; `depth` (optional) receives that strand's depth per pixel (infinity where none).
std::vector<int> frontMostStrandPerPixel(const Hairstyle& hair, const Camera& camera,
                                         std::vector<double>* depth = nullptr);

// Beyond the thesis: 1 per strand that shows in the view, i.e. is the front-most hair at
// minPixels or more pixels of a z-buffer of the projected segments (sampled every 0.25 px, camera
// depth, pixels where the head is in front skipped). Eq. 5.6 deforms the strands with a visible
// root; a strand rooted behind the head (far side, back of the neck) can still lie on top where it
// hangs into view, and the photo's orientation is what its render should show there.
std::vector<std::uint8_t> frontStrands(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* headDepth,
                                       int minPixels = 4);

// Deforms the strands with deform[s] != 0 in place; returns how many were deformed.
std::size_t deformStrandsToOrientationMap(Hairstyle& hair, const Camera& camera, const OrientationMap& map,
                                          const std::vector<std::uint8_t>& deform,
                                          const StrandDeformationOptions& options, Progress& progress);

// Mean sign-free angle (degrees) between the strands' projected segments and the map, over the
// segments of the given strands whose midpoint falls on a confident map pixel.
double meanProjectedOrientationError(const Hairstyle& hair, const Camera& camera, const OrientationMap& map,
                                     const std::vector<std::uint8_t>& which, float minConfidence = 0.02f);

}  // namespace hairdig
