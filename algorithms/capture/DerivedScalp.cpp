#include "algorithms/capture/DerivedScalp.h"

#include "algorithms/common/KdTree.h"
#include "model/Error.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hairdig {

namespace {

void checkHead(const HeadModel& head) {
  if (head.mesh.empty()) throw InputError(head.name + ": the head mesh has no faces, so no scalp can be derived");
}

// Per vertex (local frame): whether it lies above the height hairline lowered by `slack`.
std::vector<std::uint8_t> aboveHairline(const HeadModel& head, const DerivedScalpOptions& o, float slack) {
  const auto& V = head.mesh.vertices;
  float top = -std::numeric_limits<float>::infinity();
  for (const auto& v : V) top = std::max(top, v.y());
  Eigen::Vector2f axis = Eigen::Vector2f::Zero();
  std::size_t n = 0;
  for (const auto& v : V)
    if (v.y() >= top - o.craniumDepthMm) axis += Eigen::Vector2f(v.x(), v.z()), ++n;
  axis /= float(std::max<std::size_t>(n, 1));
  std::vector<std::uint8_t> out(V.size(), 0);
  for (std::size_t i = 0; i < V.size(); ++i) {
    const Eigen::Vector2f h(V[i].x() - axis.x(), V[i].z() - axis.y());
    const float cosTheta = h.norm() > 1e-6f ? h.y() / h.norm() : 1.f;   // 1 = toward the face (+z)
    const float depth = o.hairlineFrontMm + (o.hairlineBackMm - o.hairlineFrontMm) * 0.5f * (1.f - cosTheta);
    out[i] = top - V[i].y() <= depth + slack;
  }
  return out;
}

DerivedScalp finish(std::vector<float> w, ScalpEvidence e) {
  DerivedScalp d;
  d.evidence = e;
  d.scalpVertices = static_cast<std::size_t>(std::count(w.begin(), w.end(), 1.f));
  d.scalpWeight = std::move(w);
  return d;
}

}  // namespace

const char* scalpEvidenceName(ScalpEvidence e) {
  switch (e) {
    case ScalpEvidence::Roots: return "strand roots";
    case ScalpEvidence::HairPoints: return "scan hair points";
    case ScalpEvidence::Hairline: return "a hairline from height";
  }
  return "?";
}

DerivedScalp scalpFromRoots(const HeadModel& head, const Hairstyle& strands, const DerivedScalpOptions& o) {
  checkHead(head);
  std::vector<Eigen::Vector3f> roots;
  for (std::size_t s = 0; s < strands.strandCount(); ++s)
    if (strands.strandSize(s) >= 2) {
      const Eigen::Vector3f r = head.transform.applyInverse(strands.strand(s).front());
      if (r.allFinite()) roots.push_back(r);
    }
  if (roots.size() < 3) return scalpFromHairline(head, o);
  const KdTree3 rootTree(roots);
  // Median root-to-root spacing (the radius grows with it for sparse guide strands).
  std::vector<float> spacing(roots.size());
  tbb::parallel_for(std::size_t(0), roots.size(), [&](std::size_t i) {
    std::vector<int> idx;
    std::vector<float> dist;
    rootTree.knn(roots[i], 2, idx, dist);
    spacing[i] = dist.size() > 1 ? dist[1] : 0.f;
  });
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  const float radius = std::max(o.rootRadiusMm, o.rootSpacingFactor * spacing[spacing.size() / 2]) / head.transform.scale;
  const auto& V = head.mesh.vertices;
  std::vector<float> w(V.size(), 0.f);
  tbb::parallel_for(std::size_t(0), V.size(), [&](std::size_t i) {
    float d = 0;
    rootTree.nearest(V[i], &d);
    w[i] = d <= radius ? 1.f : 0.f;
  });
  // The faces around each root's nearest vertices are scalp too, so every root lies on scalp
  // faces however coarse the mesh (a face is scalp when all three of its vertices are).
  std::vector<std::vector<int>> facesOf(V.size());
  for (std::size_t f = 0; f < head.mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) facesOf[static_cast<std::size_t>(head.mesh.faces[f][k])].push_back(static_cast<int>(f));
  const KdTree3 vertexTree(V);
  std::vector<float> rd(roots.size());
  std::vector<int> idx;
  std::vector<float> dist;
  for (std::size_t i = 0; i < roots.size(); ++i) {
    vertexTree.knn(roots[i], o.rootRingVertices, idx, dist);
    rd[i] = dist.empty() ? 0.f : dist.front();
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (dist[k] > o.rootRingMaxMm / head.transform.scale) break;
      for (int f : facesOf[static_cast<std::size_t>(idx[k])])
        for (int c = 0; c < 3; ++c) w[static_cast<std::size_t>(head.mesh.faces[static_cast<std::size_t>(f)][c])] = 1.f;
    }
  }
  DerivedScalp out = finish(std::move(w), ScalpEvidence::Roots);
  // How far the roots are from the head: a large value means strands and head are in other frames.
  std::nth_element(rd.begin(), rd.begin() + rd.size() / 2, rd.end());
  out.medianRootDistanceMm = rd[rd.size() / 2] * head.transform.scale;
  return out;
}

DerivedScalp scalpFromHairPoints(const HeadModel& head, const PointCloud& cloud, const DerivedScalpOptions& o) {
  checkHead(head);
  std::vector<Eigen::Vector3f> pts;
  pts.reserve(cloud.size());
  for (const auto& p : cloud.positions) {
    const Eigen::Vector3f q = head.transform.applyInverse(p);
    if (q.allFinite()) pts.push_back(q);
  }
  if (pts.empty()) return scalpFromHairline(head, o);
  const KdTree3 tree(pts);
  TriangleMesh mesh = head.mesh;
  if (mesh.normals.size() != mesh.vertices.size()) mesh.computeVertexNormals();
  const std::vector<std::uint8_t> allowed = aboveHairline(head, o, o.hairlineSlackMm);
  const float s = head.transform.scale;
  const float lo = o.hairMinDepthMm / s, hi = o.hairMaxDepthMm / s, r = o.hairRadiusMm / s;
  const float half = 0.5f * (hi - lo), query = std::sqrt(half * half + r * r);
  std::vector<float> w(mesh.vertices.size(), 0.f);
  tbb::parallel_for(std::size_t(0), mesh.vertices.size(), [&](std::size_t i) {
    if (!allowed[i]) return;
    const Eigen::Vector3f& v = mesh.vertices[i];
    const Eigen::Vector3f n = mesh.normals[i].normalized();
    if (!n.allFinite()) return;
    std::size_t count = 0;
    tree.visitRadius(v + (lo + half) * n, query, [&](int j, float) {
      const Eigen::Vector3f d = pts[static_cast<std::size_t>(j)] - v;
      const float along = d.dot(n);
      if (along >= lo && along <= hi && (d - along * n).squaredNorm() <= r * r) ++count;
      return count >= o.minHairPoints ? -1.f : query * query;
    });
    w[i] = count >= o.minHairPoints ? 1.f : 0.f;
  });
  return finish(std::move(w), ScalpEvidence::HairPoints);
}

DerivedScalp scalpFromHairline(const HeadModel& head, const DerivedScalpOptions& o) {
  checkHead(head);
  const std::vector<std::uint8_t> above = aboveHairline(head, o, 0.f);
  std::vector<float> w(above.begin(), above.end());
  return finish(std::move(w), ScalpEvidence::Hairline);
}

}  // namespace hairdig
