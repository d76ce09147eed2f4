// PhotoDegradation: what a camera and a web upload do to a clean synthetic render, in the order
// they happen: lens / focus blur (Gaussian, sigma in pixels), sensor noise (Gaussian, sigma in
// 8-bit levels, independent per pixel and channel) and JPEG compression (through OpenCV's encoder
// at a quality 1..100, decoded again). Part of the domain randomisation of issue 26 item 4: the
// hair mask and the orientation map of a real photo are computed from such images, never from
// the render's clean pixels. Only the image changes; the ground truth (mask, orientation) stays.
// Deterministic: the noise of row y comes from itemRng(seed, y), whatever the thread count.
#pragma once

#include "model/Photo.h"

#include <cstdint>

namespace hairdig {

struct PhotoDegradeOptions {
  float blurSigmaPx = 0.f;    // Gaussian blur sigma (output pixels; 0 = none, <= 20)
  float noiseSigma = 0.f;     // Gaussian noise sigma (8-bit levels; 0 = none, <= 64)
  int jpegQuality = 0;        // JPEG quality 1..100 (0 = not compressed)
  std::uint64_t seed = 1;     // the noise's seed

  bool any() const { return blurSigmaPx > 0 || noiseSigma > 0 || jpegQuality > 0; }
};

// The degraded copy of an 8-bit grey, RGB or RGBA photo (same size and channels). Throws
// InputError for options out of range or an empty photo.
Photo degradePhoto(const Photo& photo, const PhotoDegradeOptions& options);

}  // namespace hairdig
