// `hairdig demo --out DIR`: the embedded default. Synthesises a hairstyle on the default head,
// a multi-view scan of it with outliers and body points, and a reference photo; writes them all,
// then runs every chapter on them and prints one table against the truth:
//   - the baseline "the scan itself" (every scan point as a 2 mm segment along its orientation);
//   - chapter 3: capture of the scan with the simulated example databases (cached on first use),
//     and its baseline: strands grown from the scalp through the scan's orientation field;
//   - chapter 5: single-view modelling from the photo with strokes traced from the truth, against
//     the default hairstyle database (built and cached on first use);
//   - chapter 4: a synthetic three-strand braid, its scan and the braid capture (centerline error,
//     strand retention).
// --cases picks a subset.
#include "algorithms/pipeline/CommandTable.h"

#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/braid/BraidEvaluation.h"
#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/synth/BraidSynthesizer.h"
#include "algorithms/capture/CapturePipeline.h"
#include "algorithms/capture/ExampleDatabase.h"
#include "algorithms/capture/ScalpGrowthBaseline.h"
#include "algorithms/common/StrandMetrics.h"
#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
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
#include "io/json/StrokesJson.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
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
  std::vector<std::string> cases = {"capture", "single-view", "braid"};
  int strokes = 5;
  std::string databaseCache;  // empty = the default cache folder

  bool runs(const std::string& c) const { return std::find(cases.begin(), cases.end(), c) != cases.end(); }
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

// One demo run: the output folder, the synthesised scene and the evaluation table its cases fill.
struct DemoRun {
  DemoRun(const DemoArgs& args, CommandContext& context) : a(args), ctx(context), dir(args.out) {}

  const DemoArgs& a;
  CommandContext& ctx;
  std::filesystem::path dir;
  const HeadModel& head = defaultHead();
  Hairstyle truth;
  VirtualScan scan;
  RenderedPhoto photo;
  nlohmann::ordered_json table;
  EvalOptions eopt;
  bool headerPrinted = false;

  std::string path(const char* name) const { return (dir / name).string(); }

  // One row of the table and of the printed table (with the header before the first row).
  void addRow(const char* key, const char* label, const EvalResult& r) {
    table[key] = evalResultToJson(r);
    if (!headerPrinted) printHeader(r);
    headerPrinted = true;
    printRow(label, r);
    std::fflush(stdout);
  }

  // The scene: the default head, the preset hairstyle, its virtual scan and its front photo.
  void synthesizeScene() {
    {
      RunReport::Stage s(ctx.report, "write head");
      writeMesh(path("head.obj"), head.worldMesh());
      writeScalpVertexList(path("head_scalp.txt"), head);
    }
    HairstyleSynthOptions hopt;
    hopt.preset = a.preset;
    hopt.strands = a.strands;
    hopt.seed = a.seed;
    {
      RunReport::Stage s(ctx.report, "synthesize hairstyle");
      SubProgress sp(ctx.progress, 0.0, 0.1, "hairstyle");
      truth = synthesizeHairstyle(head, hopt, sp);
      s.set("strands", truth.strandCount()).set("points", truth.pointCount());
      saveHairstyle(path("truth.hair"), truth);
      writeUsdaCurves(path("truth.usda"), truth);
    }
    VirtualScanOptions sopt;
    sopt.outlierFraction = a.outliers;
    sopt.seed = a.seed;
    {
      RunReport::Stage s(ctx.report, "virtual scan");
      SubProgress sp(ctx.progress, 0.1, 0.3, "scan");
      scan = synthesizeScan(truth, head, sopt, sp);
      s.set("points", scan.cloud.size()).set("visible_truth_points", scan.visibleTruth.size());
      writePointCloudPly(path("scan.ply"), scan.cloud);
      writePointCloudPly(path("visible.ply"), scan.visibleTruth);
      writeCamerasJson(path("scan_cameras.json"), scan.cameras);
    }
    RunReport::Stage s(ctx.report, "render photo");
    SubProgress sp(ctx.progress, 0.3, 0.35, "photo");
    PhotoRenderOptions popt;
    popt.camera = viewCamera("front", 1024, 1024);
    popt.supersample = scoringSupersample;   // the photo's render doubles as the scoring truth render
    popt.seed = a.seed;
    photo = renderPhoto(truth, head, popt, sp);
    writePhoto(path("photo.png"), photo.image);
    writePhoto(path("photo_mask.png"), photo.hairMask);
    writeOrientationMap(path("photo_orientation.png"), photo.orientation);
    writePhoto(path("photo_orientation_preview.png"), orientationMapToColor(photo.orientation));
    writeCamerasJson(path("photo_camera.json"), {photo.camera});
  }

  // Chapter 3 on the scan, against the scalp-growth baseline with as many strands.
  void captureCase() {
    RunReport::Stage s(ctx.report, "capture (chapter 3)");
    SubProgress dbp(ctx.progress, 0.4, 0.45, "example databases");
    const std::vector<ExampleDatabase> dbs = loadOrSimulateExampleDatabases(
        defaultExampleCacheDir(), thesisDatabaseParameters(), ExampleDatabaseOptions{}, dbp);
    CaptureInputs in;
    in.cloud = scan.cloud;
    in.cloudName = path("scan.ply");
    in.head = head;
    in.databases = &dbs;
    CaptureOptions o;
    o.seed = o.voting.seed = o.synthesis.seed = a.seed;
    SubProgress sp(ctx.progress, 0.45, 0.55, "capture");
    const CaptureResult r = runCapture(in, o, sp);
    saveHairstyle(path("capture_strands.data"), r.strands());
    s.set("cover_strands", r.coverStrands.strandCount()).set("clusters", r.voting.clusters.size())
        .set("strands", r.strands().strandCount());
    addRow("capture", "capture (voting)", evaluateStrands(r.strands(), truth, eopt, sp));
    ScalpBaselineOptions bo;
    bo.strands = r.strands().strandCount();   // as many strands as the capture made: a fair F1
    bo.seed = a.seed;
    const Hairstyle baseline = growBaselineFromScalp(scan.cloud, r.isHair, r.head, bo, sp);
    saveHairstyle(path("capture_baseline_strands.data"), baseline);
    addRow("capture_scalp_growth_baseline", "baseline: scalp growth", evaluateStrands(baseline, truth, eopt, sp));
  }

  // Chapter 5 on the photo with strokes traced from the truth, scored in 3-D and in the photo.
  void singleViewCase() {
    RunReport::Stage s(ctx.report, "single-view (chapter 5)");
    SubProgress dbp(ctx.progress, 0.55, 0.6, "hairstyle database");
    const std::string cache = a.databaseCache.empty() ? defaultDatabaseCacheDir() : a.databaseCache;
    bool built = false;
    const HairstyleDatabase db = loadOrBuildDefaultDatabase(cache, dbp, &built);
    s.set("database_built", built);
    SingleViewInputs in;
    in.photo = photo.image;
    in.camera = photo.camera;
    in.strokes = traceStrokesFromTruth(truth, photo.camera, a.strokes, a.seed, &head);
    in.database = &db;
    in.head = &head;
    writeStrokesJson(path("photo_strokes.json"), in.strokes, photo.image.width, photo.image.height);
    SingleViewOptions o;
    o.strands = a.strands;
    o.seed = a.seed;
    SubProgress sp(ctx.progress, 0.6, 0.75, "single-view");
    const SingleViewResult r = runSingleView(in, o, sp);
    saveHairstyle(path("singleview_strands.data"), r.strands);
    s.set("strokes", in.strokes.size()).set("strands", r.strands.strandCount());
    EvalOptions sv = eopt;
    sv.visible = nullptr;
    char label[64];
    std::snprintf(label, sizeof label, "single-view, %zu strokes", in.strokes.size());
    addRow("single_view", label, evaluateStrands(r.strands, truth, sv, sp));
    const SingleViewScores ps = scoreSingleView(r.strands, photo, truth, photo.camera, head, sp);
    // The demo gives no mask, so the pipeline segments one (r.maskSource); its IoU against the
    // rendered truth mask says how much of the silhouette error the segmentation explains.
    const double automaticMaskIoU = maskIoU(photo.hairMask, r.hairMask);
    std::printf("single-view in the photo: silhouette IoU %.3f, 2-D orientation error %.1f deg per pixel, %.1f deg at "
                "the filter scale; hair mask (%s) IoU %.3f against the truth's\n",
                ps.silhouetteIoU, ps.orientationErrorDeg, ps.orientationErrorFilteredDeg, r.maskSource.c_str(), automaticMaskIoU);
    table["single_view_photo"] = {{"silhouette_iou", ps.silhouetteIoU},
                                  {"mask_source", r.maskSource},
                                  {"mask_iou", automaticMaskIoU},
                                  {"orientation_error_deg", ps.orientationErrorDeg},
                                  {"orientation_error_filtered_deg", ps.orientationErrorFilteredDeg}};
    s.set("silhouette_iou", ps.silhouetteIoU).set("orientation_error_deg", ps.orientationErrorDeg);
  }

  // Chapter 4 on a synthesised braid of the default type.
  void braidCase() {
    RunReport::Stage s(ctx.report, "braid (chapter 4)");
    SubProgress synp(ctx.progress, 0.75, 0.8, "braid scan");
    BraidSynthOptions bo;
    bo.seed = a.seed;
    const BraidSynthResult braid = synthesizeBraid(head, bo, synp);
    writePointCloudPly(path("braid_scan.ply"), braid.hairCloud);
    saveHairstyle(path("braid_truth.data"), braid.hair);
    BraidInputs in;
    in.scan = braid.hairCloud;
    in.scanName = path("braid_scan.ply");
    in.scaleLines = braid.scaleLines;
    in.head = &head;
    BraidOptions o;
    o.seed = a.seed;
    SubProgress sp(ctx.progress, 0.8, 1.0, "braid capture");
    const BraidResult r = runBraidCapture(in, o, sp);
    saveHairstyle(path("braid_strands.data"), r.strands.strands);
    const CenterlineError ce = centerlineError(braid.truth, r.structure.curves);
    const StrandRetention keep = braidStrandRetention(r.strands.strands, braid.truth);
    s.set("best_type", r.bestType).set("centerline_error_mm", ce.mean).set("retention", keep.fraction);
    std::printf("braid (%s): best type %s, mean centerline error %.2f mm, coverage %.2f, %zu strands, %.0f %% stay in their braid strand\n",
                braidTypeName(bo.type), r.bestType.c_str(), double(ce.mean), double(ce.coverage),
                r.strands.strands.strandCount(), 100.0 * keep.fraction);
    nlohmann::ordered_json bj;
    bj["type"] = braidTypeName(bo.type);
    bj["best_type"] = r.bestType;
    bj["centerline_error_mm"] = ce.mean;
    bj["centerline_coverage"] = ce.coverage;
    bj["strand_retention"] = keep.fraction;
    table["braid"] = bj;
    writeFileAtomically(path("eval.json"), table.dump(2) + "\n");
  }
};

void runDemo(const DemoArgs& a, CommandContext& ctx) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) throw InputError(a.out + ": cannot create the output folder (" + ec.message() + ")");
  DemoRun run(a, ctx);
  run.synthesizeScene();
  run.eopt.visible = &run.scan.visibleTruth;
  run.eopt.head = &run.head;
  std::printf("hairdig demo: %s, %zu strands, scan of %zu points (%.0f %% outliers), photo 1024x1024\n",
              a.preset.c_str(), run.truth.strandCount(), run.scan.cloud.size(), 100.0 * a.outliers);
  {
    RunReport::Stage s(ctx.report, "evaluate scan as segments");
    SubProgress sp(ctx.progress, 0.35, 0.4, "evaluate");
    run.addRow("scan_as_segments", "scan as 2 mm segments",
               evaluateStrands(scanAsSegments(run.scan.cloud), run.truth, run.eopt, sp));
  }
  if (a.runs("capture")) run.captureCase();
  if (a.runs("single-view")) run.singleViewCase();
  writeFileAtomically(run.path("eval.json"), run.table.dump(2) + "\n");
  if (a.runs("braid")) run.braidCase();
  std::printf("wrote %s (truth.hair, truth.usda, head.obj, scan.ply, photo.png, eval.json, ...)\n", a.out.c_str());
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
                     sub.add_option("--cases", a->cases, "chapters to run after the synthesis: capture, single-view, braid (none: the synthesis only)")
                         ->delimiter(',')->check(CLI::IsMember({"capture", "single-view", "braid", "none"}))->capture_default_str();
                     sub.add_option("--strokes", a->strokes, "strokes traced from the truth for single-view")
                         ->check(CLI::Range(1, 20))->capture_default_str();
                     sub.add_option("--db-cache", a->databaseCache, "folder of the cached default hairstyle database");
                     return [a](CommandContext& ctx) { runDemo(*a, ctx); };
                   }});
}

}  // namespace hairdig
