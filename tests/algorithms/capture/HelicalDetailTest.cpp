#include "algorithms/capture/HelicalDetail.h"
#include "algorithms/common/Random.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace hairdig;

namespace {

constexpr float kPi = 3.14159265358979f;

// Helix about the axis c + t a (a unit, frame u, v = a x u) with radius r, axial period P,
// handedness h, phase p0; samples every `step` mm of axial advance, from t0 to t1.
std::vector<Vec3f> helix(const Vec3f& c, const Vec3f& a, float r, float P, int h, float p0, float t0, float t1,
                         float step) {
  const Vec3f u = a.unitOrthogonal(), v = a.cross(u);
  std::vector<Vec3f> out;
  for (float t = t0; t <= t1 + 1e-4f; t += step) {
    const float th = p0 + float(h) * 2.f * kPi * t / P;
    out.push_back(c + t * a + r * (std::cos(th) * u + std::sin(th) * v));
  }
  return out;
}

Hairstyle covers(int hand, float r, float P, std::uint64_t seed) {
  Hairstyle h;
  for (int s = 0; s < 60; ++s) {
    Rng rng = itemRng(seed, std::uint64_t(s));
    const Vec3f a = Vec3f(uniform(rng, -0.3f, 0.3f), -1.f, uniform(rng, -0.3f, 0.3f)).normalized();
    std::vector<Vec3f> p = helix(Vec3f(uniform(rng, -50, 50), 0, uniform(rng, -50, 50)), a, r, P, hand,
                                 uniform(rng, 0, 2 * kPi), 0, 40, 0.5f);
    for (auto& x : p) x += Vec3f(gaussian(rng, 0.2f), gaussian(rng, 0.2f), gaussian(rng, 0.2f));
    h.addStrand(p);
  }
  return h;
}

}  // namespace

TEST(HelicalDetail, EstimatesRadiusPeriodAndHandednessOfCurlyCovers) {
  HelicalDetailOptions o;
  for (int hand : {-1, 1}) {
    const HelixShape s = estimateHelixShape(covers(hand, 6.f, 25.f, 3), o);
    EXPECT_TRUE(s.curly);
    EXPECT_EQ(s.handedness, hand);
    EXPECT_NEAR(s.radiusMm, 6.f, 0.6f);
    EXPECT_NEAR(s.periodMm, 25.f, 2.5f);
    EXPECT_GT(s.fitted, s.tried / 2);
  }
}

TEST(HelicalDetail, StraightAndPlanarWavyCoversAreNotCurly) {
  HelicalDetailOptions o;
  Hairstyle straight, wavy;
  for (int s = 0; s < 60; ++s) {
    Rng rng = itemRng(5, std::uint64_t(s));
    std::vector<Vec3f> a, b;
    const float ph = uniform(rng, 0, 2 * kPi);
    for (int i = 0; i <= 120; ++i) {
      const float t = 0.5f * float(i);
      const Vec3f n(gaussian(rng, 0.2f), gaussian(rng, 0.2f), gaussian(rng, 0.2f));
      a.push_back(Vec3f(float(s), -t, 0.f) + n);
      b.push_back(Vec3f(float(s) + 9.f * std::sin(2 * kPi * t / 75.f + ph), -t, 0.f) + n);  // wavy preset's wave
    }
    straight.addStrand(a);
    wavy.addStrand(b);
  }
  EXPECT_FALSE(estimateHelixShape(straight, o).curly);
  EXPECT_FALSE(estimateHelixShape(wavy, o).curly);
}

// A strand whose root part is hidden (given as the helix's axis, as a diffused flow field grows
// it) and whose tip part is observed: the hidden part becomes the helix again, in phase with the
// observed curl (it was ~r = 6 mm off the true helix; a random phase is 4r/pi = 7.6 mm off on average).
TEST(HelicalDetail, HiddenRootPartContinuesTheObservedCurlInPhase) {
  const Vec3f c(0, 0, 0), a = Vec3f(0.2f, -1.f, 0.1f).normalized();
  const float r = 6.f, P = 25.f, p0 = 1.3f;
  const std::vector<Vec3f> truth = helix(c, a, r, P, -1, p0, 0, 150, 1.f);
  std::vector<Vec3f> pts = truth;
  std::vector<std::uint8_t> observed(pts.size(), 1);
  for (std::size_t i = 0; i < 90; ++i) {  // t < 90 mm hidden: on the axis
    pts[i] = c + float(i) * a;
    observed[i] = 0;
  }
  pts[0] = truth[0];
  HelixShape shape;
  shape.curly = true;
  shape.radiusMm = r;
  shape.periodMm = P;
  shape.handedness = -1;
  HelicalDetailOptions o;
  o.rampMm = 1e-3f;
  std::vector<Vec3f> before = pts;
  recurlStrand(pts, observed, shape, o, 0.f);
  double errBefore = 0, errAfter = 0;
  int n = 0;
  for (std::size_t i = 30; i < 90; ++i, ++n) {  // away from the root end of the moving average
    errBefore += (before[i] - truth[i]).norm();
    errAfter += (pts[i] - truth[i]).norm();
  }
  errBefore /= n;
  errAfter /= n;
  EXPECT_NEAR(errBefore, r, 0.5);
  EXPECT_LT(errAfter, 0.5 * r);  // measured 2.2 mm (a 20 degree phase lag from the junction)
  for (std::size_t i = 90; i < pts.size(); ++i) EXPECT_EQ(pts[i], truth[i]);  // observed samples kept
  EXPECT_EQ(pts[0], truth[0]);                                                 // root kept
  // The opposite handedness cannot continue it.
  std::vector<Vec3f> wrong = before;
  shape.handedness = 1;
  recurlStrand(wrong, observed, shape, o, 0.f);
  double errWrong = 0;
  for (std::size_t i = 30; i < 90; ++i) errWrong += (wrong[i] - truth[i]).norm();
  EXPECT_GT(errWrong / n, 3.0);
  // Not curly: nothing changes.
  std::vector<Vec3f> same = before;
  shape.curly = false;
  recurlStrand(same, observed, shape, o, 0.f);
  EXPECT_EQ(same, before);
}

// A hidden bridge between two observed curls, grown as the chord from one observed sample to the
// next (a grown path leaves the data where the data ends). The run's axis is its own moving
// average, which ends on those samples, so the helix about it starts up to a radius away from them;
// the junction blend (junctionFadeTurns) fades that offset in, and the strand stays continuous.
TEST(HelicalDetail, HiddenBridgeMeetsTheObservedCurlsAtBothEnds) {
  const Vec3f c(0, 0, 0), a = Vec3f(0.1f, -1.f, 0.2f).normalized();
  const float r = 6.f, P = 25.f;
  const std::vector<Vec3f> truth = helix(c, a, r, P, 1, 0.4f, 0, 150, 1.f);
  std::vector<Vec3f> grown = truth;
  std::vector<std::uint8_t> observed(grown.size(), 1);
  const std::size_t lo = 40, hi = 90;  // hidden samples [lo, hi)
  for (std::size_t i = lo; i < hi; ++i) {
    const float t = float(i - lo + 1) / float(hi - lo + 1);
    grown[i] = (1 - t) * truth[lo - 1] + t * truth[hi];
    observed[i] = 0;
  }
  HelixShape shape;
  shape.curly = true;
  shape.radiusMm = r;
  shape.periodMm = P;
  shape.handedness = 1;
  const auto largestStep = [&](const std::vector<Vec3f>& p) {
    float m = 0;
    for (std::size_t i = lo - 2; i < hi + 2; ++i) m = std::max(m, (p[i + 1] - p[i]).norm());
    return m;
  };
  const float truthStep = largestStep(truth);  // 1.8 mm
  HelicalDetailOptions o;
  o.rampMm = 1e-3f;
  std::vector<Vec3f> blended = grown, jumped = grown;
  recurlStrand(blended, observed, shape, o, 0.f);
  o.junctionFadeTurns = 0;
  recurlStrand(jumped, observed, shape, o, 0.f);
  // Measured: the helix's own largest step 1.8 mm; without the blend 5.9 mm, with it 2.6 mm; mean
  // error over the bridge 5.9 -> 3.2 mm.
  EXPECT_GT(largestStep(jumped), truthStep + 0.5f * r);  // without the blend: a jump at a junction
  EXPECT_LT(largestStep(blended), truthStep + 1.5f);
  for (std::size_t i = 0; i < grown.size(); ++i) {
    if (observed[i]) {
      EXPECT_EQ(blended[i], truth[i]);  // observed samples kept
    }
  }
  double errBlended = 0, errJumped = 0;
  for (std::size_t i = lo; i < hi; ++i) {
    errBlended += (blended[i] - truth[i]).norm();
    errJumped += (jumped[i] - truth[i]).norm();
  }
  EXPECT_LT(errBlended, errJumped);
}

// A scan sees the outer half of each curl: those tangents lean atan(4 r / P) on average (47 degrees
// for r = 7 mm, P = 26 mm) off the wisp axis, about the outward normal, against the handedness.
// turnToWispAxes turns them back: the mean direction of a helix's outer half is then its axis.
TEST(HelicalDetail, TurnToWispAxesRecoversTheAxisFromTheOuterHalfOfTheCurls) {
  const float r = 7.f, P = 26.f;
  const Vec3f n = Vec3f::UnitZ();  // outward normal of the hair sheet
  for (const int hand : {-1, 1}) {
    HelixShape shape;
    shape.curly = true;
    shape.radiusMm = r;
    shape.periodMm = P;
    shape.handedness = hand;
    EXPECT_NEAR(wispAxisTurnDeg(shape), 47.1f, 0.1f);
    double rawWorst = 180, turnedWorst = 0, wrongBest = 180;
    for (int k = 0; k < 12; ++k) {
      Rng rng = itemRng(5, std::uint64_t(k));
      const float phi = uniform(rng, 0.f, 2 * kPi);
      const Vec3f a(std::cos(phi), std::sin(phi), 0.f);  // axis in the sheet
      const std::vector<Vec3f> p = helix(Vec3f::Zero(), a, r, P, hand, uniform(rng, 0, 2 * kPi), 0, 200, 0.25f);
      std::vector<Vec3f> dirs, normals;
      for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const Vec3f axisPoint = (p[i].dot(a)) * a;
        if ((p[i] - axisPoint).dot(n) <= 0.f) continue;  // the inner half is hidden
        dirs.push_back((p[i + 1] - p[i - 1]).normalized());
        normals.push_back(n);
      }
      ASSERT_GT(dirs.size(), 100u);
      const auto angleOfMean = [&](const std::vector<Vec3f>& d) {
        Vec3f m = Vec3f::Zero();
        for (const auto& x : d) m += x;
        return std::acos(std::clamp(m.normalized().dot(a), -1.f, 1.f)) * 180.0 / kPi;
      };
      rawWorst = std::min(rawWorst, angleOfMean(dirs));
      turnedWorst = std::max(turnedWorst, angleOfMean(turnToWispAxes(dirs, normals, shape)));
      HelixShape mirrored = shape;
      mirrored.handedness = -hand;
      wrongBest = std::min(wrongBest, angleOfMean(turnToWispAxes(dirs, normals, mirrored)));
    }
    EXPECT_GT(rawWorst, 40.0) << "hand " << hand;     // the outer half leans ~47 degrees
    EXPECT_LT(turnedWorst, 6.0) << "hand " << hand;   // turned back onto the axis (measured 4.0)
    EXPECT_GT(wrongBest, 80.0) << "hand " << hand;    // the wrong handedness doubles the lean
  }
  // Not curly: unchanged.
  HelixShape flat;
  const std::vector<Vec3f> d{Vec3f::UnitX()}, nn{n};
  EXPECT_EQ(turnToWispAxes(d, nn, flat)[0], Vec3f::UnitX());
}

// Observed = near AND along a cover: a path that follows a captured curl 1 mm beside it is
// observed; one crossing the same curl (within observedMm of it, but across its tangent) is not,
// unless observedMaxDeg allows any direction; samples far from every cover are not observed.
TEST(HelicalDetail, CoverObservationNeedsThePathToRunAlongTheCover) {
  Hairstyle cover;
  const std::vector<Vec3f> curl = helix(Vec3f::Zero(), -Vec3f::UnitY(), 7.f, 26.f, 1, 0.f, 0.f, 52.f, 0.25f);
  cover.addStrand(curl);
  const CoverObservation obs(cover);
  HelicalDetailOptions o;  // 2.5 mm, 30 degrees
  // Beside the curl: offset 1 mm along the helix' radial direction.
  std::vector<Vec3f> along;
  for (const auto& p : curl) {
    Vec3f radial(p.x(), 0.f, p.z());
    along.push_back(p + radial.normalized());
  }
  const std::vector<std::uint8_t> a = obs.observed(along, o);
  EXPECT_EQ(std::count(a.begin(), a.end(), std::uint8_t(1)), std::ptrdiff_t(a.size()));
  // Across the curl at its middle sample: a straight path perpendicular to the curl's tangent there.
  const std::size_t mid = curl.size() / 2;
  const Vec3f t = (curl[mid + 1] - curl[mid - 1]).normalized();
  const Vec3f across = t.unitOrthogonal();
  std::vector<Vec3f> cross;
  for (int i = -8; i <= 8; ++i) cross.push_back(curl[mid] + 0.25f * float(i) * across);
  const std::vector<std::uint8_t> c = obs.observed(cross, o);
  EXPECT_EQ(std::count(c.begin(), c.end(), std::uint8_t(1)), 0);
  HelicalDetailOptions anyAngle = o;
  anyAngle.observedMaxDeg = 90.f;
  const std::vector<std::uint8_t> c90 = obs.observed(cross, anyAngle);
  EXPECT_EQ(std::count(c90.begin(), c90.end(), std::uint8_t(1)), std::ptrdiff_t(c90.size()));
  // Far from the cover.
  std::vector<Vec3f> far;
  for (const auto& p : along) far.push_back(p + Vec3f(30.f, 0.f, 0.f));
  const std::vector<std::uint8_t> f = obs.observed(far, o);
  EXPECT_EQ(std::count(f.begin(), f.end(), std::uint8_t(1)), 0);
  // observedEnd: one past the last observed sample.
  EXPECT_EQ(observedEnd(a), a.size());
  EXPECT_EQ(observedEnd(f), 0u);
  std::vector<std::uint8_t> mixed{0, 1, 1, 0, 1, 0, 0};
  EXPECT_EQ(observedEnd(mixed), 5u);
}

// pullTowardsCovers: observed samples move the given fraction of the way to the nearest cover
// sample; the root and the unobserved samples stay.
TEST(HelicalDetail, ObservedSamplesArePulledHalfwayTowardsTheCovers) {
  Hairstyle cover;
  const std::vector<Vec3f> curl = helix(Vec3f::Zero(), -Vec3f::UnitY(), 7.f, 26.f, 1, 0.f, 0.f, 52.f, 0.25f);
  cover.addStrand(curl);
  const CoverObservation obs(cover);
  HelicalDetailOptions o;
  std::vector<Vec3f> along;
  for (const auto& p : curl) along.push_back(p + 2.f * Vec3f(p.x(), 0.f, p.z()).normalized());  // 2 mm outside
  std::vector<std::uint8_t> observed = obs.observed(along, o);
  ASSERT_EQ(std::count(observed.begin(), observed.end(), std::uint8_t(1)), std::ptrdiff_t(observed.size()));
  for (std::size_t i = 150; i < 170; ++i) observed[i] = 0;  // an unobserved run
  std::vector<Vec3f> pulled = along;
  obs.pullTowardsCovers(pulled, observed, 0.5f);
  EXPECT_EQ(pulled[0], along[0]);
  double meanOffset = 0;
  int n = 0;
  for (std::size_t i = 1; i < along.size(); ++i) {
    if (!observed[i]) {
      EXPECT_EQ(pulled[i], along[i]);
      continue;
    }
    meanOffset += (pulled[i] - curl[i]).norm();
    ++n;
  }
  EXPECT_NEAR(meanOffset / n, 1.0, 0.1);  // was 2 mm
  std::vector<Vec3f> same = along;
  obs.pullTowardsCovers(same, observed, 0.f);
  EXPECT_EQ(same, along);
}
