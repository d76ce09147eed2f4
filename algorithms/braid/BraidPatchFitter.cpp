#include "algorithms/braid/BraidPatchFitter.h"

#include "algorithms/common/KdTree.h"
#include "algorithms/common/RigidFit.h"
#include "algorithms/common/Random.h"
#include "model/Error.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>

namespace hairdig {

namespace {

struct Samples {
  std::vector<Eigen::Vector3f> p, o, n;   // natural frame (n: outward unit normals, zero when unknown)
  float y0 = 0, y1 = 1;
};

Samples patchSamples(const BraidPatch& patch, int count) {
  Samples s;
  const std::size_t V = patch.surface.vertices.size();
  const std::size_t stride = std::max<std::size_t>(1, (V + std::size_t(std::max(count, 1)) - 1) / std::size_t(std::max(count, 1)));
  // An odd stride walks across the rings of 12 vertices instead of along one generator.
  const std::size_t st = stride % 2 == 0 ? stride + 1 : stride;
  for (std::size_t v = 0; v < V; v += st) {
    s.p.push_back(patch.surface.vertices[v]);
    s.o.push_back(patch.orientations[v]);
    s.n.push_back(patch.surface.normals.size() == V ? patch.surface.normals[v] : Eigen::Vector3f::Zero());
  }
  s.y0 = std::numeric_limits<float>::infinity();
  s.y1 = -s.y0;
  for (const auto& q : patch.surface.vertices) {
    s.y0 = std::min(s.y0, q.y());
    s.y1 = std::max(s.y1, q.y());
  }
  return s;
}

// Hat-function weights of natural y over nodes (k0, w0), (k0 + 1, 1 - w0).
inline void hat(const std::vector<float>& nodeY, float y, int& k0, float& w1) {
  const int K = int(nodeY.size());
  if (K == 1) {
    k0 = 0;
    w1 = 0;
    return;
  }
  const float t = (y - nodeY.front()) / (nodeY.back() - nodeY.front()) * float(K - 1);
  k0 = std::clamp(int(std::floor(t)), 0, K - 2);
  w1 = std::clamp(t - float(k0), 0.f, 1.f);
}

void initNodes(FittedPatch& f, const Samples& s, int K) {
  K = std::max(2, K);
  f.nodeY.resize(std::size_t(K));
  f.nodeA.assign(std::size_t(K), Eigen::Matrix3f::Identity());
  f.nodeB.assign(std::size_t(K), Eigen::Vector3f::Zero());
  f.nodeG.resize(std::size_t(K));
  for (int k = 0; k < K; ++k) {
    f.nodeY[k] = s.y0 + (s.y1 - s.y0) * float(k) / float(K - 1);
    f.nodeG[k] = f.rotation * (f.scale.cwiseProduct(Eigen::Vector3f(0.f, f.nodeY[k], 0.f))) + f.translation;
  }
}

inline float orientTerm(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return std::max(0.f, 2.f - 2.f * std::abs(a.dot(b)));
}

}  // namespace

Eigen::Vector3f FittedPatch::apply(const Eigen::Vector3f& natural) const {
  const Eigen::Vector3f x = rotation * scale.cwiseProduct(natural) + translation;
  if (nodeY.empty()) return x;
  int k0;
  float w1;
  hat(nodeY, natural.y(), k0, w1);
  const auto node = [&](int k) { return Eigen::Vector3f(nodeA[k] * (x - nodeG[k]) + nodeG[k] + nodeB[k]); };
  return (1.f - w1) * node(k0) + w1 * node(k0 + 1);
}

Eigen::Vector3f FittedPatch::applyDirection(const Eigen::Vector3f& natural, const Eigen::Vector3f& dir) const {
  Eigen::Vector3f d = rotation * scale.cwiseProduct(dir);
  if (!nodeY.empty()) {
    int k0;
    float w1;
    hat(nodeY, natural.y(), k0, w1);
    d = (1.f - w1) * (nodeA[k0] * d) + w1 * (nodeA[k0 + 1] * d);
  }
  return d.normalized();
}

Eigen::Vector3f FittedPatch::axis() const {
  if (nodeG.size() >= 2) {
    const Eigen::Vector3f a = nodeG.front() + nodeB.front(), b = nodeG.back() + nodeB.back();
    if ((b - a).squaredNorm() > 1e-8f) return (b - a).normalized();
  }
  return (rotation * Eigen::Vector3f::UnitY()).normalized();
}

FittedGeometry fittedGeometry(const BraidPatch& patch, const FittedPatch& fit) {
  FittedGeometry g;
  for (const auto& c : patch.centerlines) {
    Centerline w;
    w.reserve(c.size());
    for (const auto& p : c) w.push_back(fit.apply(p));
    g.centerlines.push_back(std::move(w));
  }
  g.vertices.reserve(patch.surface.vertices.size());
  for (std::size_t v = 0; v < patch.surface.vertices.size(); ++v) {
    g.vertices.push_back(fit.apply(patch.surface.vertices[v]));
    g.orientations.push_back(fit.applyDirection(patch.surface.vertices[v], patch.orientations[v]));
  }
  g.tubeOfVertex = patch.tubeOfVertex;
  g.tubeRadius = patch.tubeRadius * 0.5f * (fit.scale.x() + fit.scale.z());
  return g;
}

BraidPatchFitter::BraidPatchFitter(const PointCloud& scan, const std::string& name) : scan_(scan) {
  if (scan_.empty()) throwInputError(name, "the scan has no points");
  if (!scan_.hasOrientations()) throwInputError(name, "the scan needs per-point hair orientations (ox oy oz)");
  for (auto& o : scan_.orientations) {
    const float n = o.norm();
    o = n > 1e-12f && std::isfinite(n) ? Eigen::Vector3f(o / n) : Eigen::Vector3f::UnitY();
  }
  tree_ = std::make_unique<KdTree3>(scan_.positions);
}

BraidPatchFitter::~BraidPatchFitter() = default;

float BraidPatchFitter::error(const BraidPatch& patch, const FittedPatch& fit, const PatchFitOptions& o) const {
  const Samples s = patchSamples(patch, o.samplePoints);
  const float trim2 = o.trimDistanceMm * o.trimDistanceMm;
  double sum = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const Eigen::Vector3f x = fit.apply(s.p[i]);
    float d = 0;
    const int c = tree_->nearest(x, &d);
    if (c < 0 || d * d > trim2) {
      sum += trim2 + o.alpha;
      continue;
    }
    sum += d * d + o.alpha * orientTerm(scan_.orientations[std::size_t(c)], fit.applyDirection(s.p[i], s.o[i]));
  }
  return float(sum / double(std::max<std::size_t>(1, s.p.size())));
}

namespace {

// Correspondence (Eq. 4.2): among the matchNeighbors closest scan points within maxDist, the one
// of least d^2 + alpha (1 - |cos|) distance; -1 (dist = inf) without one.
struct PatchMatcher {
  const KdTree3& tree;
  const PointCloud& scan;   // unit orientations
  const PatchFitOptions& o;
  std::vector<int> knnIdx;
  std::vector<float> knnDist;

  // nrm: the sample's outward unit normal (zero = unknown): with scan normals, a scan point whose
  // normal is more than acos(normalMinCos) away is not a match (the far side of a tube).
  bool normalOk(int k, const Eigen::Vector3f& nrm) const {
    if (o.normalMinCos < -1.f || scan.normals.size() != scan.positions.size() || nrm.squaredNorm() < 0.25f) return true;
    const Eigen::Vector3f& sn = scan.normals[std::size_t(k)];
    return sn.dot(nrm) >= o.normalMinCos * sn.norm();
  }

  int match(const Eigen::Vector3f& q, const Eigen::Vector3f& dir, const Eigen::Vector3f& nrm, float maxDist,
            float& dist) {
    if (o.matchNeighbors <= 1) {
      const int k = tree.nearest(q, &dist);
      if (k >= 0 && !normalOk(k, nrm)) {
        dist = std::numeric_limits<float>::infinity();
        return -1;
      }
      return k;
    }
    tree.knn(q, o.matchNeighbors, knnIdx, knnDist);
    int best = -1;
    float bestCost = std::numeric_limits<float>::infinity();
    for (std::size_t j = 0; j < knnIdx.size(); ++j) {
      if (knnDist[j] > maxDist) break;
      if (!normalOk(knnIdx[j], nrm)) continue;
      const float cost = knnDist[j] * knnDist[j] + o.alpha * orientTerm(scan.orientations[std::size_t(knnIdx[j])], dir);
      if (cost < bestCost) {
        bestCost = cost;
        best = knnIdx[j];
        dist = knnDist[j];
      }
    }
    if (best < 0) dist = std::numeric_limits<float>::infinity();
    return best;
  }
};

// Rigid ICP of the scaled samples sp (directions so): weighted Kabsch (weights 0.05 + cos^2 of the
// orientations), the trim doubled for the first third of the iterations.
void rigidIcp(FittedPatch& f, const std::vector<Eigen::Vector3f>& sp, const std::vector<Eigen::Vector3f>& so,
              const std::vector<Eigen::Vector3f>& sn, PatchMatcher& m) {
  const PatchFitOptions& o = m.o;
  const std::size_t n = sp.size();
  std::vector<Eigen::Vector3f> x(n), c(n);
  std::vector<float> w(n);
  const float trim = o.trimDistanceMm;
  for (int it = 0; it < o.rigidIterations; ++it) {
    const float tr = it < o.rigidIterations / 3 ? 2.f * trim : trim;
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = f.rotation * sp[i] + f.translation;
      float d = 0;
      const int k = m.match(x[i], f.rotation * so[i], f.rotation * sn[i], tr, d);
      w[i] = 0.f;
      if (k < 0 || d > tr) continue;
      c[i] = m.scan.positions[std::size_t(k)];
      const float cs = m.scan.orientations[std::size_t(k)].dot(f.rotation * so[i]);
      w[i] = 0.05f + cs * cs;
    }
    const RigidFit step = fitRigid(x, c, w);
    if (step.weight < 1e-6) break;
    const Eigen::Matrix3d& dR = step.R;
    const Eigen::Vector3d& dt = step.t;
    f.rotation = (dR.cast<float>() * f.rotation);
    // Re-orthonormalise against drift.
    const Eigen::JacobiSVD<Eigen::Matrix3f> rs(f.rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
    f.rotation = rs.matrixU() * rs.matrixV().transpose();
    f.translation = dR.cast<float>() * f.translation + dt.cast<float>();
  }
}

// The data rows of the embedded deformation's normal equations: every matched sample's deformed
// position (hat weights over its two nodes) towards its scan point; returns the sum of weights.
double addDataRows(const FittedPatch& f, const Samples& s, const std::vector<Eigen::Vector3f>& x,
                   const std::vector<int>& k0, const std::vector<float>& w1, PatchMatcher& m, Eigen::MatrixXd& A,
                   Eigen::VectorXd& b) {
  const float trim = m.o.trimDistanceMm;
  double wsum = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const Eigen::Vector3f xd = f.apply(s.p[i]);
    const Eigen::Vector3f od = f.applyDirection(s.p[i], s.o[i]);
    const Eigen::Vector3f nd = s.n[i].squaredNorm() > 0.25f
                                   ? f.applyDirection(s.p[i], s.n[i].cwiseQuotient(f.scale).cwiseQuotient(f.scale))
                                   : Eigen::Vector3f::Zero();
    float d = 0;
    const int k = m.match(xd, od, nd, trim, d);
    if (k < 0 || d > trim) continue;
    const Eigen::Vector3f ci = m.scan.positions[std::size_t(k)];
    const float cs = m.scan.orientations[std::size_t(k)].dot(od);
    const double wi = 0.05 + double(cs) * cs;
    wsum += wi;
    const int ks[2] = {k0[i], k0[i] + 1};
    const float ws[2] = {1.f - w1[i], w1[i]};
    for (int r = 0; r < 3; ++r) {
      // Row: sum_k ws_k (sum_c A_k[r][c] d_k[c] + b_k[r]) = c_r - sum_k ws_k g_k[r]
      int idx[8];
      double val[8];
      double rhs = ci[r];
      for (int q = 0; q < 2; ++q) {
        const Eigen::Vector3f dk = x[i] - f.nodeG[ks[q]];
        for (int cc = 0; cc < 3; ++cc) {
          idx[q * 4 + cc] = 12 * ks[q] + 3 * r + cc;
          val[q * 4 + cc] = ws[q] * dk[cc];
        }
        idx[q * 4 + 3] = 12 * ks[q] + 9 + r;
        val[q * 4 + 3] = ws[q];
        rhs -= ws[q] * f.nodeG[ks[q]][r];
      }
      for (int p = 0; p < 8; ++p) {
        b[idx[p]] += wi * val[p] * rhs;
        for (int q = 0; q < 8; ++q) A(idx[p], idx[q]) += wi * val[p] * val[q];
      }
    }
  }
  return wsum;
}

// The regularisation rows: neighbouring nodes agree on each other's positions (smoothWeight), the
// affine parts stay near the identity (rigidityWeight), the translations are damped.
void addRegularizationRows(const FittedPatch& f, double perNode, const PatchFitOptions& o, Eigen::MatrixXd& A,
                           Eigen::VectorXd& b) {
  const int K = int(f.nodeY.size());
  const double lreg = 0.3 * o.smoothWeight * perNode;
  const double lrot = 40.0 * o.rigidityWeight * perNode;
  for (int kk = 0; kk < K; ++kk) {
    for (int j : {kk - 1, kk + 1}) {
      if (j < 0 || j >= K) continue;
      const Eigen::Vector3f e = f.nodeG[j] - f.nodeG[kk];
      for (int r = 0; r < 3; ++r) {
        int idx[5];
        double val[5];
        for (int cc = 0; cc < 3; ++cc) {
          idx[cc] = 12 * kk + 3 * r + cc;
          val[cc] = e[cc];
        }
        idx[3] = 12 * kk + 9 + r;
        val[3] = 1;
        idx[4] = 12 * j + 9 + r;
        val[4] = -1;
        const double rhs = e[r];
        for (int p = 0; p < 5; ++p) {
          b[idx[p]] += lreg * val[p] * rhs;
          for (int q = 0; q < 5; ++q) A(idx[p], idx[q]) += lreg * val[p] * val[q];
        }
      }
    }
    for (int r = 0; r < 3; ++r)
      for (int cc = 0; cc < 3; ++cc) {
        const int id = 12 * kk + 3 * r + cc;
        A(id, id) += lrot;
        b[id] += lrot * (r == cc ? 1.0 : 0.0);
      }
    for (int r = 0; r < 3; ++r) A(12 * kk + 9 + r, 12 * kk + 9 + r) += 1e-6 * perNode;
  }
}

// Non-rigid ICP: embedded deformation along y (deformationNodes nodes, an affine map and a
// translation each), one linear least-squares solve per iteration.
void nonRigidIcp(FittedPatch& f, const Samples& s, const std::vector<Eigen::Vector3f>& sp, PatchMatcher& m) {
  const PatchFitOptions& o = m.o;
  const std::size_t n = sp.size();
  initNodes(f, s, o.deformationNodes);
  const int K = int(f.nodeY.size());
  const int U = 12 * K;
  std::vector<int> k0(n);
  std::vector<float> w1(n);
  std::vector<Eigen::Vector3f> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    hat(f.nodeY, s.p[i].y(), k0[i], w1[i]);
    x[i] = f.rotation * sp[i] + f.translation;
  }
  for (int it = 0; it < o.nonRigidIterations; ++it) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(U, U);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(U);
    const double wsum = addDataRows(f, s, x, k0, w1, m, A, b);
    if (wsum < 1e-6) break;
    addRegularizationRows(f, wsum / K, o, A, b);
    const Eigen::VectorXd sol = A.ldlt().solve(b);
    if (!sol.allFinite()) break;
    for (int kk = 0; kk < K; ++kk) {
      for (int r = 0; r < 3; ++r)
        for (int cc = 0; cc < 3; ++cc) f.nodeA[kk](r, cc) = float(sol[12 * kk + 3 * r + cc]);
      for (int r = 0; r < 3; ++r) f.nodeB[kk][r] = float(sol[12 * kk + 9 + r]);
    }
  }
}

}  // namespace

FittedPatch BraidPatchFitter::fitFrom(const BraidPatch& patch, int patchIndex, const Eigen::Vector3f& scale,
                                      const Eigen::Matrix3f& rotation, const Eigen::Vector3f& translation,
                                      const PatchFitOptions& o) const {
  const Samples s = patchSamples(patch, o.samplePoints);
  const std::size_t n = s.p.size();
  FittedPatch f;
  f.patch = patchIndex;
  f.scale = scale;
  f.rotation = rotation;
  f.translation = translation;
  std::vector<Eigen::Vector3f> sp(n), so(n), sn(n);   // scaled natural samples / directions / normals
  for (std::size_t i = 0; i < n; ++i) {
    sp[i] = scale.cwiseProduct(s.p[i]);
    so[i] = scale.cwiseProduct(s.o[i]).normalized();
    sn[i] = s.n[i].squaredNorm() > 0.25f ? Eigen::Vector3f(s.n[i].cwiseQuotient(scale).normalized())
                                         : Eigen::Vector3f::Zero();
  }
  PatchMatcher matcher{*tree_, scan_, o, {}, {}};
  rigidIcp(f, sp, so, sn, matcher);
  nonRigidIcp(f, s, sp, matcher);

  // Error (Eq. 4.2) and centre.
  const float trim = o.trimDistanceMm;
  const float trim2 = trim * trim;
  double sum = 0;
  std::size_t inl = 0;
  Eigen::Vector3d cen = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f xd = f.apply(s.p[i]);
    cen += xd.cast<double>();
    float d = 0;
    const int k = tree_->nearest(xd, &d);
    if (k < 0 || d * d > trim2) {
      sum += trim2 + o.alpha;
      continue;
    }
    ++inl;
    sum += d * d + o.alpha * orientTerm(scan_.orientations[std::size_t(k)], f.applyDirection(s.p[i], s.o[i]));
  }
  f.error = float(sum / double(std::max<std::size_t>(1, n)));
  f.inlierFraction = float(double(inl) / double(std::max<std::size_t>(1, n)));
  f.center = (cen / double(std::max<std::size_t>(1, n))).cast<float>();
  return f;
}

std::vector<FittedPatch> BraidPatchFitter::fit(const BraidPatch& patch, int patchIndex, const Eigen::Vector3f& est,
                                               const PatchFitOptions& o, Progress& progress) const {
  if (o.starts < 1) throw std::invalid_argument("patch fitting: starts must be >= 1");
  std::vector<FittedPatch> out(std::size_t(o.starts));
  const Samples s = patchSamples(patch, o.samplePoints);
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& p : s.p) centre += p;
  centre /= float(std::max<std::size_t>(1, s.p.size()));
  std::uint64_t h = 1469598103934665603ull;
  for (char ch : patch.name) h = (h ^ std::uint64_t(static_cast<unsigned char>(ch))) * 1099511628211ull;
  h ^= std::uint64_t(patchIndex) * 0x9E3779B97F4A7C15ull;
  std::atomic<int> done{0};
  tbb::parallel_for(0, o.starts, [&](int st) {
    if (progress.cancelled()) return;
    Rng rng = itemRng(o.seed ^ h, std::uint64_t(st));
    const std::size_t pi = std::min(scan_.size() - 1, std::size_t(uniform01(rng) * float(scan_.size())));
    // A uniformly random unit quaternion, redrawn (up to maxStartDraws times) until the patch's
    // braiding axis lies within startAxisConeDeg of the hair orientation at the start point and
    // its face side (+z) on the outer side of the surface normal.
    const Eigen::Vector3f& hairDir = scan_.orientations[pi];
    const bool useNormal = scan_.hasNormals() && scan_.normals[pi].allFinite() && scan_.normals[pi].squaredNorm() > 0.5f;
    const float cosCone = std::cos(o.startAxisConeDeg * 3.14159265f / 180.f);
    Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
    for (int draw = 0; draw < std::max(1, o.maxStartDraws); ++draw) {
      q = Eigen::Quaternionf(gaussian(rng), gaussian(rng), gaussian(rng), gaussian(rng));
      if (q.squaredNorm() < 1e-12f) q = Eigen::Quaternionf::Identity();
      q.normalize();
      if (o.startAxisConeDeg >= 90.f) break;
      const Eigen::Matrix3f Rq = q.toRotationMatrix();
      if (std::abs(Rq.col(1).dot(hairDir)) < cosCone) continue;
      if (useNormal && Rq.col(2).dot(scan_.normals[pi]) < 0.f) continue;
      break;
    }
    const float sj = uniform(rng, 1.f - o.scaleJitter, 1.f + o.scaleJitter);
    const Eigen::Vector3f scale = est * sj;
    const Eigen::Matrix3f R = q.toRotationMatrix();
    Eigen::Vector3f target = scan_.positions[pi];
    if (scan_.hasNormals() && scan_.normals[pi].allFinite() && scan_.normals[pi].squaredNorm() > 0.5f)
      target -= scan_.normals[pi].normalized() * (0.25f * scale.z() * patch.scale.z());
    const Eigen::Vector3f t = target - R * scale.cwiseProduct(centre);
    out[std::size_t(st)] = fitFrom(patch, patchIndex, scale, R, t, o);
    out[std::size_t(st)].start = st;
    const int d = ++done;
    if (d % 10 == 0) progress.report(double(d) / o.starts, "fitting " + patch.name);
  });
  progress.checkCancelled();
  return out;
}

BraidPatchFitter::Evidence BraidPatchFitter::evidence(const BraidPatch& patch, const FittedPatch& fit,
                                                      const PatchFitOptions& o) const {
  const Samples s = patchSamples(patch, o.samplePoints);
  double own = 0, straight = 0;
  Evidence e;
  std::vector<int> matched;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    float d = 0;
    const int c = tree_->nearest(fit.apply(s.p[i]), &d);
    if (c < 0 || d > o.trimDistanceMm) continue;
    const Eigen::Vector3f& oc = scan_.orientations[std::size_t(c)];
    own += orientTerm(oc, fit.applyDirection(s.p[i], s.o[i]));
    M += oc.cast<double>() * oc.cast<double>().transpose();
    matched.push_back(c);
    ++e.matched;
  }
  if (e.matched > 0) {
    // Straight hair: one direction for all matched points, the principal axis of their orientations.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M);
    const Eigen::Vector3f axis = eig.eigenvectors().col(2).cast<float>();
    for (int c : matched) straight += orientTerm(scan_.orientations[std::size_t(c)], axis);
    e.patchOrientation = float(o.alpha * own / e.matched);
    e.straightOrientation = float(o.alpha * straight / e.matched);
  }
  return e;
}

FittedPatch BraidPatchFitter::refitScaled(const BraidPatch& patch, const FittedPatch& fit, float factor,
                                          const PatchFitOptions& o) const {
  return refitScaled(patch, fit, Eigen::Vector3f::Constant(factor), o);
}

FittedPatch BraidPatchFitter::refitScaled(const BraidPatch& patch, const FittedPatch& fit, const Eigen::Vector3f& factor,
                                          const PatchFitOptions& o) const {
  const Samples s = patchSamples(patch, o.samplePoints);
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& p : s.p) centre += p;
  centre /= float(std::max<std::size_t>(1, s.p.size()));
  const Eigen::Vector3f scale = fit.scale.cwiseProduct(factor);
  const Eigen::Vector3f t = fit.translation + fit.rotation * (fit.scale.cwiseProduct(centre) - scale.cwiseProduct(centre));
  FittedPatch f = fitFrom(patch, fit.patch, scale, fit.rotation, t, o);
  f.start = fit.start;
  return f;
}

std::vector<FittedPatch> BraidPatchFitter::propagate(const BraidPatch& patch, int patchIndex,
                                                     const std::vector<FittedPatch>& fits, float maxError,
                                                     const PatchFitOptions& o, Progress& progress) const {
  std::vector<FittedPatch> out;
  const float basePeriod = patch.period > 0.f ? patch.period : patch.scale.y();
  const auto isDup = [&](const FittedPatch& f, const std::vector<FittedPatch>& set) {  // initial fits only
    for (const auto& k : set)
      if ((k.center - f.center).norm() < o.distinctFraction * basePeriod * f.scale.y()) return true;
    return false;
  };
  const auto byError = [](const FittedPatch& a, const FittedPatch& b) {
    return a.error != b.error ? a.error < b.error : a.start < b.start;
  };
  std::vector<FittedPatch> sorted = fits;
  std::stable_sort(sorted.begin(), sorted.end(), byError);
  std::vector<FittedPatch> known;
  std::vector<FittedPatch> frontier;
  const std::size_t cap = std::size_t(std::max(1, o.propagationFrontier));
  for (const auto& f : sorted)
    if (f.error <= maxError && !isDup(f, known)) {
      known.push_back(f);
      if (frontier.size() < cap) frontier.push_back(f);
    }
  int nextStart = 0;
  for (const auto& f : fits) nextStart = std::max(nextStart, f.start + 1);
  for (int round = 0; round < o.propagationRounds && !frontier.empty(); ++round) {
    progress.checkCancelled();
    std::vector<FittedPatch> tries(frontier.size() * 2);
    const float m[3] = {1.f, 1.f - o.propagationScaleStep, 1.f + o.propagationScaleStep};
    const int variants = o.propagationScaleStep > 0.f ? 3 : 1;
    tbb::parallel_for(std::size_t(0), tries.size(), [&](std::size_t k) {
      const FittedPatch& s = frontier[k / 2];
      const float sign = k % 2 == 0 ? 1.f : -1.f;
      const Eigen::Vector3f axis = s.rotation * Eigen::Vector3f::UnitY();
      const Eigen::Vector3f t = s.translation + sign * o.propagationShift * basePeriod * s.scale.y() * axis;
      for (int v = 0; v < variants; ++v) {
        // The cross-section scale about the shifted patch's axis (the braid may narrow or widen).
        const Eigen::Vector3f sc = s.scale.cwiseProduct(Eigen::Vector3f(m[v], 1.f, m[v]));
        FittedPatch f = fitFrom(patch, patchIndex, sc, s.rotation, t, o);
        if (v == 0 || f.error < tries[k].error) tries[k] = std::move(f);
      }
    });
    for (auto& f : tries) f.start = nextStart++;
    std::stable_sort(tries.begin(), tries.end(), byError);
    std::vector<FittedPatch> next;
    for (auto& f : tries) {
      if (next.size() >= cap) break;
      if (!(f.error <= maxError)) continue;
      // New, or better than every known fit it duplicates (it then replaces them).
      bool dup = false, better = true;
      for (const auto& k : known)
        if ((k.center - f.center).norm() < o.distinctFraction * basePeriod * f.scale.y()) {
          dup = true;
          better = better && f.error < k.error;
        }
      if (dup && !better) continue;
      if (dup)
        known.erase(std::remove_if(known.begin(), known.end(), [&](const FittedPatch& k) {
                      return (k.center - f.center).norm() < o.distinctFraction * basePeriod * f.scale.y();
                    }), known.end());
      known.push_back(f);
      next.push_back(f);
      out.push_back(f);
    }
    frontier = std::move(next);
  }
  return out;
}

std::vector<FittedPatch> selectCandidates(std::vector<FittedPatch> fits, const BraidPatch& patch,
                                          const PatchFitOptions& o) {
  std::stable_sort(fits.begin(), fits.end(), [](const FittedPatch& a, const FittedPatch& b) {
    return a.error != b.error ? a.error < b.error : a.start < b.start;
  });
  std::vector<FittedPatch> kept;
  for (auto& f : fits) {
    if (int(kept.size()) >= o.keepCandidates) break;
    if (!(f.error <= o.maxCandidateError)) continue;
    const float period = (patch.period > 0.f ? patch.period : patch.scale.y()) * f.scale.y();
    bool dup = false;
    for (const auto& k : kept)
      if ((k.center - f.center).norm() < o.distinctFraction * period) dup = true;
    if (!dup) kept.push_back(std::move(f));
  }
  return kept;
}

}  // namespace hairdig
