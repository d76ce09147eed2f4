// TriangleMesh: an indexed triangle set (vertices in mm, faces as vertex index triples,
// counter-clockwise seen from outside, optional per-vertex normals). The plain exchange form
// between io/ (OpenMesh readers/writers), algorithms (ray casting, KD-trees) and the GUI (VTK).
// Algorithms that need adjacency build an OpenMesh mesh from it behind a .cpp boundary.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace hairdig {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> faces;
  std::vector<Eigen::Vector3f> normals;     // empty or one per vertex
  std::vector<Eigen::Vector2f> texcoords;   // empty or one per vertex (u, v in [0,1], v up)

  bool empty() const { return faces.empty(); }
  void computeVertexNormals();            // area-weighted
  float area() const;
  // Signed volume (positive for a closed outward-oriented mesh).
  float volume() const;
  // Throws std::logic_error on out-of-range indices or a normals size mismatch.
  void checkInvariants() const;
};

}  // namespace hairdig
