// HeadAlignment: the transformation T that places the standard head in the photo (thesis sec.
// 5.3: automatic for frontal faces from detected facial features, manual otherwise).
// Automatic: OpenCV's Haar cascades find the largest frontal face and, in its upper half, the
// eyes. The two eye centres give the roll (angle of the eye line), the scale (inter-ocular
// distance in pixels against the standard head's eyeDistanceMm) and the translation (eye
// midpoint); without two eyes, they are estimated from the face box (eyes at 38 % of its height,
// 30 % / 70 % of its width), which is less accurate. With an assumed vertical field of view, this
// gives a pinhole Camera looking at the standard head from the front (+z), rolled about the view
// axis. How far to trust it: a frontal, upright face (yaw and pitch are NOT estimated and assumed
// zero, roll only from the eye line); the depth comes from the eye distance (about +-10 % for
// real faces, whose eye distances vary by that much); a wrong field of view changes perspective,
// not the overlay of the face. Profiles and backs need a manual camera (io/json/CameraJson):
// non-frontal faces and photos without a face give "no frontal face found". Greyscale photos are
// detected as they are. Accuracy on a real portrait (tests/data/photos/astronaut.jpg):
// docs/experiments.md.
#pragma once

#include "model/Camera.h"
#include "model/Photo.h"

#include <Eigen/Core>

#include <string>

namespace hairdig {

struct HeadAlignmentOptions {
  std::string cascadeDir = "/usr/share/opencv4/haarcascades";   // opencv-data
  double fovYDeg = 32;                  // assumed vertical field of view of the photo (degrees)
  Eigen::Vector3d eyeMidpointMm{0, -4, 80};   // standard head: midpoint of the eye centres (mm)
  double eyeDistanceMm = 64;            // standard head: distance between the eye centres (mm)
  double minFaceFraction = 0.08;        // smallest face searched, as a fraction of the image height
};

struct HeadAlignment {
  Camera camera;
  Eigen::Vector4i face{0, 0, 0, 0};     // x, y, width, height of the detected face (px)
  Eigen::Vector2d leftEye{0, 0}, rightEye{0, 0};   // image positions used (px); "left" = image left
  bool eyesDetected = false;            // false: eyes estimated from the face box
  double rollDeg = 0;
  double depthMm = 0;                   // distance of the eyes from the camera
};

// Throws InputError "<photo>: no frontal face found ..." when the detector finds none, and when the
// cascades are missing (naming the file).
HeadAlignment alignHeadAutomatic(const Photo& photo, const HeadAlignmentOptions& options);

// The camera for given eye positions (image left and right eye, px) and image size.
Camera cameraFromEyes(const Eigen::Vector2d& leftEye, const Eigen::Vector2d& rightEye, int width, int height,
                      const HeadAlignmentOptions& options);

}  // namespace hairdig
