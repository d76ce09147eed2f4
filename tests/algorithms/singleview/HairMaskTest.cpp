// HairMask's automatic mask under a hat: a synthetic photo where the upper part of the combined
// hairstyle's projection is a dark hat and the lower part grey hair, with guide strokes on the
// grey hair only. The stroke colours (HairMaskOptions::strokeColourBinSize) must keep the hat out
// of the mask while the hair stays in; without them (0) GrabCut learns the hat as hair, which
// shows the scene tests what it should.
#include "SingleViewFixture.h"
#include "algorithms/common/Random.h"
#include "algorithms/singleview/HairMask.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace hairdig;

namespace {

struct HatScene {
  Photo photo, hat, hair;   // hat / hair: 0/255 masks of the two parts
  std::vector<Stroke2D> strokes;
  Camera camera;
  Hairstyle style;
};

HatScene hatScene() {
  HatScene s;
  const int W = 200;
  s.camera = viewCamera("back", W, W);   // the hair covers the back of the head
  s.style = test::tinyStyle("straight-short", 21, 400);
  const Photo sil = test::silhouette(s.style, s.camera);
  int top = W, bottom = -1;
  for (int y = 0; y < W; ++y)
    for (int x = 0; x < W; ++x)
      if (sil.row(y)[x]) top = std::min(top, y), bottom = std::max(bottom, y);
  const int split = (top + bottom) / 2;   // above: the hat; below: hair
  s.photo = Photo::blank(W, W, 3, 0);
  s.hat = Photo::blank(W, W, 1, 0);
  s.hair = Photo::blank(W, W, 1, 0);
  Rng rng = itemRng(31, 0);
  for (int y = 0; y < W; ++y)
    for (int x = 0; x < W; ++x) {
      const bool in = sil.row(y)[x] != 0, hat = in && y < split;
      if (hat) s.hat.row(y)[x] = 255;
      else if (in) s.hair.row(y)[x] = 255;
      const int base[3] = {hat ? 25 : (in ? 175 : 120), hat ? 25 : (in ? 170 : 160), hat ? 45 : (in ? 160 : 215)};
      for (int c = 0; c < 3; ++c)
        s.photo.row(y)[x * 3 + c] = std::uint8_t(std::clamp(base[c] + int(gaussian(rng, 8.f)), 0, 255));
    }
  // Vertical strokes through the hair part: the longest run of hair pixels in a few columns.
  for (int x = 0; x < W; x += 7) {
    int bestStart = -1, bestLen = 0;
    for (int y = 0; y < W;) {
      if (!s.hair.row(y)[x]) {
        ++y;
        continue;
      }
      int e = y;
      while (e < W && s.hair.row(e)[x]) ++e;
      if (e - y > bestLen) bestLen = e - y, bestStart = y;
      y = e;
    }
    if (bestLen < 12) continue;
    Stroke2D st;
    st.points = {{float(x), float(bestStart + 2)}, {float(x), float(bestStart + bestLen - 3)}};
    s.strokes.push_back(st);
  }
  return s;
}

double share(const Photo& mask, const Photo& region) {
  std::size_t in = 0, hit = 0;
  for (std::size_t i = 0; i < region.pixels.size(); ++i)
    if (region.pixels[i]) ++in, hit += mask.pixels[i] != 0;
  return in ? double(hit) / double(in) : 0.0;
}

}  // namespace

TEST(HairMask, AHatOverTheScalpIsNotHair) {
  const HatScene s = hatScene();
  ASSERT_GE(s.strokes.size(), 2u);
  ASSERT_GT(maskCoverage(s.hat), 0.01);
  HairMaskPriors p;
  p.camera = &s.camera;
  p.head = &defaultHead();
  p.hair = &s.style;
  p.strokes = s.strokes;
  HairMaskOptions o;
  const Photo with = automaticHairMask(s.photo, p, o);
  o.strokeColourBinSize = 0;
  const Photo without = automaticHairMask(s.photo, p, o);
  std::printf("hat covered %.3f with the stroke colours, %.3f without; hair covered %.3f / %.3f\n", share(with, s.hat),
              share(without, s.hat), share(with, s.hair), share(without, s.hair));
  EXPECT_LT(share(with, s.hat), 0.05);
  EXPECT_GT(share(with, s.hair), 0.8);
  EXPECT_GT(share(without, s.hat), 0.5);
}
