// End-to-end checks of `--tune KEY=VALUE` and `--tune-list` on the commands that run Options: a
// wrong key or value exits 2 before any input is read (naming the keys, or the type and range);
// --tune-list prints every key with its default and exits 0 without the required options; a tune
// overrides the command's own flag (volume: --res, then resolution.x).
#include "io/StrandIO.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <string>

using namespace hairdig;

namespace {

class TuneCli : public test::CliFixture {
 protected:
  TuneCli() : CliFixture("hairdig-tunecli") {}
  // An existing (empty) file for the commands' ExistingFile checks: --tune is checked first.
  std::string dummy(const std::string& name) {
    std::ofstream(path(name)) << "";
    return name;
  }
  // The line of `key` in a --tune-list table.
  static std::string lineOf(const std::string& table, const std::string& key) {
    std::istringstream in(table);
    for (std::string l; std::getline(in, l);)
      if (l.rfind(key + " ", 0) == 0) return l;
    return "";
  }
};

}  // namespace

TEST_F(TuneCli, AWrongKeyExitsTwoAndNamesTheKeys) {
  const std::string cloud = dummy("cloud.ply");
  test::CliResult r = run("capture --cloud " + cloud + " --out o.data --tune bogus=1");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("unknown key 'bogus'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nearest: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'hairdig capture --tune-list' lists all"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("o.data")));
  // A key in a known section lists that section's keys.
  r = run("capture --cloud " + cloud + " --out o.data --tune synthesis.helical.nonsense=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("synthesis.helical.minObservedShare"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("synthesis.helical.trimUnobservedTips"), std::string::npos) << r.err;
  // A key without its section is found.
  r = run("single-view --photo " + dummy("p.png") + " --out o --tune coverageWeight=4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nearest: retrieval.coverageWeight"), std::string::npos) << r.err;
  r = run("capture --cloud " + cloud + " --out o.data --tune voting.bandwidth");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is not KEY=VALUE"), std::string::npos) << r.err;
}

TEST_F(TuneCli, ABadValueExitsTwoAndNamesTheTypeAndRange) {
  test::CliResult r = run("single-view --photo " + dummy("p.png") + " --out o --tune retrieval.coverageCellPx=2.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("retrieval.coverageCellPx expects an int in [1, 4096], got '2.5'"), std::string::npos) << r.err;
  r = run("braid --scan " + dummy("s.ply") + " --scale-lines " + dummy("l.json") + " --out o --tune fit.starts=0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("fit.starts expects an int in [1, 10000]"), std::string::npos) << r.err;
  r = run("volume --in " + dummy("h.hair") + " --out v.vdb --tune fillCavities=maybe");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("fillCavities expects a bool"), std::string::npos) << r.err;
  r = run("polystrips --in " + dummy("h.hair") + " --out s.obj --tune strips.maxHalfWidthMm=nan");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("strips.maxHalfWidthMm expects a finite float in (0, inf)"), std::string::npos) << r.err;
  r = run("regrow --in " + dummy("v.vdb") + " --out o.hair --tune grower.resampleTo=-3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("grower.resampleTo expects a size_t"), std::string::npos) << r.err;
  r = run("capture --cloud " + dummy("c.ply") + " --out o.data --tune synthesis.finalStrands=sideways");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("one of from-scalp, across-wisps"), std::string::npos) << r.err;
}

TEST_F(TuneCli, TuneListPrintsKeysWithDefaultsAndExitsZero) {
  test::CliResult r = run("single-view --tune-list");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("KEY"), std::string::npos);
  std::string l = lineOf(r.out, "retrieval.coverageWeight");
  EXPECT_NE(l.find(" float "), std::string::npos) << l;
  EXPECT_NE(l.find(" 3 "), std::string::npos) << l;
  l = lineOf(r.out, "strands");
  EXPECT_NE(l.find(" size_t "), std::string::npos) << l;
  EXPECT_NE(l.find(" 10000 "), std::string::npos) << l;
  EXPECT_NE(lineOf(r.out, "cut").find(" bool "), std::string::npos);
  // Every command with Options has a table; the capture one includes the enum.
  for (const char* cmd : {"braid", "volume", "regrow", "polystrips", "capture"}) {
    r = run(std::string(cmd) + " --tune-list");
    EXPECT_EQ(r.code, 0) << cmd << ": " << r.err;
    EXPECT_NE(r.out.find(std::string("hairdig ") + cmd + ": "), std::string::npos) << r.out;
  }
  EXPECT_NE(lineOf(r.out, "synthesis.finalStrands").find("from-scalp|across-wisps"), std::string::npos);
  EXPECT_NE(lineOf(r.out, "voting.errorThreshold").find(" 10 "), std::string::npos);
}

TEST_F(TuneCli, ATuneOverridesTheCommandsOwnFlag) {
  synthHairstyle("h.hair", "straight-long", 60);
  const test::CliResult r = run("--report rep.json volume --in h.hair --out v.vdb --res 16,24,16 --tune resolution.x=20 "
                                "--tune resolution.z=18");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(test::slurp(path("rep.json")));
  bool found = false;
  for (const auto& s : report["stages"])
    if (s["name"] == "volume") {
      found = true;
      EXPECT_EQ(s["resolution"], nlohmann::json::array({20, 24, 18})) << s.dump();
    }
  EXPECT_TRUE(found) << report.dump();
}
