// OrientationMap: a dense 2-D orientation field over an image (chapter 5's 2-D orientation map).
// angle: per pixel, radians in [0, pi), measured in image coordinates (x right, y down) from the
// +x axis; orientations are sign-ambiguous. confidence: per pixel >= 0; 0 means "no hair / unknown".
// Row-major, width * height entries each.
#pragma once

#include <vector>

namespace hairdig {

struct OrientationMap {
  int width = 0, height = 0;
  std::vector<float> angle;
  std::vector<float> confidence;

  OrientationMap() = default;
  OrientationMap(int w, int h) : width(w), height(h), angle(std::size_t(w) * h, 0.f), confidence(std::size_t(w) * h, 0.f) {}
  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
  bool empty() const { return angle.empty(); }
};

// Smallest angle in radians [0, pi/2] between two sign-ambiguous 2-D orientations.
inline float orientationAngleDifference(float a, float b) {
  constexpr float kPi = 3.14159265358979f;
  float d = a - b;
  while (d < 0) d += kPi;
  while (d >= kPi) d -= kPi;
  return d > kPi / 2 ? kPi - d : d;
}

}  // namespace hairdig
