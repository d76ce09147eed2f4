// BraidTubes: expands braid centerlines to volumetric tubes (Hu 2019, thesis section 4.3: "we
// expand an initially small radius until inter-tube penetrations occur").
//
// Growing one common radius r from 0 until two tubes touch stops exactly at r = d/2, where d is
// the minimum distance between points of *different* centerlines (polylines, mm). We compute d
// exactly for the polylines: a KdTree3 (algorithms/common/KdTree.h) gives, for every vertex, the
// nearest vertex of another centerline; the segments around both are then compared with an exact
// segment-segment distance. (The vertex-nearest candidate is within half a segment of the true
// closest pair; checking the two neighbouring segments on each side makes the result exact for
// the fine sampling used here, see tubeRadius.)
//
// Each tube is a closed, outward-oriented triangle mesh: one ring of `sides` vertices per
// centerline vertex, placed with a parallel-transport (rotation-minimising) frame so the rings do
// not twist, plus a centre vertex per end cap. Each vertex carries the orientation of its ring:
// the unit tangent of the centerline there (central difference, second-order one-sided at the
// ends; the cap centres use the end tangent), directed along the polyline (for the procedural
// models: towards +y). Only the inter-tube distance limits r; the built-in models' smallest
// radius of curvature is 1.4-4.7x their tube radius, so tubes do not fold on themselves. The radius may vary along the centerline (tail patches).
#pragma once

#include "algorithms/braid/BraidModel.h"
#include "model/TriangleMesh.h"

#include <Eigen/Core>

#include <vector>

namespace hairdig {

struct TubeOptions {
  int sides = 12;                // ring vertices per tube cross-section
  float radiusFraction = 1.f;    // r = radiusFraction * d/2 (1 = grown until the tubes touch)
};

struct Tube {
  TriangleMesh mesh;                          // closed, faces counter-clockwise seen from outside
  std::vector<Eigen::Vector3f> orientations;  // one unit tangent per mesh vertex
};

// Minimum distance (mm) between points of different polylines; infinity with fewer than two.
// *pairA/*pairB (optional) receive the indices of the two centerlines realising it.
float minCenterlineDistance(const std::vector<Centerline>& centerlines, int* pairA = nullptr, int* pairB = nullptr);

// Exact distance between segments [p0,p1] and [q0,q1] (mm).
float segmentDistance(const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& q0,
                      const Eigen::Vector3f& q1);

// Unit tangents of a polyline (central differences, second-order one-sided at the ends).
std::vector<Eigen::Vector3f> polylineTangents(const Centerline& c);

// Rotation-minimising (parallel-transport) frame along a polyline: unit tangent (polylineTangents),
// normal and binormal = tangent x normal, one per vertex. The frame of the tube rings (buildTube) and
// of cross-section (barycentric) coordinates inside a tube (BraidStrandSynthesizer).
struct TubeFrames {
  std::vector<Eigen::Vector3f> tangent, normal, binormal;
};
TubeFrames parallelTransportFrames(const Centerline& c);

// Builds one tube along c with the given per-vertex radius (radius.size() == c.size(), > 0).
// Throws std::invalid_argument for fewer than 2 points, repeated consecutive points or sides < 3.
Tube buildTube(const Centerline& c, const std::vector<float>& radius, int sides);

}  // namespace hairdig
