// PhotoStyle: the domain randomisation of synthetic portraits (issue 26 item 4, "synthetic photos
// that look less synthetic"). One seeded draw picks, with named fields:
//   - the hair colour from five presets (black, brown, blonde, red, grey; grey mixes white and
//     pigmented strands), each an sRGB albedo the render's mean hair colour stays near;
//   - the skin tone (light to dark);
//   - the studio lighting: the key light's direction (azimuth about the view axis and elevation)
//     and strength, the fill (on the other side) and rim strengths, the ambient term;
//   - the background: studio (flat with vignette), gradient or defocused clutter (PhotoBackdrop.h),
//     with its colours;
//   - the camera's image size (400..1200 px) and the degradation: blur, noise, JPEG quality
//     (PhotoDegradation.h).
// applyPhotoStyle() writes a style into the renderer's and the degradation's options. Nothing is
// drawn unless asked: `hairdig synth photo` without --randomize renders as before, byte for byte.
// Deterministic: the draw is a function of the seed alone.
#pragma once

#include "algorithms/scene/PhotoRenderer.h"
#include "algorithms/synth/PhotoDegradation.h"

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hairdig {

enum class HairColorPreset { Black, Brown, Blonde, Red, Grey };

// "black", "brown", "blonde", "red", "grey".
std::string hairColorPresetName(HairColorPreset p);
std::vector<std::string> hairColorPresetNames();
// Throws InputError naming `what` for an unknown name.
HairColorPreset parseHairColorPreset(const std::string& name, const std::string& what);
// The preset's albedo (sRGB in [0,1]); grey: the pigmented strands' albedo.
Eigen::Vector3f hairColorAlbedo(HairColorPreset p);
// The mean sRGB colour the preset's hair shows in a photo (the default studio lights): what the
// albedo was chosen for. Shading (highlights, shadows, occlusion) moves the mean away from the
// albedo: black hair with white highlights reads lighter, blonde darker.
Eigen::Vector3f hairColorTarget(HairColorPreset p);
// Fraction of white strands (grey: 0.5, others 0).
float hairWhiteFraction(HairColorPreset p);

struct PhotoStyle {
  HairColorPreset hair = HairColorPreset::Brown;
  Eigen::Vector3f skinColor{0.82f, 0.64f, 0.55f};   // sRGB
  float keyAzimuthDeg = -35.f;     // key light about the view axis: negative = from the image's left
  float keyElevationDeg = 40.f;    // key light above the horizon
  float keyIntensity = 1.2f, fillIntensity = 0.35f, rimIntensity = 0.6f, ambient = 0.2f;
  BackdropKind background = BackdropKind::Studio;
  Eigen::Vector3f backgroundColor{0.80f, 0.81f, 0.83f}, backgroundColor2{0.35f, 0.38f, 0.45f};   // sRGB
  float backgroundAngle = 1.5708f;   // gradient direction (rad)
  int size = 1024;                   // image width and height (px)
  PhotoDegradeOptions degrade;       // blur, noise, JPEG quality
  std::uint64_t seed = 1;            // the clutter's layout and the noise derive from it
};

// The ranges a draw spans (defaults: the issue's).
struct PhotoStyleRanges {
  int minSize = 400, maxSize = 1200;
  float maxBlurSigmaPx = 1.2f;       // blur sigma uniform in [0, max] (a third of the draws: none)
  float maxNoiseSigma = 6.f;         // noise sigma uniform in [0, max] levels
  int minJpegQuality = 35, maxJpegQuality = 95;   // a fifth of the draws stay uncompressed (PNG)
  float maxKeyAzimuthDeg = 70.f;     // |azimuth| <= max
  float minKeyElevationDeg = 5.f, maxKeyElevationDeg = 65.f;
  float minKeyIntensity = 0.75f, maxKeyIntensity = 1.6f;
};

PhotoStyle randomPhotoStyle(std::uint64_t seed, const PhotoStyleRanges& ranges = {});

// Sets the hair, skin and background colours, the lights, the backdrop and the camera's size
// (viewCamera(view, size, size) when `view` is not empty; else the camera is kept) of `render`,
// and the degradation; the backdrop's and the noise's seeds derive from style.seed.
void applyPhotoStyle(const PhotoStyle& style, PhotoRenderOptions& render, PhotoDegradeOptions& degrade,
                     const std::string& view = "");

// The style as JSON (for --report and the experiments' tables).
nlohmann::json photoStyleJson(const PhotoStyle& style);

}  // namespace hairdig
