#include "algorithms/synth/PhotoStyle.h"

#include "algorithms/common/Random.h"
#include "algorithms/scene/CaptureRig.h"
#include "model/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {

constexpr float kDeg = 3.14159265358979f / 180.f;

// A unit light direction in view space (x right, y up, z toward the viewer).
Eigen::Vector3f viewDirection(float azimuthDeg, float elevationDeg) {
  const float a = azimuthDeg * kDeg, e = elevationDeg * kDeg;
  return {std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
}

// A backdrop colour: a grey level in [0.12, 0.92] tinted by up to +-0.12 per channel.
Eigen::Vector3f randomBackdropColor(Rng& rng) {
  const float g = uniform(rng, 0.12f, 0.92f);
  Eigen::Vector3f c;
  for (int ch = 0; ch < 3; ++ch) c[ch] = std::clamp(g + uniform(rng, -0.12f, 0.12f), 0.f, 1.f);
  return c;
}

}  // namespace

std::string hairColorPresetName(HairColorPreset p) {
  switch (p) {
    case HairColorPreset::Black: return "black";
    case HairColorPreset::Blonde: return "blonde";
    case HairColorPreset::Red: return "red";
    case HairColorPreset::Grey: return "grey";
    default: return "brown";
  }
}

std::vector<std::string> hairColorPresetNames() { return {"black", "brown", "blonde", "red", "grey"}; }

HairColorPreset parseHairColorPreset(const std::string& name, const std::string& what) {
  for (HairColorPreset p : {HairColorPreset::Black, HairColorPreset::Brown, HairColorPreset::Blonde,
                            HairColorPreset::Red, HairColorPreset::Grey})
    if (hairColorPresetName(p) == name) return p;
  throwInputError(what, "unknown hair colour '" + name + "' (black, brown, blonde, red or grey)");
}

Eigen::Vector3f hairColorAlbedo(HairColorPreset p) {
  switch (p) {
    case HairColorPreset::Black: return {0.06f, 0.05f, 0.045f};
    case HairColorPreset::Blonde: return {0.80f, 0.64f, 0.40f};
    case HairColorPreset::Red: return {0.58f, 0.22f, 0.09f};
    case HairColorPreset::Grey: return {0.30f, 0.28f, 0.26f};
    default: return {0.32f, 0.19f, 0.11f};   // the renderer's default medium brown
  }
}

Eigen::Vector3f hairColorTarget(HairColorPreset p) {
  switch (p) {
    case HairColorPreset::Black: return {0.20f, 0.19f, 0.18f};
    case HairColorPreset::Blonde: return {0.63f, 0.52f, 0.37f};
    case HairColorPreset::Red: return {0.52f, 0.26f, 0.17f};
    case HairColorPreset::Grey: return {0.52f, 0.50f, 0.47f};
    default: return {0.34f, 0.25f, 0.18f};
  }
}

float hairWhiteFraction(HairColorPreset p) { return p == HairColorPreset::Grey ? 0.5f : 0.f; }

PhotoStyle randomPhotoStyle(std::uint64_t seed, const PhotoStyleRanges& r) {
  // One stream per group of fields, so a new field in one group leaves the others' draws alone.
  Rng colours = itemRng(seed, 0), lights = itemRng(seed, 1), backdrop = itemRng(seed, 2), camera = itemRng(seed, 3);
  PhotoStyle s;
  s.seed = seed;
  s.hair = HairColorPreset(std::min(4, int(uniform01(colours) * 5)));
  const float tone = uniform01(colours);
  const Eigen::Vector3f light(0.93f, 0.77f, 0.67f), dark(0.40f, 0.26f, 0.18f);
  s.skinColor = ((1 - tone) * light + tone * dark).cwiseMax(0.f).cwiseMin(1.f);

  s.keyAzimuthDeg = uniform(lights, -r.maxKeyAzimuthDeg, r.maxKeyAzimuthDeg);
  s.keyElevationDeg = uniform(lights, r.minKeyElevationDeg, r.maxKeyElevationDeg);
  s.keyIntensity = uniform(lights, r.minKeyIntensity, r.maxKeyIntensity);
  s.fillIntensity = uniform(lights, 0.1f, 0.55f);
  s.rimIntensity = uniform(lights, 0.15f, 0.9f);
  s.ambient = uniform(lights, 0.1f, 0.32f);

  const float kind = uniform01(backdrop);
  s.background = kind < 0.3f ? BackdropKind::Studio : kind < 0.6f ? BackdropKind::Gradient : BackdropKind::Clutter;
  s.backgroundColor = randomBackdropColor(backdrop);
  s.backgroundColor2 = randomBackdropColor(backdrop);
  s.backgroundAngle = uniform(backdrop, 0.f, 2 * 3.14159265f);

  s.size = r.minSize + int(uniform01(camera) * float(r.maxSize - r.minSize + 1));
  s.size = std::clamp(s.size, r.minSize, r.maxSize);
  s.degrade.blurSigmaPx = uniform01(camera) < 1.f / 3.f ? 0.f : uniform(camera, 0.f, r.maxBlurSigmaPx);
  s.degrade.noiseSigma = uniform(camera, 0.f, r.maxNoiseSigma);
  s.degrade.jpegQuality = uniform01(camera) < 0.2f ? 0 : r.minJpegQuality + int(uniform01(camera) * float(r.maxJpegQuality - r.minJpegQuality + 1));
  s.degrade.jpegQuality = s.degrade.jpegQuality == 0 ? 0 : std::clamp(s.degrade.jpegQuality, r.minJpegQuality, r.maxJpegQuality);
  return s;
}

void applyPhotoStyle(const PhotoStyle& s, PhotoRenderOptions& o, PhotoDegradeOptions& d, const std::string& view) {
  o.hairColor = hairColorAlbedo(s.hair);
  o.whiteStrandFraction = hairWhiteFraction(s.hair);
  o.skinColor = s.skinColor;
  o.keyLight = viewDirection(s.keyAzimuthDeg, s.keyElevationDeg);
  // The fill comes from the other side, low; the rim from behind and above, on the key's side.
  const float side = s.keyAzimuthDeg <= 0 ? 1.f : -1.f;
  o.fillLight = viewDirection(side * 55.f, 5.f);
  o.rimLight = Eigen::Vector3f(-0.25f * side, 0.75f, -0.6f);
  o.keyIntensity = s.keyIntensity;
  o.fillIntensity = s.fillIntensity;
  o.rimIntensity = s.rimIntensity;
  o.ambient = s.ambient;
  o.backgroundColor = s.backgroundColor;
  o.backdrop.kind = s.background;
  o.backdrop.color2 = s.backgroundColor2;
  o.backdrop.angle = s.backgroundAngle;
  o.backdrop.seed = splitmix64(s.seed ^ 0x6261636b64726f70ull);
  if (!view.empty()) o.camera = viewCamera(view, s.size, s.size);
  d = s.degrade;
  d.seed = splitmix64(s.seed ^ 0x6e6f697365ull);
}

nlohmann::json photoStyleJson(const PhotoStyle& s) {
  auto v3 = [](const Eigen::Vector3f& c) { return nlohmann::json::array({c.x(), c.y(), c.z()}); };
  return {{"hair_color", hairColorPresetName(s.hair)},
          {"skin_color", v3(s.skinColor)},
          {"key_azimuth_deg", s.keyAzimuthDeg},
          {"key_elevation_deg", s.keyElevationDeg},
          {"key_intensity", s.keyIntensity},
          {"fill_intensity", s.fillIntensity},
          {"rim_intensity", s.rimIntensity},
          {"ambient", s.ambient},
          {"background", backdropKindName(s.background)},
          {"background_color", v3(s.backgroundColor)},
          {"background_color2", v3(s.backgroundColor2)},
          {"size", s.size},
          {"blur_sigma_px", s.degrade.blurSigmaPx},
          {"noise_sigma", s.degrade.noiseSigma},
          {"jpeg_quality", s.degrade.jpegQuality}};
}

}  // namespace hairdig
