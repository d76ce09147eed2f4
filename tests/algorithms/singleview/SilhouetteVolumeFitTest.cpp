// SilhouetteVolumeFit: a thin hairstyle (the synthesizer's short style with little volume) fitted
// to the mask of the same style with 25 mm of volume. Asserts: the rendered silhouette's IoU with
// the mask rises a lot; roots do not move; no point enters the head (defaultHeadSdf); strand and
// point counts and strand lengths are kept; per-sector offsets are smooth; a style fitted to its
// own mask hardly moves; the result does not depend on the thread count; a mask of the wrong size
// is an InputError.
#include "SingleViewFixture.h"
#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/SilhouetteVolumeFit.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "model/Error.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

using namespace hairdig;

namespace {

Hairstyle shortStyle(float volumeMm) {
  HairstyleSynthOptions s;
  s.preset = "straight-short";
  s.strands = 700;
  s.samplesPerStrand = 32;
  s.seed = 21;
  s.volume = volumeMm;
  NullProgress np;
  return synthesizeHairstyle(defaultHead(), s, np);
}

using test::silhouette;

struct Case {
  Camera camera;
  Hairstyle thin, full;
  Photo mask;
};

const Case& fitCase(const std::string& view) {
  static std::map<std::string, Case> cases;
  auto it = cases.find(view);
  if (it != cases.end()) return it->second;
  Case c;
  c.camera = viewCamera(view, 256, 256);
  c.thin = shortStyle(2.f);
  c.full = shortStyle(25.f);
  c.mask = silhouette(c.full, c.camera);
  return cases.emplace(view, std::move(c)).first->second;
}

void checkInvariants(const Hairstyle& before, const Hairstyle& after) {
  ASSERT_EQ(after.strandCount(), before.strandCount());
  ASSERT_EQ(after.pointCount(), before.pointCount());
  ASSERT_EQ(after.offsets(), before.offsets());
  std::size_t entered = 0;
  for (std::size_t i = 0; i < after.pointCount(); ++i)
    entered += defaultHeadSdf(before.points()[i]) >= 0.f && defaultHeadSdf(after.points()[i]) < 0.f;
  EXPECT_EQ(entered, 0u);
  for (std::size_t s = 0; s < after.strandCount(); ++s) {
    ASSERT_EQ(after.root(s), before.root(s)) << "strand " << s;
    const float l0 = before.strandLength(s), l1 = after.strandLength(s);
    ASSERT_NEAR(l1, l0, 0.02f * l0 + 0.5f) << "strand " << s;
  }
}

}  // namespace

TEST(SilhouetteVolumeFit, ThinStyleGrowsToTheMaskFrontAndSide) {
  for (const std::string view : {"front", "right"}) {
    const Case& c = fitCase(view);
    SilhouetteVolumeFitStats st;
    const auto t0 = std::chrono::steady_clock::now();
    const Hairstyle fit = fitVolumeToSilhouette(c.thin, c.mask, c.camera, defaultHead(), {}, &st);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double before = maskIoU(silhouette(c.thin, c.camera), c.mask);
    const double after = maskIoU(silhouette(fit, c.camera), c.mask);
    std::printf("%s: rendered silhouette IoU %.3f -> %.3f (rasterised %.3f -> %.3f); %zu sectors expanded, mean %.1f "
                "max %.1f mm; %zu points moved, %zu pushed out; %.3f s\n",
                view.c_str(), before, after, st.silhouetteIoUBefore, st.silhouetteIoUAfter, st.sectorsExpanded,
                st.meanOffsetMm, st.maxOffsetMm, st.movedPoints, st.pushedOut, secs);
    checkInvariants(c.thin, fit);
    // Measured (700 strands, 256 px): front 0.406 -> 0.842, right profile 0.707 -> 0.794 (the
    // profile's remaining misses are gaps inside the silhouette, which moving outward cannot fill).
    EXPECT_GT(after, before + (view == "front" ? 0.3 : 0.06)) << view;
    EXPECT_GT(after, 0.77) << view;
    EXPECT_GT(st.silhouetteIoUAfter, st.silhouetteIoUBefore);
    // The volume added is of the order of the difference (25 - 2 mm lift), never beyond the cap.
    EXPECT_GT(st.maxOffsetMm, 8.f);
    EXPECT_LE(st.maxOffsetMm, SilhouetteVolumeFitOptions{}.maxOffsetMm + 1e-3f);
    // Smooth over neighbouring sectors.
    const auto& o = st.sectorOffsetMm;
    for (std::size_t k = 0; k < o.size(); ++k) EXPECT_LT(std::abs(o[k] - o[(k + 1) % o.size()]), 3.f) << k;
  }
}

TEST(SilhouetteVolumeFit, StyleFittedToItsOwnMaskHardlyMoves) {
  const Case& c = fitCase("front");
  SilhouetteVolumeFitStats st;
  const Hairstyle fit = fitVolumeToSilhouette(c.full, c.mask, c.camera, defaultHead(), {}, &st);
  checkInvariants(c.full, fit);
  double sum = 0;
  for (std::size_t i = 0; i < fit.pointCount(); ++i) sum += (fit.points()[i] - c.full.points()[i]).norm();
  EXPECT_LT(sum / double(fit.pointCount()), 0.5);
  EXPECT_LT(st.maxOffsetMm, 3.f);
}

TEST(SilhouetteVolumeFit, SwitchedOffOrEmptyCasesAndBadMask) {
  const Case& c = fitCase("front");
  SilhouetteVolumeFitOptions o;
  o.iterations = 1;
  Hairstyle a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = fitVolumeToSilhouette(c.thin, c.mask, c.camera, defaultHead(), o);
  }
  b = fitVolumeToSilhouette(c.thin, c.mask, c.camera, defaultHead(), o);
  EXPECT_EQ(a.points(), b.points());
  EXPECT_TRUE(fitVolumeToSilhouette(Hairstyle{}, c.mask, c.camera, defaultHead(), o).empty());
  Photo small = Photo::blank(100, 100, 1, 255);
  EXPECT_THROW(fitVolumeToSilhouette(c.thin, small, c.camera, defaultHead(), o), InputError);
  EXPECT_THROW(fitVolumeToSilhouette(c.thin, Photo::blank(256, 256, 1, 0), c.camera, defaultHead(), o), InputError);
}
