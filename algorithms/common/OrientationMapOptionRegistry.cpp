#include "algorithms/common/OrientationMapOptionRegistry.h"

#include "algorithms/common/OptionRegistry.h"
#include "algorithms/common/OrientationMap2D.h"

namespace hairdig {

void registerOrientationMapOptions(OptionRegistry& r, OrientationMap2DOptions& o) {
  using R = OptionRange;
  r.add("orientations", o.orientations, R::between(2, 360), "angular bins of the Gabor bank over [0, pi)");
  r.add("sigma", o.sigma, R::positive(), "Gaussian std-dev across the strand (px, sigma_u)");
  r.add("lambda", o.lambda, R::positive(), "wavelength of the cosine across the strand (px)");
  r.add("gamma", o.gamma, R::positive(), "sigma_u / sigma_v of the Gabor kernel");
  r.add("refinementIterations", o.refinementIterations, R::nonNegative(),
        "confidence-weighted smoothing passes (0 = raw filter bank)");
  r.add("refinementSigma", o.refinementSigma, R::positive(), "Gaussian std-dev of one smoothing pass (px)");
  r.add("chromaWeight", o.chromaWeight, R::nonNegative(),
        "weight of the red-blue opponent channel in the bank (beyond the thesis; 0 = luminance only)");
}

}  // namespace hairdig
