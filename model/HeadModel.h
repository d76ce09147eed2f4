// HeadModel: a head (with neck and shoulders) as a closed triangle mesh in mm, a scalp region,
// and the similarity transform that places it in the scene (world = s * R * local + t).
// scalpWeight: one value per vertex in [0,1] (1 = scalp, 0 = skin); the hairline is its 0.5
// level. A user mesh plus a scalp mask (vertex list or texture) replaces the default head.
#pragma once

#include "model/TriangleMesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace hairdig {

struct SimilarityTransform {
  float scale = 1.f;
  Eigen::Quaternionf rotation = Eigen::Quaternionf::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();

  Eigen::Vector3f apply(const Eigen::Vector3f& p) const { return scale * (rotation * p) + translation; }
  Eigen::Vector3f applyInverse(const Eigen::Vector3f& p) const {
    return rotation.conjugate() * (p - translation) / scale;
  }
  Eigen::Vector3f applyToDirection(const Eigen::Vector3f& d) const { return rotation * d; }
  Eigen::Matrix4f matrix() const;
  bool isIdentity() const;
};

struct HeadModel {
  std::string name = "default head";
  TriangleMesh mesh;                 // local coordinates (mm)
  std::vector<float> scalpWeight;    // per vertex, empty = no scalp
  SimilarityTransform transform;     // local -> world

  bool hasScalp() const { return !scalpWeight.empty(); }
  bool isScalpVertex(int v) const { return hasScalp() && scalpWeight[v] >= 0.5f; }
  // A face belongs to the scalp when all three vertices do.
  bool isScalpFace(int f) const;
  // The mesh with the transform applied (world coordinates).
  TriangleMesh worldMesh() const;
  void checkInvariants() const;
};

}  // namespace hairdig
