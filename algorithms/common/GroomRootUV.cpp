#include "algorithms/common/GroomRootUV.h"

#include "algorithms/common/MeshDistance.h"

#include <tbb/parallel_for.h>

namespace hairdig {

Eigen::Vector3f barycentricCoordinates(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  // Solve p - a = v (b - a) + w (c - a) in the least-squares sense (p may sit off the plane).
  const Eigen::Vector3d e0 = (b - a).cast<double>(), e1 = (c - a).cast<double>(), q = (p - a).cast<double>();
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = q.dot(e0), d21 = q.dot(e1);
  const double den = d00 * d11 - d01 * d01;
  if (!(std::abs(den) > 1e-12 * std::max(1.0, d00 * d11))) {
    const float da = (p - a).squaredNorm(), db = (p - b).squaredNorm(), dc = (p - c).squaredNorm();
    if (da <= db && da <= dc) return {1.f, 0.f, 0.f};
    return db <= dc ? Eigen::Vector3f(0.f, 1.f, 0.f) : Eigen::Vector3f(0.f, 0.f, 1.f);
  }
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  return {float(1.0 - v - w), float(v), float(w)};
}

std::vector<Vec2f> groomRootUVs(const Hairstyle& strands, const HeadModel& head) {
  const TriangleMesh& local = head.mesh;
  if (local.texcoords.empty() || local.texcoords.size() != local.vertices.size() || local.faces.empty()) return {};
  const TriangleMesh world = head.worldMesh();
  const MeshDistance surface(world);
  std::vector<Vec2f> uv(strands.strandCount(), Vec2f::Zero());
  tbb::parallel_for(std::size_t(0), strands.strandCount(), [&](std::size_t i) {
    if (strands.strandSize(i) == 0) return;
    int face = -1;
    const Vec3f c = surface.closestPoint(strands.root(i), nullptr, &face);
    if (face < 0) return;
    const Eigen::Vector3i& f = world.faces[static_cast<std::size_t>(face)];
    const Eigen::Vector3f w = barycentricCoordinates(c, world.vertices[f[0]], world.vertices[f[1]], world.vertices[f[2]]);
    uv[i] = w[0] * local.texcoords[f[0]] + w[1] * local.texcoords[f[1]] + w[2] * local.texcoords[f[2]];
  });
  return uv;
}

}  // namespace hairdig
