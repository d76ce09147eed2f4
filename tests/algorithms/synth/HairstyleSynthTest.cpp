#include "algorithms/common/MeshDistance.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "model/Error.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>

using namespace hairdig;
using V3 = Eigen::Vector3f;

namespace {

constexpr std::size_t kStrands = 1200;

const MeshDistance& headDistance() {
  static const MeshDistance md(defaultHead().mesh);
  return md;
}

// One synthesis per preset, shared by the tests (the cache keeps the suite fast).
const Hairstyle& style(const std::string& preset) {
  static std::map<std::string, Hairstyle> cache;
  auto it = cache.find(preset);
  if (it != cache.end()) return it->second;
  HairstyleSynthOptions o;
  o.preset = preset;
  o.strands = kStrands;
  NullProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  Hairstyle h = synthesizeHairstyle(defaultHead(), o, progress);
  std::printf("%s: %zu strands in %.3f s\n", preset.c_str(), h.strandCount(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return cache.emplace(preset, std::move(h)).first->second;
}

float meanLength(const Hairstyle& h) {
  double s = 0;
  for (std::size_t i = 0; i < h.strandCount(); ++i) s += h.strandLength(i);
  return float(s / double(h.strandCount()));
}

// Turning angles (radians) between consecutive segments of every strand.
std::vector<float> turningAngles(const Hairstyle& h) {
  std::vector<float> out;
  for (std::size_t i = 0; i < h.strandCount(); ++i) {
    const auto s = h.strand(i);
    for (std::size_t k = 2; k < s.size(); ++k) {
      const V3 a = s[k - 1] - s[k - 2], b = s[k] - s[k - 1];
      if (a.norm() < 1e-6f || b.norm() < 1e-6f) continue;
      out.push_back(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.f, 1.f)));
    }
  }
  return out;
}

// Mean curvature: total turning per mm of strand.
float meanCurvature(const Hairstyle& h) {
  double turn = 0, len = 0;
  for (float a : turningAngles(h)) turn += a;
  for (std::size_t i = 0; i < h.strandCount(); ++i) len += h.strandLength(i);
  return float(turn / len);
}

}  // namespace

class EveryPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPreset, RootedOnTheScalpOutsideTheHeadAndOrdered) {
  const HeadModel& head = defaultHead();
  const Hairstyle& h = style(GetParam());
  ASSERT_EQ(h.strandCount(), kStrands);
  ASSERT_NO_THROW(h.checkInvariants());
  const MeshDistance& md = headDistance();
  std::size_t inside = 0, rootOnSkin = 0, inward = 0;
  for (std::size_t i = 0; i < h.strandCount(); ++i) {
    const auto s = h.strand(i);
    ASSERT_EQ(s.size(), 100u);
    V3 faceNormal;
    int face = -1;
    const V3 c = md.closestPoint(s[0], &faceNormal, &face);
    EXPECT_LT((c - s[0]).norm(), 0.5f) << "strand " << i;
    rootOnSkin += !head.isScalpFace(face);
    // The first segment leaves the scalp (along the normal, combed).
    inward += (s[1] - s[0]).dot(faceNormal) <= 0.f;
    // The root lies exactly on the surface (inside() there is a coin flip); test the rest.
    for (std::size_t k = 1; k < s.size(); ++k) {
      ASSERT_TRUE(s[k].allFinite());
      inside += md.inside(s[k]);
    }
  }
  // A root on a hairline face may snap to a neighbouring non-scalp face.
  EXPECT_LE(rootOnSkin, kStrands / 100);
  EXPECT_LE(inward, kStrands / 200);
  EXPECT_LE(inside, h.pointCount() / 10000) << inside << " of " << h.pointCount() << " points inside the head";
  // Nothing flies away: every point within the bust's neighbourhood.
  Eigen::Vector3f lo, hi;
  ASSERT_TRUE(h.bounds(lo, hi));
  EXPECT_GT(lo.y(), -700.f);
  EXPECT_LT(hi.y(), 140.f);
  EXPECT_LT(hi.cwiseAbs().maxCoeff(), 700.f);
}

TEST_P(EveryPreset, DeterministicAcrossRunsAndThreadCounts) {
  HairstyleSynthOptions o;
  o.preset = GetParam();
  o.strands = 300;
  o.seed = 77;
  NullProgress p;
  Hairstyle one, many;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = synthesizeHairstyle(defaultHead(), o, p);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 4);
    many = synthesizeHairstyle(defaultHead(), o, p);
  }
  const Hairstyle again = synthesizeHairstyle(defaultHead(), o, p);
  ASSERT_EQ(one.pointCount(), many.pointCount());
  EXPECT_EQ(0, std::memcmp(one.points().data(), many.points().data(), one.pointCount() * sizeof(V3)));
  EXPECT_EQ(0, std::memcmp(one.points().data(), again.points().data(), one.pointCount() * sizeof(V3)));
  EXPECT_EQ(one.offsets(), many.offsets());
  o.seed = 78;
  const Hairstyle other = synthesizeHairstyle(defaultHead(), o, p);
  EXPECT_NE(0, std::memcmp(one.points().data(), other.points().data(), one.pointCount() * sizeof(V3)));
}

INSTANTIATE_TEST_SUITE_P(Presets, EveryPreset, ::testing::ValuesIn(hairstylePresetNames()),
                         [](const auto& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

TEST(HairstyleSynth, PresetNames) {
  const auto names = hairstylePresetNames();
  for (const char* n : {"straight-short", "straight-long", "wavy", "curly", "bob-bangs", "ponytail"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(HairstyleSynth, StraightPresetsAreSmooth) {
  for (const char* preset : {"straight-short", "straight-long", "bob-bangs"}) {
    std::vector<float> a = turningAngles(style(preset));
    ASSERT_FALSE(a.empty());
    std::sort(a.begin(), a.end());
    const float p999 = a[std::size_t(0.999 * double(a.size() - 1))];
    const float deg = 180.f / float(M_PI);
    std::printf("%s turning angle: median %.2f deg, 99.9%% %.2f deg, max %.2f deg\n", preset,
                a[a.size() / 2] * deg, p999 * deg, a.back() * deg);
    EXPECT_LT(a[a.size() / 2] * deg, 3.f) << preset;
    EXPECT_LT(p999 * deg, 25.f) << preset;
    EXPECT_LT(a.back() * deg, 90.f) << preset;  // no strand ever folds back
  }
}

TEST(HairstyleSynth, CurlinessAndLengthsDifferPerPreset) {
  const float straight = meanCurvature(style("straight-long"));
  const float wavy = meanCurvature(style("wavy"));
  const float curly = meanCurvature(style("curly"));
  std::printf("mean curvature (rad/mm): straight-long %.4f wavy %.4f curly %.4f\n", straight, wavy, curly);
  EXPECT_GT(wavy, 1.5f * straight);
  EXPECT_GT(curly, 4.f * straight);
  EXPECT_GT(curly, 1.5f * wavy);

  const float shortLen = meanLength(style("straight-short"));
  const float bobLen = meanLength(style("bob-bangs"));
  const float longLen = meanLength(style("straight-long"));
  std::printf("mean length (mm): short %.1f bob %.1f long %.1f\n", shortLen, bobLen, longLen);
  EXPECT_GT(shortLen, 45.f);
  EXPECT_LT(shortLen, 95.f);
  EXPECT_GT(bobLen, 1.3f * shortLen);
  EXPECT_GT(longLen, 1.5f * bobLen);
  EXPECT_GT(longLen, 330.f);
  EXPECT_LT(longLen, 480.f);

  // Per-wisp length variation: lengths are not all equal.
  const Hairstyle& h = style("straight-long");
  float lo = 1e9f, hi = 0.f;
  for (std::size_t i = 0; i < h.strandCount(); ++i) {
    lo = std::min(lo, h.strandLength(i));
    hi = std::max(hi, h.strandLength(i));
  }
  EXPECT_GT(hi - lo, 50.f);
}

TEST(HairstyleSynth, BobIsCutAtTheJawAndBangsOverTheForehead) {
  const Hairstyle& h = style("bob-bangs");
  std::size_t belowShoulders = 0, bangs = 0;
  for (std::size_t i = 0; i < h.strandCount(); ++i) {
    const V3& tip = h.tip(i);
    belowShoulders += tip.y() < -160.f;
    // Bangs: tips hanging in front of the forehead, above the eyes.
    bangs += tip.z() > 60.f && tip.y() > 5.f && tip.y() < 45.f && std::abs(tip.x()) < 60.f;
  }
  EXPECT_EQ(belowShoulders, 0u);
  EXPECT_GT(bangs, kStrands / 40);
}

// A side-swept fringe: the strands rooted at the front hairline cross the forehead toward the
// chosen side (and the mirrored sign sweeps the other way); none enters the head, the rest of the
// style is the same as without the fringe.
TEST(HairstyleSynth, FringeSweepCombsTheFrontHairAcrossTheForeheadToOneSide) {
  const MeshDistance& md = headDistance();
  auto sweep = [&](std::optional<float> s) {
    HairstyleSynthOptions o;
    o.preset = "straight-short";
    o.strands = kStrands;
    o.length = 140.f;
    o.fringeSweep = s;
    NullProgress np;
    return synthesizeHairstyle(defaultHead(), o, np);
  };
  const Hairstyle none = sweep({}), right = sweep(1.2f), left = sweep(-1.2f);
  // Over the forehead (in front, between the eyebrows' height and the hairline): mean sideways
  // travel of a strand's points from its root.
  auto acrossForehead = [&](const Hairstyle& h, std::size_t* count) {
    double dx = 0;
    *count = 0;
    for (std::size_t i = 0; i < h.strandCount(); ++i)
      for (const V3& p : h.strand(i))
        if (p.z() > 75.f && p.y() > 20.f && p.y() < 55.f && std::abs(p.x()) < 45.f) {
          dx += p.x() - h.strand(i)[0].x();
          ++*count;
        }
    return *count ? float(dx / double(*count)) : 0.f;
  };
  std::size_t nNone, nRight, nLeft;
  acrossForehead(none, &nNone);
  const float dxRight = acrossForehead(right, &nRight), dxLeft = acrossForehead(left, &nLeft);
  EXPECT_GT(nRight, 20 * std::max<std::size_t>(nNone, 1)) << nNone << " forehead points without a fringe";
  EXPECT_GT(nLeft, 20 * std::max<std::size_t>(nNone, 1));
  EXPECT_GT(dxRight, 10.f);
  EXPECT_LT(dxLeft, -10.f);
  std::size_t inside = 0, changed = 0;
  for (std::size_t i = 0; i < right.strandCount(); ++i) {
    for (std::size_t k = 1; k < right.strand(i).size(); ++k) inside += md.inside(right.strand(i)[k]);
    changed += (right.tip(i) - none.tip(i)).norm() > 1e-3f;
  }
  EXPECT_LE(inside, right.pointCount() / 10000);
  // Only the fringe's wisps (the front of the hairline) change.
  EXPECT_GT(changed, kStrands / 50);
  EXPECT_LT(changed, kStrands / 5);
}

TEST(HairstyleSynth, PonytailConvergesAtTheBand) {
  const HeadModel& head = defaultHead();
  const V3 band = defaultPonytailBand(head);
  EXPECT_LT(band.z(), -100.f);  // at the back of the head
  EXPECT_LT(headDistance().unsignedDistance(band), 20.f);
  const Hairstyle& h = style("ponytail");
  const HairstyleSynthOptions defaults;
  std::size_t through = 0, hanging = 0;
  for (std::size_t i = 0; i < h.strandCount(); ++i) {
    float best = 1e9f;
    for (const auto& p : h.strand(i)) best = std::min(best, (p - band).norm());
    through += best < defaults.bandRadius + 6.f;
    hanging += h.tip(i).y() < band.y() - 100.f;  // the tail falls below the band
  }
  EXPECT_GE(through, kStrands * 99 / 100);
  EXPECT_GE(hanging, kStrands * 95 / 100);
}

TEST(HairstyleSynth, TranslatedHeadTranslatesTheHair) {
  HeadModel moved = defaultHead();
  moved.transform.translation = V3(5.f, -40.f, 12.f);
  HairstyleSynthOptions o;
  o.preset = "straight-short";
  o.strands = 200;
  NullProgress p;
  const Hairstyle a = synthesizeHairstyle(defaultHead(), o, p);
  const Hairstyle b = synthesizeHairstyle(moved, o, p);
  ASSERT_EQ(a.pointCount(), b.pointCount());
  float worst = 0.f;
  for (std::size_t k = 0; k < a.pointCount(); ++k)
    worst = std::max(worst, (b.points()[k] - a.points()[k] - moved.transform.translation).norm());
  EXPECT_LT(worst, 1e-2f);
}

TEST(HairstyleSynth, BadInput) {
  NullProgress p;
  HairstyleSynthOptions o;
  o.strands = 10;
  o.preset = "mohawk";
  try {
    synthesizeHairstyle(defaultHead(), o, p);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mohawk"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("straight-long"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ponytail"), std::string::npos);
  }
  o.preset = "wavy";
  o.samplesPerStrand = 1;
  EXPECT_THROW(synthesizeHairstyle(defaultHead(), o, p), InputError);
  o.samplesPerStrand = 100;
  o.length = -3.f;
  EXPECT_THROW(synthesizeHairstyle(defaultHead(), o, p), InputError);
  o.length.reset();
  HeadModel bald = defaultHead();
  bald.scalpWeight.clear();
  EXPECT_THROW(synthesizeHairstyle(bald, o, p), InputError);
  std::fill(bald.scalpWeight.begin(), bald.scalpWeight.end(), 0.f);
  bald.scalpWeight.assign(bald.mesh.vertices.size(), 0.f);
  EXPECT_THROW(synthesizeHairstyle(bald, o, p), InputError);
  o.strands = 0;
  EXPECT_TRUE(synthesizeHairstyle(defaultHead(), o, p).empty());
}

TEST(HairstyleSynth, ReportsProgressAndCancels) {
  HairstyleSynthOptions o;
  o.strands = 2000;
  o.preset = "straight-short";
  double last = -1;
  bool monotone = true;
  CallbackProgress progress([&](double f, const std::string&) {
    monotone &= f >= last;
    last = f;
  });
  synthesizeHairstyle(defaultHead(), o, progress);
  EXPECT_TRUE(monotone);
  EXPECT_NEAR(last, 1.0, 1e-9);
  CallbackProgress cancelled;
  cancelled.requestCancel();
  EXPECT_THROW(synthesizeHairstyle(defaultHead(), o, cancelled), CancelledError);
}
