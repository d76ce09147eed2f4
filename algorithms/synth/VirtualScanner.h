// VirtualScanner: a synthetic multi-view-stereo capture of a ground-truth hairstyle on a head,
// the input side of chapter 3 ("robust hair capture using simulated examples", sec. 3.1: an
// oriented point cloud from multi-view stereo, with noise, holes, outliers and body points).
//
// Model: K virtual cameras on a capture dome (CaptureRig::captureRing) each rasterise a z-buffer
// of the head mesh and of the strands as thin lines (CpuRasterizer). Strands are sampled every
// truthSampleStepMm; a sample is seen by a camera when it projects inside the image and its depth
// is within visibilityEpsilonMm of the z-buffer there, i.e. it belongs to the outer hair layer
// as seen from that camera. MVS reconstructs a point only where >= minViews cameras see it.
// Head samples (face, neck, shoulders) go through the same test. Seen samples are thinned with a
// voxel hash grid (one random sample per pointSpacingMm cube), blobs are cut out as holes, the
// survivors get Gaussian position noise and angular orientation noise, and outliers are added:
// uniform ones in the inflated bounding box and clustered floaters just outside the hair surface.
#pragma once

#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <cstdint>
#include <vector>

namespace hairdig {

struct VirtualScanOptions {
  int cameras = 12;                  // number of virtual cameras (>= 2); rings as in captureRing()
  int imageSize = 640;               // square image size of each camera (pixels)
  double cameraDistanceMm = 600;     // distance of the cameras from the centre of the hair
  float strandThicknessMm = 0.4f;    // strand width in the visibility z-buffer (mm, >= 1 pixel)
  float visibilityEpsilonMm = 1.0f;  // a sample is seen when its depth <= z-buffer + this (mm)
  int minViews = 2;                  // cameras that must see a sample for MVS to reconstruct it
  float truthSampleStepMm = 1.0f;    // arc-length step of the strand / skin samples tested (mm)
  float pointSpacingMm = 1.5f;       // voxel size of the thinning grid ~ output point spacing (mm)
  float positionNoiseMm = 0.5f;      // standard deviation of the Gaussian position noise, per axis (mm)
  float orientationNoiseDeg = 10.f;  // RMS angular orientation error (deg); the angle is half-normal
                                     // |N(0, sigma)|, the rotation axis uniform around the tangent
  float outlierFraction = 0.3f;      // fraction of the final cloud that is outliers, in [0, 1)
  float floaterShare = 0.5f;         // share of the outliers that are clustered floaters (rest uniform)
  float floaterOffsetMm = 12.f;      // floaters lie 1..this mm outside the hair surface
  float floaterSpreadMm = 2.5f;      // standard deviation of a floater cluster (mm)
  bool bodyPoints = true;            // reconstruct visible skin (face, neck, shoulders) as label 1
  float holeFraction = 0.1f;         // fraction of the surface points removed in blobs, in [0, 1)
  float holeRadiusMm = 8.f;          // mean blob radius (mm); radii vary in [0.5, 1.5] x this
  std::uint64_t seed = 1;            // same seed => identical scan (for any thread count)
};

struct VirtualScan {
  // The scanned cloud: positions (mm), orientations (unit, sign-ambiguous: hair = noisy strand
  // tangent with a random sign; skin and outliers = a random direction, tangent to the skin for
  // label 1), normals (unit: hair = mean direction to the cameras that saw the point, made
  // perpendicular to the tangent; skin = surface normal; outliers = random), confidence in (0, 1]
  // (grows with the number of views), labels: 0 = hair, 1 = body skin, 2 = outlier.
  // Points are in a seeded random order (labels are not sorted).
  PointCloud cloud;
  // Noise-free strand samples that >= minViews cameras saw, before thinning and before holes:
  // every truthSampleStepMm along each strand; positions + orientations (unit tangents root->tip).
  PointCloud visibleTruth;
  // Per cloud point: the visibleTruth index its hair point was made from, -1 for skin and outliers.
  std::vector<std::int32_t> truthIndex;
  std::vector<Camera> cameras;
};

// Throws InputError on invalid options (counts < 1, negative noise, fractions outside [0, 1),
// non-positive spacing) and on a non-finite input point; polls progress for cancellation.
VirtualScan synthesizeScan(const Hairstyle& truth, const HeadModel& head, const VirtualScanOptions& options,
                           Progress& progress);

}  // namespace hairdig
