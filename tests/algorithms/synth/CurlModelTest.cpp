// The second curl model (CurlModel.h): a helix around a wandering axis, radius and period varying
// along the strand; off by default, so the presets' output does not change.
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/CurlModel.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/SynthStyleKeys.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairdig;

namespace {

std::vector<float> arcSamples(float length, float step) {
  std::vector<float> s;
  for (float x = 0; x <= length; x += step) s.push_back(x);
  return s;
}

// Mean of the offsets over the window [k - half, k + half] (one turn when half = P / 2 / step).
Eigen::Vector2f windowMean(const std::vector<Eigen::Vector2f>& v, std::size_t k, std::size_t half) {
  Eigen::Vector2f m = Eigen::Vector2f::Zero();
  for (std::size_t j = k - half; j <= k + half; ++j) m += v[j];
  return m / float(2 * half + 1);
}

}  // namespace

TEST(CurlModel, WithoutWanderOrVariationItIsTheFixedHelix) {
  const auto s = arcSamples(200.f, 0.5f);
  const WanderingCurlParams p{6.f, 24.f, 0.f, 70.f, 0.f};
  const WanderingCurlWisp w = drawWanderingCurlWisp(5);
  const auto off = wanderingCurlOffsets(s, p, w, 0.3f, 1.f, 1.f);
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k] < 30.f) continue;  // the ramp
    const float th = 0.3f + 6.2831853f * s[k] / 24.f;
    EXPECT_NEAR(off[k].x(), 6.f * std::cos(th), 1e-2f) << s[k];
    EXPECT_NEAR(off[k].y(), 6.f * std::sin(th), 1e-2f) << s[k];
  }
  EXPECT_NEAR(off[0].norm(), 0.f, 1e-6f);  // the root stays on the guide
}

TEST(CurlModel, TheAxisWandersAndTheRadiusVaries) {
  const auto s = arcSamples(300.f, 0.5f);
  const WanderingCurlParams p{6.f, 24.f, 5.f, 60.f, 0.25f};
  const WanderingCurlWisp w = drawWanderingCurlWisp(11);
  const auto off = wanderingCurlOffsets(s, p, w, 0.f, 1.f, 1.f);
  const std::size_t half = 24;  // 12 mm: half a turn either side
  float maxAxis = 0, minR = 1e9f, maxR = 0;
  for (std::size_t k = 80 + half; k + half < s.size(); ++k) {
    const Eigen::Vector2f axis = windowMean(off, k, half);
    maxAxis = std::max(maxAxis, axis.norm());
    const float r = (off[k] - axis).norm();
    minR = std::min(minR, r);
    maxR = std::max(maxR, r);
  }
  std::printf("wandering curl: axis off the guide up to %.2f mm, radius %.2f-%.2f mm\n", maxAxis, minR, maxR);
  EXPECT_GT(maxAxis, 3.f);   // wander 5 mm (the window mean also averages the period's variation)
  EXPECT_LT(maxAxis, 8.f);
  EXPECT_LT(minR, 5.f);      // 6 x (1 - 0.25) = 4.5 at the least
  EXPECT_GT(maxR, 7.f);      // 6 x 1.25 = 7.5 at the most
  // Deterministic per wisp seed, different between wisps.
  EXPECT_EQ(wanderingCurlOffsets(s, p, drawWanderingCurlWisp(11), 0.f, 1.f, 1.f), off);
  EXPECT_NE(wanderingCurlOffsets(s, p, drawWanderingCurlWisp(12), 0.f, 1.f, 1.f), off);
}

TEST(CurlModel, HairstyleOptionsSwitchItOnAndValidate) {
  HairstyleSynthOptions o;
  o.preset = "curly";
  o.strands = 200;
  o.samplesPerStrand = 60;
  NullProgress np;
  const Hairstyle fixed = synthesizeHairstyle(defaultHead(), o, np);
  ASSERT_NE(findSynthStyleKey("curl_wander_mm"), nullptr);
  setSynthStyleValue(o, *findSynthStyleKey("curl_wander_mm"), 4.f);
  setSynthStyleValue(o, *findSynthStyleKey("curl_variation"), 0.2f);
  const Hairstyle wander = synthesizeHairstyle(defaultHead(), o, np);
  ASSERT_EQ(wander.strandCount(), fixed.strandCount());
  double moved = 0;
  for (std::size_t i = 0; i < fixed.points().size(); ++i) moved += (fixed.points()[i] - wander.points()[i]).norm();
  moved /= double(fixed.points().size());
  std::printf("wandering curl moves the curly preset's points by %.2f mm on average\n", moved);
  EXPECT_GT(moved, 1.5);
  // Roots stay where they were.
  for (std::size_t i = 0; i < fixed.strandCount(); ++i) EXPECT_EQ(fixed.root(i), wander.root(i));
  o.curlVariation = 0.95f;
  EXPECT_THROW(synthesizeHairstyle(defaultHead(), o, np), InputError);
  o.curlVariation = 0.2f;
  o.curlWander = -1.f;
  EXPECT_THROW(synthesizeHairstyle(defaultHead(), o, np), InputError);
}
