// CaptureRig: virtual camera placements around a head.
// captureRing() places cameras like a multi-view capture dome (thesis ch. 3.1 captures with a ring
// of DSLRs around the subject): one ring at the given height, and for larger counts further rings
// at higher elevations (looking down onto the crown), azimuths staggered between rings.
// viewCamera() gives the canonical portrait views of the default scene (head centred near the
// origin, y up, face toward +z; the person's right is -x). All cameras use Camera::lookAt
// (OpenCV convention: image y down, camera looking down +z_cam).
#pragma once

#include "model/Camera.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hairdig {

// count cameras (>= 1) looking at `target`. The main ring lies at world height heightMm, every
// camera at distance radiusMm from `target`'s vertical axis (main ring) or from `target` itself
// (upper rings, elevations 40 deg and 70 deg above the main ring's elevation); fovDeg is the
// vertical field of view. Rings: 1 for count <= 6, 2 for count <= 16, 3 above; cameras are shared
// among rings in proportion to ring circumference. Camera 0 is in front (+z) of the target.
// Throws InputError on count < 1, radiusMm <= 0, width/height < 1 or fovDeg outside (0, 180).
std::vector<Camera> captureRing(int count, double radiusMm, double heightMm, const Eigen::Vector3d& target,
                                int width, int height, double fovDeg);

// One canonical view of the default scene: "front" (from +z), "back" (from -z), "right" (from the
// person's right, -x), "left" (from +x), "side" (= "right"), "three-quarter" (45 deg between front
// and right). 800 mm from the target (0, -45, 0) at the target's height, 32 deg vertical field of
// view (about 460 mm of the scene from the shoulders to above the crown). Throws InputError on an unknown view name.
Camera viewCamera(const std::string& view, int width, int height);

// The names viewCamera() accepts.
const std::vector<std::string>& viewCameraNames();

}  // namespace hairdig
