// Capture on real, artist-made hair (issue 27): Sintel's guide groom (CC BY 3.0, Blender
// Foundation; tests/data/heads) densified on her own head with `hairdig densify`, scanned with
// `synth scan --head`, captured with sketched examples (strokes traced from the truth on a camera
// behind the head, as a TD traces the flow on a photo; no database simulation needed) and scored
// against the densified truth beside the scalp-growth baseline. Full-size numbers (with the
// simulated databases, the TressFX ponytail, without --head): docs/experiments.md and
// tests/experiments/capture/real_hair_capture.sh.
#include "TestPaths.h"
#include "io/StrandIO.h"
#include "io/json/CameraJson.h"
#include "io/json/StrokesJson.h"
#include "model/Camera.h"
#include "model/Stroke2D.h"

#include "CliTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

using namespace hairdig;

namespace {

class RealHairCaptureCli : public test::CliFixture {
 protected:
  RealHairCaptureCli() : CliFixture("hairdig-realhair") {}

  // P, visible recall and F1 at 3 mm / 30 deg of `pred` against truth.hair.
  std::array<double, 3> score(const std::string& pred, const std::string& headArgs) {
    const test::CliResult r = run("eval --pred " + pred + " --truth truth.hair --visible visible.ply" + headArgs);
    EXPECT_EQ(r.code, 0) << r.err;
    const nlohmann::json eval = nlohmann::json::parse(r.out);
    for (const auto& t : eval["thresholds"])
      if (std::abs(t["distance_mm"].get<double>() - 3.0) < 1e-3) return {t["precision"].get<double>(), t["recall_visible"].get<double>(), t["f1"].get<double>()};
    ADD_FAILURE() << "no 3 mm threshold in " << r.out;
    return {0, 0, 0};
  }
};

// Twelve example strokes: the longest quarter of the strands rooted on the back half, projected
// into a camera 700 mm behind the hair's centre.
void writeBackSketches(const Hairstyle& truth, const std::filesystem::path& dir) {
  Vec3f lo, hi;
  truth.bounds(lo, hi);
  const Eigen::Vector3d centre = (0.5f * (lo + hi)).cast<double>();
  const Camera cam = Camera::lookAt(centre - Eigen::Vector3d(0, 0, 700), centre, {0, 1, 0}, 35.0, 800, 800);
  writeCamerasJson((dir / "sketch_camera.json").string(), {cam});
  std::vector<std::size_t> back;
  for (std::size_t s = 0; s < truth.strandCount(); ++s)
    if (truth.strandSize(s) >= 2 && truth.root(s).z() < float(centre.z())) back.push_back(s);
  std::stable_sort(back.begin(), back.end(), [&](std::size_t a, std::size_t b) { return truth.strandLength(a) > truth.strandLength(b); });
  back.resize(back.size() / 4);
  std::vector<Stroke2D> strokes;
  for (std::size_t k = 0; k < back.size() && strokes.size() < 12; k += std::max<std::size_t>(1, back.size() / 12)) {
    Stroke2D st;
    st.kind = StrokeKind::Example;
    for (const auto& p : truth.strand(back[k])) {
      Eigen::Vector2d px;
      if (cam.project(p.cast<double>(), px)) st.points.push_back(px.cast<float>());
    }
    if (st.points.size() >= 2) strokes.push_back(st);
  }
  ASSERT_GE(strokes.size(), 8u);
  writeStrokesJson((dir / "sketch_strokes.json").string(), strokes, 800, 800);
}

}  // namespace

TEST_F(RealHairCaptureCli, SintelsGroomIsCapturedAboveTheScalpGrowthBaseline) {
  const std::string data = HAIRDIG_TEST_DATA_DIR;
  const std::string head = " --head '" + data + "/heads/sintel_head.obj' --scalp truth.scalp.txt";
  test::CliResult r = run("densify --in '" + data + "/heads/sintel.data' --out truth.hair --strands 10000 --points 32 "
                          "--head '" + data + "/heads/sintel_head.obj'");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("synth scan --hairstyle truth.hair --out scan.ply --visible-out visible.ply --spacing 2.5" + head);
  ASSERT_EQ(r.code, 0) << r.err;
  writeBackSketches(loadHairstyle(path("truth.hair").string()), dir_);
  r = run("capture --cloud scan.ply --out capture.hair --baseline-out baseline.hair --strands 10000 "
          "--db sketch:sketch_strokes.json --camera sketch_camera.json" + head);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto capture = score("capture.hair", head), baseline = score("baseline.hair", head);
  std::printf("Sintel at 3 mm / 30 deg: capture P %.3f Rvis %.3f F1 %.3f; baseline P %.3f Rvis %.3f F1 %.3f\n", capture[0],
              capture[1], capture[2], baseline[0], baseline[1], baseline[2]);
  // Measured (2026-12-25): capture P 0.912, visible recall 0.978, F1 0.887 (before the evidence
  // bound and the root emergence of StrandSynthesis: P 0.834, F1 0.852); baseline F1 0.770.
  EXPECT_GE(capture[0], 0.89);
  EXPECT_GE(capture[1], 0.95);
  EXPECT_GE(capture[2], baseline[2] + 0.07) << "baseline F1 " << baseline[2];
}
