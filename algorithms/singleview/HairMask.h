// HairMask: the 2-D hair region of the photo (thesis Fig. 5.4b: a manually prepared binary mask),
// either given by the user or segmented with GrabCut (OpenCV, Rother et al. 2004) from a trimap of
// definite / probable hair and background; grabCut iterations refine the probable pixels with
// colour GMMs.
// - refineHairMask: the trimap of a rough mask alone: the rough mask eroded by bandPx is definite
//   hair, the rest of it probable hair, a band of bandPx around it probable background, everything
//   else definite background.
// - automaticHairMask: the trimap of everything the pipeline knows (hairTrimap), from weakest to
//   strongest: probable hair where the combined hairstyle H_c projects in view (points hidden behind
//   the aligned standard head dropped) and where the head's scalp is in view, or else the user's
//   rough mask (its interior eroded by bandPx definite hair where the head shows no skin); a band
//   of bandPx around it probable background; the rest definite background; the
//   standard head's visible skin (scalpWeight < 0.5: forehead, ears, neck) probable background
//   (inside a rough mask: probable hair); the face core (skin in front, below the brows and above the chin, within
//   faceCoreHalfWidthMm of the midline, head-local mm, and facing the camera: not in profiles,
//   where hair may hang in front of the cheek) and the detected face box below the eyes and
//   the eyes definite background; the guide strokes definite hair (last: the user's word wins).
//   Without a rough mask, probable hair in colours no stroke shows becomes probable background
//   (a hat over the scalp is not hair; HairMaskOptions::strokeColourBinSize).
//   After GrabCut only the connected hair regions that touch a stroke are kept (all regions of at
//   least 2 % of the largest without strokes).
#pragma once

#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Photo.h"
#include "model/Stroke2D.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace hairdig {

struct HairMaskOptions {
  int iterations = 4;                // GrabCut iterations
  int bandPx = 20;                   // width of the uncertain band on each side of the probable hair (px)
  int hairSplatPx = 6;               // closing radius of H_c's projected segments (px)
  float strokeWidthPx = 3.f;         // width of the definite-hair line drawn under each guide stroke (px)
  float faceCoreTopMm = 8.f;         // face core: below this head-local y (mm; the eye midpoint is at y = -4)
  float faceCoreBottomMm = -125.f;   // ... above this head-local y (mm; the chin is at y ~ -120)
  float faceCoreHalfWidthMm = 46.f;  // ... within this head-local |x| (mm; the eyes are at +-32)
  float faceCoreFrontMm = 30.f;      // ... in front of this head-local z (mm; the face is at z ~ 90)
  float faceCoreMinFacing = 0.5f;    // ... and facing the camera: cos(normal, direction to the camera) above this
  float eyeRadiusFraction = 0.3f;    // detected eyes: definite background disc, radius x eye distance
  // Hair colours from the strokes (automatic mask from H_c and the head, beyond the thesis): the
  // prior puts probable hair wherever H_c or the scalp projects, a hat or a hood included, and
  // GrabCut then learns the hat's colours as hair. Probable-hair pixels whose CIE Lab colour lies
  // in no bin (cubes of binSize levels of 8-bit Lab) within binRadius bins of a stroke colour
  // become probable background; a stroke colour is a bin holding at least minShare of the pixels
  // under the guide strokes (a stroke that grazes the hat or the backdrop at its ends does not make
  // their colours hair). 0 = off; needs at least minStrokeColourPixels under the strokes.
  int strokeColourBinSize = 16;
  int strokeColourBinRadius = 1;
  float strokeColourMinShare = 0.03f;
  int minStrokeColourPixels = 40;
};

// Trimap labels (the values of OpenCV's GrabCut mask).
enum class TrimapLabel : std::uint8_t { Background = 0, Hair = 1, ProbableBackground = 2, ProbableHair = 3 };

// What the pipeline knows about where the hair is, besides the photo's colours. Every member is
// optional; camera and head go together (no head prior without them).
struct HairMaskPriors {
  const Camera* camera = nullptr;              // the camera that places the standard head in the photo
  const HeadModel* head = nullptr;             // the standard head
  const Hairstyle* hair = nullptr;             // H_c: probable hair where it projects in view
  const Photo* roughMask = nullptr;            // user rough mask: probable hair instead of H_c's projection
  std::vector<Stroke2D> strokes;               // guide strokes (px): definite hair under them
  std::vector<Eigen::Vector2d> eyes;           // detected eye centres (px): definite background
  std::optional<Eigen::Vector4i> faceBox;      // detected face (x, y, w, h px; needs two eyes): below the eyes = background
};

// Validates a user mask (1 channel or the first channel of a colour image, any value > 127 = hair)
// and returns it as 1 channel 0/255. Throws InputError when it is empty, all black or of a size
// other than the photo's.
Photo normalizeHairMask(const Photo& mask, int width, int height);

// GrabCut refinement of a rough mask alone (same checks as normalizeHairMask).
Photo refineHairMask(const Photo& photo, const Photo& roughMask, const HairMaskOptions& options);

// The trimap of `priors` for a width x height photo (1 channel of TrimapLabel values).
Photo hairTrimap(int width, int height, const HairMaskPriors& priors, const HairMaskOptions& options);

// GrabCut on hairTrimap(priors), then the connected regions as above. Returns 1 channel 0/255;
// `trimap` (optional) receives the trimap. Throws InputError naming the photo when the trimap holds
// no hair (nothing projects into the photo) or no hair is left.
Photo automaticHairMask(const Photo& photo, const HairMaskPriors& priors, const HairMaskOptions& options,
                        Photo* trimap = nullptr);

// Fraction of non-zero pixels.
double maskCoverage(const Photo& mask);

// Intersection over union of two masks of the same size (non-zero = inside; 0 when both are empty).
double maskIoU(const Photo& a, const Photo& b);

}  // namespace hairdig
