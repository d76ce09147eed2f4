#include "algorithms/singleview/StrandDeformation2D.h"

#include "model/Error.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace hairdig {

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Solver = Eigen::SimplicialLDLT<SpMat>;

std::unique_ptr<Solver> factorise(int n, const StrandDeformationOptions& o) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, i == 0 ? o.rootWeight : o.positionWeight);
  // Orientation rows: p_{i+1} - p_i.
  for (int i = 0; i + 1 < n; ++i) {
    const int a = i, b = i + 1;
    t.emplace_back(a, a, o.alpha1);
    t.emplace_back(b, b, o.alpha1);
    t.emplace_back(a, b, -o.alpha1);
    t.emplace_back(b, a, -o.alpha1);
  }
  // Curvature rows: p_{i-1} - 2 p_i + p_{i+1}.
  for (int i = 1; i + 1 < n; ++i) {
    const int idx[3] = {i - 1, i, i + 1};
    const double c[3] = {1, -2, 1};
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s) t.emplace_back(idx[r], idx[s], o.alpha2 * c[r] * c[s]);
  }
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  auto solver = std::make_unique<Solver>();
  solver->compute(A);
  if (solver->info() != Eigen::Success) throw std::runtime_error("strand deformation: factorisation failed");
  return solver;
}

// Map orientation at a pixel (unit vector) or false when not confident / outside.
bool mapDirection(const OrientationMap& map, const Eigen::Vector2d& p, float minConf, Eigen::Vector2d& dir) {
  const int x = int(std::lround(p.x())), y = int(std::lround(p.y()));
  if (x < 0 || y < 0 || x >= map.width || y >= map.height) return false;
  const std::size_t i = map.index(x, y);
  if (!(map.confidence[i] > minConf)) return false;
  dir = Eigen::Vector2d(std::cos(map.angle[i]), std::sin(map.angle[i]));
  return true;
}

}  // namespace

std::vector<std::uint8_t> visibleRoots(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* headDepth) {
  std::vector<std::uint8_t> v(hair.strandCount(), 0);
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    if (hair.strandSize(s) == 0) continue;
    Eigen::Vector2d px;
    double z;
    const Vec3f& r = hair.root(s);
    if (!camera.project(r.cast<double>(), px, &z)) continue;
    if (px.x() < 0 || px.y() < 0 || px.x() > camera.width - 1 || px.y() > camera.height - 1) continue;
    if (headDepth && headDepth->occluded(camera, r, 2.f)) continue;
    v[s] = 1;
  }
  return v;
}

std::vector<int> frontMostStrandPerPixel(const Hairstyle& hair, const Camera& camera, std::vector<double>* depth) {
  const int w = camera.width, h = camera.height;
  std::vector<int> id(std::size_t(w) * h, -1);
  std::vector<double> zbuf(id.size(), std::numeric_limits<double>::infinity());
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      Eigen::Vector2d a, b;
      double za, zb;
      if (!camera.project(pts[i].cast<double>(), a, &za) || !camera.project(pts[i + 1].cast<double>(), b, &zb)) continue;
      const int n = 1 + int(4 * (b - a).norm());
      if (n > 4 * (w + h)) continue;
      for (int k = 0; k <= n; ++k) {
        const double t = double(k) / n;
        const Eigen::Vector2d p = a + t * (b - a);
        const int x = int(std::floor(p.x())), y = int(std::floor(p.y()));
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const double z = za + t * (zb - za);
        const std::size_t j = std::size_t(y) * w + x;
        if (z < zbuf[j]) zbuf[j] = z, id[j] = int(s);
      }
    }
  }
  if (depth) *depth = std::move(zbuf);
  return id;
}

std::vector<std::uint8_t> frontStrands(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* headDepth,
                                       int minPixels) {
  const int w = camera.width;
  std::vector<double> zbuf;
  const std::vector<int> id = frontMostStrandPerPixel(hair, camera, &zbuf);
  std::vector<int> count(hair.strandCount(), 0);
  for (std::size_t j = 0; j < id.size(); ++j) {
    if (id[j] < 0) continue;
    if (headDepth && headDepth->at(int(j % w), int(j / w)) + 2.0 < zbuf[j]) continue;
    ++count[std::size_t(id[j])];
  }
  std::vector<std::uint8_t> out(hair.strandCount(), 0);
  for (std::size_t s = 0; s < out.size(); ++s) out[s] = count[s] >= std::max(1, minPixels);
  return out;
}

std::size_t deformStrandsToOrientationMap(Hairstyle& hair, const Camera& camera, const OrientationMap& map,
                                          const std::vector<std::uint8_t>& deform, const StrandDeformationOptions& o,
                                          Progress& progress) {
  if (map.empty()) throw InputError("strand deformation: the orientation map is empty");
  if (deform.size() != hair.strandCount()) throw std::invalid_argument("deform flags do not match the strands");
  std::map<int, std::unique_ptr<Solver>> solvers;
  std::vector<std::size_t> todo;
  for (std::size_t s = 0; s < hair.strandCount(); ++s)
    if (deform[s] && hair.strandSize(s) >= 3) {
      todo.push_back(s);
      const int n = int(hair.strandSize(s));
      if (!solvers.count(n)) solvers[n] = factorise(n, o);
    }
  const Eigen::Matrix3d K = camera.K(), Kinv = K.inverse();
  const Eigen::Matrix3d Rt = camera.R.transpose();
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size(), 16), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<Eigen::Vector2d> p;
    std::vector<double> depth;
    Eigen::VectorXd bx, by;
    for (std::size_t t = r.begin(); t < r.end(); ++t) {
      if (progress.cancelled()) return;
      const std::size_t s = todo[t];
      auto pts = hair.strand(s);
      const int n = int(pts.size());
      const Solver& solver = *solvers.at(n);
      p.resize(n);
      depth.resize(n);
      bool ok = true;
      for (int i = 0; i < n; ++i) {
        double z;
        if (!camera.project(pts[i].cast<double>(), p[i], &z) || z <= 1) ok = false;
        depth[i] = z;
      }
      if (!ok) continue;
      bx.resize(n);
      by.resize(n);
      const std::vector<Eigen::Vector2d> p0 = p;
      for (int it = 0; it < o.iterations; ++it) {
        double delta = 0;
        for (int i = 0; i + 1 < n; ++i) delta += (p[i + 1] - p[i]).norm();
        delta /= (n - 1);
        if (delta <= 1e-9) break;
        const std::vector<Eigen::Vector2d>& pbar = o.anchorToInitial ? p0 : p;
        for (int i = 0; i < n; ++i) {
          const double w = i == 0 ? o.rootWeight : o.positionWeight;
          bx[i] = w * pbar[i].x();
          by[i] = w * pbar[i].y();
        }
        for (int i = 0; i + 1 < n; ++i) {
          const Eigen::Vector2d seg = p[i + 1] - p[i];
          Eigen::Vector2d m;
          Eigen::Vector2d target;
          if (mapDirection(map, p[i], o.minConfidence, m)) {
            if (m.dot(seg) < 0) m = -m;
            target = m * delta;
          } else {
            target = seg;
          }
          // alpha1 (p_{i+1} - p_i - target): gradient adds -alpha1 target to row i, +alpha1 target to row i+1.
          bx[i] -= o.alpha1 * target.x();
          by[i] -= o.alpha1 * target.y();
          bx[i + 1] += o.alpha1 * target.x();
          by[i + 1] += o.alpha1 * target.y();
        }
        const Eigen::VectorXd nx = solver.solve(bx), ny = solver.solve(by);
        for (int i = 0; i < n; ++i) p[i] = Eigen::Vector2d(nx[i], ny[i]);
      }
      for (int i = 1; i < n; ++i) {
        const Eigen::Vector3d xc = depth[i] * (Kinv * Eigen::Vector3d(p[i].x(), p[i].y(), 1.0));
        pts[i] = (Rt * (xc - camera.t)).cast<float>();
      }
      const std::size_t d = ++done;
      if ((d & 255) == 0) progress.report(double(d) / todo.size(), "deforming strands to the orientation map");
    }
  });
  progress.checkCancelled();
  return done.load();
}

double meanProjectedOrientationError(const Hairstyle& hair, const Camera& camera, const OrientationMap& map,
                                     const std::vector<std::uint8_t>& which, float minConf) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    if (!which.empty() && !which[s]) continue;
    const auto pts = hair.strand(s);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      Eigen::Vector2d a, b;
      if (!camera.project(pts[i].cast<double>(), a) || !camera.project(pts[i + 1].cast<double>(), b)) continue;
      Eigen::Vector2d m;
      if (!mapDirection(map, 0.5 * (a + b), minConf, m)) continue;
      const Eigen::Vector2d d = b - a;
      if (d.norm() < 1e-9) continue;
      const double c = std::min(1.0, std::abs(d.normalized().dot(m)));
      sum += std::acos(c) * 180.0 / 3.14159265358979323846;
      ++n;
    }
  }
  return n ? sum / n : 0.0;
}

}  // namespace hairdig

