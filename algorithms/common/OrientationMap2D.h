// OrientationMap2D: the dense 2-D orientation map of a portrait photo inside the hair mask
// (thesis sec. 5.4.1, which uses Luo et al.'s map, itself following Paris et al. 2004 "Capture of
// hair geometry from multiple images" and Chai et al. 2012 "Single-view hair modeling for portrait
// manipulation").
//
// Method: the luminance is convolved with a bank of `orientations` quadrature Gabor pairs
//   K_t(u, v) = exp(-u^2 / (2 sigma_u^2) - v^2 / (2 sigma_v^2)) exp(i 2 pi u / lambda),
//   u = -x sin t + y cos t (across the strand), v = x cos t + y sin t (along the strand),
// the even (cosine) part made zero-mean, sigma_u = sigma, sigma_v = sigma / gamma, and
// F_t = |K_t * I| (the local energy: independent of the stripe phase, so pixels on a strand's
// edge, where the even response of Chai et al.'s kernel crosses zero, are not misread). The
// orientation is the arg-max bin refined to sub-bin precision by a parabola through the (cyclic)
// neighbouring responses; confidence is Paris et al.'s spread of the response around the peak,
//   w = sqrt( mean_t d(t, t*)^2 (F_t - F_t*)^2 ),  d = sign-free angular distance.
// Because the Gabor response is a smooth (roughly Gaussian, width ~ lambda / (2 pi sigma_v) rad)
// function of t, the parabola recovers the peak to a small fraction of a bin, so 32 bins
// (5.6 deg) suffice where a dense bank needs 180 (1 deg) bins for the same quantisation, at a
// fraction of the time.
// Refinement (in the spirit of Chai et al.'s iterations, which re-filter the confidence map; here
// the confident field itself is diffused, which is cheaper and lowers the mean error):
// `refinementIterations` times, the confidence-weighted doubled-angle field w (cos 2t, sin 2t) is Gaussian-filtered
// (refinementSigma px) inside the mask; the new angle is its argument / 2 and the new confidence
// its magnitude (high where the filter bank was confident and neighbours agree).
// Chroma channel (beyond the thesis, chromaWeight > 0, colour photos): the filter bank also runs on
// the red-blue opponent channel chromaWeight (R - B) / 255 and F_t is the root of the summed squared
// energies, so strands that differ in tint but hardly in brightness still show; the filter bank
// runs twice (the measurements: docs/experiments.md, probe FineOrientationProbe.MapCandidates).
// Filtering is done in the Fourier domain on 256 px tiles (tiles without hair are skipped) in
// parallel with oneTBB; every pixel depends only on the input, so results are thread-count
// independent.
#pragma once

#include "model/OrientationMap.h"
#include "model/Photo.h"
#include "model/Progress.h"

namespace hairdig {

struct OrientationMap2DOptions {
  int orientations = 32;          // angular bins of the filter bank over [0, pi) (2..360); see above
  float sigma = 1.8f;             // px, Gaussian std-dev across the strand (sigma_u, Chai et al. 2012)
  float lambda = 4.f;             // px, wavelength of the cosine across the strand (Chai et al. 2012)
  float gamma = 0.75f;            // sigma_u / sigma_v (sigma_v = 2.4 px along the strand)
  int refinementIterations = 3;   // confidence-weighted smoothing passes (0 = raw filter bank)
  float refinementSigma = 1.5f;   // px, Gaussian std-dev of one smoothing pass
  float chromaWeight = 0.f;       // > 0 (beyond the thesis): the red-blue opponent channel filtered too (see above)
};

// photo: 1, 3 or 4 channels (alpha ignored). mask: nullptr = everywhere, else 1 channel of the
// photo's size, non-zero = hair. Returns angle in [0, pi) (image x right, y down) and confidence
// >= 0 (0 outside the mask). Throws InputError on an empty photo, a bad mask or bad options;
// polls cancellation (CancelledError).
OrientationMap computeOrientationMap(const Photo& photo, const Photo* mask, const OrientationMap2DOptions& options,
                                     Progress& progress);

}  // namespace hairdig
