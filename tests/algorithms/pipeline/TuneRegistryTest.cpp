// The chapters' option registries (capture, single view, braid, volume, regrow, polystrips): every
// key binds its own field (setting one key changes that key's value and no other's), the defaults
// are the Options' own, named keys reach the intended fields, and the capture registry keeps every
// key of the former hand-kept --tune table.
#include "algorithms/braid/BraidOptionRegistry.h"
#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/capture/CaptureOptionRegistry.h"
#include "algorithms/capture/CapturePipeline.h"
#include "algorithms/common/OptionRegistry.h"
#include "algorithms/polystrip/PolystripExport.h"
#include "algorithms/polystrip/PolystripOptionRegistry.h"
#include "algorithms/polystrip/PolystripPatching.h"
#include "algorithms/polystrip/Polystrips.h"
#include "algorithms/singleview/SingleViewOptionRegistry.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/common/HairVolume.h"
#include "algorithms/volume/Regrow.h"
#include "algorithms/volume/VolumeOptionRegistry.h"
#include "model/Error.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

using namespace hairdig;

namespace {

// A valid value of `e` other than its default, as text (nullopt when the range holds one value).
std::optional<std::string> otherValue(const OptionEntry& e) {
  if (e.type == OptionType::Bool) return e.defaultText == "true" ? "false" : "true";
  if (e.type == OptionType::Enum) {
    for (const auto& n : e.enumNames)
      if (n != e.defaultText) return n;
    return std::nullopt;
  }
  const bool integral = e.type == OptionType::Int || e.type == OptionType::Size;
  const double d = std::stod(e.defaultText);
  const double lo = std::isinf(e.range.min) ? -1e6 : e.range.min, hi = std::isinf(e.range.max) ? 1e6 : e.range.max;
  for (double c : {d + 1, d - 1, d * 0.5, 0.5 * (lo + hi), lo, hi, std::floor(0.5 * (lo + hi))}) {
    if (c == d || !e.range.contains(c) || (integral && c != std::floor(c)) || (e.type == OptionType::Size && c < 0))
      continue;
    if (e.type == OptionType::Float && float(c) == float(d)) continue;
    if (integral) return std::to_string(static_cast<long long>(c));
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, c).ptr);
  }
  return std::nullopt;
}

std::vector<std::string> defaultsOf(const OptionRegistry& r) {
  std::vector<std::string> d;
  for (const auto& e : r.entries()) d.push_back(e.defaultText);
  return d;
}

// For every key: on fresh Options, set it to another valid value; a registry built afterwards on
// the same Options (its defaults = the fields now) differs from the untouched defaults in exactly
// that key, and reads the value back.
template <class... Options>
void expectEveryKeyBindsItsOwnField(void (*reg)(OptionRegistry&, Options&...), std::size_t minKeys) {
  std::tuple<Options...> pristine;
  OptionRegistry base;
  std::apply([&](auto&... o) { reg(base, o...); }, pristine);
  ASSERT_GE(base.size(), minKeys);
  const std::vector<std::string> before = defaultsOf(base);
  for (std::size_t k = 0; k < base.size(); ++k) {
    const OptionEntry& e = base.entries()[k];
    const auto value = otherValue(e);
    if (!value) continue;
    std::tuple<Options...> opts;
    OptionRegistry r;
    std::apply([&](auto&... o) { reg(r, o...); }, opts);
    ASSERT_NO_THROW(r.set(e.key, *value)) << e.key << "=" << *value;
    OptionRegistry after;
    std::apply([&](auto&... o) { reg(after, o...); }, opts);
    const std::vector<std::string> now = defaultsOf(after);
    for (std::size_t j = 0; j < now.size(); ++j)
      EXPECT_EQ(now[j] != before[j], j == k) << "set " << e.key << "=" << *value << ", key " << base.entries()[j].key
                                            << ": " << before[j] << " -> " << now[j];
  }
}

std::string defaultOf(const OptionRegistry& r, const std::string& key) {
  for (const auto& e : r.entries())
    if (e.key == key) return e.defaultText;
  ADD_FAILURE() << "no key " << key;
  return "";
}

}  // namespace

TEST(TuneRegistry, EveryCaptureKeyBindsItsOwnField) { expectEveryKeyBindsItsOwnField(registerCaptureOptions, 180); }
TEST(TuneRegistry, EverySingleViewKeyBindsItsOwnField) {
  expectEveryKeyBindsItsOwnField(registerSingleViewOptions, 140);
}
TEST(TuneRegistry, EveryBraidKeyBindsItsOwnField) { expectEveryKeyBindsItsOwnField(registerBraidOptions, 70); }
TEST(TuneRegistry, EveryVolumeAndRegrowKeyBindsItsOwnField) {
  expectEveryKeyBindsItsOwnField(registerHairVolumeOptions, 8);
  expectEveryKeyBindsItsOwnField(registerRegrowOptions, 14);
}
TEST(TuneRegistry, EveryPolystripKeyBindsItsOwnField) { expectEveryKeyBindsItsOwnField(registerPolystripOptions, 30); }

TEST(TuneRegistry, DefaultsAreTheOptionsDefaults) {
  {
    CaptureOptions o;
    OptionRegistry r;
    registerCaptureOptions(r, o);
    const CaptureOptions d;
    EXPECT_EQ(defaultOf(r, "voting.errorThreshold"), "10");
    EXPECT_EQ(std::stof(defaultOf(r, "voting.memberThreshold")), d.voting.memberThreshold);
    EXPECT_EQ(std::stoul(defaultOf(r, "synthesis.strandCount")), d.synthesis.strandCount);
    EXPECT_EQ(std::stof(defaultOf(r, "synthesis.helical.minObservedShare")), d.synthesis.helical.minObservedShare);
    EXPECT_EQ(std::stof(defaultOf(r, "headFit.trimFraction")), d.headFit.trimFraction);
    EXPECT_EQ(defaultOf(r, "synthesis.finalStrands"), "from-scalp");
    EXPECT_EQ(defaultOf(r, "synthesis.coverExtendUncurledTips"), "false");
  }
  {
    SingleViewOptions o;
    OptionRegistry r;
    registerSingleViewOptions(r, o);
    const SingleViewOptions d;
    EXPECT_EQ(defaultOf(r, "strands"), std::to_string(d.strands));
    EXPECT_EQ(std::stof(defaultOf(r, "retrieval.coverageWeight")), d.retrieval.coverageWeight);
    EXPECT_EQ(std::stod(defaultOf(r, "frontAlignment.alpha1")), 30.0);   // not the deformation's 10
    EXPECT_EQ(std::stod(defaultOf(r, "deformation.alpha1")), d.deformation.alpha1);
    EXPECT_EQ(std::stof(defaultOf(r, "frontOrientation.chromaWeight")), 3.f);
    EXPECT_EQ(std::stof(defaultOf(r, "orientation.chromaWeight")), d.orientation.chromaWeight);
    EXPECT_EQ(std::stod(defaultOf(r, "shapes.helix.depthWeight")), 0.5);
    EXPECT_EQ(std::stod(defaultOf(r, "alignment.eyeMidpointMm.z")), d.alignment.eyeMidpointMm.z());
    EXPECT_EQ(defaultOf(r, "cutting.seed"), "11");
  }
  {
    BraidOptions o;
    OptionRegistry r;
    registerBraidOptions(r, o);
    EXPECT_EQ(defaultOf(r, "fit.starts"), "100");
    EXPECT_EQ(defaultOf(r, "strands.grow.maxTurnDeg"), "50");   // BraidStrandOptions::defaultGrow, not 40
    EXPECT_EQ(defaultOf(r, "strands.grow.resampleTo"), "0");
  }
  {
    HairVolumeOptions v;
    OptionRegistry r;
    registerHairVolumeOptions(r, v);
    EXPECT_EQ(defaultOf(r, "resolution.y"), "192");
    RegrowOptions g;
    OptionRegistry rg;
    registerRegrowOptions(rg, g);
    EXPECT_EQ(std::stof(defaultOf(rg, "rootLiftMm")), g.rootLiftMm);
    EXPECT_EQ(defaultOf(rg, "grower.resampleTo"), "100");
  }
  {
    PolystripOptions s;
    PatchOptions p;
    PolystripAtlasOptions a;
    OptionRegistry r;
    registerPolystripOptions(r, s, p, a);
    EXPECT_EQ(defaultOf(r, "patch.k"), "6");
    EXPECT_EQ(defaultOf(r, "atlas.mediumLengthMm"), "250");
    EXPECT_EQ(defaultOf(r, "strips.surfaceResolution.y"), "96");
  }
}

TEST(TuneRegistry, NamedKeysReachTheIntendedFields) {
  CaptureOptions c;
  OptionRegistry rc;
  registerCaptureOptions(rc, c);
  rc.applyAll({"synthesis.helical.trimUnobservedTips=off", "cover.maxTurnDeg=40", "voting.screenKeep=9",
               "synthesis.finalStrands=across-wisps", "orientation.map.sigma=2.5", "headFit.iterations=12",
               "selection.thinning.phiStride=3"});
  EXPECT_FALSE(c.synthesis.helical.trimUnobservedTips);
  EXPECT_EQ(c.cover.maxTurnDeg, 40.f);
  EXPECT_EQ(c.voting.screenKeep, 9);
  EXPECT_EQ(c.synthesis.finalStrands, FinalStrands::AcrossWisps);
  EXPECT_EQ(c.orientation.map.sigma, 2.5f);
  EXPECT_EQ(c.headFit.iterations, 12);
  EXPECT_EQ(c.selection.thinning.phiStride, 3);

  SingleViewOptions s;
  OptionRegistry rs;
  registerSingleViewOptions(rs, s);
  rs.applyAll({"retrieval.coverageWeight=10", "combination.dataWeight=2", "frontAlignment.iterations=5",
               "growth.stepMm=0.5", "shapes.helix.segments=3", "depth.minGainPx=4", "mask.bandPx=12", "cut=false"});
  EXPECT_EQ(s.retrieval.coverageWeight, 10.f);
  EXPECT_EQ(s.combination.dataWeight, 2.0);
  EXPECT_EQ(s.frontAlignment.iterations, 5);
  EXPECT_EQ(s.deformation.iterations, 100);
  EXPECT_EQ(s.growth.stepMm, 0.5f);
  EXPECT_EQ(s.shapes.helix.segments, 3);
  EXPECT_EQ(s.depth.minGainPx, 4);
  EXPECT_EQ(s.mask.bandPx, 12);
  EXPECT_FALSE(s.cut);

  BraidOptions b;
  OptionRegistry rb;
  registerBraidOptions(rb, b);
  rb.applyAll({"structure.expansion.maxCycles=2", "strands.grow.stepMm=0.5", "fit.alpha=50"});
  EXPECT_EQ(b.structure.expansion.maxCycles, 2);
  EXPECT_EQ(b.strands.grow.stepMm, 0.5f);
  EXPECT_EQ(b.fit.alpha, 50.f);

  PolystripOptions ps;
  PatchOptions pp;
  PolystripAtlasOptions pa;
  OptionRegistry rp;
  registerPolystripOptions(rp, ps, pp, pa);
  rp.applyAll({"strips.maxHalfWidthMm=9", "patch.views=4", "atlas.narrowWidthMm=5"});
  EXPECT_EQ(ps.maxHalfWidthMm, 9.f);
  EXPECT_EQ(pp.views, 4);
  EXPECT_EQ(pa.widthBinsMm[0], 5.f);
}

// The keys of the hand-kept table `capture --tune` had before the registry: scripts use them.
TEST(TuneRegistry, CaptureKeepsTheFormerTuneKeys) {
  const char* former[] = {
      "segmentation.minCoherence", "segmentation.minAxialCoherence", "segmentation.axialConeDeg",
      "segmentation.coherenceRadiusMm", "segmentation.neighbourRadiusMm", "segmentation.minNeighbours",
      "segmentation.maxHeadDistanceMm", "cover.fieldVoxelMm", "cover.pointFieldVoxelMm", "cover.pointFieldSigmaMm",
      "cover.occupancyRadiusMm", "cover.seedSpacingMm", "cover.stepMm", "cover.maxLengthMm", "cover.minLengthMm",
      "cover.maxTurnDeg", "cover.maxMeanDistanceMm", "voting.icpIterations", "voting.screenKeep", "voting.bandwidth",
      "synthesis.fieldVoxelMm", "synthesis.unclusteredFieldWeight", "synthesis.pointFieldWeight",
      "synthesis.wispFieldWeight", "synthesis.volumeRadiusMm", "synthesis.fillDepthMm", "synthesis.growStepMm",
      "synthesis.maxTurnDeg", "synthesis.outputSpacingMm", "synthesis.coverStrandShare", "synthesis.coverJoinMm",
      "synthesis.coverJoinDeg", "synthesis.helical.radiusScale", "synthesis.helical.periodScale",
      "synthesis.helical.observedMm", "synthesis.helical.rampMm", "synthesis.helical.junctionFadeTurns",
      "synthesis.helical.coverPull", "synthesis.helical.minFittedShare", "synthesis.helical.minHandedness",
      "synthesis.helical.axisVoxelMm", "synthesis.helical.axisTurnDeg", "synthesis.helical.axisMaxDensity",
      "synthesis.helical.observedMaxDeg", "synthesis.helical.minObservedShare", "synthesis.coverExtendTips",
      "synthesis.coverExtendUncurledTips", "synthesis.helical.trimUnobservedTips"};
  CaptureOptions o;
  OptionRegistry r;
  registerCaptureOptions(r, o);
  for (const char* k : former) EXPECT_TRUE(r.contains(k)) << k;
}
