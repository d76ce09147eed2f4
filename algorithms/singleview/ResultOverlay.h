// ResultOverlay: what a TD looks at first after a single-view run (overlay.png beside the strands,
// and the same picture in the desktop application): the photo, dimmed, with the result's strands
// that show in the view (not hidden by the standard head) drawn over it, the hair mask's outline,
// and the guide strokes (green when the result follows them, red when not, StrokeCheck; a dot at
// the root).
#pragma once

#include "algorithms/singleview/StrokeCheck.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/Photo.h"
#include "model/Stroke2D.h"

#include <span>

namespace hairdig {

struct HeadDepthMap;

struct ResultOverlayOptions {
  float photoDim = 0.55f;        // the photo's brightness under the overlay (1 = unchanged)
  float strandOpacity = 0.45f;   // of the strands drawn over it
  int strokeWidthPx = 0;         // 0 = from the image size (about 1/300 of the larger side)
};

// RGB, the photo's size. checks: one per stroke (empty = every stroke drawn as followed).
Photo renderResultOverlay(const Photo& photo, const Hairstyle& strands, const Camera& camera, const HeadDepthMap* headDepth,
                          const Photo& hairMask, std::span<const Stroke2D> strokes, std::span<const StrokeCheck> checks,
                          const ResultOverlayOptions& options = {});

}  // namespace hairdig
