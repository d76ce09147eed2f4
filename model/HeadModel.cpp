#include "model/HeadModel.h"

#include <stdexcept>

namespace hairdig {

Eigen::Matrix4f SimilarityTransform::matrix() const {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = scale * rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = translation;
  return m;
}

bool SimilarityTransform::isIdentity() const {
  return scale == 1.f && rotation.coeffs() == Eigen::Quaternionf::Identity().coeffs() && translation.isZero();
}

bool HeadModel::isScalpFace(int f) const {
  const auto& face = mesh.faces[f];
  return isScalpVertex(face[0]) && isScalpVertex(face[1]) && isScalpVertex(face[2]);
}

TriangleMesh HeadModel::worldMesh() const {
  TriangleMesh out = mesh;
  for (auto& v : out.vertices) v = transform.apply(v);
  for (auto& n : out.normals) n = transform.applyToDirection(n);
  return out;
}

void HeadModel::checkInvariants() const {
  mesh.checkInvariants();
  if (!scalpWeight.empty() && scalpWeight.size() != mesh.vertices.size())
    throw std::logic_error("HeadModel: scalp weight size differs from vertex count");
}

}  // namespace hairdig
