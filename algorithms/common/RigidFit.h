// RigidFit: the least-squares rigid motion between paired points, the weighted Kabsch / Umeyama
// solution shared by every ICP of the project (the strand ICP of Eq. 3.3, the braid patch ICP of
// Eq. 4.2). R, t minimise sum_i w_i |q_i - (R p_i + t)|^2: with the weighted centroids p̄, q̄ and
// the cross-covariance H = sum_i w_i (p_i - p̄)(q_i - q̄)^T = U S V^T (SVD), R = V D U^T with
// D = diag(1, 1, sign det(V U^T)) (a rotation, never a reflection) and t = q̄ - R p̄
// (Umeyama 1991, without scale). Pairs with weight <= 0 are ignored. Computed in double.
// The unweighted fit with a scale (a similarity) is Eigen::umeyama (capture/HeadFitter uses it).
#pragma once

#include <Eigen/Core>

#include <span>

namespace hairdig {

struct RigidFit {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();   // q ~ R p + t
  double weight = 0;   // sum of the positive weights; 0: no pair counted, R, t are the identity
};

// from, to, weights: the same length (pairs p_i -> q_i, weights w_i). Deterministic: sums in index order.
RigidFit fitRigid(std::span<const Eigen::Vector3f> from, std::span<const Eigen::Vector3f> to,
                  std::span<const float> weights);

}  // namespace hairdig
