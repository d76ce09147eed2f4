// Braid capture on braids of the second generator (Figure8BraidSynthesizer, issue 27 item 6)
// and, for comparison, of `synth braid`: per case the best type, coverage, centerline error and
// time. Not a test: run by hand (see docs/experiments.md, "Braid (chapter 4)").
//   HAIRDIG_BRAID_CASES="0 3"         only these cases (indices of the table below)
//   HAIRDIG_BRAID_OPT="fit.starts=60"   any `hairdig braid --tune` keys, space-separated
//   HAIRDIG_BRAID_STRANDS=1           also synthesise strands (the full `hairdig braid` run)
#include "algorithms/braid/BraidEvaluation.h"
#include "algorithms/braid/BraidOptionRegistry.h"
#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/common/OptionRegistry.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/BraidSynthesizer.h"
#include "algorithms/synth/Figure8BraidSynthesizer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace hairdig;

namespace {

struct Case {
  std::string name;
  std::function<BraidSynthResult()> make;
};

BraidSynthResult fig8(const std::function<void(Figure8BraidOptions&)>& edit, std::uint64_t seed = 1) {
  Figure8BraidOptions o;
  o.seed = seed;
  edit(o);
  NullProgress np;
  return synthesizeFigure8Braid(defaultHead(), o, np);
}

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"fig8 default (P52, bend 0.6)", [] { return fig8([](auto&) {}); }});
  c.push_back({"fig8 P45", [] { return fig8([](auto& o) { o.periodMm = o.periodEndMm = 45.f; }, 2); }});
  c.push_back({"fig8 P60", [] { return fig8([](auto& o) { o.periodMm = o.periodEndMm = 60.f; }, 3); }});
  c.push_back({"fig8 P45->60", [] { return fig8([](auto& o) { o.periodMm = 45.f; o.periodEndMm = 60.f; }, 4); }});
  c.push_back({"fig8 bend 1.0", [] { return fig8([](auto& o) { o.bend = 1.f; }, 5); }});
  c.push_back({"fig8 tight (a 11, b 4.5)", [] { return fig8([](auto& o) { o.halfWidthMm = 11.f; o.depthMm = 4.5f; }, 6); }});
  c.push_back({"fig8 loose (a 15, b 6.5)", [] { return fig8([](auto& o) { o.halfWidthMm = 15.f; o.depthMm = 6.5f; }, 7); }});
  c.push_back({"fig8 flat strands (aspect 0.6)", [] { return fig8([](auto& o) { o.fibreAspect = 0.6f; }, 8); }});
  c.push_back({"fig8 skew 0.3", [] { return fig8([](auto& o) { o.skew = 0.3f; }, 9); }});
  c.push_back({"fig8 loose fibres 300", [] { return fig8([](auto& o) { o.looseFibres = 300; }, 10); }});
  c.push_back({"fig8 occluded 30 mm", [] { return fig8([](auto& o) { o.occlusionMm = 30.f; }, 11); }});
  c.push_back({"fig8 visible-depth z line", [] { return fig8([](auto& o) { o.visibleThicknessLine = true; }, 12); }});
  c.push_back({"fig8 P45->60 bend 1 loose 300", [] {
                 return fig8([](auto& o) { o.periodMm = 45.f; o.periodEndMm = 60.f; o.bend = 1.f; o.looseFibres = 300; }, 13);
               }});
  c.push_back({"synth braid three-strand", [] {
                 BraidSynthOptions o;
                 NullProgress np;
                 return synthesizeBraid(defaultHead(), o, np);
               }});
  return c;
}

// The mean offset (predicted - truth) of the nearest predicted centerline vertex over the truth
// vertices, in world coordinates (mm): a bias toward the scanner shows in z.
Eigen::Vector3f meanOffset(const BraidCurveSet& truth, const BraidCurveSet& pred) {
  std::vector<Eigen::Vector3f> pv;
  for (const auto& b : pred.braids)
    for (const auto& c : b.centerlines) pv.insert(pv.end(), c.begin(), c.end());
  if (pv.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (const auto& b : truth.braids)
    for (const auto& c : b.centerlines)
      for (const auto& p : c) {
        std::size_t best = 0;
        for (std::size_t k = 1; k < pv.size(); ++k)
          if ((pv[k] - p).squaredNorm() < (pv[best] - p).squaredNorm()) best = k;
        sum += (pv[best] - p).cast<double>();
        ++n;
      }
  return (sum / double(n)).cast<float>();
}

bool wanted(std::size_t i) {
  const char* e = std::getenv("HAIRDIG_BRAID_CASES");
  if (!e) return true;
  std::istringstream in(e);
  std::size_t k;
  while (in >> k)
    if (k == i) return true;
  return false;
}

}  // namespace

TEST(Figure8BraidAccuracy, Table) {
  const auto all = cases();
  std::printf("%-34s %-16s %8s %8s %8s %8s %7s\n", "case", "type", "points", "t2p", "p2t", "mean", "cover");
  double sum = 0, worst = 0;
  int n = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!wanted(i)) continue;
    const BraidSynthResult s = all[i].make();
    BraidOptions opt;
    opt.synthesizeStrands = std::getenv("HAIRDIG_BRAID_STRANDS") != nullptr;
    if (const char* e = std::getenv("HAIRDIG_BRAID_OPT")) {
      OptionRegistry reg;
      registerBraidOptions(reg, opt);
      std::istringstream in(e);
      std::string kv;
      while (in >> kv) reg.apply(kv);
    }
    BraidInputs in;
    in.scan = s.hairCloud;
    in.scaleLines = s.scaleLines;
    NullProgress np;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const BraidResult r = runBraidCapture(in, opt, np);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const CenterlineError ce = centerlineError(s.truth, r.structure.curves);
      const Eigen::Vector3f off = meanOffset(s.truth, r.structure.curves);
      std::printf("%2zu %-31s %-16s %8zu %8.2f %8.2f %8.2f %7.3f  %.1f s  braids %zu  scale x%.2f  offset (%.2f %.2f %.2f)\n",
                  i, all[i].name.c_str(), r.bestType.c_str(), in.scan.size(), double(ce.truthToPred),
                  double(ce.predToTruth), double(ce.mean), double(ce.coverage), sec, r.structure.curves.braids.size(),
                  double(r.scaleCorrection), double(off.x()), double(off.y()), double(off.z()));
      sum += ce.mean;
      worst = std::max(worst, double(ce.mean));
      ++n;
    } catch (const std::exception& e) {
      std::printf("%2zu %-31s FAILED: %s\n", i, all[i].name.c_str(), e.what());
    }
    std::fflush(stdout);
  }
  if (n > 0) std::printf("mean centerline error %.2f mm over %d cases, worst %.2f mm\n", sum / n, n, worst);
}
