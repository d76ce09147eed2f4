#include "algorithms/synth/CurlModel.h"

#include "algorithms/common/Random.h"

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {
constexpr float kTwoPi = 6.28318530717959f;

float ramp30(float s) {
  const float t = std::clamp(s / 30.f, 0.f, 1.f);
  return t * t * (3.f - 2.f * t);
}
}  // namespace

WanderingCurlWisp drawWanderingCurlWisp(std::uint64_t wispSeed) {
  Rng rng = itemRng(wispSeed, 0);
  WanderingCurlWisp w;
  for (float& q : w.q) q = uniform(rng, 0.f, kTwoPi);
  w.radiusCycleMm = uniform(rng, 50.f, 120.f);
  w.periodCycleMm = uniform(rng, 50.f, 120.f);
  return w;
}

std::vector<Eigen::Vector2f> wanderingCurlOffsets(const std::vector<float>& s, const WanderingCurlParams& p,
                                                  const WanderingCurlWisp& w, float phase, float amplitude, float unit) {
  std::vector<Eigen::Vector2f> out(s.size(), Eigen::Vector2f::Zero());
  const float v = std::clamp(p.variation, 0.f, 0.9f);
  const float lw = std::max(p.wanderPeriodMm, 1e-3f) * unit;
  const float lr = w.radiusCycleMm * unit, lp = w.periodCycleMm * unit;
  float th = phase;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (k > 0) {
      // Midpoint rule for th' = 2 pi / P(s).
      const float mid = 0.5f * (s[k] + s[k - 1]);
      const float period = p.periodMm * unit * (1.f + v * std::sin(kTwoPi * mid / lp + w.q[3]));
      th += kTwoPi * (s[k] - s[k - 1]) / std::max(period, 1e-3f);
    }
    const float ramp = ramp30(s[k] / unit);
    const float r = p.radiusMm * unit * amplitude * (1.f + v * std::sin(kTwoPi * s[k] / lr + w.q[2]));
    const float wander = p.wanderMm * unit * ramp;
    out[k] = Eigen::Vector2f(wander * std::sin(kTwoPi * s[k] / lw + w.q[0]) + ramp * r * std::cos(th),
                             wander * std::sin(kTwoPi * s[k] / (1.37f * lw) + w.q[1]) + ramp * r * std::sin(th));
  }
  return out;
}

}  // namespace hairdig
