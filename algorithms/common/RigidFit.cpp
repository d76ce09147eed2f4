#include "algorithms/common/RigidFit.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <cassert>

namespace hairdig {

RigidFit fitRigid(std::span<const Eigen::Vector3f> from, std::span<const Eigen::Vector3f> to,
                  std::span<const float> weights) {
  assert(from.size() == to.size() && from.size() == weights.size());
  RigidFit fit;
  Eigen::Vector3d pc = Eigen::Vector3d::Zero(), qc = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!(weights[i] > 0.f)) continue;
    fit.weight += weights[i];
    pc += double(weights[i]) * from[i].cast<double>();
    qc += double(weights[i]) * to[i].cast<double>();
  }
  if (fit.weight <= 0) return fit;
  pc /= fit.weight;
  qc /= fit.weight;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i)
    if (weights[i] > 0.f) H += double(weights[i]) * (from[i].cast<double>() - pc) * (to[i].cast<double>() - qc).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  fit.R = svd.matrixV() * D * svd.matrixU().transpose();
  fit.t = qc - fit.R * pc;
  return fit;
}

}  // namespace hairdig
