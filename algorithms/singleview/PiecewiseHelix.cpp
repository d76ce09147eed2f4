#include "algorithms/singleview/PiecewiseHelix.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {

template <typename T>
using V3 = Eigen::Matrix<T, 3, 1>;

// Rotates v about W by the angle |W| s: v cos + (W x v) f1 + W (W . v) f2, where cos = 1 - w^2 f2.
template <typename T>
void helixCoefficients(const T& w2, const T& s, T& f1, T& f2, T& f3) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T x2 = w2 * s * s;
  if (x2 < T(1e-6)) {
    f1 = s - w2 * s * s * s / T(6);
    f2 = s * s / T(2) - w2 * s * s * s * s / T(24);
    f3 = s * s * s / T(6) - w2 * s * s * s * s * s / T(120);
  } else {
    const T w = sqrt(w2);
    const T ws = w * s;
    f1 = sin(ws) / w;
    f2 = (T(1) - cos(ws)) / w2;
    f3 = (ws - sin(ws)) / (w2 * w);
  }
}

template <typename T>
V3<T> rotateAbout(const V3<T>& W, const T& w2, const T& f1, const T& f2, const V3<T>& v) {
  const T c = T(1) - w2 * f2;
  return v * c + W.cross(v) * f1 + W * (W.dot(v)) * f2;
}

// Evaluates the curve at arc lengths `arc` (ascending); params: [rx ry rz, kappa_0, tau_0, ...].
template <typename T>
void evaluateHelix(const T* params, int segments, double segLen, const Eigen::Matrix3d& frame0, const Vec3f& root,
                   const std::vector<double>& arc, std::vector<V3<T>>& out) {
  V3<T> F[3];
  for (int c = 0; c < 3; ++c) {
    const T v[3] = {T(frame0(0, c)), T(frame0(1, c)), T(frame0(2, c))};
    T rv[3];
    ceres::AngleAxisRotatePoint(params, v, rv);
    F[c] = V3<T>(rv[0], rv[1], rv[2]);
  }
  V3<T> r0(T(root.x()), T(root.y()), T(root.z()));
  out.resize(arc.size());
  std::size_t i = 0;
  for (int k = 0; k < segments; ++k) {
    const T kappa = params[3 + 2 * k], tau = params[4 + 2 * k];
    const V3<T> W = F[0] * tau + F[2] * kappa;
    const T w2 = W.squaredNorm();
    const double s0 = k * segLen, s1 = (k + 1 == segments) ? 1e30 : (k + 1) * segLen;
    const V3<T> WT = W.cross(F[0]);
    const T WdT = W.dot(F[0]);
    while (i < arc.size() && arc[i] <= s1) {
      T f1, f2, f3;
      helixCoefficients(w2, T(arc[i] - s0), f1, f2, f3);
      out[i] = r0 + F[0] * f1 + WT * f2 + W * (WdT * f3);
      ++i;
    }
    if (k + 1 < segments) {
      T f1, f2, f3;
      helixCoefficients(w2, T(segLen), f1, f2, f3);
      const V3<T> end = r0 + F[0] * f1 + WT * f2 + W * (WdT * f3);
      V3<T> G[3];
      for (int c = 0; c < 3; ++c) G[c] = rotateAbout(W, w2, f1, f2, F[c]);
      for (int c = 0; c < 3; ++c) F[c] = G[c];
      r0 = end;
    }
  }
}

struct HelixCost {
  int segments;
  double segLen;
  Eigen::Matrix3d frame0;
  Vec3f root;
  std::vector<double> arc;
  std::vector<Eigen::Vector2d> target;
  std::vector<double> depth;
  Camera camera;
  double depthWeight, curvatureWeight;

  template <typename T>
  bool operator()(const T* const* p, T* residual) const {
    std::vector<V3<T>> pts;
    evaluateHelix(p[0], segments, segLen, frame0, root, arc, pts);
    const Eigen::Matrix3d& R = camera.R;
    const std::size_t n = arc.size();
    for (std::size_t i = 0; i < n; ++i) {
      V3<T> xc;
      for (int r = 0; r < 3; ++r)
        xc[r] = T(R(r, 0)) * pts[i][0] + T(R(r, 1)) * pts[i][1] + T(R(r, 2)) * pts[i][2] + T(camera.t[r]);
      const T z = xc[2] < T(1) ? T(1) : xc[2];
      residual[3 * i] = T(camera.fx) * xc[0] / z + T(camera.cx) - T(target[i].x());
      residual[3 * i + 1] = T(camera.fy) * xc[1] / z + T(camera.cy) - T(target[i].y());
      residual[3 * i + 2] = T(depthWeight) * (xc[2] - T(depth[i]));
    }
    for (int k = 0; k < 2 * segments; ++k) residual[3 * n + k] = T(curvatureWeight) * p[0][3 + k];
    return true;
  }
};

}  // namespace

PiecewiseHelix fitPiecewiseHelix(std::span<const Vec3f> strand, const Camera& camera, const PiecewiseHelixOptions& o) {
  PiecewiseHelix out;
  out.points.assign(strand.begin(), strand.end());
  const int segments = std::max(1, o.segments);
  out.kappa.assign(segments, 0.0);
  out.tau.assign(segments, 0.0);
  if (strand.size() < 3) return out;
  std::vector<double> arc(strand.size(), 0.0);
  for (std::size_t i = 1; i < strand.size(); ++i) arc[i] = arc[i - 1] + (strand[i] - strand[i - 1]).norm();
  const double L = arc.back();
  if (!(L > 1e-3)) return out;
  auto cost = std::make_unique<HelixCost>();
  cost->segments = segments;
  cost->segLen = L / segments;
  cost->root = strand[0];
  cost->arc = arc;
  cost->camera = camera;
  cost->depthWeight = o.depthWeight;
  cost->curvatureWeight = o.curvatureWeight;
  cost->target.resize(strand.size());
  cost->depth.resize(strand.size());
  for (std::size_t i = 0; i < strand.size(); ++i) {
    double z = 0;
    if (!camera.project(strand[i].cast<double>(), cost->target[i], &z)) return out;
    cost->depth[i] = z;
  }
  // Initial frame: tangent from the first samples, normal toward the overall bend.
  const std::size_t j = std::min<std::size_t>(3, strand.size() - 1);
  Eigen::Vector3d T0 = (strand[j] - strand[0]).cast<double>().normalized();
  Eigen::Vector3d bend = (strand.back() - strand[0]).cast<double>();
  Eigen::Vector3d N0 = bend - T0 * T0.dot(bend);
  if (N0.norm() < 1e-6) N0 = T0.unitOrthogonal();
  N0.normalize();
  cost->frame0.col(0) = T0;
  cost->frame0.col(1) = N0;
  cost->frame0.col(2) = T0.cross(N0);

  const int nParams = 3 + 2 * segments;
  std::vector<double> params(nParams, 0.0);
  for (int k = 0; k < segments; ++k) {
    params[3 + 2 * k] = 1e-3;
    params[4 + 2 * k] = 1e-4;
  }
  const int nRes = int(3 * strand.size()) + 2 * segments;
  const HelixCost* c = cost.get();
  auto* fn = new ceres::DynamicAutoDiffCostFunction<HelixCost, 8>(cost.release());
  fn->AddParameterBlock(nParams);
  fn->SetNumResiduals(nRes);
  ceres::Problem problem;
  problem.AddResidualBlock(fn, nullptr, params.data());
  ceres::Solver::Options so;
  so.max_num_iterations = o.maxIterations;
  so.linear_solver_type = ceres::DENSE_QR;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  std::vector<V3<double>> pts;
  evaluateHelix(params.data(), segments, c->segLen, c->frame0, c->root, c->arc, pts);
  double sq = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) return out;
    Eigen::Vector2d px;
    camera.project(pts[i], px);
    sq += (px - c->target[i]).squaredNorm();
  }
  for (std::size_t i = 0; i < pts.size(); ++i) out.points[i] = pts[i].cast<float>();
  for (int k = 0; k < segments; ++k) {
    out.kappa[k] = params[3 + 2 * k];
    out.tau[k] = params[4 + 2 * k];
  }
  out.rmsPx = std::sqrt(sq / pts.size());
  return out;
}

}  // namespace hairdig
