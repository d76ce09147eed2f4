#include "algorithms/common/RigidFit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>
#include <vector>

namespace hairdig {
namespace {

struct Pairs {
  std::vector<Eigen::Vector3f> from, to;
  std::vector<float> weights;
};

Pairs movedCloud(const Eigen::Matrix3d& R, const Eigen::Vector3d& t, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-50.f, 50.f);
  Pairs p;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f a(u(rng), u(rng), u(rng));
    p.from.push_back(a);
    p.to.push_back((R * a.cast<double>() + t).cast<float>());
    p.weights.push_back(0.5f + float(i % 3));
  }
  return p;
}

TEST(RigidFit, RecoversAKnownMotion) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(12, -40, 7.5);
  const Pairs p = movedCloud(R, t, 40, 3);
  const RigidFit fit = fitRigid(p.from, p.to, p.weights);
  EXPECT_LT((fit.R - R).norm(), 1e-5);
  EXPECT_LT((fit.t - t).norm(), 1e-3);
  EXPECT_NEAR(fit.R.determinant(), 1.0, 1e-9);
  float ws = 0;
  for (float w : p.weights) ws += w;
  EXPECT_NEAR(fit.weight, ws, 1e-4);
}

TEST(RigidFit, ZeroWeightsIgnoreOutliers) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d t(-3, 5, 100);
  Pairs p = movedCloud(R, t, 30, 5);
  // Wild outliers with weight 0 must not move the fit; with weight 1 they must.
  for (int i = 0; i < 5; ++i) {
    p.from.push_back(Eigen::Vector3f(float(i), 0, 0));
    p.to.push_back(Eigen::Vector3f(500.f, -500.f * float(i), 300.f));
    p.weights.push_back(0.f);
  }
  const RigidFit fit = fitRigid(p.from, p.to, p.weights);
  EXPECT_LT((fit.R - R).norm(), 1e-5);
  EXPECT_LT((fit.t - t).norm(), 1e-3);
  for (std::size_t i = p.weights.size() - 5; i < p.weights.size(); ++i) p.weights[i] = 1.f;
  const RigidFit spoiled = fitRigid(p.from, p.to, p.weights);
  EXPECT_GT((spoiled.t - t).norm(), 1.0);
}

TEST(RigidFit, NeverReturnsAReflection) {
  // `to` is the mirror image of `from` (x -> -x): the best proper rotation, not the mirror.
  Pairs p;
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-20.f, 20.f);
  for (int i = 0; i < 25; ++i) {
    const Eigen::Vector3f a(u(rng), u(rng), u(rng));
    p.from.push_back(a);
    p.to.push_back(Eigen::Vector3f(-a.x(), a.y(), a.z()));
    p.weights.push_back(1.f);
  }
  const RigidFit fit = fitRigid(p.from, p.to, p.weights);
  EXPECT_NEAR(fit.R.determinant(), 1.0, 1e-9);
  EXPECT_LT((fit.R * fit.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

TEST(RigidFit, NoWeightGivesTheIdentity) {
  const std::vector<Eigen::Vector3f> a{{1, 2, 3}, {4, 5, 6}}, b{{7, 8, 9}, {1, 1, 1}};
  const std::vector<float> w{0.f, -1.f};
  const RigidFit fit = fitRigid(a, b, w);
  EXPECT_EQ(fit.weight, 0.0);
  EXPECT_TRUE(fit.R.isIdentity());
  EXPECT_TRUE(fit.t.isZero());
}

}  // namespace
}  // namespace hairdig
