// End-to-end checks of the braid summary (`hairdig braid`): summary.json reports the scale
// correction and the braid evidence ratio of the chosen patches, and an empty database is a clear
// input error (exit 2).
#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

using namespace hairdig;

namespace {

class BraidTargetsCli : public test::CliFixture {
 protected:
  BraidTargetsCli() : CliFixture("hairdig-braid-targets") {}
};

TEST_F(BraidTargetsCli, SummaryHasScaleCorrectionAndEvidenceRatio) {
  test::CliResult r = run("synth braid --type four-strand --length 120 --strands 800 --seed 4 --out s");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("braid --scan s/scan.ply --scale-lines s/lines.json --types four-strand --starts 24 --no-strands "
          "--scale-factor 1.2 --out o");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(test::slurp(path("o/summary.json")));
  ASSERT_TRUE(summary.contains("scale_correction"));
  const double corr = summary["scale_correction"].get<double>();
  // The estimate is 20 % too large: the calibration can only keep it or shrink it.
  EXPECT_GT(corr, 0.7);
  EXPECT_LE(corr, 1.0);
  ASSERT_TRUE(summary.contains("evidence_ratio"));
  const auto& ev = summary["evidence_ratio"];
  EXPECT_GT(ev["max"].get<double>(), 0.0);
  EXPECT_LE(ev["mean"].get<double>(), ev["max"].get<double>());
  // Every chosen patch passed the no-braid test.
  EXPECT_LE(ev["max"].get<double>(), ev["limit"].get<double>());
  EXPECT_GT(summary["measured_scale_mm"]["width"].get<double>(), 10.0);

  r = run("braid --scan s/scan.ply --scale-lines s/lines.json --types none --out o2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("patch database is empty"), std::string::npos) << r.err;
}

}  // namespace
