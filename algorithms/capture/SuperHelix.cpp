#include "algorithms/capture/SuperHelix.h"

#include <ceres/ceres.h>
#include <ceres/jet.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hairdig {

namespace {

constexpr int kMaxDofs = 3 * kMaxSuperHelixElements;
using Jet = ceres::Jet<double, kMaxDofs>;

template <typename T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using M3 = Eigen::Matrix<T, 3, 3>;

// f1 = sin x / x, f2 = (1 - cos x) / x^2, f3 = (x - sin x) / x^3, f4 = (cos x - 1 + x^2/2) / x^4
// as functions of x2 = x^2 (Taylor series near 0 so autodiff never sees sqrt(0) or cancellation).
template <typename T>
void helixFunctions(const T& x2, T& f1, T& f2, T& f3, T& f4) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x2 < 1e-2) {
    const T x4 = x2 * x2, x6 = x4 * x2;
    f1 = 1.0 - x2 / 6.0 + x4 / 120.0 - x6 / 5040.0;
    f2 = 0.5 - x2 / 24.0 + x4 / 720.0 - x6 / 40320.0;
    f3 = 1.0 / 6.0 - x2 / 120.0 + x4 / 5040.0 - x6 / 362880.0;
    f4 = 1.0 / 24.0 - x2 / 720.0 + x4 / 40320.0 - x6 / 3628800.0;
    return;
  }
  const T x = sqrt(x2);
  const T s = sin(x), c = cos(x);
  f1 = s / x;
  f2 = (1.0 - c) / x2;
  f3 = (x - s) / (x2 * x);
  f4 = (c - 1.0 + 0.5 * x2) / (x2 * x2);
}

// One element with material Darboux vector w over arc length u, in the element's local frame:
// rotation R(u) = exp(u [w]x), offset p(u) = int_0^u R e3 and, optionally, P(u) = int_0^u p.
template <typename T>
void helixLocal(const V3<T>& w, double u, M3<T>* R, V3<T>* p, V3<T>* P) {
  const T x2 = w.squaredNorm() * (u * u);
  T f1, f2, f3, f4;
  helixFunctions(x2, f1, f2, f3, f4);
  const V3<T> e3(T(0.0), T(0.0), T(1.0));
  const V3<T> we3(w[1], -w[0], T(0.0));                                // w x e3
  const V3<T> wwe3(w[0] * w[2], w[1] * w[2], -(w[0] * w[0] + w[1] * w[1]));  // w x (w x e3)
  if (R) {
    M3<T> K;
    K << T(0.0), -w[2], w[1], w[2], T(0.0), -w[0], -w[1], w[0], T(0.0);
    *R = M3<T>::Identity() + (u * f1) * K + ((u * u) * f2) * (K * K);
  }
  if (p) *p = u * e3 + ((u * u) * f2) * we3 + ((u * u * u) * f3) * wwe3;
  if (P) *P = (0.5 * u * u) * e3 + ((u * u * u) * f3) * we3 + ((u * u * u * u) * f4) * wwe3;
}

inline double value(double x) { return x; }
inline double value(const Jet& x) { return x.a; }
template <typename T>
Eigen::Vector3d value(const V3<T>& v) {
  return {value(v[0]), value(v[1]), value(v[2])};
}
template <typename T>
Eigen::Matrix3d value(const M3<T>& m) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 9; ++i) out(i) = value(m(i));
  return out;
}

// Signed depth inside the solid (negative outside); kind None gives -infinity-like -1e30.
template <typename T>
T signedDepthT(const RodBoundary& b, const V3<T>& p) {
  using std::sqrt;
  if (b.kind == RodBoundary::Kind::None) return T(-1e30);
  const V3<T> d = p - b.centre.cast<T>();
  T d2 = d.squaredNorm();
  if (b.kind == RodBoundary::Kind::SphereCylinder && d[1] < 0.0) d2 = d[0] * d[0] + d[2] * d[2];
  return b.radius - sqrt(d2 + 1e-12);
}

// Penetration used by the energy: max(0, depth), or with smoothing delta > 0 the softplus
// delta log(1 + exp(depth / delta)) (C-infinity, within 0.7 delta of max(0, depth)).
template <typename T>
T contactDepthT(const T& depth, double delta) {
  using std::exp;
  using std::log;
  if (delta <= 0.0) return depth > 0.0 ? depth : T(0.0);
  const T z = depth / delta;
  if (z > 0.0) return depth + delta * log(1.0 + exp(-z));
  return delta * log(1.0 + exp(z));
}

template <typename T>
T penetrationT(const RodBoundary& b, const V3<T>& p) {
  using std::sqrt;
  if (b.kind == RodBoundary::Kind::None) return T(0.0);
  const V3<T> d = p - b.centre.cast<T>();
  T d2 = d.squaredNorm();
  if (b.kind == RodBoundary::Kind::SphereCylinder && d[1] < 0.0) d2 = d[0] * d[0] + d[2] * d[2];
  const double r2 = b.radius * b.radius;
  if (!(d2 < r2)) return T(0.0);
  return b.radius - sqrt(d2 + 1e-12);
}

template <typename T>
void energyT(const SuperHelixRod& rod, const SuperHelixOptions& o, const RodBoundary& b, const double* len,
             const T* q, T& elastic, T& gravity, T& collision) {
  const int n = o.elementCount;
  const V3<T> g = o.gravity.cast<T>();
  elastic = T(0.0);
  gravity = T(0.0);
  collision = T(0.0);
  M3<T> Q = rod.rootFrame.cast<T>();
  V3<T> r = V3<T>::Zero();  // r(s) - r(0)
  const V3<T> root = rod.root.cast<T>();
  const int samples = std::max(1, o.collisionSamplesPerElement);
  for (int e = 0; e < n; ++e) {
    const double l = len[e];
    const V3<T> w(q[3 * e], q[3 * e + 1], q[3 * e + 2]);
    const T dk1 = w[0] - rod.kappa1Rest, dk2 = w[1] - rod.kappa2Rest, dt = w[2] - rod.twistRest;
    elastic += (rod.stiffness * l) * (dk1 * dk1 + dk2 * dk2 + o.twistWeight * dt * dt);
    M3<T> R;
    V3<T> p, P;
    helixLocal<T>(w, l, &R, &p, &P);
    // int over the element of (r(s) - r(0)) = l (r_e - r(0)) + Q_e P(l)
    gravity += -o.gravityWeight * g.dot(l * r + Q * P);
    if (b.kind != RodBoundary::Kind::None) {
      // Samples are located in plain doubles first; only those in or near contact (few) are
      // differentiated, the others contribute (numerically) zero energy and gradient.
      const Eigen::Vector3d wd = value(w), rd = value(r), rootd = rod.root;
      // Farther out than 15 delta the softplus term is below 1e-13 delta^2: treated as zero.
      const double skipDepth = 15.0 * std::max(0.0, o.contactSmoothing);
      const Eigen::Matrix3d Qd = value(Q);
      for (int j = 1; j <= samples; ++j) {
        const double u = l * j / samples;
        Eigen::Vector3d pd;
        helixLocal<double>(wd, u, nullptr, &pd, nullptr);
        if (signedDepthT<double>(b, rootd + rd + Qd * pd) <= -skipDepth) continue;
        V3<T> pj;
        helixLocal<T>(w, u, nullptr, &pj, nullptr);
        const T pen = contactDepthT<T>(signedDepthT<T>(b, root + r + Q * pj), o.contactSmoothing);
        collision += o.collisionWeight * pen * pen;
      }
    }
    r += Q * p;
    Q = (Q * R).eval();
  }
}

class EnergyFunction final : public ceres::FirstOrderFunction {
 public:
  explicit EnergyFunction(const SuperHelix& h) : h_(h) {}
  int NumParameters() const override { return h_.coordinateCount(); }
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    const int m = h_.coordinateCount();
    if (!gradient) {
      double a, b, c;
      energyT<double>(h_.rod(), h_.options(), h_.boundary(), h_.elementLengths().data(), x, a, b, c);
      *cost = a + b + c;
      return std::isfinite(*cost);
    }
    Jet xj[kMaxDofs];
    for (int i = 0; i < m; ++i) xj[i] = Jet(x[i], i);
    Jet a, b, c;
    energyT<Jet>(h_.rod(), h_.options(), h_.boundary(), h_.elementLengths().data(), xj, a, b, c);
    const Jet e = a + b + c;
    *cost = e.a;
    for (int i = 0; i < m; ++i) gradient[i] = e.v[i];
    return std::isfinite(*cost);
  }

 private:
  const SuperHelix& h_;
};

}  // namespace

double RodBoundary::penetration(const Eigen::Vector3d& p) const { return penetrationT<double>(*this, p); }

SuperHelix::SuperHelix(SuperHelixRod rod, SuperHelixOptions options, RodBoundary boundary)
    : rod_(std::move(rod)), options_(std::move(options)), boundary_(boundary) {
  if (options_.elementCount < 1 || options_.elementCount > kMaxSuperHelixElements)
    throw std::invalid_argument("SuperHelix: elementCount must be in 1.." +
                                std::to_string(kMaxSuperHelixElements));
  if (!(rod_.length > 0.0)) throw std::invalid_argument("SuperHelix: length must be positive");
  if (!(options_.elementGrowth > 0.0)) throw std::invalid_argument("SuperHelix: elementGrowth must be positive");
  const int n = options_.elementCount;
  lengths_.resize(n);
  starts_.resize(n + 1);
  double sum = 0.0, w = 1.0;
  for (int e = 0; e < n; ++e, w *= options_.elementGrowth) sum += w;
  w = 1.0;
  starts_[0] = 0.0;
  for (int e = 0; e < n; ++e, w *= options_.elementGrowth) {
    lengths_[e] = rod_.length * w / sum;
    starts_[e + 1] = starts_[e] + lengths_[e];
  }
  starts_[n] = rod_.length;
}

std::vector<double> SuperHelix::restCoordinates() const {
  std::vector<double> q(coordinateCount());
  for (int e = 0; e < elementCount(); ++e) {
    q[3 * e] = rod_.kappa1Rest;
    q[3 * e + 1] = rod_.kappa2Rest;
    q[3 * e + 2] = rod_.twistRest;
  }
  return q;
}

std::vector<double> SuperHelix::straightCoordinates() const {
  return std::vector<double>(coordinateCount(), 0.0);
}

std::vector<double> SuperHelix::bentCoordinates(const Eigen::Vector3d& direction, double curvature,
                                               double arcLength) const {
  // dt/ds = Omega x t = kappa2 m1 - kappa1 m2 in a frame with zero twist.
  const Eigen::Vector3d m1 = rod_.rootFrame.col(0), m2 = rod_.rootFrame.col(1);
  Eigen::Vector3d d = direction - direction.dot(rod_.rootFrame.col(2)) * rod_.rootFrame.col(2);
  std::vector<double> q(coordinateCount(), 0.0);
  if (d.norm() < 1e-12) return q;
  d.normalize();
  for (int e = 0; e < elementCount(); ++e) {
    const double covered = std::clamp(arcLength - starts_[e], 0.0, lengths_[e]) / lengths_[e];
    q[3 * e] = -curvature * covered * d.dot(m2);
    q[3 * e + 1] = curvature * covered * d.dot(m1);
  }
  return q;
}

SuperHelixEnergy SuperHelix::energy(const std::vector<double>& q) const {
  if (static_cast<int>(q.size()) != coordinateCount())
    throw std::invalid_argument("SuperHelix::energy: wrong coordinate count");
  SuperHelixEnergy e;
  energyT<double>(rod_, options_, boundary_, lengths_.data(), q.data(), e.elastic, e.gravity, e.collision);
  return e;
}

double SuperHelix::energyAndGradient(const std::vector<double>& q, std::vector<double>& gradient) const {
  if (static_cast<int>(q.size()) != coordinateCount())
    throw std::invalid_argument("SuperHelix::energyAndGradient: wrong coordinate count");
  gradient.assign(coordinateCount(), 0.0);
  double cost = 0;
  EnergyFunction(*this).Evaluate(q.data(), &cost, gradient.data());
  return cost;
}

Eigen::Vector3d SuperHelix::position(const std::vector<double>& q, double s, Eigen::Matrix3d* frame) const {
  if (static_cast<int>(q.size()) != coordinateCount())
    throw std::invalid_argument("SuperHelix::position: wrong coordinate count");
  s = std::clamp(s, 0.0, rod_.length);
  Eigen::Matrix3d Q = rod_.rootFrame;
  Eigen::Vector3d r = rod_.root;
  for (int e = 0; e < elementCount(); ++e) {
    const double l = lengths_[e];
    const Eigen::Vector3d w(q[3 * e], q[3 * e + 1], q[3 * e + 2]);
    const bool last = e + 1 == elementCount();
    const double u = s - starts_[e];
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    if (last || u <= l) {
      helixLocal<double>(w, std::clamp(u, 0.0, l), &R, &p, nullptr);
      if (frame) *frame = Q * R;
      return r + Q * p;
    }
    helixLocal<double>(w, l, &R, &p, nullptr);
    r += Q * p;
    Q = (Q * R).eval();
  }
  return r;
}

std::vector<Eigen::Vector3d> SuperHelix::centerline(const std::vector<double>& q, int n) const {
  if (n < 2) throw std::invalid_argument("SuperHelix::centerline: need at least 2 points");
  if (static_cast<int>(q.size()) != coordinateCount())
    throw std::invalid_argument("SuperHelix::centerline: wrong coordinate count");
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  Eigen::Matrix3d Q = rod_.rootFrame;
  Eigen::Vector3d r = rod_.root;
  int e = 0;
  for (int i = 0; i < n; ++i) {
    const double s = rod_.length * i / (n - 1);
    while (e + 1 < elementCount() && s > starts_[e + 1]) {
      const Eigen::Vector3d w(q[3 * e], q[3 * e + 1], q[3 * e + 2]);
      Eigen::Matrix3d R;
      Eigen::Vector3d p;
      helixLocal<double>(w, lengths_[e], &R, &p, nullptr);
      r += Q * p;
      Q = (Q * R).eval();
      ++e;
    }
    const Eigen::Vector3d w(q[3 * e], q[3 * e + 1], q[3 * e + 2]);
    Eigen::Vector3d p;
    helixLocal<double>(w, std::clamp(s - starts_[e], 0.0, lengths_[e]), nullptr, &p, nullptr);
    out.push_back(r + Q * p);
  }
  return out;
}

SuperHelixSolveReport SuperHelix::solveStatic(std::vector<double>& q) const {
  if (static_cast<int>(q.size()) != coordinateCount())
    throw std::invalid_argument("SuperHelix::solveStatic: wrong coordinate count");
  SuperHelixSolveReport rep;
  rep.initialEnergy = energy(q).total();
  ceres::GradientProblem problem(new EnergyFunction(*this));
  ceres::GradientProblemSolver::Options opts;
  opts.line_search_direction_type = ceres::BFGS;
  opts.use_approximate_eigenvalue_bfgs_scaling = true;
  opts.max_num_iterations = options_.maxIterations;
  opts.gradient_tolerance = options_.gradientTolerance;
  opts.function_tolerance = options_.functionTolerance;
  opts.parameter_tolerance = 1e-12;
  opts.logging_type = ceres::SILENT;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(opts, problem, q.data(), &summary);
  rep.iterations = static_cast<int>(summary.iterations.size());
  rep.converged = summary.termination_type == ceres::CONVERGENCE;

  std::vector<double> grad;
  rep.finalEnergy = energyAndGradient(q, grad);
  for (double v : grad) rep.gradientMaxNorm = std::max(rep.gradientMaxNorm, std::abs(v));
  return rep;
}

}  // namespace hairdig
