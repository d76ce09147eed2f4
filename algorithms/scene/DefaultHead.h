// DefaultHead: the embedded, procedurally generated default head (cranium, brow, eye sockets with
// eyeballs, nose, cheeks, lips, jaw and chin, ears, neck, shoulders and upper torso cut by a flat
// cap). The shape is a smooth signed-distance function (polynomial smooth-min unions of ellipsoids,
// capsules and round cones, smooth subtraction for the eye sockets and ear bowls) in millimetres,
// y up, face toward +z, cranium centre at the origin (crown y ~ +110, chin y ~ -120, shoulders
// y ~ -240..-300, torso cut at y = -340). It is polygonised on a narrow-band grid by surface nets
// (one quad per sign-changing grid edge, vertices projected onto the zero level); if that meets an
// ambiguous cell (non-manifold), marching tetrahedra on the Kuhn subdivision (watertight and
// manifold by construction) is used instead. OpenMesh's multiple-choice quadric decimater with a
// normal-flip guard then reduces it to targetFaces, giving a closed, outward-oriented genus-0 mesh.
// scalpWeight is a smooth step across an anatomical hairline: forehead hairline ~70 mm above the
// brow, receding temples, sideburns, around the top of the ears and down to the nape.
#pragma once

#include "model/HeadModel.h"

#include <Eigen/Core>

#include <cstddef>

namespace hairdig {

struct DefaultHeadOptions {
  float gridSpacing = 3.5f;           // polygonisation grid spacing (mm); smaller = finer
  std::size_t targetFaces = 60000;    // triangle count after decimation (0 = no decimation)
  float hairlineWidth = 8.f;          // width (mm) of the smooth 0..1 scalp-weight transition
  float hairlineRaise = 0.f;          // moves the whole hairline up (+) or down (-) (mm)
};

// Signed distance-like function of the default head in its local frame (mm, negative inside).
// It is exact near the surface only up to the smooth-min blending (|gradient| in [0.7, 1.1]);
// cheap (~0.2 us), thread-safe, and the surface the default mesh was built from.
float defaultHeadSdf(const Eigen::Vector3f& p);
// Central-difference gradient of defaultHeadSdf, normalised (the outward surface normal near it).
Eigen::Vector3f defaultHeadSdfNormal(const Eigen::Vector3f& p);
// Scalp weight of a point on (or near) the default head surface, local frame, in [0,1].
float defaultHeadScalpWeight(const Eigen::Vector3f& p, const DefaultHeadOptions& options = {});

// Builds the head (mesh with vertex normals, scalpWeight, identity transform).
HeadModel buildDefaultHead(const DefaultHeadOptions& options = {});
// The default head with default options, built once on first use (thread-safe) and cached.
const HeadModel& defaultHead();

}  // namespace hairdig
