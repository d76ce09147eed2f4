#include "algorithms/capture/ScalpGrowthBaseline.h"

#include "algorithms/common/StrandMetrics.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/VirtualScanner.h"
#include "model/Error.h"

#include <gtest/gtest.h>

using namespace hairdig;

// On a clean scan of straight long hair, strands grown from the scalp through the scan's field
// are rooted, stay out of the head and mostly lie on the truth.
TEST(ScalpGrowthBaseline, GrowsRootedStrandsThatFollowTheScan) {
  NullProgress progress;
  HairstyleSynthOptions ho;
  ho.preset = "straight-long";
  ho.strands = 800;
  const Hairstyle truth = synthesizeHairstyle(defaultHead(), ho, progress);
  VirtualScanOptions so;
  so.outlierFraction = 0.f;
  const VirtualScan scan = synthesizeScan(truth, defaultHead(), so, progress);
  std::vector<std::uint8_t> isHair(scan.cloud.size());
  for (std::size_t i = 0; i < isHair.size(); ++i) isHair[i] = scan.cloud.labels[i] == 0;
  ScalpBaselineOptions o;
  o.strands = 800;
  const Hairstyle grown = growBaselineFromScalp(scan.cloud, isHair, defaultHead(), o, progress);
  ASSERT_GT(grown.strandCount(), 640u);
  EvalOptions eo;
  eo.head = &defaultHead();
  eo.thresholds = {{4.f, 40.f}};
  const EvalResult r = evaluateStrands(grown, truth, eo, progress);
  EXPECT_GT(r.rootedFraction, 0.95);
  EXPECT_LT(r.insideHeadFraction, 0.01);
  EXPECT_GT(r.thresholds[0].precision, 0.5);
}

TEST(ScalpGrowthBaseline, RejectsACloudWithoutHairOrientations) {
  PointCloud cloud;
  cloud.positions.assign(10, Vec3f(0, 100, 0));
  NullProgress progress;
  EXPECT_THROW(growBaselineFromScalp(cloud, std::vector<std::uint8_t>(10, 1), defaultHead(), {}, progress), InputError);
}
