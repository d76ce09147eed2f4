// VisibleSilhouette: where a hairstyle shows in a photo, and how well that covers the photo's hair
// mask (beyond the thesis; the single-view result's "does it fill the hair?" check, which needs no
// ground truth). The silhouette is every projected strand segment whose end points the standard
// head does not hide (HeadDepthMap, 2 mm margin), drawn lineWidthPx wide and closed by one pixel
// so that neighbouring strands join (compare it with the hair mask by HairMask's maskIoU).
#pragma once

#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/Photo.h"

#include <functional>

namespace hairdig {

struct HeadDepthMap;

// Calls segment(a, b) (pixels) for every projected strand segment whose two end points are in
// front of the camera and not hidden by the head (headDepth, 2 mm margin; nullptr = none).
void forEachVisibleSegment(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* headDepth,
                           const std::function<void(const Eigen::Vector2d& a, const Eigen::Vector2d& b)>& segment);

// 1 channel, 255 where the hairstyle shows (camera.width x camera.height).
Photo visibleSilhouette(const Hairstyle& hair, const Camera& camera, const HeadDepthMap* headDepth, int lineWidthPx = 2);

}  // namespace hairdig
