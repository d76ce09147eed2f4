// Tests of the 2-D orientation map: known stripe angles, confidence, mask, a rendered hairstyle
// against its true orientation map, determinism and bad input.
#include "algorithms/common/OrientationMap2D.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "algorithms/common/Random.h"
#include "model/Error.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

using namespace hairdig;

namespace {

constexpr float kPi = 3.14159265358979f;

// Grey stripes whose lines run along angle `deg` (image coordinates, x right, y down), period in px.
Photo stripes(int size, float deg, float period = 4.5f) {
  Photo p = Photo::blank(size, size, 1);
  const float t = deg * kPi / 180;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = -x * std::sin(t) + y * std::cos(t);
      p.row(y)[x] = std::uint8_t(std::lround(127.5f + 100.f * std::cos(2 * kPi * u / period)));
    }
  return p;
}

Photo noise(int size, std::uint64_t seed) {
  Photo p = Photo::blank(size, size, 1);
  Rng r = itemRng(seed, 0);
  for (auto& v : p.pixels) v = std::uint8_t(std::clamp(127.5f + 100.f * gaussian(r), 0.f, 255.f));
  return p;
}

float meanOver(const OrientationMap& m, int border, bool confidence, float deg = 0) {
  double s = 0;
  int n = 0;
  for (int y = border; y < m.height - border; ++y)
    for (int x = border; x < m.width - border; ++x, ++n) {
      const std::size_t i = m.index(x, y);
      s += confidence ? m.confidence[i] : orientationAngleDifference(m.angle[i], deg * kPi / 180) * 180 / kPi;
    }
  return float(s / n);
}

const RenderedPhoto& renderedHair() {
  static const RenderedPhoto r = [] {
    NullProgress np;
    HairstyleSynthOptions h;
    h.preset = "wavy";
    h.strands = 2000;
    h.samplesPerStrand = 60;
    const Hairstyle hair = synthesizeHairstyle(defaultHead(), h, np);
    PhotoRenderOptions o;
    o.camera = viewCamera("front", 320, 320);
    return renderPhoto(hair, defaultHead(), o, np);
  }();
  return r;
}

// Confidence-weighted mean angular error (degrees) inside the true hair mask.
double weightedError(const OrientationMap& est, const RenderedPhoto& r) {
  double s = 0, w = 0;
  for (int y = 0; y < est.height; ++y)
    for (int x = 0; x < est.width; ++x) {
      if (!r.hairMask.row(y)[x]) continue;
      const std::size_t i = est.index(x, y);
      s += est.confidence[i] * orientationAngleDifference(est.angle[i], r.orientation.angle[i]);
      w += est.confidence[i];
    }
  return w > 0 ? s / w * 180 / kPi : 90;
}

}  // namespace

TEST(OrientationMap2D, StripesGiveTheirAngle) {
  NullProgress np;
  for (const float deg : {0.f, 30.f, 45.f, 90.f, 135.f, 100.f}) {
    for (const int refine : {0, 3}) {
      OrientationMap2DOptions o;
      o.refinementIterations = refine;
      const OrientationMap m = computeOrientationMap(stripes(96, deg), nullptr, o, np);
      ASSERT_EQ(m.width, 96);
      // Every interior pixel within 2 degrees, the mean much closer.
      for (int y = 12; y < 84; ++y)
        for (int x = 12; x < 84; ++x)
          ASSERT_LT(orientationAngleDifference(m.angle[m.index(x, y)], deg * kPi / 180) * 180 / kPi, 2.f)
              << deg << " deg at " << x << "," << y << " refine " << refine;
      EXPECT_LT(meanOver(m, 12, false, deg), 0.75f) << deg;
      for (float a : m.angle) {
        ASSERT_GE(a, 0.f);
        ASSERT_LT(a, kPi);
      }
    }
  }
}

TEST(OrientationMap2D, ConfidenceHigherOnStripesThanOnNoise) {
  NullProgress np;
  const OrientationMap2DOptions o;
  const OrientationMap s = computeOrientationMap(stripes(96, 30), nullptr, o, np);
  const OrientationMap n = computeOrientationMap(noise(96, 3), nullptr, o, np);
  const float cs = meanOver(s, 12, true), cn = meanOver(n, 12, true);
  EXPECT_GT(cs, 3.f * cn) << cs << " vs " << cn;
  for (float c : n.confidence) ASSERT_GE(c, 0.f);
}

TEST(OrientationMap2D, ZeroConfidenceOutsideTheMask) {
  NullProgress np;
  Photo mask = Photo::blank(300, 300, 1);
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 300; ++x) mask.row(y)[x] = (x - 150) * (x - 150) + (y - 120) * (y - 120) < 70 * 70 ? 255 : 0;
  const OrientationMap m = computeOrientationMap(stripes(300, 45), &mask, OrientationMap2DOptions{}, np);
  std::size_t inside = 0;
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 300; ++x) {
      const std::size_t i = m.index(x, y);
      if (mask.row(y)[x]) {
        ++inside;
        EXPECT_GT(m.confidence[i], 0.f);
        EXPECT_LT(orientationAngleDifference(m.angle[i], kPi / 4) * 180 / kPi, 2.f);
      } else {
        ASSERT_EQ(m.confidence[i], 0.f);
      }
    }
  EXPECT_GT(inside, 10000u);
}

TEST(OrientationMap2D, RenderedHairMatchesTrueOrientation) {
  const RenderedPhoto& r = renderedHair();
  NullProgress np;
  const OrientationMap est = computeOrientationMap(r.image, &r.hairMask, OrientationMap2DOptions{}, np);
  OrientationMap2DOptions raw;
  raw.refinementIterations = 0;
  const OrientationMap unrefined = computeOrientationMap(r.image, &r.hairMask, raw, np);
  OrientationMap2DOptions dense;
  dense.orientations = 180;
  dense.refinementIterations = 0;
  const OrientationMap denseMap = computeOrientationMap(r.image, &r.hairMask, dense, np);
  const double e = weightedError(est, r), e0 = weightedError(unrefined, r), eDense = weightedError(denseMap, r);
  std::printf("rendered 320 px: refined %.2f deg, raw 32 bins %.2f deg, dense 180 bins %.2f deg\n", e, e0, eDense);
  // Measured: refined 8.6, raw 10.4, dense 10.4 deg; a random field scores 45 deg and swapped x/y or
  // a mirrored angle convention scores far above 20. The bound leaves ~40 % headroom.
  EXPECT_LT(e, 12.0);
  EXPECT_LE(e, e0) << "refinement should not hurt";
  EXPECT_LE(e, eDense) << "32 bins with sub-bin peak and refinement should match a dense 180-bin bank";
  EXPECT_LT(std::abs(e0 - eDense), 0.5) << "sub-bin refinement should make 32 bins as good as 180";
}

TEST(OrientationMap2D, DeterministicAcrossThreadCounts) {
  const RenderedPhoto& r = renderedHair();
  NullProgress np;
  const OrientationMap2DOptions o;
  OrientationMap a, b;
  tbb::task_arena(1).execute([&] { a = computeOrientationMap(r.image, &r.hairMask, o, np); });
  tbb::task_arena(2).execute([&] { b = computeOrientationMap(r.image, &r.hairMask, o, np); });
  EXPECT_EQ(a.angle, b.angle);
  EXPECT_EQ(a.confidence, b.confidence);
}

TEST(OrientationMap2D, BadInputThrows) {
  NullProgress np;
  const OrientationMap2DOptions o;
  EXPECT_THROW(computeOrientationMap(Photo{}, nullptr, o, np), InputError);
  const Photo img = stripes(64, 0);
  const Photo wrongSize = Photo::blank(63, 64, 1, 255);
  EXPECT_THROW(computeOrientationMap(img, &wrongSize, o, np), InputError);
  const Photo wrongChannels = Photo::blank(64, 64, 3, 255);
  EXPECT_THROW(computeOrientationMap(img, &wrongChannels, o, np), InputError);
  OrientationMap2DOptions bad;
  bad.orientations = 1;
  EXPECT_THROW(computeOrientationMap(img, nullptr, bad, np), InputError);
  bad = o;
  bad.sigma = 0;
  EXPECT_THROW(computeOrientationMap(img, nullptr, bad, np), InputError);
  Photo truncated = img;
  truncated.pixels.pop_back();
  EXPECT_THROW(computeOrientationMap(truncated, nullptr, o, np), InputError);
}

TEST(OrientationMap2D, CancellationThrows) {
  CallbackProgress cancelled;
  cancelled.requestCancel();
  EXPECT_THROW(computeOrientationMap(stripes(64, 0), nullptr, OrientationMap2DOptions{}, cancelled), CancelledError);
}

TEST(OrientationMap2D, TinyAndNonSquarePhotos) {
  NullProgress np;
  const OrientationMap2DOptions o;
  const OrientationMap one = computeOrientationMap(Photo::blank(1, 1, 3, 90), nullptr, o, np);
  ASSERT_EQ(one.angle.size(), 1u);
  EXPECT_TRUE(std::isfinite(one.confidence[0]));
  // Horizontal strands in a wide 4-channel photo spanning several tiles.
  Photo wide = Photo::blank(600, 40, 4, 255);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 600; ++x)
      for (int c = 0; c < 3; ++c) wide.row(y)[4 * x + c] = (y % 4) < 2 ? 40 : 200;
  const OrientationMap m = computeOrientationMap(wide, nullptr, o, np);
  for (int y = 10; y < 30; ++y)
    for (int x = 10; x < 590; ++x) ASSERT_LT(orientationAngleDifference(m.angle[m.index(x, y)], 0.f), 2.f * kPi / 180);
}

// Stripes of constant luminance that differ only in the red-blue tint: the luminance bank sees
// nothing (no confidence), the chroma channel (chromaWeight) finds their angle; a grey photo gives
// the same map with or without the chroma channel.
TEST(OrientationMap2D, ChromaChannelSeesTintOnlyStripes) {
  NullProgress np;
  const int size = 96;
  const float deg = 35.f, t = deg * kPi / 180;
  Photo tint = Photo::blank(size, size, 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = -x * std::sin(t) + y * std::cos(t);
      const float c = 30.f * std::cos(2 * kPi * u / 4.5f);
      std::uint8_t* p = tint.row(y) + 3 * x;
      p[0] = std::uint8_t(std::lround(128 + c));
      p[1] = 128;
      p[2] = std::uint8_t(std::lround(128 - c * 0.299f / 0.114f));   // 0.299 R + 0.114 B constant
    }
  OrientationMap2DOptions lumOnly;
  lumOnly.refinementIterations = 0;
  OrientationMap2DOptions withChroma = lumOnly;
  withChroma.chromaWeight = 3.f;
  const OrientationMap a = computeOrientationMap(tint, nullptr, lumOnly, np);
  const OrientationMap b = computeOrientationMap(tint, nullptr, withChroma, np);
  EXPECT_LT(meanOver(a, 12, true), 0.02f * meanOver(b, 12, true)) << "rounding leaves the luminance almost flat";
  EXPECT_LT(meanOver(b, 12, false, deg), 2.f);
  const Photo grey = stripes(64, 20);
  const OrientationMap g0 = computeOrientationMap(grey, nullptr, lumOnly, np);
  const OrientationMap g1 = computeOrientationMap(grey, nullptr, withChroma, np);
  EXPECT_EQ(g0.angle, g1.angle);
  EXPECT_EQ(g0.confidence, g1.confidence);
}
