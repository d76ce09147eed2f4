// End-to-end checks of the front of `hairdig capture` (capture-front): a cloud without hair and
// a cloud whose orientations are all NaN exit 2 with the cause, before any database work
// (the head fit runs first).
#include "algorithms/common/Random.h"
#include "algorithms/scene/DefaultHead.h"
#include "io/PointCloudPly.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace hairdig;

namespace {

fs::path freshDir(const char* name) {
  const fs::path d = fs::temp_directory_path() / ("hairdig-capfront-" + std::string(name) + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Points on the default head's face and neck only (no hair), NaN orientations when asked.
PointCloud skinOnly(bool nanOrientations) {
  PointCloud c;
  Rng rng = itemRng(11, 0);
  while (c.size() < 4000) {
    Eigen::Vector3f p(uniform(rng, -70, 70), uniform(rng, -200, 40), 300);
    for (int it = 0; it < 80; ++it) p.z() -= defaultHeadSdf(p);
    if (!p.allFinite() || !(std::abs(defaultHeadSdf(p)) <= 0.5f)) continue;
    c.positions.push_back(p);
    c.orientations.push_back(nanOrientations ? Eigen::Vector3f(NAN, NAN, NAN) : Eigen::Vector3f(0.f, 1.f, 0.f));
  }
  return c;
}

}  // namespace

TEST(CaptureFrontCli, NoHairAndNanOrientationsExitTwoWithTheCause) {
  const fs::path dir = freshDir("nohair");
  writePointCloudPly((dir / "skin.ply").string(), skinOnly(false));
  // HOME in the folder: an empty database cache, so a run that got past the front would simulate.
  auto r = test::runHairdigIn(dir, "capture --cloud skin.ply --out o.data --no-head-fit --db none");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("skin.ply"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no hair"), std::string::npos) << r.err;
  {
    // Written by hand: hairdig's own writer refuses NaN.
    const PointCloud nan = skinOnly(true);
    std::ofstream f(dir / "nan.ply");
    f << "ply\nformat ascii 1.0\nelement vertex " << nan.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty float ox\nproperty float oy\nproperty float oz\nend_header\n";
    for (const auto& p : nan.positions) f << p.x() << ' ' << p.y() << ' ' << p.z() << " nan nan nan\n";
  }
  r = test::runHairdigIn(dir, "capture --cloud nan.ply --out o.data --no-head-fit --db none");
  EXPECT_EQ(r.code, 2) << r.err;
  // The PLY reader already refuses them, naming the property and the byte offset.
  EXPECT_NE(r.err.find("nan.ply"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a finite number"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o.data"));
  fs::remove_all(dir);
}
