// MeshDistance: distance, closest-point, inside/outside and ray queries against a triangle mesh
// (world coordinates, mm). An AABB tree over the triangles (CGAL AABB_tree, built eagerly in the
// constructor together with its distance-query KD-tree) answers unsigned distance and closest
// points; CGAL::Side_of_triangle_mesh (ray parity with random re-shooting on degenerate hits) on the
// same tree answers inside(), so a closed, consistently oriented mesh is assumed for inside() and
// signedDistance(). Every const query is thread-safe (no lazily built shared state).
#pragma once

#include "model/TriangleMesh.h"

#include <Eigen/Core>

#include <memory>

namespace hairdig {

class MeshDistance {
 public:
  // Copies the mesh into the search structure; `mesh` may be destroyed afterwards.
  // Faces that would make the mesh non-manifold are kept as isolated triangles.
  explicit MeshDistance(const TriangleMesh& mesh);
  ~MeshDistance();
  MeshDistance(MeshDistance&&) noexcept;
  MeshDistance& operator=(MeshDistance&&) noexcept;
  MeshDistance(const MeshDistance&) = delete;
  MeshDistance& operator=(const MeshDistance&) = delete;

  bool empty() const;
  // Euclidean distance (mm) from p to the nearest point of any triangle; +inf for an empty mesh.
  float unsignedDistance(const Eigen::Vector3f& p) const;
  // The nearest surface point; optionally the unit normal of the face it lies on (from the face's
  // vertex order, counter-clockwise = outward) and that face's index in the input mesh.
  Eigen::Vector3f closestPoint(const Eigen::Vector3f& p, Eigen::Vector3f* faceNormal = nullptr,
                               int* face = nullptr) const;
  // True when p lies strictly inside the closed mesh (points on the surface count as outside).
  bool inside(const Eigen::Vector3f& p) const;
  // unsignedDistance, negative inside.
  float signedDistance(const Eigen::Vector3f& p) const;
  // First intersection of the ray origin + t * dir (t >= 0, dir need not be unit) with the mesh:
  // returns false when the ray misses; t is in units of |dir|.
  bool intersectRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float& t,
                    int* face = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hairdig
