// `hairdig demo --out DIR`: the embedded default. Synthesises a hairstyle on the default head,
// a multi-view scan of it with outliers and body points, and a reference photo; writes them all,
// then evaluates the baseline "the scan itself" (every scan point as a 2 mm segment along its
// orientation) against the truth and prints the table. Later pipelines join the table as they land.
#include "algorithms/pipeline/CommandTable.h"

#include "algorithms/common/StrandMetrics.h"
#include "algorithms/synth/CaptureRig.h"
#include "algorithms/synth/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/synth/PhotoRenderer.h"
#include "algorithms/synth/VirtualScanner.h"
#include "io/AtomicFile.h"
#include "io/HeadIO.h"
#include "io/ImageIO.h"
#include "io/MeshIO.h"
#include "io/OrientationMapIO.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/UsdaWriter.h"
#include "io/json/CameraJson.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace hairdig {
namespace {

struct DemoArgs {
  std::string out = "hairdig-demo";
  std::string preset = "wavy";
  std::size_t strands = 10000;
  std::uint64_t seed = 1;
  float outliers = 0.3f;
};

// The scan as a "reconstruction": each point becomes a 2 mm segment along its orientation.
Hairstyle scanAsSegments(const PointCloud& cloud) {
  Hairstyle h;
  h.reserve(cloud.size(), 2 * cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    Eigen::Vector3f d = cloud.hasOrientations() ? cloud.orientations[i] : Eigen::Vector3f::UnitY();
    if (!(d.norm() > 0.5f)) d = Eigen::Vector3f::UnitY();
    d.normalize();
    const Vec3f seg[2] = {cloud.positions[i] - d, cloud.positions[i] + d};
    h.addStrand(seg);
  }
  return h;
}

// One row of the demo table: P, visible-truth recall and F1 per threshold, then rootedness.
void printRow(const char* name, const EvalResult& r) {
  std::printf("%-24s", name);
  for (const auto& t : r.thresholds)
    std::printf(" | %5.3f %5.3f %5.3f", t.precision, t.recallVisible ? *t.recallVisible : t.recall, t.f1);
  std::printf(" | %6.3f %6.3f\n", r.rootedFraction, r.insideHeadFraction);
}

void printHeader(const EvalResult& r) {
  std::printf("%-24s", "");
  for (const auto& t : r.thresholds) {
    char cell[64];
    std::snprintf(cell, sizeof cell, "%g mm, %g deg", double(t.t.distanceMm), double(t.t.angleDeg));
    std::printf(" | %-17s", cell);
  }
  std::printf(" |\n%-24s", "method");
  for (std::size_t i = 0; i < r.thresholds.size(); ++i) std::printf(" |  prec  rvis    F1");
  std::printf(" | rooted inside\n");
}

void runDemo(const DemoArgs& a, CommandContext& ctx) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) throw InputError(a.out + ": cannot create the output folder (" + ec.message() + ")");
  const fs::path dir(a.out);
  auto path = [&dir](const char* name) { return (dir / name).string(); };

  const HeadModel& head = defaultHead();
  {
    RunReport::Stage s(ctx.report, "write head");
    writeMesh(path("head.obj"), head.worldMesh());
    writeScalpVertexList(path("head_scalp.txt"), head);
  }

  HairstyleSynthOptions hopt;
  hopt.preset = a.preset;
  hopt.strands = a.strands;
  hopt.seed = a.seed;
  Hairstyle truth;
  {
    RunReport::Stage s(ctx.report, "synthesize hairstyle");
    SubProgress sp(ctx.progress, 0.0, 0.3, "hairstyle");
    truth = synthesizeHairstyle(head, hopt, sp);
    s.set("strands", truth.strandCount()).set("points", truth.pointCount());
    saveHairstyle(path("truth.hair"), truth);
    writeUsdaCurves(path("truth.usda"), truth);
  }

  VirtualScanOptions sopt;
  sopt.outlierFraction = a.outliers;
  sopt.seed = a.seed;
  VirtualScan scan;
  {
    RunReport::Stage s(ctx.report, "virtual scan");
    SubProgress sp(ctx.progress, 0.3, 0.55, "scan");
    scan = synthesizeScan(truth, head, sopt, sp);
    s.set("points", scan.cloud.size()).set("visible_truth_points", scan.visibleTruth.size());
    writePointCloudPly(path("scan.ply"), scan.cloud);
    writePointCloudPly(path("visible.ply"), scan.visibleTruth);
    writeCamerasJson(path("scan_cameras.json"), scan.cameras);
  }

  {
    RunReport::Stage s(ctx.report, "render photo");
    SubProgress sp(ctx.progress, 0.55, 0.8, "photo");
    PhotoRenderOptions popt;
    popt.camera = viewCamera("front", 1024, 1024);
    popt.seed = a.seed;
    RenderedPhoto photo = renderPhoto(truth, head, popt, sp);
    writePhoto(path("photo.png"), photo.image);
    writePhoto(path("photo_mask.png"), photo.hairMask);
    writeOrientationMap(path("photo_orientation.png"), photo.orientation);
    writePhoto(path("photo_orientation_preview.png"), orientationMapToColor(photo.orientation));
    writeCamerasJson(path("photo_camera.json"), {photo.camera});
  }

  nlohmann::ordered_json table;
  {
    RunReport::Stage s(ctx.report, "evaluate baselines");
    SubProgress sp(ctx.progress, 0.8, 1.0, "evaluate");
    EvalOptions eopt;
    eopt.visible = &scan.visibleTruth;
    eopt.head = &head;
    const Hairstyle baseline = scanAsSegments(scan.cloud);
    const EvalResult r = evaluateStrands(baseline, truth, eopt, sp);
    table["scan_as_segments"] = evalResultToJson(r);
    std::printf("hairdig demo: %s, %zu strands, scan of %zu points (%.0f %% outliers), photo 1024x1024\n",
                a.preset.c_str(), truth.strandCount(), scan.cloud.size(), 100.0 * a.outliers);
    printHeader(r);
    printRow("scan as 2 mm segments", r);
  }
  writeFileAtomically(path("eval.json"), table.dump(2) + "\n");
  std::printf("wrote %s (truth.hair, truth.usda, head.obj, head_scalp.txt, scan.ply, visible.ply, photo.png, eval.json, ...)\n",
              a.out.c_str());
}

}  // namespace

void addDemoCommand(std::vector<CommandDef>& table) {
  table.push_back({"demo", "the built-in default: synthesise a scene, capture it, evaluate, write everything",
                   [](CLI::App& sub) -> CommandRunner {
                     auto a = std::make_shared<DemoArgs>();
                     sub.add_option("--out", a->out, "output folder")->capture_default_str();
                     sub.add_option("--preset", a->preset, "hairstyle preset")->capture_default_str();
                     sub.add_option("--strands", a->strands, "strands of the ground truth")
                         ->check(CLI::Range(1, 200000))->capture_default_str();
                     sub.add_option("--outliers", a->outliers, "outlier fraction of the scan")
                         ->check(CLI::Range(0.0, 0.95))->capture_default_str();
                     sub.add_option("--seed", a->seed, "random seed")->capture_default_str();
                     return [a](CommandContext& ctx) { runDemo(*a, ctx); };
                   }});
}

}  // namespace hairdig
