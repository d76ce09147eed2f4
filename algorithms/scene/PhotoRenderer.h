// PhotoRenderer: a CPU "studio photo" of a hairstyle on a head, the synthetic input of chapter 5
// (single-view hair modeling from a portrait) together with its ground truth: the hair mask and
// the true 2-D orientation map (sec. 5.x's orientation map, here from the projected strand tangent).
//
// Strands are shaded with Kajiya-Kay diffuse plus two shifted specular lobes in the manner of
// Marschner et al. / Scheuermann (primary: white-ish, shifted toward the root; secondary: tinted
// by the hair colour, shifted toward the tip), per-strand colour variation, self-shadowing by
// light transmittance through a voxelised hair density (an opacity-shadow-map approximation),
// density ambient occlusion and a head shadow map. The head is Lambert-shaded skin with wrap
// lighting and a soft ambient term, shadowed by the hair. The background is a PhotoBackdrop. Strands are drawn as thin lines into a
// supersampled G-buffer (CpuRasterizer) and box-filtered down (anti-aliasing). Deterministic.
#pragma once

#include "algorithms/scene/PhotoBackdrop.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/OrientationMap.h"
#include "model/Photo.h"
#include "model/Progress.h"

#include <Eigen/Core>

#include <cstdint>

namespace hairdig {

struct PhotoRenderOptions {
  PhotoRenderOptions();
  Camera camera;                                     // default: viewCamera("front", 1024, 1024)
  Eigen::Vector3f hairColor{0.32f, 0.19f, 0.11f};    // sRGB in [0,1] (medium brown)
  Eigen::Vector3f skinColor{0.82f, 0.64f, 0.55f};    // sRGB in [0,1]
  Eigen::Vector3f backgroundColor{0.80f, 0.81f, 0.83f};   // sRGB in [0,1]; a soft vignette is added
  BackdropOptions backdrop;        // the background's kind (studio, gradient, clutter; PhotoBackdrop.h)
  int supersample = 2;                               // samples per pixel per axis (1..4)
  float strandWidthPx = 1.0f;                        // minimum strand width in output pixels
  float strandWidthMm = 0.12f;                       // strand width in mm (wins when wider on screen)
  // Light directions point toward the lights, in view space (x right, y up, z toward the viewer),
  // so the studio lighting follows the camera; they are normalised.
  Eigen::Vector3f keyLight{-0.45f, 0.65f, 0.62f};    // key light, upper left (casts the shadows)
  Eigen::Vector3f fillLight{0.75f, 0.05f, 0.55f};    // fill light, right
  Eigen::Vector3f rimLight{0.25f, 0.75f, -0.6f};     // rim light, behind and above
  float keyIntensity = 1.2f, fillIntensity = 0.35f, rimIntensity = 0.6f, ambient = 0.2f;
  float colorVariation = 0.16f;    // standard deviation of per-strand log-brightness
  // Grey hair is a mix of pigmented and white strands: this fraction of the strands (seeded per
  // strand) takes whiteStrandColor instead of hairColor (0 = none).
  float whiteStrandFraction = 0.f;
  Eigen::Vector3f whiteStrandColor{0.86f, 0.85f, 0.82f};   // sRGB in [0,1]
  float primaryShift = -0.08f;     // tangent shift of the primary highlight (toward the root)
  float secondaryShift = 0.12f;    // tangent shift of the secondary highlight (toward the tip)
  float primaryExponent = 90.f, secondaryExponent = 22.f;
  float primaryStrength = 0.24f, secondaryStrength = 0.45f;
  float shadowDepthMm = 5.f;       // path through typical-density hair at which key light falls to 1/e
  float aoStrength = 0.9f;         // ambient occlusion strength of dense hair (0 = off)
  float cavityStrength = 2.f;      // darkening of concave skin (eye sockets, lips, ears; 0 = off)
  float shadowVoxelMm = 3.f;       // voxel size of the density grid used for shadows and occlusion
  float shadowMarchMm = 80.f;      // how far toward the key light hair can shadow a point (mm)
  int maskClosingPx = 1;           // radius of the morphological closing that fills the hair mask
  std::uint64_t seed = 1;          // per-strand colour variation; same seed => identical image
};

struct RenderedPhoto {
  Photo image;              // RGB 8-bit, camera.width x camera.height
  Photo hairMask;           // 1 channel, 255 = hair (>= half of a pixel's samples hit hair, then closed)
  OrientationMap orientation;   // front-most strand's projected tangent, angle in [0, pi) image
                                // coordinates; confidence 1 inside the mask, 0 elsewhere
  Camera camera;
};

// Throws InputError on invalid options (supersample outside 1..4, an empty camera image,
// non-finite colours or points).
RenderedPhoto renderPhoto(const Hairstyle& hair, const HeadModel& head, const PhotoRenderOptions& options,
                          Progress& progress);

// For viewing: hue = 2 * angle, full saturation, value = confidence (clamped to [0,1]); RGB 8-bit.
Photo orientationMapToColor(const OrientationMap& map);

}  // namespace hairdig
