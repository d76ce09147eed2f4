// StrandIcp: rigid point-to-point ICP between one cover strand S_c and one example strand S_e
// (thesis Sec. 3.4, Eq. 3.3): every cover sample s_c,i is paired with its closest example sample
// s_e,i (KdTree3 per example strand, queried in the example's frame), and the rotation and
// translation minimising E = sum_i |p(s_c,i) - T(p(s_e,i))|^2 are found in closed form (Kabsch /
// SVD). An optional root candidate on the scalp is attached as one more cover sample (Sec. 3.4:
// "we attach it to the cover strand as an additional sample").
// T(p) = R p + u; the vote coordinates use the pivot form T(p) = R (p - c) + c + t with the head
// centre c, so t is the displacement of the head centre (see StrandVoting).
#pragma once

#include "algorithms/capture/ExampleSet.h"
#include "algorithms/common/KdTree.h"

#include <Eigen/Core>

#include <memory>
#include <span>
#include <vector>

namespace hairdig {

struct RigidTransform {
  Eigen::Matrix3f R = Eigen::Matrix3f::Identity();
  Eigen::Vector3f u = Eigen::Vector3f::Zero();  // T(p) = R p + u
  Eigen::Vector3f apply(const Eigen::Vector3f& p) const { return R * p + u; }
  Eigen::Vector3f applyInverse(const Eigen::Vector3f& q) const { return R.transpose() * (q - u); }
};

struct IcpResult {
  RigidTransform T;
  float error = 0;        // E of Eq. 3.3 over the cover samples (+ the root sample), mm^2
  float meanDistance = 0; // mean closest-point distance over the same samples, mm (Eq. 3.4 test)
  int samples = 0;        // n(S_c) used in Eq. 3.4 (cover samples + root sample)
  int matchedExample = 0; // C(T): distinct example samples matched by cover samples
  int firstMatched = 0, lastMatched = 0;  // min / max example index matched by cover samples
  int rootMatch = -1;     // example index matched by the root sample (-1 without root)
  int iterations = 0;
};

// Per-example KdTree3 over its samples (world positions of the ExampleSet).
class ExampleIndex {
 public:
  explicit ExampleIndex(const ExampleSet& set);
  const ExampleSet& set() const { return *set_; }
  const KdTree3& tree(int e) const { return *trees_[static_cast<std::size_t>(e)]; }
  std::size_t size() const { return trees_.size(); }

 private:
  const ExampleSet* set_;
  std::vector<std::unique_ptr<KdTree3>> trees_;
};

// Runs up to `iterations` ICP iterations from T0 (stops early when the error changes by less
// than 1e-4 relative). root may be nullptr.
IcpResult alignExample(const ExampleIndex& index, int example, std::span<const Eigen::Vector3f> cover,
                       const Eigen::Vector3f* root, const RigidTransform& T0, int iterations);

// E of Eq. 3.3 for a fixed transform (closest example sample per cover sample), no root sample.
IcpResult matchingError(const ExampleIndex& index, int example, std::span<const Eigen::Vector3f> cover,
                        const RigidTransform& T);

// Rotation about the axis `up` through `pivot` by `angle` (radians) as a RigidTransform.
RigidTransform rotationAbout(const Eigen::Vector3f& pivot, const Eigen::Vector3f& up, float angle);

// Cover strand resampled for fitting: n = clamp(round(length / spacing) + 1, minSamples, maxSamples).
std::vector<Eigen::Vector3f> fittingSamples(std::span<const Eigen::Vector3f> strand, float spacingMm, int minSamples,
                                            int maxSamples);

}  // namespace hairdig
