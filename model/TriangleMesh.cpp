#include "model/TriangleMesh.h"

#include <Eigen/Geometry>

#include <stdexcept>

namespace hairdig {

void TriangleMesh::computeVertexNormals() {
  normals.assign(vertices.size(), Eigen::Vector3f::Zero());
  for (const auto& f : faces) {
    const Eigen::Vector3f n = (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
    for (int k = 0; k < 3; ++k) normals[f[k]] += n;
  }
  for (auto& n : normals) {
    const float l = n.norm();
    n = l > 0 ? Eigen::Vector3f(n / l) : Eigen::Vector3f::UnitY();
  }
}

float TriangleMesh::area() const {
  double a = 0;
  for (const auto& f : faces)
    a += 0.5 * (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]).norm();
  return float(a);
}

float TriangleMesh::volume() const {
  double v = 0;
  for (const auto& f : faces)
    v += vertices[f[0]].cast<double>().dot(vertices[f[1]].cast<double>().cross(vertices[f[2]].cast<double>())) / 6.0;
  return float(v);
}

void TriangleMesh::checkInvariants() const {
  const int n = int(vertices.size());
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || f[k] >= n) throw std::logic_error("TriangleMesh: face index out of range");
  if (!normals.empty() && normals.size() != vertices.size())
    throw std::logic_error("TriangleMesh: normals size mismatch");
  if (!texcoords.empty() && texcoords.size() != vertices.size())
    throw std::logic_error("TriangleMesh: texcoords size mismatch");
}

}  // namespace hairdig
