// Fine-scale orientation probe (development aid, experiments program): the per-pixel error against the truth
// render of photo maps (Gabor at the default and the front alignment's fine scale, with the chroma
// channel, oriented smoothing, Hessian ridges, the structure tensor, least variation along a line)
// and of oracles (the truth smoothed at several scales; the photo's own 2 x 2 supersampled
// orientation). HAIRDIG_SV_SCENES / HAIRDIG_SV_SEED as in HeldOutScenes.h.
// Measured (768 px, seed 601 = HAIRDIG_SV_SEED=100), wavy right / back:
//   truth smoothed 0.5 / 1 / 1.5 / 2.4 px: 3.7 / 10.1 / 11.7 / 12.9 and 4.1 / 11.3 / 13.2 / 14.5
//     (a result whose front layer is coherent at the photo map's 2.4 px scale cannot beat these);
//   the photo's supersampled orientation 6.3 / 6.9 (the per-pixel information is in the photo);
//   Gabor default 15.5 / 18.2, fine 14.8 / 17.0, fine + chroma 1 / 3 / 5: 14.4 / 16.6, 14.1 / 16.1,
//     14.1 / 16.1; raw fine 18.5 / 20.4, oriented smoothing 14.6 / 16.8 (best of 3 passes);
//   Hessian 15.1 / 17.4, structure tensor 15.7 / 18.3, line homogeneity 18.7 / 20.3.
#include "tests/algorithms/singleview/HeldOutScenes.h"
#include "algorithms/common/OrientationMap2D.h"
#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/StrandDeformation2D.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace hairdig;
using test::mapError;

namespace {

constexpr double kPi = 3.14159265358979323846;

cv::Mat1f lum(const Photo& p) {
  cv::Mat1f g(p.height, p.width);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const std::uint8_t* q = p.row(y) + p.channels * x;
      g(y, x) = (0.299f * q[0] + 0.587f * q[1] + 0.114f * q[2]) / 255.f;
    }
  return g;
}

// Sampled Gaussian derivative kernels of order 0, 1, 2.
cv::Mat1f gk(double s, int order) {
  const int r = std::max(1, int(std::ceil(3.5 * s)));
  cv::Mat1f k(2 * r + 1, 1);
  double sum = 0;
  for (int i = -r; i <= r; ++i) sum += std::exp(-i * i / (2 * s * s));
  for (int i = -r; i <= r; ++i) {
    const double g = std::exp(-i * i / (2 * s * s)) / sum;
    k(i + r) = float(order == 0 ? g : order == 1 ? -i / (s * s) * g : (i * i / (s * s) - 1) / (s * s) * g);
  }
  return k;
}

cv::Mat1f conv(const cv::Mat1f& I, double s, int ox, int oy) {
  cv::Mat1f o;
  cv::sepFilter2D(I, o, CV_32F, gk(s, ox), gk(s, oy), cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
  return o;
}

// Orientation along the strand from a tensor field (a, b, c) = [[a, b], [b, c]] whose principal
// eigenvector is ACROSS the strand.
OrientationMap fromAcrossTensor(const cv::Mat1f& a, const cv::Mat1f& b, const cv::Mat1f& c, const Photo& mask) {
  OrientationMap m(a.cols, a.rows);
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      if (!mask.row(y)[x]) continue;
      double t = 0.5 * std::atan2(2.0 * b(y, x), double(a(y, x) - c(y, x))) + kPi / 2;
      while (t >= kPi) t -= kPi;
      while (t < 0) t += kPi;
      m.angle[m.index(x, y)] = float(t);
      m.confidence[m.index(x, y)] = std::hypot(2.0 * b(y, x), double(a(y, x) - c(y, x))) / std::max(1e-12, double(a(y, x) + c(y, x)));
    }
  return m;
}

OrientationMap hessianMap(const cv::Mat1f& I, const Photo& mask, double s, double rho) {
  const cv::Mat1f xx = conv(I, s, 2, 0), yy = conv(I, s, 0, 2), xy = conv(I, s, 1, 1);
  // H^2 = H H^T: same eigenvectors, eigenvalues squared (largest |lambda| = across).
  cv::Mat1f a = xx.mul(xx) + xy.mul(xy), b = xy.mul(xx + yy), c = xy.mul(xy) + yy.mul(yy);
  if (rho > 0) {
    cv::GaussianBlur(a, a, cv::Size(0, 0), rho);
    cv::GaussianBlur(b, b, cv::Size(0, 0), rho);
    cv::GaussianBlur(c, c, cv::Size(0, 0), rho);
  }
  return fromAcrossTensor(a, b, c, mask);
}

OrientationMap structureMap(const cv::Mat1f& I, const Photo& mask, double s, double rho) {
  const cv::Mat1f gx = conv(I, s, 1, 0), gy = conv(I, s, 0, 1);
  cv::Mat1f a = gx.mul(gx), b = gx.mul(gy), c = gy.mul(gy);
  cv::GaussianBlur(a, a, cv::Size(0, 0), rho);
  cv::GaussianBlur(b, b, cv::Size(0, 0), rho);
  cv::GaussianBlur(c, c, cv::Size(0, 0), rho);
  return fromAcrossTensor(a, b, c, mask);
}

// Orientation of least intensity variation along a short line through the pixel (bilinear samples
// at offsets -len..len along each of n directions), the squared differences to the centre summed.
OrientationMap homogeneityMap(const cv::Mat1f& I0, const Photo& mask, int len, int n, double rho) {
  cv::Mat1f I = I0.clone();
  if (rho > 0) cv::GaussianBlur(I0, I, cv::Size(0, 0), rho);
  OrientationMap m(I.cols, I.rows);
  auto at = [&](double x, double y) {
    x = std::clamp(x, 0.0, double(I.cols - 1.001));
    y = std::clamp(y, 0.0, double(I.rows - 1.001));
    const int x0 = int(x), y0 = int(y);
    const double fx = x - x0, fy = y - y0;
    return (1 - fy) * ((1 - fx) * I(y0, x0) + fx * I(y0, x0 + 1)) + fy * ((1 - fx) * I(y0 + 1, x0) + fx * I(y0 + 1, x0 + 1));
  };
  std::vector<double> cost(n);
  for (int y = 0; y < I.rows; ++y)
    for (int x = 0; x < I.cols; ++x) {
      if (!mask.row(y)[x]) continue;
      const double c0 = I(y, x);
      int best = 0;
      for (int k = 0; k < n; ++k) {
        const double t = kPi * k / n, dx = std::cos(t), dy = std::sin(t);
        double e = 0;
        for (int j = 1; j <= len; ++j) {
          const double a = at(x + j * dx, y + j * dy) - c0, b = at(x - j * dx, y - j * dy) - c0;
          e += a * a + b * b;
        }
        cost[k] = e;
        if (e < cost[best]) best = k;
      }
      const double cm = cost[(best + n - 1) % n], cp = cost[(best + 1) % n], cb = cost[best];
      const double curv = cm - 2 * cb + cp;
      const double d = curv > 0 ? std::clamp(0.5 * (cm - cp) / curv, -0.5, 0.5) : 0.0;
      double a = (best + d) * kPi / n;
      if (a < 0) a += kPi;
      if (a >= kPi) a -= kPi;
      m.angle[m.index(x, y)] = float(a);
      m.confidence[m.index(x, y)] = 1.f;
    }
  return m;
}

// One pass of smoothing along the local orientation: per pixel the confidence-weighted doubled-angle
// mean of the (nearest) pixels at offsets -3 len..3 len along its orientation (Gaussian weights,
// std-dev len), each weighted also by the agreement of its orientation (exp(-d^2 / 2 tol^2)).
OrientationMap orientedSmoothing(const OrientationMap& m, const Photo& mask, double len, double tol) {
  OrientationMap o = m;
  const int R = int(std::ceil(3 * len));
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      if (!mask.row(y)[x]) continue;
      const std::size_t i = m.index(x, y);
      const double t = m.angle[i], dx = std::cos(t), dy = std::sin(t);
      double c = 0, s = 0, wsum = 0;
      for (int j = -R; j <= R; ++j) {
        const int u = int(std::lround(x + j * dx)), v = int(std::lround(y + j * dy));
        if (u < 0 || v < 0 || u >= m.width || v >= m.height || !mask.row(v)[u]) continue;
        const std::size_t k = m.index(u, v);
        const double d = orientationAngleDifference(m.angle[k], float(t));
        const double w = std::exp(-0.5 * j * j / (len * len)) * std::exp(-0.5 * d * d / (tol * tol)) * m.confidence[k];
        c += w * std::cos(2 * m.angle[k]);
        s += w * std::sin(2 * m.angle[k]);
        wsum += w;
      }
      if (!(wsum > 0)) continue;
      double a = 0.5 * std::atan2(s, c);
      if (a < 0) a += kPi;
      if (a >= kPi) a -= kPi;
      o.angle[i] = float(a);
      o.confidence[i] = float(std::hypot(c, s) / wsum * m.confidence[i]);
    }
  return o;
}

}  // namespace

TEST(FineOrientationProbe, MapCandidates) {
  NullProgress np;
  for (const auto& sc : test::heldOutViewScenes()) {
    const test::HeldOutRender r = test::renderHeldOutScene(sc, 768, np);
    const Photo& pm = r.photo.hairMask;
    const Photo& tm = r.truthRender.hairMask;
    const OrientationMap& truth = r.truthRender.orientation;
    auto err = [&](const OrientationMap& m) { return mapError(m, truth, pm, tm); };
    std::printf("%s %s %llu\n", sc.preset.c_str(), sc.view.c_str(), (unsigned long long)sc.seed);
    std::printf("  truth smoothed (floor of a map coherent at that scale):");
    for (double s : {0.5, 1.0, 1.5, 2.4}) std::printf(" %.1f px %.2f", s, mapError(smoothOrientation(truth, tm, s), truth, tm, tm));
    std::printf("\n  the photo's own 2 x 2 supersampled orientation (information limit) %.2f\n", err(r.photo.orientation));
    const OrientationMap2DOptions fine{.sigma = 1.f, .lambda = 2.5f, .refinementIterations = 2};
    const OrientationMap gabor = computeOrientationMap(r.photo.image, &pm, fine, np);
    std::printf("  Gabor default %.2f, fine %.2f", err(computeOrientationMap(r.photo.image, &pm, OrientationMap2DOptions{}, np)),
                err(gabor));
    for (float cw : {1.f, 3.f, 5.f}) {
      OrientationMap2DOptions co = fine;
      co.chromaWeight = cw;
      std::printf(", fine + chroma %.0f %.2f", cw, err(computeOrientationMap(r.photo.image, &pm, co, np)));
    }
    OrientationMap2DOptions raw = fine;
    raw.refinementIterations = 0;
    OrientationMap oriented = computeOrientationMap(r.photo.image, &pm, raw, np);
    std::printf("\n  raw fine Gabor %.2f, oriented smoothing (2.5 px) of it:", err(oriented));
    for (int it = 0; it < 3; ++it) std::printf(" %.2f", err(oriented = orientedSmoothing(oriented, pm, 2.5, kPi / 2)));
    const cv::Mat1f I = lum(r.photo.image);
    std::printf("\n  Hessian 0.8 px + 1.5 px %.2f, structure tensor 0.8 px + 2.4 px %.2f, line homogeneity 4 px %.2f\n",
                err(hessianMap(I, pm, 0.8, 1.5)), err(structureMap(I, pm, 0.8, 2.4)), err(homogeneityMap(I, pm, 4, 32, 0)));
    std::fflush(stdout);
  }
}
