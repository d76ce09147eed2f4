#include "algorithms/capture/SuperHelix.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace hairdig;

namespace {

Eigen::Matrix3d frameWithTangent(const Eigen::Vector3d& t, const Eigen::Vector3d& hint) {
  const Eigen::Vector3d tn = t.normalized();
  const Eigen::Vector3d m1 = (hint - hint.dot(tn) * tn).normalized();
  Eigen::Matrix3d f;
  f.col(0) = m1;
  f.col(1) = tn.cross(m1);
  f.col(2) = tn;
  return f;
}

SuperHelixRod horizontalRod(double length, double k, double kappa1) {
  SuperHelixRod rod;
  rod.length = length;
  rod.stiffness = k;
  rod.kappa1Rest = kappa1;
  rod.root = Eigen::Vector3d(0, 90, 0);
  rod.rootFrame = frameWithTangent(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 1, 0));
  return rod;
}

RodBoundary noBoundary() {
  RodBoundary b;
  b.kind = RodBoundary::Kind::None;
  return b;
}

}  // namespace

TEST(SuperHelix, RestShapeWithoutGravityIsTheNaturalCircleExactly) {
  SuperHelixOptions o;
  o.gravityWeight = 0.0;
  const double kappa = 0.04;
  SuperHelix h(horizontalRod(150, 1.0, kappa), o, noBoundary());
  std::vector<double> q = h.restCoordinates();
  std::vector<double> g;
  EXPECT_EQ(h.energyAndGradient(q, g), 0.0);
  for (double v : g) EXPECT_EQ(v, 0.0);
  const std::vector<double> q0 = q;
  h.solveStatic(q);
  EXPECT_EQ(q, q0);
  // Omega = kappa m1: dt/ds = -kappa m2, so the centre of the circle is r0 - m2 / kappa.
  const Eigen::Vector3d m2 = h.rod().rootFrame.col(1), m1 = h.rod().rootFrame.col(0);
  const Eigen::Vector3d c = h.rod().root - m2 / kappa;
  for (const auto& p : h.centerline(q, 50)) {
    EXPECT_NEAR((p - c).norm(), 1.0 / kappa, 1e-9);
    EXPECT_NEAR((p - c).dot(m1), 0.0, 1e-9);  // planar
  }
}

TEST(SuperHelix, SolverRecoversTheRestHelixFromAStraightStart) {
  SuperHelixOptions o;
  o.gravityWeight = 0.0;
  SuperHelixRod rod = horizontalRod(120, 1.5, 0.05);
  rod.twistRest = 0.02;
  SuperHelix h(rod, o, noBoundary());
  std::vector<double> q = h.straightCoordinates();
  const auto rep = h.solveStatic(q);
  EXPECT_LT(rep.finalEnergy, 1e-12);
  const auto a = h.centerline(q, 40), b = h.centerline(h.restCoordinates(), 40);
  for (int i = 0; i < 40; ++i) EXPECT_LT((a[i] - b[i]).norm(), 1e-4);
  // A helix with kappa = 0.05, tau = 0.02: radius kappa / (kappa^2 + tau^2) around its axis.
  const double radius = 0.05 / (0.05 * 0.05 + 0.02 * 0.02);
  Eigen::Matrix3d f0;
  h.position(q, 0.0, &f0);
  const Eigen::Vector3d omega = (0.05 * f0.col(0) + 0.02 * f0.col(2));
  const Eigen::Vector3d axis = omega.normalized();
  // Axis point: r0 + (normal towards the axis) * radius; normal = dt/ds / kappa = -m2.
  const Eigen::Vector3d centre = rod.root - f0.col(1) * radius;
  for (const auto& p : b) {
    const Eigen::Vector3d d = p - centre;
    EXPECT_NEAR((d - d.dot(axis) * axis).norm(), radius, 1e-6);
  }
}

TEST(SuperHelix, CenterlineIsArcLengthParametrisedAndMatchesPosition) {
  SuperHelix h(horizontalRod(200, 1.0, 0.03));
  std::vector<double> q(h.coordinateCount());
  for (int i = 0; i < h.coordinateCount(); ++i) q[i] = 0.02 * std::sin(1.7 * i + 0.3);
  const int n = 401;
  const auto pts = h.centerline(q, n);
  double arc = 0;
  for (int i = 1; i < n; ++i) {
    const double d = (pts[i] - pts[i - 1]).norm();
    EXPECT_LE(d, 200.0 / (n - 1) + 1e-9);
    arc += d;
    EXPECT_LT((h.position(q, 200.0 * i / (n - 1)) - pts[i]).norm(), 1e-9);
  }
  EXPECT_NEAR(arc, 200.0, 0.05);
  double total = 0;
  for (int e = 0; e < h.elementCount(); ++e) total += h.elementLength(e);
  EXPECT_NEAR(total, 200.0, 1e-9);
  EXPECT_LT(h.elementLength(0), h.elementLength(h.elementCount() - 1));
}

TEST(SuperHelix, AutodiffGradientMatchesFiniteDifferences) {
  SuperHelixRod rod = horizontalRod(150, 1.0, 0.03);
  SuperHelix h(rod);
  std::vector<double> q = h.bentCoordinates(Eigen::Vector3d(0, -1, 0), 1.0 / 80.0, 120.0);
  for (int i = 0; i < h.coordinateCount(); ++i) q[i] += 0.003 * std::cos(2.3 * i);
  std::vector<double> g;
  h.energyAndGradient(q, g);
  EXPECT_GT(h.energy(q).collision, 0.0);  // the test covers the contact term too
  for (int i = 0; i < h.coordinateCount(); ++i) {
    auto qp = q, qm = q;
    const double eps = 1e-6;
    qp[i] += eps;
    qm[i] -= eps;
    const double fd = (h.energy(qp).total() - h.energy(qm).total()) / (2 * eps);
    EXPECT_NEAR(g[i], fd, 1e-4 * (1.0 + std::abs(fd))) << "coordinate " << i;
  }
}

TEST(SuperHelix, EquilibriumLowersTheEnergyToAStationaryPointOutsideTheBoundary) {
  SuperHelixRod rod = horizontalRod(100, 1.0, 0.03);
  const double th = 80.0 * M_PI / 180.0;
  rod.rootFrame = frameWithTangent(Eigen::Vector3d(0, std::cos(th), -std::sin(th)), Eigen::Vector3d(1, 0, 0));
  RodBoundary b;  // sphere R = 90 extruded into a cylinder, root on top
  SuperHelix h(rod, {}, b);
  std::vector<double> q = h.straightCoordinates();
  const auto rep = h.solveStatic(q);
  EXPECT_LT(rep.finalEnergy, rep.initialEnergy - 0.05);
  EXPECT_TRUE(rep.converged);
  EXPECT_LT(rep.gradientMaxNorm, 1e-3);
  double maxPen = 0;
  for (const auto& p : h.centerline(q, 400)) maxPen = std::max(maxPen, b.penetration(p));
  EXPECT_LT(maxPen, 0.5);  // soft penalty of weight D: sub-millimetre
  // Gravity pulls the tip below the root.
  EXPECT_LT(h.centerline(q, 2).back().y(), rod.root.y() - 5.0);
}

TEST(SuperHelix, StifferRodsSagLess) {
  double tipY[3];
  const double ks[3] = {1.0, 1.5, 2.0};
  for (int i = 0; i < 3; ++i) {
    SuperHelix h(horizontalRod(100, ks[i], 0.0), {}, noBoundary());
    std::vector<double> q = h.straightCoordinates();
    h.solveStatic(q);
    tipY[i] = h.position(q, 100.0).y();
  }
  EXPECT_LT(tipY[0], tipY[1] - 0.5);
  EXPECT_LT(tipY[1], tipY[2] - 0.5);
  EXPECT_LT(tipY[2], 90.0);  // still sags
}

TEST(SuperHelix, BoundaryPenetrationDepth) {
  RodBoundary b;
  EXPECT_EQ(b.penetration(Eigen::Vector3d(0, 100, 0)), 0.0);
  EXPECT_NEAR(b.penetration(Eigen::Vector3d(0, 80, 0)), 10.0, 1e-6);
  EXPECT_NEAR(b.penetration(Eigen::Vector3d(85, -300, 0)), 5.0, 1e-6);  // cylinder below the centre
  b.kind = RodBoundary::Kind::Sphere;
  EXPECT_EQ(b.penetration(Eigen::Vector3d(85, -300, 0)), 0.0);
  EXPECT_THROW(SuperHelix(horizontalRod(0.0, 1, 0)), std::invalid_argument);
  SuperHelixOptions o;
  o.elementCount = kMaxSuperHelixElements + 1;
  EXPECT_THROW(SuperHelix(horizontalRod(10.0, 1, 0), o), std::invalid_argument);
}
