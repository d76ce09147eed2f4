// Tests of the photo renderer: mask, orientation ground truth, determinism.
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "model/Error.h"
#include "algorithms/synth/SynthTestScene.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <vector>

using namespace hairdig;

namespace {

constexpr float kPi = 3.14159265358979f;

// 60 parallel straight strands, 120 mm long, 1 mm apart, in the plane z = 130 (in front of the
// head, facing the front camera), running along (cos a, sin a, 0) in world space (y up).
Hairstyle curtain(float angleDeg) {
  const float a = angleDeg * kPi / 180;
  const Eigen::Vector3f d(std::cos(a), std::sin(a), 0), across(-std::sin(a), std::cos(a), 0);
  Hairstyle h;
  for (int i = 0; i < 60; ++i) {
    std::vector<Eigen::Vector3f> s;
    for (int k = 0; k <= 40; ++k) s.push_back(Eigen::Vector3f(0, 0, 130) + (i - 30.f) * across + (3.f * k - 60.f) * d);
    h.addStrand(s);
  }
  return h;
}

PhotoRenderOptions smallOptions(int size = 256) {
  PhotoRenderOptions o;
  o.camera = viewCamera("front", size, size);
  return o;
}

const HeadModel& head() {
  static const HeadModel h = test::icosphereHead(100, 3);
  return h;
}

}  // namespace

TEST(PhotoRender, MaskCoversHairAndHairDiffersFromBackground) {
  const Hairstyle hair = test::analyticHair(1500, 150, 40);
  NullProgress np;
  const PhotoRenderOptions o = smallOptions();
  const RenderedPhoto r = renderPhoto(hair, head(), o, np);
  ASSERT_EQ(r.image.width, 256);
  ASSERT_EQ(r.image.channels, 3);
  ASSERT_EQ(r.hairMask.channels, 1);
  ASSERT_EQ(r.orientation.width, 256);
  std::size_t area = 0;
  Eigen::Vector3d hairMean = Eigen::Vector3d::Zero(), cornerMean = Eigen::Vector3d::Zero();
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      const std::uint8_t m = r.hairMask.row(y)[x];
      ASSERT_TRUE(m == 0 || m == 255);
      const float conf = r.orientation.confidence[r.orientation.index(x, y)];
      EXPECT_EQ(conf, m ? 1.f : 0.f);
      const std::uint8_t* p = r.image.row(y) + 3 * x;
      const Eigen::Vector3d c(p[0], p[1], p[2]);
      if (m) {
        ++area;
        hairMean += c;
      }
      if (x < 16 && y < 16) cornerMean += c;
    }
  ASSERT_GT(area, 2000u);
  hairMean /= double(area);
  cornerMean /= 256.0;
  // The corner is background: close to the background colour; hair is clearly different (and brown:
  // red > green > blue).
  EXPECT_LT((cornerMean - 255.0 * o.backgroundColor.cast<double>()).norm(), 30.0);
  EXPECT_GT((hairMean - cornerMean).norm(), 60.0);
  EXPECT_GT(hairMean.x(), hairMean.y());
  EXPECT_GT(hairMean.y(), hairMean.z());
  EXPECT_EQ(r.camera.width, 256);
}

TEST(PhotoRender, OrientationMapMatchesProjectedTangent) {
  NullProgress np;
  // World direction (cos a, sin a) appears in the image (y down) at angle -a mod pi.
  for (float a : {0.f, 90.f, 45.f, 30.f}) {
    const RenderedPhoto r = renderPhoto(curtain(a), head(), smallOptions(), np);
    float expected = -a * kPi / 180;
    while (expected < 0) expected += kPi;
    std::size_t n = 0, good = 0;
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) {
        const std::size_t i = r.orientation.index(x, y);
        if (r.orientation.confidence[i] == 0) continue;
        ASSERT_GE(r.orientation.angle[i], 0.f);
        ASSERT_LT(r.orientation.angle[i], kPi);
        ++n;
        good += orientationAngleDifference(r.orientation.angle[i], expected) < 2.f * kPi / 180;
      }
    ASSERT_GT(n, 1000u) << a;
    EXPECT_GT(double(good) / n, 0.99) << a;
  }
}

TEST(PhotoRender, MaskMatchesProjectedHair) {
  NullProgress np;
  const PhotoRenderOptions o = smallOptions();
  const Hairstyle hair = curtain(20);
  const RenderedPhoto r = renderPhoto(hair, head(), o, np);
  // Every projected strand point (densely resampled) lands in the mask ...
  Hairstyle dense = hair;
  dense.resample(481);
  std::vector<std::uint8_t> near(256 * 256, 0);
  std::size_t inMask = 0, total = 0;
  for (const auto& p : dense.points()) {
    Eigen::Vector2d px;
    ASSERT_TRUE(o.camera.project(p.cast<double>(), px));
    const int x = int(std::lround(px.x())), y = int(std::lround(px.y()));
    if (x < 0 || y < 0 || x >= 256 || y >= 256) continue;
    ++total;
    inMask += r.hairMask.row(y)[x] == 255;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        if (x + dx >= 0 && y + dy >= 0 && x + dx < 256 && y + dy < 256) near[(y + dy) * 256 + x + dx] = 1;
  }
  ASSERT_GT(total, 10000u);
  EXPECT_GT(double(inMask) / total, 0.98);
  // ... and every mask pixel is within 2 px of a projected strand point.
  std::size_t maskArea = 0, maskNear = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x)
      if (r.hairMask.row(y)[x]) {
        ++maskArea;
        maskNear += near[y * 256 + x];
      }
  ASSERT_GT(maskArea, 1000u);
  EXPECT_EQ(maskNear, maskArea);
}

TEST(PhotoRender, HeadHidesHairBehindIt) {
  // A curtain behind the head (z = -130) is invisible from the front: empty mask.
  Hairstyle behind = curtain(0);
  behind.transform(1.f, Eigen::Vector3f(0, 0, -260));
  NullProgress np;
  const RenderedPhoto r = renderPhoto(behind, head(), smallOptions(), np);
  std::size_t area = 0;
  for (auto m : r.hairMask.pixels) area += m != 0;
  EXPECT_EQ(area, 0u);
  const RenderedPhoto back = renderPhoto(behind, head(), [] {
    PhotoRenderOptions o;
    o.camera = viewCamera("back", 256, 256);
    return o;
  }(), np);
  area = 0;
  for (auto m : back.hairMask.pixels) area += m != 0;
  EXPECT_GT(area, 1000u);
}

TEST(PhotoRender, DeterministicPerSeedAndThreadCount) {
  const Hairstyle hair = test::analyticHair(800, 150, 40);
  NullProgress np;
  PhotoRenderOptions o = smallOptions(200);
  RenderedPhoto a, b;
  tbb::task_arena(1).execute([&] { a = renderPhoto(hair, head(), o, np); });
  tbb::task_arena(2).execute([&] { b = renderPhoto(hair, head(), o, np); });
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.hairMask.pixels, b.hairMask.pixels);
  EXPECT_EQ(a.orientation.angle, b.orientation.angle);
  o.seed = 99;
  const RenderedPhoto c = renderPhoto(hair, head(), o, np);
  EXPECT_NE(a.image.pixels, c.image.pixels);        // per-strand colours change
  EXPECT_EQ(a.hairMask.pixels, c.hairMask.pixels);  // the geometry does not
  EXPECT_EQ(a.orientation.angle, c.orientation.angle);
}

TEST(PhotoRender, SupersamplingAntiAliases) {
  // With supersampling, a strand edge produces intermediate colours between hair and background.
  NullProgress np;
  PhotoRenderOptions o = smallOptions();
  o.supersample = 1;
  const RenderedPhoto hard = renderPhoto(curtain(10), head(), o, np);
  o.supersample = 3;
  const RenderedPhoto soft = renderPhoto(curtain(10), head(), o, np);
  auto distinct = [](const Photo& p) {
    std::vector<int> seen(1 << 18, 0);
    int n = 0;
    for (std::size_t i = 0; i + 2 < p.pixels.size(); i += 3) {
      const int key = (p.pixels[i] >> 2) << 12 | (p.pixels[i + 1] >> 2) << 6 | (p.pixels[i + 2] >> 2);
      n += seen[key]++ == 0;
    }
    return n;
  };
  EXPECT_GT(distinct(soft.image), distinct(hard.image));
}

TEST(PhotoRender, OrientationColoursAndBadOptions) {
  OrientationMap m(3, 1);
  m.angle = {0.f, kPi / 4, kPi / 2};
  m.confidence = {1.f, 1.f, 0.f};
  const Photo c = orientationMapToColor(m);
  ASSERT_EQ(c.channels, 3);
  EXPECT_EQ(c.pixels[0], 255);   // angle 0 -> hue 0 (red)
  EXPECT_EQ(c.pixels[1], 0);
  EXPECT_EQ(c.pixels[2], 0);
  EXPECT_EQ(c.pixels[3], 128);   // angle pi/4 -> hue 90 deg (yellow-green)
  EXPECT_EQ(c.pixels[4], 255);
  EXPECT_EQ(c.pixels[5], 0);
  EXPECT_EQ(c.pixels[6] + c.pixels[7] + c.pixels[8], 0);   // confidence 0 -> black

  NullProgress np;
  const Hairstyle hair = curtain(0);
  PhotoRenderOptions o = smallOptions(64);
  o.supersample = 0;
  EXPECT_THROW(renderPhoto(hair, head(), o, np), InputError);
  o = smallOptions(64);
  o.hairColor = Eigen::Vector3f(2, 0, 0);
  EXPECT_THROW(renderPhoto(hair, head(), o, np), InputError);
  o = smallOptions(64);
  o.camera.width = 0;
  EXPECT_THROW(renderPhoto(hair, head(), o, np), InputError);
  Hairstyle nan = hair;
  nan.points()[5].y() = std::nanf("");
  EXPECT_THROW(renderPhoto(nan, head(), smallOptions(64), np), InputError);
  // The default camera is the 1024 x 1024 front view.
  const PhotoRenderOptions d;
  EXPECT_EQ(d.camera.width, 1024);
  EXPECT_GT(d.camera.center().z(), 500);
}

TEST(PhotoRender, DefaultHeadAndPresets) {
  const HeadModel& head = defaultHead();
  NullProgress np;
  for (const char* preset : {"bob-bangs"}) {
    HairstyleSynthOptions ho;
    ho.preset = preset;
    ho.strands = 2000;
    ho.samplesPerStrand = 60;
    const Hairstyle hair = synthesizeHairstyle(head, ho, np);
    for (const char* view : {"front", "back"}) {
      PhotoRenderOptions o;
      o.camera = viewCamera(view, 256, 256);
      const RenderedPhoto r = renderPhoto(hair, head, o, np);
      // Every mask pixel is within 2 px of some projected strand point, and the hair covers a good
      // part of its own projection (the rest is hidden by the head or is sub-pixel strand spacing).
      std::vector<std::uint8_t> near(256 * 256, 0), proj(256 * 256, 0);
      for (const auto& p : hair.points()) {
        Eigen::Vector2d px;
        if (!o.camera.project(p.cast<double>(), px)) continue;
        const int x = int(std::lround(px.x())), y = int(std::lround(px.y()));
        if (x >= 0 && y >= 0 && x < 256 && y < 256) proj[y * 256 + x] = 1;
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx)
            if (x + dx >= 0 && y + dy >= 0 && x + dx < 256 && y + dy < 256) near[(y + dy) * 256 + x + dx] = 1;
      }
      std::size_t mask = 0, maskNear = 0, projected = 0;
      for (int i = 0; i < 256 * 256; ++i) {
        mask += r.hairMask.pixels[i] != 0;
        maskNear += r.hairMask.pixels[i] != 0 && near[i];
        projected += proj[i];
      }
      EXPECT_GT(mask, 0.3 * projected) << preset << " " << view;
      EXPECT_GT(double(maskNear), 0.995 * mask) << preset << " " << view;
      // The face is skin from the front: the nose tip is not hair.
      if (std::string(view) == "front") {
        Eigen::Vector2d nose;
        ASSERT_TRUE(o.camera.project(Eigen::Vector3d(0, -40, 115), nose));
        EXPECT_EQ(r.hairMask.row(int(nose.y()))[int(nose.x())], 0) << preset;
      }
    }
  }
}
