// A head unlike the default one, for the head-fit quality tests: an ellipsoid (semi-axes 80 x 100
// x 95 mm about (0, 5, 5), no neck) with a plain face (no nose, brow or chin); the scalp is its
// upper part behind a hairline 25 mm above the centre at the face, 35 mm below it at the back.
#pragma once

#include "support/SphereHead.h"

namespace hairdig::test {

inline HeadModel ellipsoidHead() {
  HeadModel h = sphereHead(1.f, 40, 80);
  h.name = "ellipsoid";
  const Eigen::Vector3f axes(80.f, 100.f, 95.f), centre(0.f, 5.f, 5.f);
  h.scalpWeight.clear();
  for (auto& v : h.mesh.vertices) {
    const Eigen::Vector3f d = v.cwiseProduct(axes);
    v = centre + d;
    h.scalpWeight.push_back(d.y() > -5.f + 30.f * (d.z() / axes.z()) ? 1.f : 0.f);
  }
  h.mesh.computeVertexNormals();
  return h;
}

}  // namespace hairdig::test
