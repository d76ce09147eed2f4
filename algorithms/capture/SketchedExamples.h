// SketchedExamples: user-sketched example strands (thesis Sec. 3.6, Fig. 3.9): 2-D strokes drawn on
// a photo (Stroke2D, kind Example, image pixels) are re-projected onto the captured surface and
// smoothed "using Equation 3.7 with an additional positional term" into 3-D example strands that
// replace or join the simulated database. Re-projection: every cloud point is projected into the
// stroke's camera and binned per pixel (front-most depth); a stroke sample takes the front-most
// depth within searchRadiusPx pixels and is lifted along its camera ray to that depth; samples
// without a hit get their depth interpolated along the stroke (strokes without any hit are
// dropped). The 3-D polyline is then smoothed with Eq. 3.7 plus beta |p - p~|^2 (WispConnection).
#pragma once

#include "algorithms/capture/WispConnection.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/PointCloud.h"
#include "model/Stroke2D.h"

#include <cstdint>
#include <vector>

namespace hairdig {

struct SketchedExampleOptions {
  float searchRadiusPx = 4.f;         // pixels around a stroke sample searched for cloud points
  float strokeStepPx = 2.f;           // strokes are resampled every this many pixels
  WispConnectionOptions smoothing{5.f, 1.f};  // alpha = 5 (Eq. 3.7), positional weight beta = 1
  std::size_t samples = 100;          // samples per example strand
};

// Strokes of kind Example only; stroke.photoIndex selects the camera. points: the cloud (hair
// points preferred; pass isHair to restrict, may be empty). Throws InputError for a stroke whose
// photo index has no camera.
Hairstyle sketchedExampleStrands(const std::vector<Stroke2D>& strokes, const std::vector<Camera>& cameras,
                                 const PointCloud& cloud, const std::vector<std::uint8_t>& isHair,
                                 const SketchedExampleOptions& options);

}  // namespace hairdig
