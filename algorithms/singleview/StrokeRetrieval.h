// StrokeRetrieval: example retrieval from user strokes (thesis sec. 5.3.1, Eq. 5.1-5.2).
// Every strand S of every example E is projected into the photo with the aligned camera T; a
// stroke U (root -> tip, resampled to strokeSamples points evenly by arc length) is compared with
//   D(U, S) = sum_{s_i in U} min_{s_j in S} |p(s_i) - p(s_j)|             (Eq. 5.1, pixels)
// where the min runs over the projected strand polyline (its segments, so the coarse stored
// sampling does not bias long strands; pointToSegment = false uses its vertices only), and
//   D(U, E) = min_{S in E} D(U, S)                                          (Eq. 5.2).
// Extension (reverseWeight, 0 = the thesis' one-sided sum): Eq. 5.1 only asks the stroke to lie on
// the strand, so a long strand passing over a short stroke (a long wavy strand over a bob's side,
// a strand from the back of the head crossing the bangs) costs as little as a strand that starts
// and ends where the stroke does. The cost therefore adds the reverse sum, every projected strand
// vertex's distance to the stroke polyline, scaled to the stroke's sample count:
//   D'(U, S) = D(U, S) + reverseWeight * |U| / |S| * sum_{s_j in S} min_{u} |p(s_j) - u|.
// The best example and its best strand are returned. Speed: the database is projected once per
// camera (ProjectedDatabase, parallel), with per strand its box and the boxes of its chunks of 6
// segments, and per example its strands in image order (Z-order) in groups of 32 with their union
// boxes. A query visits an example's groups best first (the first group whose box bound exceeds
// the best cost so far ends it), drops a strand as soon as a lower bound (its box, its chunk boxes
// per stroke sample plus the running sum) or the running sum exceeds the best cost found so far
// (an atomic shared by the parallel example loop), and finds each sample's nearest segment through
// the nearest chunks only. The bounds carry a margin over float rounding, pruning is strict and
// ties go to the smaller (example, strand), so the answer is the exhaustive search's, bit for bit,
// whatever the thread count (test Retrieval.ChunkBoundsChangeNoResult).
#pragma once

#include "algorithms/singleview/HairstyleDatabase.h"
#include "model/Camera.h"
#include "model/Stroke2D.h"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace hairdig {

struct StrokeRetrievalOptions {
  int strokeSamples = 16;       // samples of the stroke in Eq. 5.1 (>= 2)
  bool pointToSegment = true;   // distance to the projected polyline (true) or to its vertices
  float reverseWeight = 1.f;    // weight of the strand-to-stroke sum (0 = Eq. 5.1 alone), see above
  // The reverse sum runs over the strand vertices that project inside the photo only (mean over
  // them): hair leaving the frame (long hair below the shoulders in a head-and-shoulders photo)
  // cannot be traced, and the full sum ranks every example longer than the frame behind short ones.
  bool reverseInsideImage = true;
  float orientationWeightPx = 0.f;  // px added per stroke sample times (1 - |cos|) to the nearest segment (0 = off)
  int prePassStep = 16;         // sparse pre-pass over every n-th strand for the pruning bound (<= 1 = off)
  // Consistent retrieval of several strokes (retrieveExamples, see above; 0 = every stroke on its own).
  float consistencyWeight = 3.f;   // weight of the other strokes' mean normalised cost
  float candidateSlack = 0.6f;     // candidates: normalised cost r_k(E) <= 1 + slack (see retrieveExamples)
  float consistencyCap = 3.f;      // normalised costs are truncated here
  float consistencyFloorPx = 2.f;  // px per sample added to costs before normalising
  // Mask coverage (retrieveExamples with a mask, beyond the thesis; see MaskCoverage): a candidate's
  // score also adds coverageWeight x (the share of the mask's hair cells its strands leave empty +
  // its spill outside the mask): strokes alone can pick an example of another style whose hair
  // spills far outside the mask. 0 = retrieval by strokes alone. Larger weights fix more such
  // picks but let the single best example beat the whole pipeline where one example already fits.
  float coverageWeight = 3.f;
  int coverageCellPx = 8;          // mask cell (pixels)
  // Visible strands only (beyond the thesis, whose Eq. 5.1 projects every strand; off by default):
  // strand points hidden behind the standard head (by occlusionMarginMm, HeadDepthMap) are left out
  // of the projection, and segments touching them out of the distances, when the caller passes the
  // head's depth to projectDatabase / exampleStrokeCost. A TD draws on the hair they see: on the
  // NASA portrait, strokes over the forehead go to strands that cross the top of the head and fall
  // down the back (hidden from the crown on), and the combined hairstyle leaves the forehead bare;
  // with this on the fringe covers it. Off by default: on synthetic scenes it drops some runs,
  // back views above all, below the single-example baseline.
  bool visibleStrandsOnly = false;
  float occlusionMarginMm = 40.f;   // only points this far behind the head's surface are hidden (mm): hair crossing
                                    // to the far side, not hair grazing the head's outline
};

struct MaskCells;
struct HeadDepthMap;

struct ProjectedDatabase {
  const HairstyleDatabase* database = nullptr;
  Camera camera;
  // Per example: projected points (pixels; points behind the camera get a far-away sentinel),
  // in the layout of example.strands, and per strand its pixel bounding box (x0, y0, x1, y1),
  // followed by one box per group of 32 strands of `order`.
  std::vector<std::vector<Eigen::Vector2f>> points;
  std::vector<std::vector<Eigen::Vector4f>> boxes;
  // Per example, its strand indices in image order (Z-order of the box centres): the groups of
  // consecutive strands of this order are compact in the photo, so their boxes prune well.
  std::vector<std::vector<std::uint32_t>> order;
  // Per example, the boxes of every strand's chunks of 6 consecutive segments (strand s's are
  // chunkBoxes[e][chunkBegin[e][s] .. chunkBegin[e][s + 1])): lower bounds of Eq. 5.1's per-sample
  // distances, so most strands are dropped or evaluated on a few segments.
  std::vector<std::vector<Eigen::Vector4f>> chunkBoxes;
  std::vector<std::vector<std::uint32_t>> chunkBegin;
};

// headDepth (renderHeadDepth(head, camera), nullptr = none): points hidden behind the head get the
// far-away sentinel too (see visibleStrandsOnly), and per-strand boxes cover the others only.
ProjectedDatabase projectDatabase(const HairstyleDatabase& db, const Camera& camera,
                                  const HeadDepthMap* headDepth = nullptr, float occlusionMarginMm = 2.f);

struct RetrievalMatch {
  int example = -1;   // index into the database
  int strand = -1;    // best strand of that example
  double cost = std::numeric_limits<double>::infinity();   // min_S D'(U, S) in pixels (sum over samples)
  double meanDistancePx() const { return cost; }
  int samples = 0;
};

// Resamples a stroke to n points evenly spaced by arc length (a 1-point stroke is repeated).
std::vector<Eigen::Vector2f> resampleStroke(const Stroke2D& stroke, int n);

// Eq. 5.1 for one projected strand (pixels).
double strokeStrandDistance(std::span<const Eigen::Vector2f> strokeSamples, std::span<const Eigen::Vector2f> strand,
                            bool pointToSegment);

// D'(U, S) of the header comment: Eq. 5.1 plus the weighted reverse sum (pixels). With
// reverseInsideImage only the strand vertices inside [0, imageSize] enter the reverse sum (its
// mean over them).
double strokeMatchCost(std::span<const Eigen::Vector2f> strokeSamples, std::span<const Eigen::Vector2f> strand,
                       const StrokeRetrievalOptions& options,
                       const Eigen::Vector2f& imageSize = Eigen::Vector2f::Constant(std::numeric_limits<float>::max()));

// The best example for one stroke. Throws InputError for an empty stroke or database.
RetrievalMatch retrieveExample(const ProjectedDatabase& projected, const Stroke2D& stroke,
                               const StrokeRetrievalOptions& options);
// One match per stroke, in stroke order (match.cost / samples = mean distance per sample, px).
// With several strokes and consistencyWeight > 0, a stroke's example is chosen among its
// candidates (r_k(E) <= 1 + candidateSlack, r below; D(U_k, E) of Eq. 5.2) by
//   r_k(E) + consistencyWeight * mean_{j != k} r_j(E),  r_j(E) = min(cap, (D(U_j, E) + f) / (D_j* + f))
// (D_j* = stroke j's best cost, f = consistencyFloorPx per sample): of two examples that explain a
// stroke about equally well, the one that also explains the other strokes wins (an extension of
// the thesis: Eq. 5.2 alone hands a straight stroke to a curly example 1 px closer, and the
// combination then grows curls into straight hair). The returned strand is the chosen example's
// best strand for the stroke.
// With `mask` (its hair cells) and coverageWeight > 0 that joint score (several strokes) also adds
//   coverageWeight * (1 - coverage(E) + spill(E))   (examplesMaskCoverage, with headDepth).
std::vector<RetrievalMatch> retrieveExamples(const ProjectedDatabase& projected, std::span<const Stroke2D> strokes,
                                             const StrokeRetrievalOptions& options, const MaskCells* mask = nullptr,
                                             const HeadDepthMap* headDepth = nullptr);

// D(U, E) for one given example (its strands projected with `camera`): min over its strands of
// strokeMatchCost, in pixels (infinity when no strand projects).
double exampleStrokeCost(const Hairstyle& example, const Camera& camera, const Stroke2D& stroke,
                         const StrokeRetrievalOptions& options, const HeadDepthMap* headDepth = nullptr);

// Per given example (index into the database), how well it explains every stroke at once: the
// mean over the strokes of min(c_k(E) - min_F c_k(F), excessCapPx), c_k(E) = D'(U_k, E) / |U_k|
// (px per sample, D' of the header comment, the cost exampleStrokeCost gives) and F over the given
// examples. With the cap, one stroke that no example explains (37 vs 57 px) cannot outweigh the
// others (infinity = the plain mean excess, the ranking of the sum of costs). Infinity when none
// of its strands projects. Parallel over (stroke, example) pairs; deterministic.
std::vector<double> exampleConsensusCosts(const ProjectedDatabase& projected, std::span<const Stroke2D> strokes,
                                          std::span<const int> examples, const StrokeRetrievalOptions& options,
                                          float excessCapPx = std::numeric_limits<float>::infinity());

// Checks the strokes against an image: at least one stroke, each with >= 2 points and a length
// >= 5 px, and every point inside [0, width) x [0, height) (with a 2 px tolerance). Throws
// InputError "<name>: stroke k ..." otherwise.
void validateStrokes(std::span<const Stroke2D> strokes, int width, int height, const std::string& name);

}  // namespace hairdig
