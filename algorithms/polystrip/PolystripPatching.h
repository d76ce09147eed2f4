// PolystripPatching: scalp-coverage patching of polystrips (thesis 6.3.5). The strips (alpha 1,
// i.e. rendered without hair transparency) and the head are rasterised from `views` cameras
// around the head (CpuRasterizer); the error map is 1 where the front-most surface of a pixel is a
// scalp face of the head, 0 elsewhere; it is thresholded at errorThreshold and its blobs are found
// with OpenCV (connected components). For the largest blobs, the scalp point under the blob is
// found, its k closest strips (k = 6) are searched, and of the pairs among them the one whose
// average (both resampled to the same rows, linear blend) passes closest to the point is added as
// a new strip, so patches stay inside the convex hull of the hair. The average of two strips
// rooted on the convex scalp runs partly under it (a chord: some 30 % of the rows of unlifted
// patches lay inside the default head, where they cover nothing), so every patch row is lifted
// along the head's outward normal to clearanceMm above the head. This repeats until no scalp is
// visible, no blob can be patched any more, or maxIterations. A point that stays exposed gets a
// wider patch on each retry (retryWidening^retries), but never wider than maxHalfWidthMm per side
// (the strips' own cap), and after maxRetries patches it is given up: some scalp pixels no patch
// between neighbouring strips can reach (seen edge-on, or beyond the hair's edge) would otherwise
// widen without bound, and 1.5^200 overflows to inf. Deterministic (rasteriser and blob order are).
#pragma once

#include "algorithms/polystrip/Polystrips.h"
#include "model/Camera.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

#include <cstddef>
#include <vector>

namespace hairdig {

struct PatchOptions {
  int views = 8;                     // cameras around the head (half at 20 deg, half at 55 deg elevation)
  int imageSize = 256;               // square alpha maps (pixels)
  float cameraDistanceMm = 650.f;    // from the target (mm)
  float fovDeg = 40.f;               // vertical field of view (degrees)
  Vec3f target{0.f, 40.f, 0.f};      // look-at point, the top of the default head (mm)
  float errorThreshold = 0.5f;       // binary error map threshold (6.3.5)
  int k = 6;                         // closest strips considered per blob (6.3.5: k = 6)
  int maxIterations = 40;            // render / patch rounds
  int stripsPerIteration = 48;       // blobs patched per round (largest first)
  int minBlobPixels = 1;             // smaller blobs are ignored
  float retryWidening = 1.5f;        // width factor of a patch at a point patched before
  float maxHalfWidthMm = 15.f;       // cap of each side of a patch (mm), as PolystripOptions::maxHalfWidthMm
  int maxRetries = 4;                // patches tried at one exposed point (within 4 mm) before it is given up
  float clearanceMm = 0.5f;          // patch rows are lifted to at least this far outside the head (mm)
  std::size_t samples = 16;          // rows of a patch strip
};

struct ScalpCoverage {
  double coverage = 1.0;             // 1 - exposed / scalp pixels, over all views
  std::size_t scalpPixels = 0;       // scalp pixels visible without hair
  std::size_t exposedPixels = 0;     // scalp pixels visible through the strips
};

struct PatchResult {
  ScalpCoverage before, after;
  std::size_t added = 0;
  int iterations = 0;
};

// The views' cameras.
std::vector<Camera> patchCameras(const PatchOptions& options);

ScalpCoverage scalpCoverage(const std::vector<Polystrip>& strips, const HeadModel& head, const PatchOptions& options);

// Appends patch strips to `strips`. Throws InputError when the head has no scalp.
PatchResult patchPolystrips(std::vector<Polystrip>& strips, const HeadModel& head, const PatchOptions& options,
                            Progress& progress);

}  // namespace hairdig
