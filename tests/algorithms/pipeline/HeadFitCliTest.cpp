// `hairdig capture` reports the head fit's quality: a warning naming --head / --no-head-fit (and,
// with --strict, exit 2) on a scan of a head unlike the default one, quiet on the default head;
// the quality lands in --report's "head fit" stage. `--db sketch:guides.json` (a strokes file
// without example strokes, read after the head stages) stops each run right after them, so no
// example database is loaded.
#include "CliTestUtil.h"
#include "io/HeadIO.h"
#include "io/MeshIO.h"
#include "support/EllipsoidHead.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace hairdig {
namespace {

using test::CliFixture;
using test::CliResult;

class HeadFitCli : public CliFixture {
 protected:
  HeadFitCli() : CliFixture("hairdig-headfit") {}
  nlohmann::json headStage(const std::string& report, const std::string& name) {
    const auto j = nlohmann::json::parse(test::slurp(path(report)));
    for (const auto& s : j["stages"])
      if (s["name"] == name) return s;
    ADD_FAILURE() << "no stage " << name << " in " << j.dump();
    return {};
  }
};

TEST_F(HeadFitCli, WarnsOnAHeadUnlikeTheDefaultAndStaysQuietOnTheDefault) {
  const HeadModel ellipsoid = test::ellipsoidHead();
  writeMesh(path("ellipsoid.obj").string(), ellipsoid.mesh);
  writeScalpVertexList(path("ellipsoid_scalp.txt").string(), ellipsoid);
  {
    std::ofstream f(path("guides.json"));
    f << R"({"format":"hairdig-strokes","version":1,"strokes":[{"kind":"guide","points":[[10,10],[40,60]]}]})" << "\n";
  }
  const std::string scanOpts = " --spacing 3";
  ASSERT_EQ(run("synth hairstyle --preset straight-short --strands 1500 --samples 40 --head ellipsoid.obj "
                "--scalp ellipsoid_scalp.txt --out e.hair").code, 0);
  ASSERT_EQ(run("synth scan --hairstyle e.hair --head ellipsoid.obj --scalp ellipsoid_scalp.txt --out e.ply" + scanOpts).code, 0);
  synthHairstyle("d.hair", "straight-short", 1500);
  ASSERT_EQ(run("synth scan --hairstyle d.hair --out d.ply" + scanOpts).code, 0);

  // The ellipsoid scan: a warning naming --head and --no-head-fit, "doubtful" in the report.
  CliResult r = run("capture --cloud e.ply --out o.hair --db sketch:guides.json --report e.json");
  EXPECT_EQ(r.code, 2);   // from --db sketch:guides.json (no example stroke), after the head fit
  EXPECT_NE(r.err.find("head fit doubtful"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--head MESH"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--no-head-fit"), std::string::npos) << r.err;
  nlohmann::json s = headStage("e.json", "head fit");
  EXPECT_EQ(s["quality"], "doubtful");
  EXPECT_LT(s["inlier_share"].get<double>(), 0.6);
  // --strict: the head fit itself stops the run (exit 2, before the databases).
  r = run("capture --cloud e.ply --out o.hair --db sketch:guides.json --strict");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("(--strict)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("guides.json"), std::string::npos) << r.err;   // stopped at the head fit

  // The default head's own scan: no warning, "ok", even with --strict.
  r = run("capture --cloud d.ply --out o.hair --db sketch:guides.json --strict --report d.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.find("doubtful"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("guides.json"), std::string::npos) << r.err;   // went on past the head fit
  s = headStage("d.json", "head fit");
  EXPECT_EQ(s["quality"], "ok");
  EXPECT_GT(s["inlier_share"].get<double>(), 0.75);

  // The ellipsoid given as --head on its own scan is taken as placed and checked: fine.
  r = run("capture --cloud e.ply --out o.hair --head ellipsoid.obj --scalp ellipsoid_scalp.txt --db sketch:guides.json --strict "
          "--report h.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.find("doubtful"), std::string::npos) << r.err;
  EXPECT_EQ(headStage("h.json", "head check")["quality"], "ok");
  // Without --scalp the scalp is derived from the scan's hair points and written beside --out.
  r = run("capture --cloud e.ply --out o.hair --head ellipsoid.obj --db sketch:guides.json");
  EXPECT_NE(r.err.find("o.scalp.txt"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("o.scalp.txt")));
}

}  // namespace
}  // namespace hairdig
