// Shared by the head-fit tests (tests/algorithms/capture/HeadFitterTest.cpp) and the head-fit
// table of the experiments program (tests/experiments/capture/HeadFitterTable.cpp).
#pragma once

#include "algorithms/capture/HeadFitter.h"
#include "algorithms/common/MeshDistance.h"
#include "model/HeadModel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace hairdig::headfit_test {

inline constexpr float kPi = 3.14159265f;

// Error of a fitted placement against the true one: mean distance of the fitted surface (every
// 4th vertex) to the true surface, the same over scalp vertices, mean vertex displacement, scale
// error (%) and rotation error (deg).
struct HeadError {
  double surfaceMm = 0, scalpSurfaceMm = 0, vertexMm = 0, scalePct = 0, rotDeg = 0;
};
inline HeadError headError(const HeadModel& head, const SimilarityTransform& truth, const SimilarityTransform& fit) {
  HeadModel t = head;
  t.transform = truth;
  const MeshDistance md(t.worldMesh());
  HeadError e;
  std::size_t n = 0, ns = 0;
  for (std::size_t v = 0; v < head.mesh.vertices.size(); v += 4) {
    const Eigen::Vector3f& p = head.mesh.vertices[v];
    const Eigen::Vector3f w = fit.apply(p);
    const double d = md.unsignedDistance(w);
    e.surfaceMm += d;
    e.vertexMm += (w - truth.apply(p)).norm();
    ++n;
    if (head.isScalpVertex(static_cast<int>(v))) e.scalpSurfaceMm += d, ++ns;
  }
  e.surfaceMm /= double(n);
  e.vertexMm /= double(n);
  e.scalpSurfaceMm /= double(std::max<std::size_t>(ns, 1));
  e.scalePct = 100.0 * std::abs(fit.scale / truth.scale - 1.0);
  e.rotDeg = fit.rotation.angularDistance(truth.rotation) * 180.0 / kPi;
  return e;
}

}  // namespace hairdig::headfit_test
