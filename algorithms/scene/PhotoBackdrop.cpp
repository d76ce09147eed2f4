#include "algorithms/scene/PhotoBackdrop.h"

#include "algorithms/common/Random.h"
#include "algorithms/scene/HairShading.h"
#include "model/Error.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {

// The studio's soft vertical gradient and vignette at sample (x, y) of W x H.
float studioShade(int x, int y, int W, int H) {
  const float fy = (y + 0.5f) / H, dx = (x + 0.5f) / W - 0.5f, dy = fy - 0.45f;
  return (1.06f - 0.14f * fy) * (1.f - 0.35f * (dx * dx + dy * dy));
}

// A colour scattered around `c` (sRGB): brightness x [0.55, 1.25], hue jitter +-0.08 per channel.
cv::Scalar scatteredColor(Rng& rng, const Eigen::Vector3f& c) {
  const float b = uniform(rng, 0.55f, 1.25f);
  Eigen::Vector3f s;
  for (int ch = 0; ch < 3; ++ch) s[ch] = std::clamp(c[ch] * b + uniform(rng, -0.08f, 0.08f), 0.f, 1.f);
  const Eigen::Vector3f l = srgbToLinear(s);
  return cv::Scalar(l.x(), l.y(), l.z());
}

// The clutter: a base wall from `c1` to `c2`, then shapes (rectangles 50 %, discs 30 %, bars 20 %)
// of random size and colour, a fine hashed texture, then the defocus blur.
cv::Mat renderClutter(const BackdropOptions& o, const Eigen::Vector3f& c1, int W, int H, int S) {
  cv::Mat img(H, W, CV_32FC3);
  const Eigen::Vector3f l1 = srgbToLinear(c1), l2 = srgbToLinear(o.color2);
  for (int y = 0; y < H; ++y) {
    const float t = (y + 0.5f) / H;
    const Eigen::Vector3f c = (1 - t) * l1 + t * l2;
    auto* row = img.ptr<cv::Vec3f>(y);
    for (int x = 0; x < W; ++x) row[x] = cv::Vec3f(c.x(), c.y(), c.z());
  }
  Rng rng = itemRng(o.seed, 0);
  const float side = float(std::min(W, H));
  for (int k = 0; k < o.clutterShapes; ++k) {
    const cv::Scalar col = scatteredColor(rng, uniform01(rng) < 0.5f ? c1 : o.color2);
    const float kind = uniform01(rng);
    const cv::Point p(int(uniform(rng, -0.1f, 1.1f) * W), int(uniform(rng, -0.1f, 1.1f) * H));
    const float size = side * uniform(rng, 0.04f, 0.35f);
    if (kind < 0.5f) {
      const cv::Point q(p.x + int(size * uniform(rng, 0.3f, 1.5f)), p.y + int(size * uniform(rng, 0.3f, 1.5f)));
      cv::rectangle(img, p, q, col, cv::FILLED, cv::LINE_8);
    } else if (kind < 0.8f) {
      cv::circle(img, p, std::max(1, int(0.5f * size)), col, cv::FILLED, cv::LINE_8);
    } else {
      const float a = uniform(rng, 0.f, 3.14159265f);
      const cv::Point q(p.x + int(2 * size * std::cos(a)), p.y + int(2 * size * std::sin(a)));
      cv::line(img, p, q, col, std::max(1, int(size * uniform(rng, 0.05f, 0.2f))), cv::LINE_8);
    }
  }
  if (o.clutterTexture > 0) {
    for (int y = 0; y < H; ++y) {
      auto* row = img.ptr<cv::Vec3f>(y);
      for (int x = 0; x < W; ++x) {
        // One texel per output pixel (S x S samples), hashed from the seed and the texel.
        const std::uint64_t h = splitmix64(o.seed ^ splitmix64((std::uint64_t(y / S) << 32) | std::uint64_t(x / S)));
        const float n = float(h >> 40) / float(1ull << 24) - 0.5f;
        row[x] *= 1.f + 2.f * o.clutterTexture * n;
      }
    }
  }
  if (o.clutterBlurPx > 0) cv::GaussianBlur(img, img, cv::Size(0, 0), o.clutterBlurPx * S, 0, cv::BORDER_REFLECT);
  return img;
}

}  // namespace

std::string backdropKindName(BackdropKind k) {
  switch (k) {
    case BackdropKind::Gradient: return "gradient";
    case BackdropKind::Clutter: return "clutter";
    default: return "studio";
  }
}

std::vector<std::string> backdropKindNames() { return {"studio", "gradient", "clutter"}; }

BackdropKind parseBackdropKind(const std::string& name, const std::string& what) {
  for (BackdropKind k : {BackdropKind::Studio, BackdropKind::Gradient, BackdropKind::Clutter})
    if (backdropKindName(k) == name) return k;
  throwInputError(what, "unknown background '" + name + "' (studio, gradient or clutter)");
}

Backdrop::Backdrop(const BackdropOptions& options, const Eigen::Vector3f& color, int W, int H, int supersample)
    : o_(options), W_(W), H_(H), lin1_(srgbToLinear(color)), lin2_(srgbToLinear(options.color2)) {
  const std::string w = "photo options";
  if (!o_.color2.allFinite() || o_.color2.minCoeff() < 0 || o_.color2.maxCoeff() > 1)
    throwInputError(w, "the second background colour must be in [0, 1]");
  if (!std::isfinite(o_.angle)) throwInputError(w, "the background gradient angle must be finite");
  if (o_.clutterShapes < 1 || o_.clutterShapes > 2000) throwInputError(w, "clutter shapes must be in 1..2000");
  if (!(o_.clutterBlurPx >= 0 && o_.clutterBlurPx <= 50)) throwInputError(w, "clutter blur must be in [0, 50] px");
  if (!(o_.clutterTexture >= 0 && o_.clutterTexture <= 0.5f)) throwInputError(w, "clutter texture must be in [0, 0.5]");
  if (o_.kind == BackdropKind::Clutter) clutter_ = renderClutter(o_, color, W, H, std::max(1, supersample));
}

Eigen::Vector3f Backdrop::at(int x, int y) const {
  switch (o_.kind) {
    case BackdropKind::Gradient: {
      // Position along the direction, 0 at the image's first corner in that direction, 1 at the last.
      const float c = std::cos(o_.angle), s = std::sin(o_.angle);
      const float u = (x + 0.5f) / W_ - 0.5f, v = (y + 0.5f) / H_ - 0.5f;
      const float t = std::clamp((u * c + v * s) / (0.5f * (std::abs(c) + std::abs(s))) * 0.5f + 0.5f, 0.f, 1.f);
      const float dx = u, dy = v + 0.05f;
      return ((1 - t) * lin1_ + t * lin2_) * (1.f - 0.35f * (dx * dx + dy * dy));
    }
    case BackdropKind::Clutter: {
      const cv::Vec3f c = clutter_.at<cv::Vec3f>(y, x);
      return {c[0], c[1], c[2]};
    }
    default: return lin1_ * studioShade(x, y, W_, H_);
  }
}

}  // namespace hairdig
