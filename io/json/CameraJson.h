// CameraJson: pinhole cameras (model/Camera.h: x = K (R X + t), OpenCV convention, mm, pixels)
// as a versioned JSON document holding one or more cameras:
//   {"format": "hairdig-cameras", "version": 1,
//    "cameras": [{"width": 1024, "height": 1024, "fx": 1500, "fy": 1500, "cx": 512, "cy": 512,
//                 "R": [r00, r01, r02, r10, ..., r22] (row-major), "t": [tx, ty, tz]}]}
// R must be a rotation: |R R^T - I| <= 1e-4 per entry and |det R - 1| <= 1e-4. Sizes are
// integers in [1, 65536], focal lengths > 0, everything finite; unknown keys are rejected with
// their JSON path (InputError naming the file). Numbers are written with round-trip precision.
#pragma once

#include "model/Camera.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace hairdig {

class JsonCursor;

std::vector<Camera> readCamerasJson(const std::string& path);
// Exactly one camera in the file.
Camera readCameraJson(const std::string& path);
// Throw std::invalid_argument for a camera that would not read back (see above).
void writeCamerasJson(const std::string& path, const std::vector<Camera>& cameras);
void writeCameraJson(const std::string& path, const Camera& camera);

// One camera object, for documents that embed cameras.
nlohmann::ordered_json cameraToJson(const Camera& camera);
Camera cameraFromJson(const JsonCursor& object);
// Empty when valid, else what is wrong (non-finite, not a rotation, ...).
std::string cameraProblem(const Camera& camera);

}  // namespace hairdig
