// PhotoBackdrop: what the photo renderer shows where no head or hair is, in linear RGB per
// supersample. Three kinds, for domain randomisation of synthetic portraits (issue 26 item 4: a
// hair mask or a retrieval that leans on a plain backdrop fails on real photos):
// `color` below is the renderer's backgroundColor.
//   Studio   - the background colour with a soft vertical gradient and vignette (the default, as
//              every photo before domain randomisation was rendered);
//   Gradient - a linear blend from `color` to `color2` along the image-plane direction `angle`
//              (0 = left to right, pi/2 = top to bottom), with the same vignette;
//   Clutter  - a defocused room: `clutterShapes` rectangles, discs and bars in colours scattered
//              around `color` and `color2`, plus a fine seeded texture, blurred by
//              `clutterBlurPx` output pixels (a background out of the portrait's focus).
// Deterministic for a seed (one sequential RNG draws the shapes; the texture is hashed per pixel).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hairdig {

enum class BackdropKind { Studio, Gradient, Clutter };

// "studio", "gradient", "clutter".
std::string backdropKindName(BackdropKind k);
std::vector<std::string> backdropKindNames();
// Throws InputError naming `what` for an unknown name.
BackdropKind parseBackdropKind(const std::string& name, const std::string& what);

struct BackdropOptions {
  BackdropKind kind = BackdropKind::Studio;
  Eigen::Vector3f color2{0.35f, 0.38f, 0.45f};   // sRGB in [0,1]: the gradient's end, the clutter's second hue
  float angle = 1.5708f;                         // gradient direction in the image plane (rad)
  int clutterShapes = 40;                        // clutter: number of shapes (1..2000)
  float clutterBlurPx = 2.5f;                    // clutter: defocus blur sigma in output pixels (0 = sharp)
  float clutterTexture = 0.06f;                  // clutter: relative amplitude of the fine texture
  std::uint64_t seed = 1;
};

// The backdrop of a W x H sample grid (supersampled: `supersample` samples per output pixel per
// axis, so blur and texture scale with the output image). Clutter is rasterised on construction;
// Studio and Gradient are evaluated per sample.
class Backdrop {
 public:
  // color: sRGB in [0,1] (PhotoRenderOptions::backgroundColor).
  Backdrop(const BackdropOptions& options, const Eigen::Vector3f& color, int W, int H, int supersample);
  // Linear RGB of sample (x, y).
  Eigen::Vector3f at(int x, int y) const;

 private:
  BackdropOptions o_;
  int W_, H_;
  Eigen::Vector3f lin1_, lin2_;
  cv::Mat clutter_;   // CV_32FC3 linear RGB, Clutter only
};

}  // namespace hairdig
