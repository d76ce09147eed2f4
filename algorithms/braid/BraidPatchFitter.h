// BraidPatchFitter: random-sampling patch fitting (Hu 2019, section 4.4, Eq. 4.2).
//
// For one example patch P_e of the database, N fits (starts) each begin from a random pose: the
// patch centre at a uniformly drawn scan point (moved inward along that point's normal by a quarter
// of the patch thickness when the scan has normals), a uniformly random unit quaternion (redrawn
// until the patch's braiding axis is within startAxisConeDeg of the hair orientation at that point
// and its face side looks out of the surface: our addition; a uniform quaternion wastes most starts
// across the hair flow, and a fishtail's 7 thin locks then got no start in the right basin on one
// of two seeds), and a
// scale of U(1 - scaleJitter, 1 + scaleJitter) times the per-axis estimate from the scale lines.
// Then rigidIterations of rigid ICP (per patch sample, of its matchNeighbors closest scan points (KdTree3)
// the one of least Eq. 4.2 distance, so a crossing lock of another direction is not matched; weighted
// Kabsch; the correspondence weight is the squared cosine between the patch and scan orientations,
// correspondences farther than the trim distance are rejected; the first third of the iterations
// use twice the trim distance; with scan normals, a scan point whose normal faces away from the
// sample's outward normal is no match (normalMinCos, our addition: on a one-sided scan the far side
// of every tube otherwise matches the seen side and pulls the patch toward the scanner) and
// nonRigidIterations of non-rigid ICP: an embedded deformation
// (Sumner et al. 2007, the regularised non-rigid ICP of [59]) with `deformationNodes` affine nodes
// along the patch's y axis; a patch point moves by the hat-function blend of its two neighbouring
// nodes, x' = sum_k w_k(y) (A_k (x - g_k) + g_k + b_k); each iteration solves the linear least
// squares of the data term plus the ED smoothness term |A_k (g_j - g_k) + g_k + b_k - g_j - b_j|^2
// and |A_k - I|^2, so bending, twist and taper of the input braid are followed.
// Fitting error (Eq. 4.2), per patch sample i with closest scan point c_i:
//   e_i = |p(c_i) - p(v_i)|^2 + alpha |o(c_i) -+ o(v_i)|^2   (orientations sign-agnostic:
//   |o_c -+ o_v|^2 = 2 - 2 |o_c . o_v|), and e_i = trim^2 + alpha for samples without a scan point
//   within the trim distance (occluded or off the braid); error = mean of e_i (mm^2).
// Parallel over starts (oneTBB); start s of patch p draws from itemRng(seed ^ hash(p), s), so the
// result does not depend on the thread count.
#pragma once

#include "algorithms/braid/BraidPatch.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace hairdig {

class KdTree3;

struct PatchFitOptions {
  int starts = 100;               // N random starts per patch (thesis: 100)
  int rigidIterations = 30;       // thesis: 30
  int nonRigidIterations = 30;    // thesis: 30
  float alpha = 100.f;            // orientation weight of Eq. 4.2 (thesis: 100)
  // Start orientation (our addition): the random quaternion is redrawn until the patch's y axis is within
  // this angle of the hair orientation at the start point (and its +z face on the outer side of the
  // point's normal, when the scan has normals); >= 90 = any quaternion, as in the thesis.
  float startAxisConeDeg = 30.f;
  int maxStartDraws = 200;        // redraws before the last drawn quaternion is taken as it is
  float scaleJitter = 0.1f;       // initial scale in [1 - j, 1 + j] x the estimate (thesis: 0.9-1.1)
  float trimDistanceMm = 8.f;     // correspondences farther than this are rejected (mm)
  int samplePoints = 600;         // patch surface samples used by ICP
  int matchNeighbors = 8;         // ICP correspondence: of this many closest scan points, the one of least Eq. 4.2
                                  // distance (1 = the closest point)
  // Normal compatibility (our addition, for one-sided scans): with scan normals, a correspondence
  // needs cos(scan normal, the patch sample's outward normal) >= this; < -1 = off (the thesis).
  float normalMinCos = 0.f;
  int deformationNodes = 6;       // non-rigid: affine nodes along the patch's y axis (>= 2)
  float smoothWeight = 1.f;       // non-rigid: ED smoothness weight (relative)
  float rigidityWeight = 1.f;     // non-rigid: weight keeping node affines near the identity (relative)
  int keepCandidates = 20;        // best distinct fits kept per patch (selectCandidates)
  float distinctFraction = 0.3f;  // fits whose centres are closer than this x scaled period are duplicates
  float maxCandidateError = 45.f; // fits with a larger error are never candidates (mm^2); braids fit at 13-25 (up to 35 at
                                  // the braid's start); unbraided hair is rejected by the evidence test (BraidOptions)
  float candidateErrorRatio = 2.5f;// runBraidCapture: candidates need error <= ratio x the best error of all patches
                                  // (the braid's start, among converging hair, fits at ~2.3x the best)
  float tailCandidateErrorRatio = 1.8f;// the same for tail patches (poor tail fits at the braid's start swap strands)
  float typeErrorRatio = 1.3f;    // runBraidCapture: and a type whose best error is <= ratio x the best of all types
  int propagationRounds = 6;      // propagate(): rounds of shifted restarts from good fits (0 = off)
  int propagationFrontier = 8;    // propagate(): at most this many fits (the best) restart per round
  float propagationShift = 0.5f;  // propagate(): shift along the fitted axis, in scaled periods
  float propagationScaleStep = 0.07f;  // propagate(): each shifted restart also tries the cross-section (x, z)
                                       // scale x (1 -+ step) and keeps the best (0 = off)
  std::uint64_t seed = 1;
};

struct FittedPatch {
  int patch = -1;                                  // database index
  int start = -1;                                  // start index
  Eigen::Vector3f scale = Eigen::Vector3f::Ones(); // natural-frame per-axis scale
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();   // rigid: x = R (S p) + t
  std::vector<float> nodeY;                        // natural y of the deformation nodes
  std::vector<Eigen::Vector3f> nodeG;              // rigid world positions of the nodes
  std::vector<Eigen::Matrix3f> nodeA;              // node affines (identity = rigid)
  std::vector<Eigen::Vector3f> nodeB;              // node translations
  float error = 0.f;                               // Eq. 4.2, mean per sample (mm^2)
  float inlierFraction = 0.f;                      // samples with a scan point within the trim distance
  Eigen::Vector3f center = Eigen::Vector3f::Zero();  // world centre of the fitted samples

  // Natural-frame point / direction -> world (rigid + non-rigid).
  Eigen::Vector3f apply(const Eigen::Vector3f& natural) const;
  Eigen::Vector3f applyDirection(const Eigen::Vector3f& natural, const Eigen::Vector3f& dir) const;
  // World unit vector of the patch's braiding direction (+y) at its centre.
  Eigen::Vector3f axis() const;
};

// The fitted patch geometry in world coordinates.
struct FittedGeometry {
  std::vector<Centerline> centerlines;
  std::vector<Eigen::Vector3f> vertices, orientations;   // surface vertices, unit orientations
  std::vector<int> tubeOfVertex;
  float tubeRadius = 0.f;                                // patch radius x mean (x, z) scale
};
FittedGeometry fittedGeometry(const BraidPatch& patch, const FittedPatch& fit);

class BraidPatchFitter {
 public:
  // The scan needs orientations (InputError otherwise); normals are optional.
  explicit BraidPatchFitter(const PointCloud& scan, const std::string& nameForErrors = "scan");
  ~BraidPatchFitter();
  BraidPatchFitter(const BraidPatchFitter&) = delete;
  BraidPatchFitter& operator=(const BraidPatchFitter&) = delete;

  // All options.starts fits of one patch, in start order.
  std::vector<FittedPatch> fit(const BraidPatch& patch, int patchIndex, const Eigen::Vector3f& scaleEstimate,
                               const PatchFitOptions& options, Progress& progress) const;
  // One fit from a given initial pose (used by fit(); exposed for tests).
  FittedPatch fitFrom(const BraidPatch& patch, int patchIndex, const Eigen::Vector3f& scale,
                      const Eigen::Matrix3f& rotation, const Eigen::Vector3f& translation,
                      const PatchFitOptions& options) const;
  // Coverage completion (our addition to the random sampling of section 4.4, so that a long braid
  // is covered end to end with N = 100): every fit with error <= maxError restarts the ICP from
  // its own pose shifted by +-propagationShift periods along its axis (cross-section scale times 1 and
  // 1 -+ propagationScaleStep, the best of the three); new fits within maxError
  // whose centres are not duplicates (distinctFraction), or that beat every fit they duplicate, are kept and propagate in the next round.
  // Each round propagates at most propagationFrontier fits, the best first (bounded time: uncapped,
  // a fishtail's many near-equal fits took 120 s).
  // Deterministic (seeds in order, parallel within a round).
  std::vector<FittedPatch> propagate(const BraidPatch& patch, int patchIndex, const std::vector<FittedPatch>& fits,
                                     float maxError, const PatchFitOptions& options, Progress& progress) const;
  // The fit restarted (rigid + non-rigid ICP) from its own rigid pose with its scale multiplied
  // by `factor` about the patch centre (the scale calibration of runBraidCapture).
  FittedPatch refitScaled(const BraidPatch& patch, const FittedPatch& fit, float factor,
                          const PatchFitOptions& options) const;
  // The same with a per-axis factor (natural frame: x width, y period, z thickness).
  FittedPatch refitScaled(const BraidPatch& patch, const FittedPatch& fit, const Eigen::Vector3f& factor,
                          const PatchFitOptions& options) const;
  // Braid evidence of a fit: alpha x the mean orientation term of Eq. 4.2 over the scan points
  // matched by the samples (within the trim distance), for the patch's own orientations and for
  // the straight-hair null model (one direction for all of them: the principal axis of their
  // orientations). A braid's crossing strands make the null model much worse; on unbraided hair
  // it is better, whatever the patch's pose.
  struct Evidence {
    float patchOrientation = 0.f, straightOrientation = 0.f;   // alpha x mean orientation term
    int matched = 0;                                           // samples with a scan point
  };
  Evidence evidence(const BraidPatch& patch, const FittedPatch& fit, const PatchFitOptions& options) const;
  // Eq. 4.2 error of a fitted patch against the scan (same definition as FittedPatch::error).
  float error(const BraidPatch& patch, const FittedPatch& fit, const PatchFitOptions& options) const;

  const KdTree3& tree() const { return *tree_; }
  const PointCloud& scan() const { return scan_; }

 private:
  PointCloud scan_;
  std::unique_ptr<KdTree3> tree_;
};

// The best distinct fits: sorted by error, duplicates (centres closer than distinctFraction x the
// scaled period) and fits above maxCandidateError dropped, at most keepCandidates.
std::vector<FittedPatch> selectCandidates(std::vector<FittedPatch> fits, const BraidPatch& patch,
                                          const PatchFitOptions& options);

}  // namespace hairdig
