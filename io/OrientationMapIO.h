// OrientationMap as a lossless 16-bit PNG, readable by any image tool: red = angle / pi * 65535
// (angle in [0, pi), image coordinates, x right, y down), green = confidence * 65535 (confidence
// clamped to [0, 1]), blue = 0. Angle precision is pi / 65535 (0.003 degrees). Used for the true
// 2-D orientation map of `synth photo` and for computed maps, so scripts can compare them.
#pragma once

#include "model/OrientationMap.h"

#include <string>

namespace hairdig {

void writeOrientationMap(const std::string& path, const OrientationMap& map);   // atomic
// Throws InputError naming the file when it is not a 16-bit 3-channel PNG of this encoding.
OrientationMap readOrientationMap(const std::string& path);

}  // namespace hairdig
