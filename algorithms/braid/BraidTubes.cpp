#include "algorithms/braid/BraidTubes.h"

#include "algorithms/common/KdTree.h"

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace hairdig {

float segmentDistance(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& q0,
                      const Eigen::Vector3f& q1) {
  // Closest points of two segments (Ericsson, Real-Time Collision Detection 5.1.9), in double.
  const Eigen::Vector3d P0 = p0.cast<double>(), Q0 = q0.cast<double>();
  const Eigen::Vector3d d1 = (p1 - p0).cast<double>(), d2 = (q1 - q0).cast<double>(), r = P0 - Q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double eps = 1e-18;
  double s = 0, t = 0;
  if (a <= eps && e <= eps) {
    s = t = 0;
  } else if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return float(((P0 + d1 * s) - (Q0 + d2 * t)).norm());
}

float minCenterlineDistance(const std::vector<Centerline>& centerlines, int* pairA, int* pairB) {
  const int n = int(centerlines.size());
  float best = std::numeric_limits<float>::infinity();
  int bi = -1, bj = -1;
  if (n < 2) {
    if (pairA) *pairA = -1;
    if (pairB) *pairB = -1;
    return best;
  }
  // For centerline i, a KD-tree over the vertices of all other centerlines gives each vertex's
  // nearest foreign vertex; the segments around both are then compared exactly.
  struct Best {
    float d = std::numeric_limits<float>::infinity();
    int j = -1;
  };
  std::vector<Best> perLine(static_cast<std::size_t>(n));
  tbb::parallel_for(0, n, [&](int i) {
    std::vector<Eigen::Vector3f> others;
    std::vector<std::pair<int, int>> owner;
    for (int j = 0; j < n; ++j)
      if (j != i)
        for (int l = 0; l < int(centerlines[j].size()); ++l) {
          others.push_back(centerlines[j][l]);
          owner.emplace_back(j, l);
        }
    const Centerline& ci = centerlines[i];
    Best b;
    if (others.empty() || ci.empty()) return;
    const KdTree3 tree(std::move(others));
    for (int k = 0; k < int(ci.size()); ++k) {
      float dv = 0.f;
      const int hit = tree.nearest(ci[k], &dv);
      const auto [j, l] = owner[static_cast<std::size_t>(hit)];
      const Centerline& cj = centerlines[j];
      float d = dv;
      for (int a = std::max(0, k - 2); a < std::min(int(ci.size()) - 1, k + 2); ++a)
        for (int c = std::max(0, l - 2); c < std::min(int(cj.size()) - 1, l + 2); ++c)
          d = std::min(d, segmentDistance(ci[a], ci[a + 1], cj[c], cj[c + 1]));
      if (d < b.d || (d == b.d && j < b.j)) b = {d, j};
    }
    perLine[i] = b;
  });
  for (int i = 0; i < n; ++i)
    if (perLine[i].d < best) {
      best = perLine[i].d;
      bi = std::min(i, perLine[i].j);
      bj = std::max(i, perLine[i].j);
    }
  if (pairA) *pairA = bi;
  if (pairB) *pairB = bj;
  return best;
}

std::vector<Eigen::Vector3f> polylineTangents(const Centerline& c) {
  const std::size_t m = c.size();
  std::vector<Eigen::Vector3f> t(m);
  if (m == 0) return t;
  if (m < 3) {
    const Eigen::Vector3f d = (c.back() - c.front()).normalized();
    std::fill(t.begin(), t.end(), d);
    return t;
  }
  for (std::size_t k = 1; k + 1 < m; ++k) t[k] = (c[k + 1] - c[k - 1]).normalized();
  // Second-order one-sided differences at the ends (exact for uniformly sampled quadratics).
  t[0] = (-3.f * c[0] + 4.f * c[1] - c[2]).normalized();
  t[m - 1] = (3.f * c[m - 1] - 4.f * c[m - 2] + c[m - 3]).normalized();
  for (std::size_t k : {std::size_t(0), m - 1})
    if (!t[k].allFinite() || t[k].squaredNorm() < 0.5f) t[k] = (k == 0 ? c[1] - c[0] : c[m - 1] - c[m - 2]).normalized();
  return t;
}

TubeFrames parallelTransportFrames(const Centerline& c) {
  TubeFrames f;
  const int m = int(c.size());
  f.tangent = polylineTangents(c);
  f.normal.resize(static_cast<std::size_t>(m));
  f.binormal.resize(static_cast<std::size_t>(m));
  if (m == 0) return f;
  // Parallel transport: the normal of ring k+1 is the normal of ring k rotated by the minimal
  // rotation taking tangent k to tangent k+1.
  const Eigen::Vector3f& t0 = f.tangent[0];
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();
  if (std::abs(t0.x()) > std::abs(t0.y()) && std::abs(t0.x()) > std::abs(t0.z())) axis = Eigen::Vector3f::UnitZ();
  f.normal[0] = (axis - t0 * t0.dot(axis)).normalized();
  for (int k = 1; k < m; ++k) {
    const Eigen::Quaternionf q = Eigen::Quaternionf::FromTwoVectors(f.tangent[k - 1], f.tangent[k]);
    Eigen::Vector3f n = q * f.normal[k - 1];
    f.normal[k] = (n - f.tangent[k] * f.tangent[k].dot(n)).normalized();
  }
  for (int k = 0; k < m; ++k) f.binormal[k] = f.tangent[k].cross(f.normal[k]);
  return f;
}

Tube buildTube(const Centerline& c, const std::vector<float>& radius, int sides) {
  const int m = int(c.size());
  if (m < 2) throw std::invalid_argument("tube: a centerline needs at least 2 points");
  if (sides < 3) throw std::invalid_argument("tube: sides must be >= 3");
  if (radius.size() != c.size()) throw std::invalid_argument("tube: one radius per centerline point");
  for (int k = 0; k + 1 < m; ++k)
    if ((c[k + 1] - c[k]).squaredNorm() <= 0.f) throw std::invalid_argument("tube: repeated consecutive centerline points");
  for (float r : radius)
    if (!(r > 0.f) || !std::isfinite(r)) throw std::invalid_argument("tube: radius must be positive");

  const TubeFrames fr = parallelTransportFrames(c);
  const std::vector<Eigen::Vector3f>& tan = fr.tangent;
  const std::vector<Eigen::Vector3f>& nrm = fr.normal;
  Tube tube;
  TriangleMesh& mesh = tube.mesh;
  mesh.vertices.reserve(std::size_t(m) * sides + 2);
  tube.orientations.reserve(mesh.vertices.capacity());
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3f& bn = fr.binormal[k];
    for (int j = 0; j < sides; ++j) {
      const double th = 2.0 * std::numbers::pi * j / sides;
      mesh.vertices.push_back(c[k] + radius[k] * (float(std::cos(th)) * nrm[k] + float(std::sin(th)) * bn));
      tube.orientations.push_back(tan[k]);
    }
  }
  const int cap0 = int(mesh.vertices.size());
  mesh.vertices.push_back(c.front());
  tube.orientations.push_back(tan.front());
  const int cap1 = int(mesh.vertices.size());
  mesh.vertices.push_back(c.back());
  tube.orientations.push_back(tan.back());

  const auto v = [sides](int k, int j) { return k * sides + (j % sides); };
  mesh.faces.reserve(std::size_t(2) * sides * m);
  for (int k = 0; k + 1 < m; ++k)
    for (int j = 0; j < sides; ++j) {
      mesh.faces.emplace_back(v(k, j), v(k, j + 1), v(k + 1, j + 1));
      mesh.faces.emplace_back(v(k, j), v(k + 1, j + 1), v(k + 1, j));
    }
  for (int j = 0; j < sides; ++j) {
    mesh.faces.emplace_back(cap0, v(0, j + 1), v(0, j));
    mesh.faces.emplace_back(cap1, v(m - 1, j), v(m - 1, j + 1));
  }
  mesh.computeVertexNormals();
  return tube;
}

}  // namespace hairdig
