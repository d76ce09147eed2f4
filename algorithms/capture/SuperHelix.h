// Super-Helix rod (Bertails et al. 2006; thesis Sec. 3.3, Eq. 3.1-3.2): a Kirchhoff/Cosserat rod
// cut into N elements (lengths growing geometrically towards the tip), each with constant
// material curvatures kappa1, kappa2 and twist tau. Integrating Eq. 3.1 (de_i/ds = Omega x e_i)
// with a constant Darboux vector gives a closed-form helix per element (frame = Q0 exp(s [w]x));
// elements are chained from the clamped root (r(0), frame(0)).
// Static equilibrium = minimum of the potential energy E = E_e + E_g + E_c (Eq. 3.2) over the 3N
// generalized coordinates, solved with Ceres' dense BFGS line-search solver. The gradient comes
// from Ceres automatic differentiation (Jets) of the same templated energy, so energy and gradient
// never disagree (hand-derived adjoints of the chained closed forms are long and error prone).
// Dense BFGS because it converges best on long rods (the alternatives compared: docs/experiments.md).
// The contact penalty is smoothed (SuperHelixOptions::contactSmoothing): the exact thesis form is
// only C1 where contact starts, which stalls the solver on long rods draped over the boundary.
// Units: millimetres, curvatures in 1/mm, y up.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace hairdig {

// Upper bound of SuperHelixOptions::elementCount (fixes the autodiff Jet size).
inline constexpr int kMaxSuperHelixElements = 12;

struct SuperHelixOptions {
  int elementCount = 10;              // helical elements per rod, 1..kMaxSuperHelixElements
  // Length ratio of consecutive elements (root to tip). > 1 puts short elements at the root, where
  // gravity bends the rod within ~sqrt(k / (B L)) mm (8-16 mm for L = 400-100 mm, k = 1).
  double elementGrowth = 1.3;
  double twistWeight = 0.6;           // A of E_e (thesis lines 617-651: constant Poisson ratio)
  double gravityWeight = 4.1e-5;      // B of E_g (thesis lines 656-668), per mm of length x mm of drop
  double collisionWeight = 0.1;       // D of E_c (thesis lines 674-678), per mm^2 of penetration per sample
  Eigen::Vector3d gravity{0.0, -1.0, 0.0};  // unit direction g
  int collisionSamplesPerElement = 6; // penetration is measured at these points per element
  // E_c uses softplus_delta(depth) = delta log(1 + exp(depth / delta)) instead of max(0, depth)
  // when delta > 0 (mm). The thesis' D dl^2 is only C1 where contact starts, which stalls BFGS on
  // draped rods; delta = 0.5 mm converges them and keeps rods a fraction of a millimetre off the
  // surface (like a hair radius). 0: exact thesis form.
  double contactSmoothing = 0.5;
  int maxIterations = 1000;           // BFGS iterations
  double gradientTolerance = 1e-9;    // Ceres gradient_tolerance (absolute, energy units per 1/mm)
  double functionTolerance = 1e-10;   // Ceres relative function tolerance
};

// Collision boundary of the simulation (thesis Fig. 3.5): a sphere (scalp) or that sphere
// extruded downwards into an infinite vertical cylinder of the same radius (neck, shoulders, back
// for long hair: below the centre the solid is the cylinder).
struct RodBoundary {
  enum class Kind { None, Sphere, SphereCylinder };
  Kind kind = Kind::SphereCylinder;
  Eigen::Vector3d centre{0.0, 0.0, 0.0};  // mm
  double radius = 90.0;                   // mm

  // Depth of p inside the solid (0 outside), mm.
  double penetration(const Eigen::Vector3d& p) const;
};

// One rod: length, stiffness k, natural curvatures/twist and the clamped root.
struct SuperHelixRod {
  double length = 200.0;      // L, mm
  double stiffness = 1.0;     // k of E_e
  double kappa1Rest = 0.0;    // kappa1^0, 1/mm
  double kappa2Rest = 0.0;    // kappa2^0, 1/mm (the thesis sets 0, lines 724-731)
  double twistRest = 0.0;     // tau^0, 1/mm
  Eigen::Vector3d root{0.0, 0.0, 0.0};                // r(0), mm
  Eigen::Matrix3d rootFrame = Eigen::Matrix3d::Identity();  // columns m1(0), m2(0), t(0)
};

struct SuperHelixEnergy {
  double elastic = 0, gravity = 0, collision = 0;
  double total() const { return elastic + gravity + collision; }
};

struct SuperHelixSolveReport {
  double initialEnergy = 0, finalEnergy = 0;
  double gradientMaxNorm = 0;  // max |dE/dq| at the result
  int iterations = 0;
  bool converged = false;      // Ceres reported convergence (not an iteration limit / failure)
};

// Generalized coordinates q: 3N values (kappa1, kappa2, tau) of element 0, 1, ... (1/mm).
class SuperHelix {
 public:
  // Throws std::invalid_argument on elementCount out of range or non-positive length.
  SuperHelix(SuperHelixRod rod, SuperHelixOptions options = {}, RodBoundary boundary = {});

  int elementCount() const { return options_.elementCount; }
  int coordinateCount() const { return 3 * options_.elementCount; }
  double elementLength(int e) const { return lengths_[e]; }
  double elementStart(int e) const { return starts_[e]; }  // arc length, e in 0..N
  const std::vector<double>& elementLengths() const { return lengths_; }
  const SuperHelixRod& rod() const { return rod_; }
  const SuperHelixOptions& options() const { return options_; }
  const RodBoundary& boundary() const { return boundary_; }

  // q of the rest shape (every element at the natural curvatures and twist).
  std::vector<double> restCoordinates() const;
  // q of a straight rod along t(0).
  std::vector<double> straightCoordinates() const;
  // q of a planar rod that bends with the given curvature (1/mm) towards `direction` (world,
  // projected orthogonal to t(0)) over its first arcLength mm and is straight after (element
  // curvatures are the covered fractions): a cheap start close to a strand draped over a sphere.
  std::vector<double> bentCoordinates(const Eigen::Vector3d& direction, double curvature, double arcLength) const;

  // Eq. 3.2 terms at q. E_e = k sum_e l (dk1^2 + dk2^2 + A dtau^2); E_g = -B int g.(r(s)-r(0)) ds
  // (closed form per element); E_c = D sum over collision samples of (smoothed) penetration^2.
  SuperHelixEnergy energy(const std::vector<double>& q) const;
  // Total energy and its gradient (size 3N) at q.
  double energyAndGradient(const std::vector<double>& q, std::vector<double>& gradient) const;

  // Centerline point at arc length s in [0, L]; frame (m1, m2, t as columns) if asked.
  Eigen::Vector3d position(const std::vector<double>& q, double s,
                           Eigen::Matrix3d* frame = nullptr) const;
  // n >= 2 points evenly spaced in arc length from the root (exact, not resampled).
  std::vector<Eigen::Vector3d> centerline(const std::vector<double>& q, int n) const;

  // Minimises the energy starting from q (replaced by the equilibrium).
  SuperHelixSolveReport solveStatic(std::vector<double>& q) const;

 private:
  SuperHelixRod rod_;
  SuperHelixOptions options_;
  RodBoundary boundary_;
  std::vector<double> lengths_, starts_;
};

}  // namespace hairdig
