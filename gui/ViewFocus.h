// ViewFocus: what the 3-D camera's framing aims at (Viewport3D::setFocusPoints): the visible
// hair, and of clouds and heads only the part above the shoulders (kHeadFocusHeight below the
// crown of the highest visible head), so a bust's torso does not shrink the hair in view.
// At most kFocusSamplesPerLayer points per layer.
#pragma once

#include "model/Document.h"

#include <Eigen/Core>

#include <vector>

namespace hairdig {

std::vector<Eigen::Vector3f> cameraFocusPoints(const Document& doc);

}  // namespace hairdig
