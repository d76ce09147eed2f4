// End-to-end checks of the beyond-thesis example databases: `simulate-db --curvature-max` simulates
// and caches the extra rest curvatures (0.07.. /mm, 3 stiffnesses each) next to the thesis' 18, and
// `capture --db-set extended` is what makes their names valid for --db (the thesis set rejects them
// before any database work).
#include "algorithms/common/Random.h"
#include "io/PointCloudPly.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using namespace hairdig;

namespace {

class ExtendedDbCli : public test::CliFixture {
 protected:
  ExtendedDbCli() : CliFixture("hairdig-extdb") {}
};

}  // namespace

TEST_F(ExtendedDbCli, CurvatureMaxAddsTheTighterDatabases) {
  const std::string small = " --phi-samples 2 --length-samples 1 --cache cache";
  auto r = run("simulate-db --curvature-max 0.08" + small);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("24 example databases"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("24 simulated"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(path("cache/examples_c0.08_k2.0.hdb")));
  EXPECT_FALSE(fs::exists(path("cache/examples_c0.09_k1.0.hdb")));
  // The default is the thesis' 18, all cached now.
  r = run("simulate-db" + small);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("18 example databases in cache: 18 loaded"), std::string::npos) << r.out;
  EXPECT_EQ(run("simulate-db --curvature-max 0.5" + small).code, 2);
}

TEST_F(ExtendedDbCli, ThesisSetRejectsExtendedNamesBeforeDatabaseWork) {
  PointCloud c;
  Rng rng = itemRng(4, 0);
  for (int i = 0; i < 3000; ++i) {
    const float a = uniform(rng, 0.f, 6.2832f), b = uniform(rng, -1.f, 1.f);
    c.positions.emplace_back(110 * std::sqrt(1 - b * b) * std::cos(a), 110 * b, 110 * std::sqrt(1 - b * b) * std::sin(a));
    c.orientations.emplace_back(0.f, 1.f, 0.f);
  }
  writePointCloudPly(path("c.ply").string(), c);
  auto r = run("capture --cloud c.ply --out o.data --no-head-fit --cache cache --db c0.11_k1.0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown database 'c0.11_k1.0'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("cache")));
  r = run("capture --cloud c.ply --out o.data --no-head-fit --cache cache --db-set wide");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--db-set"), std::string::npos) << r.err;
}
