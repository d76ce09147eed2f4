#include "algorithms/common/OrientationMap2D.h"

#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace hairdig {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kTile = 256;   // core tile edge in pixels

std::string photoName(const Photo& photo) { return photo.path.empty() ? std::string("photo") : photo.path; }

void validate(const Photo& photo, const Photo* mask, const OrientationMap2DOptions& o) {
  const std::string name = photoName(photo);
  if (photo.empty() || photo.width <= 0 || photo.height <= 0) throwInputError(name, "the photo is empty");
  if (photo.channels != 1 && photo.channels != 3 && photo.channels != 4)
    throwInputError(name, "unsupported channel count " + std::to_string(photo.channels) + " (expected 1, 3 or 4)");
  if (photo.pixels.size() != std::size_t(photo.width) * photo.height * photo.channels)
    throwInputError(name, "pixel buffer size does not match width x height x channels");
  if (mask) {
    const std::string mname = mask->path.empty() ? std::string("hair mask") : mask->path;
    if (mask->width != photo.width || mask->height != photo.height)
      throwInputError(mname, "mask is " + std::to_string(mask->width) + " x " + std::to_string(mask->height) +
                                 " but the photo is " + std::to_string(photo.width) + " x " +
                                 std::to_string(photo.height));
    if (mask->channels != 1) throwInputError(mname, "mask must have 1 channel, has " + std::to_string(mask->channels));
    if (mask->pixels.size() != std::size_t(mask->width) * mask->height)
      throwInputError(mname, "mask pixel buffer size does not match width x height");
  }
  if (o.orientations < 2 || o.orientations > 360)
    throwInputError("orientation options", "orientations must be in 2..360, is " + std::to_string(o.orientations));
  if (!(o.sigma > 0.f && o.sigma <= 32.f)) throwInputError("orientation options", "sigma must be in (0, 32] px");
  if (!(o.lambda > 0.f && o.lambda <= 128.f)) throwInputError("orientation options", "lambda must be in (0, 128] px");
  if (!(o.gamma > 0.05f && o.gamma <= 20.f)) throwInputError("orientation options", "gamma must be in (0.05, 20]");
  if (!(o.sigma / o.gamma <= 64.f)) throwInputError("orientation options", "sigma / gamma must be at most 64 px");
  if (!(o.chromaWeight >= 0.f && o.chromaWeight <= 100.f))
    throwInputError("orientation options", "chromaWeight must be in [0, 100]");
  if (o.refinementIterations < 0 || o.refinementIterations > 100)
    throwInputError("orientation options", "refinementIterations must be in 0..100");
  if (o.refinementIterations > 0 && !(o.refinementSigma > 0.f && o.refinementSigma <= 32.f))
    throwInputError("orientation options", "refinementSigma must be in (0, 32] px");
}

cv::Mat1f luminance(const Photo& photo) {
  cv::Mat1f grey(photo.height, photo.width);
  for (int y = 0; y < photo.height; ++y) {
    const std::uint8_t* p = photo.row(y);
    float* g = grey[y];
    for (int x = 0; x < photo.width; ++x, p += photo.channels)
      g[x] = photo.channels == 1 ? p[0] / 255.f : (0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2]) / 255.f;
  }
  return grey;
}

// The red-blue opponent channel weight * (R - B) / 255 (the per-strand warm / cool tint).
cv::Mat1f chroma(const Photo& photo, float weight) {
  cv::Mat1f c(photo.height, photo.width);
  for (int y = 0; y < photo.height; ++y) {
    const std::uint8_t* p = photo.row(y);
    float* g = c[y];
    for (int x = 0; x < photo.width; ++x, p += photo.channels) g[x] = weight * (float(p[0]) - float(p[2])) / 255.f;
  }
  return c;
}

// Quadrature Gabor pair for strand direction t (real part: zero-mean even kernel, imaginary part:
// odd kernel), wrapped around the origin of a dftW x dftH buffer, returned as its complex spectrum.
cv::Mat gaborSpectrum(double t, const OrientationMap2DOptions& o, int radius, int dftW, int dftH) {
  const double su = o.sigma, sv = o.sigma / o.gamma;
  const double c = std::cos(t), s = std::sin(t);
  const int n = 2 * radius + 1;
  std::vector<double> even(std::size_t(n) * n), odd(even.size()), env(even.size());
  double mean = 0, wsum = 0;
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const double u = -dx * s + dy * c, v = dx * c + dy * s;
      const double e = std::exp(-u * u / (2 * su * su) - v * v / (2 * sv * sv));
      const std::size_t i = std::size_t(dy + radius) * n + (dx + radius);
      env[i] = e;
      even[i] = e * std::cos(2 * kPi * u / o.lambda);
      odd[i] = e * std::sin(2 * kPi * u / o.lambda);
      mean += even[i];
      wsum += e;
    }
  // Remove the even kernel's DC response with the envelope's shape (flat regions respond 0; the
  // odd kernel is zero-mean by symmetry).
  const double dc = mean / wsum;
  cv::Mat2f buf = cv::Mat2f::zeros(dftH, dftW);
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const std::size_t i = std::size_t(dy + radius) * n + (dx + radius);
      buf((dy + dftH) % dftH, (dx + dftW) % dftW) = cv::Vec2f(float(even[i] - dc * env[i]), float(odd[i]));
    }
  cv::Mat spec;
  cv::dft(buf, spec, cv::DFT_COMPLEX_OUTPUT);
  return spec;
}

}  // namespace

OrientationMap computeOrientationMap(const Photo& photo, const Photo* mask, const OrientationMap2DOptions& options,
                                     Progress& progress) {
  validate(photo, mask, options);
  const int W = photo.width, H = photo.height, N = options.orientations;
  progress.report(0.0, "2-D orientation map: filter bank");
  progress.checkCancelled();

  const float sigmaMax = std::max(options.sigma, options.sigma / options.gamma);
  const int radius = std::max(1, int(std::ceil(3.f * sigmaMax)));
  const int dftW = cv::getOptimalDFTSize(std::min(kTile, W) + 2 * radius);
  const int dftH = cv::getOptimalDFTSize(std::min(kTile, H) + 2 * radius);

  std::vector<cv::Mat> spectra(N);
  tbb::parallel_for(0, N, [&](int i) { spectra[i] = gaborSpectrum(kPi * i / N, options, radius, dftW, dftH); });

  std::vector<cv::Mat1f> channels = {luminance(photo)};
  if (options.chromaWeight > 0.f && photo.channels >= 3) channels.push_back(chroma(photo, options.chromaWeight));
  std::vector<cv::Mat1f> padded(channels.size());
  for (std::size_t ch = 0; ch < channels.size(); ++ch)
    cv::copyMakeBorder(channels[ch], padded[ch], radius, radius, radius, radius, cv::BORDER_REFLECT_101);

  auto inMask = [&](int x, int y) { return !mask || mask->row(y)[x] != 0; };

  OrientationMap out(W, H);
  const int tilesX = (W + kTile - 1) / kTile, tilesY = (H + kTile - 1) / kTile;
  const double binWidth = kPi / N;

  tbb::parallel_for(0, tilesX * tilesY, [&](int tileIndex) {
    progress.checkCancelled();
    const int x0 = (tileIndex % tilesX) * kTile, y0 = (tileIndex / tilesX) * kTile;
    const int tw = std::min(kTile, W - x0), th = std::min(kTile, H - y0);
    bool any = !mask;
    for (int y = y0; y < y0 + th && !any; ++y)
      for (int x = x0; x < x0 + tw && !any; ++x) any = inMask(x, y);
    if (!any) return;

    // Squared energies summed over the channels (luminance, then the chroma when used).
    std::vector<float> resp(std::size_t(N) * tw * th, 0.f);
    for (std::size_t ch = 0; ch < padded.size(); ++ch) {
      cv::Mat1f buf = cv::Mat1f::zeros(dftH, dftW);
      padded[ch](cv::Rect(x0, y0, tw + 2 * radius, th + 2 * radius))
          .copyTo(buf(cv::Rect(0, 0, tw + 2 * radius, th + 2 * radius)));
      cv::Mat spec;
      cv::dft(buf, spec, cv::DFT_COMPLEX_OUTPUT, th + 2 * radius);
      cv::Mat prod;
      cv::Mat2f filtered;
      for (int i = 0; i < N; ++i) {
        cv::mulSpectrums(spec, spectra[i], prod, 0);
        cv::dft(prod, filtered, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_COMPLEX_OUTPUT);
        float* r = resp.data() + std::size_t(i) * tw * th;
        for (int y = 0; y < th; ++y) {
          const cv::Vec2f* f = filtered[y + radius] + radius;
          for (int x = 0; x < tw; ++x) r[std::size_t(y) * tw + x] += f[x][0] * f[x][0] + f[x][1] * f[x][1];
        }
      }
    }
    for (float& v : resp) v = std::sqrt(v);

    const std::size_t plane = std::size_t(tw) * th;
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        if (!inMask(x0 + x, y0 + y)) continue;
        const float* r = resp.data() + std::size_t(y) * tw + x;
        int best = 0;
        float fBest = r[0];
        for (int i = 1; i < N; ++i)
          if (r[i * plane] > fBest) fBest = r[i * plane], best = i;
        double spread = 0;
        for (int i = 0; i < N; ++i) {
          int bins = std::abs(i - best);
          bins = std::min(bins, N - bins);
          const double d = bins * binWidth, df = double(r[i * plane]) - fBest;
          spread += d * d * df * df;
        }
        const double fm = r[((best + N - 1) % N) * plane], fp = r[((best + 1) % N) * plane];
        const double curv = fm - 2.0 * fBest + fp;
        const double delta = curv < 0 ? std::clamp(0.5 * (fm - fp) / curv, -0.5, 0.5) : 0.0;
        double a = (best + delta) * binWidth;
        if (a < 0) a += kPi;
        if (a >= kPi) a -= kPi;
        const std::size_t o = out.index(x0 + x, y0 + y);
        const float fa = float(a);
        out.angle[o] = fa >= float(kPi) ? 0.f : fa;
        out.confidence[o] = float(std::sqrt(spread / N));
      }
  });
  progress.checkCancelled();

  if (options.refinementIterations > 0) {
    cv::Mat1f m(H, W);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) m(y, x) = inMask(x, y) ? 1.f : 0.f;
    cv::Mat1f mBlur;
    cv::GaussianBlur(m, mBlur, cv::Size(0, 0), options.refinementSigma);
    cv::Mat1f vx(H, W), vy(H, W);
    for (int it = 0; it < options.refinementIterations; ++it) {
      progress.report(0.7 + 0.3 * it / options.refinementIterations, "2-D orientation map: refinement");
      progress.checkCancelled();
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const std::size_t o = out.index(x, y);
          const float w = out.confidence[o];
          vx(y, x) = w * std::cos(2.f * out.angle[o]);
          vy(y, x) = w * std::sin(2.f * out.angle[o]);
        }
      cv::GaussianBlur(vx, vx, cv::Size(0, 0), options.refinementSigma);
      cv::GaussianBlur(vy, vy, cv::Size(0, 0), options.refinementSigma);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          if (!inMask(x, y)) continue;
          const std::size_t o = out.index(x, y);
          const float norm = std::max(mBlur(y, x), 1e-6f);
          const float cx = vx(y, x) / norm, cy = vy(y, x) / norm;
          float a = 0.5f * std::atan2(cy, cx);
          if (a < 0) a += float(kPi);
          if (a >= float(kPi)) a = 0.f;
          out.angle[o] = a;
          out.confidence[o] = std::sqrt(cx * cx + cy * cy);
        }
    }
  }
  progress.report(1.0, "2-D orientation map: done");
  return out;
}

}  // namespace hairdig
