// PointOrientation: 3-D hair orientations for the points of a capture cloud that carries none
// (thesis 3.2: "the 3D orientation of each point ... from the input", here estimated; issue #3
// item 2). Two estimators, both giving sign-ambiguous unit directions and a confidence in [0, 1]:
//
// From local line structure (no photos): for a point p with neighbours q within lineRadiusMm,
// the local surface normal n is the smallest principal axis of the neighbourhood (PCA); in the
// tangent plane a robust line fit scores every direction d(theta) = cos theta b1 + sin theta b2,
// theta in lineBins bins over [0, pi), by
//   S(theta) = sum_q exp(-dperp(q, theta)^2 / (2 lineWidthMm^2)) exp(-h(q)^2 / (2 lineWidthMm^2)),
// dperp = distance of q from the line p + t d(theta) within the plane, h = its height over the
// plane; the best bin is refined by a parabola (a strand through p gathers its own samples along
// d, other strands only where they cross). Confidence = 1 - mean S / max S.
//
// From photos with cameras (Paris et al. 2004, Luo et al. 2013 multi-view line consistency):
// every photo gets a 2-D orientation map with confidence (OrientationMap2D's Gabor bank); a point
// visible in camera c (its depth within visibilityMm of a point-splat z-buffer of the cloud and
// the head) whose projection has orientation theta_c and confidence w_c constrains its 3-D
// direction d to the plane through the camera centre that contains the image line: with m_c
// the unit normal of that plane, d minimises sum_c w_c (m_c . d)^2 (+ normalWeight x the mean w_c
// x (n . d)^2 when the cloud has normals: hair runs in its surface), i.e. d is the eigenvector
// of the smallest eigenvalue of sum_c w_c m_c m_c^T (+ ...). This is the direction that
// maximises the projected orientation consistency across the views. Confidence = (l1 - l0) / l1
// (eigenvalues ascending: 1 = one well-defined direction). Points seen by no photo get the
// line-structure estimate at half its confidence.
//
// Both are optionally smoothed: smoothingIterations passes replace each direction by the
// principal axis of the confidence-weighted tensors sum w_j d_j d_j^T of its neighbours within
// smoothingRadiusMm. Parallel (oneTBB), per-point results, independent of the thread count.
#pragma once

#include "algorithms/common/OrientationMap2D.h"
#include "model/Camera.h"
#include "model/HeadModel.h"
#include "model/Photo.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hairdig {

struct PointOrientationOptions {
  // Line structure.
  float lineRadiusMm = 6.f;        // neighbourhood radius of the PCA and the line fit (mm)
  float lineWidthMm = 0.6f;        // Gaussian width of the line-fit score (mm; ~ the position noise)
  int lineBins = 36;               // candidate directions over [0, pi) (5 deg bins)
  // Photos.
  OrientationMap2DOptions map;     // 2-D orientation maps (Gabor bank + refinement)
  float visibilityMm = 4.f;        // a point is seen when within this depth of the z-buffer (mm)
  float splatRadiusMm = 2.f;       // footprint of a cloud point / head vertex in the z-buffer (mm)
  float zBufferCellMm = 1.f;       // z-buffer cell size at the cloud's median depth (mm)
  float normalWeight = 0.5f;       // weight of "perpendicular to the normal" (cloud normals), 0 = off
  float minMapConfidence = 0.f;    // 2-D confidences below this are ignored
  // Both.
  int smoothingIterations = 4;     // neighbour tensor smoothing passes (0 = off)
  float smoothingRadiusMm = 3.f;   // (mm)
};

struct PointOrientationResult {
  std::vector<Eigen::Vector3f> orientations;  // per cloud point, unit; zero where not estimated
  std::vector<float> confidence;              // per cloud point in [0, 1]; 0 where not estimated
  std::size_t estimated = 0;                  // points that received a direction
  std::size_t seenByPhotos = 0;               // points seen by >= 1 photo (photo estimator)
};

// `mask` (optional, per cloud point, non-zero = estimate here, e.g. HairSegmentation's isHair):
// other points get zero and only masked points are neighbours. Non-finite points are skipped.
PointOrientationResult estimateOrientationsFromLines(const PointCloud& cloud, const std::vector<std::uint8_t>* mask,
                                                     const PointOrientationOptions& options, Progress& progress);

// photos[i] is seen by cameras[i] (same size). head (optional, world placement): occludes in the
// visibility test. Points seen by no photo fall back to the line-structure estimate.
// Throws InputError when the photo and camera counts differ, a photo is empty or its size differs
// from its camera's.
PointOrientationResult estimateOrientationsFromPhotos(const PointCloud& cloud, const std::vector<std::uint8_t>* mask,
                                                      const std::vector<Photo>& photos,
                                                      const std::vector<Camera>& cameras, const HeadModel* head,
                                                      const PointOrientationOptions& options, Progress& progress);

// Mean angle (degrees, sign-free) between estimated and reference orientations over the points
// where both are non-zero (and mask is set when given); NaN when there are none.
float meanOrientationErrorDeg(const std::vector<Eigen::Vector3f>& estimated,
                              const std::vector<Eigen::Vector3f>& reference,
                              const std::vector<std::uint8_t>* mask = nullptr);

}  // namespace hairdig
