// Tests of the domain randomisation of synthetic photos: backdrops, hair colour presets, the
// degradation (blur, noise, JPEG) and the seeded style draw.
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "algorithms/synth/PhotoDegradation.h"
#include "algorithms/synth/PhotoStyle.h"
#include "algorithms/synth/SynthTestScene.h"
#include "model/Error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tbb/task_arena.h>

#include <cmath>
#include <set>
#include <vector>

using namespace hairdig;

namespace {

const HeadModel& head() {
  static const HeadModel h = test::icosphereHead(100, 3);
  return h;
}

const Hairstyle& hair() {
  static const Hairstyle h = test::analyticHair(1500, 150, 40);
  return h;
}

PhotoRenderOptions small(int size = 160) {
  PhotoRenderOptions o;
  o.camera = viewCamera("front", size, size);
  return o;
}

RenderedPhoto render(const PhotoRenderOptions& o) {
  NullProgress np;
  return renderPhoto(hair(), head(), o, np);
}

// Mean squared 4-neighbour Laplacian of the green channel: the image's high-frequency energy.
double laplacianEnergy(const Photo& p) {
  double e = 0;
  for (int y = 1; y + 1 < p.height; ++y)
    for (int x = 1; x + 1 < p.width; ++x) {
      auto g = [&](int xx, int yy) { return double(p.row(yy)[3 * xx + 1]); };
      const double l = 4 * g(x, y) - g(x - 1, y) - g(x + 1, y) - g(x, y - 1) - g(x, y + 1);
      e += l * l;
    }
  return e / double((p.width - 2) * (p.height - 2));
}

// Mask pixels whose 3 x 3 neighbourhood is all hair.
bool interior(const Photo& m, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= m.width || yy >= m.height || !m.row(yy)[xx]) return false;
    }
  return true;
}

}  // namespace

TEST(PhotoStyle, BackgroundChangesPixelsOutsideTheHairButNotTheMask) {
  PhotoRenderOptions o = small();
  const RenderedPhoto studio = render(o);
  for (BackdropKind k : {BackdropKind::Gradient, BackdropKind::Clutter}) {
    o.backdrop.kind = k;
    const RenderedPhoto r = render(o);
    EXPECT_EQ(r.hairMask.pixels, studio.hairMask.pixels) << backdropKindName(k);
    EXPECT_EQ(r.orientation.angle, studio.orientation.angle) << backdropKindName(k);
    double outside = 0, inside = 0, face = 0;
    std::size_t nOut = 0, nIn = 0;
    for (int y = 0; y < 160; ++y)
      for (int x = 0; x < 160; ++x) {
        double d = 0;
        for (int ch = 0; ch < 3; ++ch) d += std::abs(int(r.image.row(y)[3 * x + ch]) - int(studio.image.row(y)[3 * x + ch]));
        if (!studio.hairMask.row(y)[x]) outside += d, ++nOut;
        else if (interior(studio.hairMask, x, y)) inside += d, ++nIn;
        // The sphere's face below the fringe (skin, no hair): 12 x 12 pixels about (80, 75).
        if (std::abs(x - 80) < 6 && std::abs(y - 75) < 6) face += d;
      }
    ASSERT_GT(nIn, 500u);
    // The background changes; the skin does not, and the hair, which hides most of the backdrop
    // inside its mask, far less.
    EXPECT_GT(outside / double(nOut), 20.0) << backdropKindName(k);
    EXPECT_EQ(face, 0.0) << backdropKindName(k);
    EXPECT_LT(inside / double(nIn), 0.5 * outside / double(nOut)) << backdropKindName(k);
  }
}

TEST(PhotoStyle, ClutterIsTexturedAndSeeded) {
  PhotoRenderOptions o = small();
  o.backdrop.kind = BackdropKind::Clutter;
  const RenderedPhoto a = render(o);
  EXPECT_EQ(render(o).image.pixels, a.image.pixels);
  o.backdrop.seed = 99;
  const RenderedPhoto b = render(o);
  EXPECT_NE(b.image.pixels, a.image.pixels);
  // The clutter's bottom row (below the hair and the head) varies far more than the studio's
  // smooth vignette.
  const RenderedPhoto studio = render(small());
  auto rowSpread = [](const Photo& p) {
    int lo = 255, hi = 0;
    for (int x = 0; x < p.width; ++x) lo = std::min<int>(lo, p.row(150)[3 * x + 1]), hi = std::max<int>(hi, p.row(150)[3 * x + 1]);
    return hi - lo;
  };
  EXPECT_LT(rowSpread(studio.image), 12);
  EXPECT_GT(std::max(rowSpread(a.image), rowSpread(b.image)), 25);
}

TEST(PhotoStyle, HairColourPresetsRenderNearTheirTarget) {
  std::vector<Eigen::Vector3d> means;
  std::vector<double> spread;   // standard deviation of the interior pixels' green channel
  const std::vector<std::string> names = hairColorPresetNames();
  for (const std::string& n : names) {
    const HairColorPreset p = parseHairColorPreset(n, "test");
    PhotoRenderOptions o = small();
    o.hairColor = hairColorAlbedo(p);
    o.whiteStrandFraction = hairWhiteFraction(p);
    const RenderedPhoto r = render(o);
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    double g2 = 0;
    std::size_t k = 0;
    for (int y = 0; y < 160; ++y)
      for (int x = 0; x < 160; ++x)
        if (interior(r.hairMask, x, y)) {
          for (int ch = 0; ch < 3; ++ch) m[ch] += r.image.row(y)[3 * x + ch] / 255.0;
          g2 += std::pow(r.image.row(y)[3 * x + 1] / 255.0, 2);
          ++k;
        }
    ASSERT_GT(k, 500u);
    means.push_back(m / double(k));
    spread.push_back(std::sqrt(std::max(0.0, g2 / double(k) - means.back().y() * means.back().y())));
  }
  auto target = [&](std::size_t i) { return Eigen::Vector3d(hairColorTarget(parseHairColorPreset(names[i], "test")).cast<double>()); };
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double own = (means[i] - target(i)).norm();
    EXPECT_LT(own, 0.1) << names[i] << " mean " << means[i].transpose() << " target " << target(i).transpose();
    for (std::size_t j = 0; j < names.size(); ++j)
      if (j != i) {
        EXPECT_LT(own, (means[i] - target(j)).norm()) << names[i] << " is nearer " << names[j];
      }
  }
  // Grey hair is salt and pepper: its pixels spread more in brightness than brown's.
  EXPECT_GT(spread[4], 1.25 * spread[1]) << spread[4] << " vs " << spread[1];
  EXPECT_THROW(parseHairColorPreset("green", "--hair-color"), InputError);
}

TEST(PhotoStyle, DegradationBlurLowersAndNoiseRaisesHighFrequencies) {
  const Photo clean = render(small()).image;
  PhotoDegradeOptions d;
  d.blurSigmaPx = 1.2f;
  const Photo blurred = degradePhoto(clean, d);
  EXPECT_LT(laplacianEnergy(blurred), 0.5 * laplacianEnergy(clean));
  d = {};
  d.noiseSigma = 8.f;
  const Photo noisy = degradePhoto(clean, d);
  EXPECT_GT(laplacianEnergy(noisy), laplacianEnergy(clean) + 100.0);
  // The noise has the asked sigma (clipping aside) and is seeded.
  double var = 0;
  for (std::size_t i = 0; i < clean.pixels.size(); ++i) var += std::pow(double(noisy.pixels[i]) - clean.pixels[i], 2);
  EXPECT_NEAR(std::sqrt(var / double(clean.pixels.size())), 8.0, 1.0);
  EXPECT_EQ(degradePhoto(clean, d).pixels, noisy.pixels);
  d = {};
  d.jpegQuality = 30;
  const Photo jpeg = degradePhoto(clean, d);
  double diff = 0;
  for (std::size_t i = 0; i < clean.pixels.size(); ++i) diff += std::abs(int(jpeg.pixels[i]) - int(clean.pixels[i]));
  diff /= double(clean.pixels.size());
  EXPECT_GT(diff, 0.3);   // compressed: not the PNG's pixels
  EXPECT_LT(diff, 8.0);   // but the same picture
  d = {};
  EXPECT_EQ(degradePhoto(clean, d).pixels, clean.pixels);
  d.jpegQuality = 101;
  EXPECT_THROW(degradePhoto(clean, d), InputError);
}

TEST(PhotoStyle, DrawsSpanTheRangesAndAreSeeded) {
  std::set<std::string> colours, backgrounds;
  int lo = 100000, hi = 0, jpeg = 0, blurred = 0;
  for (std::uint64_t s = 1; s <= 200; ++s) {
    const PhotoStyle st = randomPhotoStyle(s);
    colours.insert(hairColorPresetName(st.hair));
    backgrounds.insert(backdropKindName(st.background));
    lo = std::min(lo, st.size), hi = std::max(hi, st.size);
    jpeg += st.degrade.jpegQuality > 0;
    blurred += st.degrade.blurSigmaPx > 0;
    ASSERT_TRUE(st.keyAzimuthDeg >= -70 && st.keyAzimuthDeg <= 70);
  }
  EXPECT_EQ(colours.size(), 5u);
  EXPECT_EQ(backgrounds.size(), 3u);
  EXPECT_GE(lo, 400);
  EXPECT_LT(lo, 440);
  EXPECT_LE(hi, 1200);
  EXPECT_GT(hi, 1160);
  EXPECT_GT(jpeg, 120);
  EXPECT_LT(jpeg, 200);
  EXPECT_GT(blurred, 100);
  EXPECT_EQ(photoStyleJson(randomPhotoStyle(7)).dump(), photoStyleJson(randomPhotoStyle(7)).dump());
  EXPECT_NE(photoStyleJson(randomPhotoStyle(7)).dump(), photoStyleJson(randomPhotoStyle(8)).dump());
}

TEST(PhotoStyle, SameSeedSameBytesWhateverTheThreadCount) {
  auto styled = [](std::uint64_t seed) {
    PhotoStyleRanges r;
    r.minSize = 120, r.maxSize = 200;   // small, for speed
    PhotoStyle st = randomPhotoStyle(seed, r);
    st.background = BackdropKind::Clutter;
    st.degrade.noiseSigma = 4.f;
    st.degrade.jpegQuality = 60;
    PhotoRenderOptions o;
    PhotoDegradeOptions d;
    applyPhotoStyle(st, o, d, "front");
    EXPECT_EQ(o.camera.width, st.size);
    return degradePhoto(render(o).image, d).pixels;
  };
  const auto a = styled(11);
  std::vector<std::uint8_t> b;
  tbb::task_arena one(1);
  one.execute([&] { b = styled(11); });
  EXPECT_EQ(a, b);
  EXPECT_NE(styled(12), a);
}
