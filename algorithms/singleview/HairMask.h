// HairMask: the 2-D hair region of the photo (thesis Fig. 5.4b: a manually prepared binary mask),
// either given by the user or refined from a rough one with GrabCut (OpenCV, Rother et al. 2004):
// pixels of the rough mask eroded by bandPx are definite hair, the rest of the rough mask probable
// hair, a band of bandPx around it probable background and everything else definite background;
// grabCut iterations refine the probable pixels with colour GMMs.
#pragma once

#include "model/Photo.h"

namespace hairdig {

struct HairMaskOptions {
  int iterations = 4;   // GrabCut iterations
  int bandPx = 20;      // width of the uncertain band on each side of the rough mask's edge (px)
};

// Validates a user mask (1 channel or the first channel of a colour image, any value > 127 = hair)
// and returns it as 1 channel 0/255. Throws InputError when it is empty, all black or of a size
// other than the photo's.
Photo normalizeHairMask(const Photo& mask, int width, int height);

// GrabCut refinement of a rough mask (same checks as normalizeHairMask).
Photo refineHairMask(const Photo& photo, const Photo& roughMask, const HairMaskOptions& options);

// Fraction of non-zero pixels.
double maskCoverage(const Photo& mask);

}  // namespace hairdig
