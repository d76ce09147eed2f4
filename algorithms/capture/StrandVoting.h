// StrandVoting: strand fitting of thesis Sec. 3.4. Every cover strand S_c votes for the rigid
// transformations T that align example strands S_e with it; the modes of the votes in the 7-D
// space T = (t, 10 r, 100 I) are the clusters.
//  1. Root candidates (RANSAC): the scalp point nearest to S_c, then rootCandidates scalp samples
//     drawn within rootRadiusMm of it (itemRng(seed, cover index)).
//  2. ICP (Eq. 3.3), rootCandidates x examples per cover strand, the root attached as one more
//     sample, icpIterations iterations. The initial T rotates a simulated example about the head's
//     vertical axis through the pivot c (head centre) so that its canonical growth direction
//     (towards -z, the back) points at the cover strand. To stay within the time budget, all
//     examples are first screened with screenIterations iterations from the nearest root; only the
//     screenKeep best go through the full RANSAC x icpIterations fit. Of the root candidates the one
//     with the smallest E is kept (one vote per cover/example pair).
//  3. A fit is a vote when E <= T_E n(S_c) (Eq. 3.4). ICP minimises the squared distances of
//     Eq. 3.3; the test of Eq. 3.4 takes E as the sum of closest-point distances, so T_E = 10 mm is
//     the tolerated mean matching error in mm as the thesis describes it ("the tolerance of
//     average matching error between two strands").
//     Vote coordinates: t = displacement of the pivot (T(p) = R (p - c) + c + t), r = Euler angles
//     (R = Ry(r_y) Rx(r_x) Rz(r_z), radians, y = head up axis) times rotationScale, I times indexScale.
//  4. Mean shift (Eq. 3.5-3.6, MeanShift.h) per example with sigma = bandwidth, votes weighted by
//     C(T) = number of example samples matched. Iterative extraction: the densest mode is taken;
//     every not yet clustered cover strand (voting or not) with E(S_c, T(S_e)) <= T_E n(S_c) joins
//     its cluster; all votes of those cover strands are removed; modes whose votes changed are
//     re-sought; repeat until no vote is left or maxClusters clusters exist.
// Parallel over cover strands (votes) and examples (mean shift) with oneTBB; deterministic.
#pragma once

#include "algorithms/capture/ExampleSet.h"
#include "algorithms/capture/ScalpSurface.h"
#include "algorithms/capture/StrandIcp.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <array>
#include <cstdint>
#include <vector>

namespace hairdig {

struct StrandVotingOptions {
  int rootCandidates = 5;           // RANSAC root candidates per cover strand (thesis: 5)
  float rootRadiusMm = 20.f;        // within this of the nearest scalp point (thesis: 20 mm)
  int icpIterations = 30;           // ICP iterations per cover/example/root triple (thesis: 30)
  float errorThreshold = 10.f;      // T_E of Eq. 3.4 (thesis: 10 mm): mean matching error of a vote
  float memberThreshold = 6.f;      // T_E used when a mode reveals its cover strands (mm); tighter
                                    // than the vote test: 10 mm merges neighbouring wisps (P 0.73
                                    // vs 0.81 at 3 mm / 30 deg on the straight-long scan)
  float rotationScale = 10.f;       // Euler angles (radians) x this in the vote space (thesis: 10)
  float indexScale = 100.f;         // example index x this (thesis: 100)
  float bandwidth = 5.f;            // sigma of Eq. 3.5 (thesis: 5)
  float coverSpacingMm = 5.f;       // cover strands are resampled to this spacing for fitting (mm)
  int coverMinSamples = 3;          // at least this many fitting samples per cover strand
  int coverMaxSamples = 16;         // at most this many (long cover strands are sampled coarser)
  float minCoverLengthMm = 8.f;     // shorter cover strands neither vote nor join clusters (mm)
  std::size_t maxVotingCovers = 1200;  // cover strands that vote (spatially spread subset, longest first)
  float votingVoxelMm = 6.f;        // one voting cover strand per voxel of this size and round (mm)
  int screenIterations = 3;         // ICP iterations of the screening pass over all examples
  int screenKeep = 6;               // examples per cover strand that get the full RANSAC fit
  int maxSeedsPerExample = 150;     // mean-shift seeds per example (votes, evenly strided)
  int maxClusters = 3000;           // stop after this many clusters
  int minClusterCovers = 1;         // a mode needs this many member cover strands to be a cluster
  float memberSearchMm = 8.f;       // cover strands with a sample this close to T(S_e) are tested
  std::uint64_t seed = 1;
};

struct Vote {
  int cover = 0, example = 0;
  std::array<float, 7> coords{};  // (t, rotationScale r, indexScale I)
  RigidTransform T;
  float error = 0;   // E, mm^2
  int samples = 0;   // n
  int matched = 0;   // C(T)
  int firstMatched = 0, lastMatched = 0, rootMatch = -1;
};

struct VoteMode {
  int example = 0;
  std::array<float, 7> coords{};
  double density = 0;   // rho at the mode
  int cluster = -1;     // cluster it became, -1 if none
};

struct StrandCluster {
  int example = 0;                      // index into the ExampleSet
  int mode = -1;                        // index into VotingResult::modes
  RigidTransform T;
  std::vector<Vec3f> examplePoints;     // T(S_e), world mm
  std::vector<int> covers;              // member cover strands (indices into the cover Hairstyle)
  double density = 0;
};

struct VotingResult {
  std::vector<Vote> votes;
  std::vector<VoteMode> modes;          // every mode found (clustered or not), by example
  std::vector<StrandCluster> clusters;  // in extraction order (densest first)
  std::vector<int> coverCluster;        // per cover strand: its cluster or -1
  std::vector<int> votingCovers;        // the cover strands that voted
  std::size_t icpRuns = 0;
  double votingSeconds = 0, clusteringSeconds = 0;
};

// Vote coordinates of T (pivot form, see above).
std::array<float, 7> voteCoordinates(const RigidTransform& T, const Eigen::Vector3f& pivot, int example,
                                     const StrandVotingOptions& options);
// Inverse of voteCoordinates (the index coordinate is ignored).
RigidTransform transformFromCoordinates(const std::array<float, 7>& coords, const Eigen::Vector3f& pivot,
                                        const StrandVotingOptions& options);

// The cover strands that vote: longest first, at most one per voxel, up to maxVotingCovers.
std::vector<int> chooseVotingCovers(const Hairstyle& cover, const StrandVotingOptions& options);

// Initial transform of an example for a cover strand whose samples are `samples`.
RigidTransform initialExampleTransform(const ExampleSet& set, int example, std::span<const Vec3f> samples,
                                       const Eigen::Vector3f& up);

// Root candidates (scalp sample positions) of one cover strand.
std::vector<Vec3f> rootCandidates(std::span<const Vec3f> samples, const ScalpSurface& scalp, int count,
                                  float radiusMm, std::uint64_t seed, std::uint64_t item);

VotingResult voteAndCluster(const Hairstyle& cover, const ExampleIndex& examples, const ScalpSurface& scalp,
                            const StrandVotingOptions& options, Progress& progress);

}  // namespace hairdig
