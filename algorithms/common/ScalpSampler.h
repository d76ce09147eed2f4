// ScalpSampler: root positions on the scalp of a head, uniform by area over the scalp faces
// (faces whose three vertices have scalpWeight >= 0.5), in WORLD coordinates (head.transform
// applied). Stratified for even coverage: the scalp faces are ordered along a Morton curve of
// their centroids and n jittered strata (j + u_j) / n of the cumulative area pick the faces, so
// every 1/n of the area receives exactly one sample; the point inside a face is uniform
// (square-root barycentric mapping). Deterministic per seed.
#pragma once

#include "model/HeadModel.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hairdig {

struct ScalpSample {
  Eigen::Vector3f position;  // world, mm, on the face
  Eigen::Vector3f normal;    // world, unit; barycentric blend of the vertex normals (face normal without them)
  int face = -1;             // index into head.mesh.faces
};

// Total scalp area in world units (mm^2).
double scalpArea(const HeadModel& head);

// n samples; empty when n == 0. Throws InputError when the head has no scalp face.
// The returned order is shuffled (deterministically), so any prefix is itself well spread.
std::vector<ScalpSample> sampleScalp(const HeadModel& head, std::size_t n, std::uint64_t seed);

}  // namespace hairdig
