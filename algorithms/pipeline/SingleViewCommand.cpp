// `hairdig single-view --photo p.png --strokes s.json [--camera cam.json | --align auto]
// [--mask m.png | --rough-mask r.png] [--db db.hdb] [--strands 10000] [--no-cut] [--no-volume-fit]
// [--no-depth-fit] [--no-deform] [--no-shapes] [--no-front-align] [--tune KEY=VALUE ...] --out DIR [--truth T]`:
// chapter 5 (algorithms/singleview/SingleViewPipeline). Writes into DIR: strands.hair (final),
// combined.hair (H_c), retrieved.json + retrieved_<k>.hair (the best example and strand per
// stroke), labels.json (the combination's label grid), orientation.png (16-bit map) and
// orientation_preview.png, mask.png (+ mask_trimap.png: GrabCut's trimap, black = background,
// dark grey = probable background, light grey = probable hair, white = hair), camera.json,
// overlay.png (the strands that show over the photo, the mask's outline, the strokes: red where the
// result does not follow one, which the log also warns about). With
// --truth, also scores the result and the single-best-example baseline (silhouette IoU,
// orientation error, F1 at 4 mm / 40 deg) and prints them as JSON.
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/pipeline/ImportArgs.h"
#include "algorithms/pipeline/TuneArgs.h"

#include "algorithms/singleview/SingleViewEvaluation.h"
#include "algorithms/singleview/ResultOverlay.h"
#include "algorithms/singleview/SingleViewOptionRegistry.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "io/AtomicFile.h"
#include "io/ImageIO.h"
#include "io/OrientationMapIO.h"
#include "io/StrandIO.h"
#include "io/json/CameraJson.h"
#include "io/json/StrokesJson.h"
#include "model/Error.h"
#include "model/Log.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace hairdig {
namespace {

struct SingleViewArgs {
  std::string photo, strokes, camera, align, mask, roughMask, db, out, truth;
  std::string cache = defaultDatabaseCacheDir();
  std::size_t strands = 10000;
  std::uint64_t seed = 1;
  int traceStrokes = 0;
  bool noCut = false, noVolumeFit = false, noDepthFit = false, noDeform = false, noShapes = false, noFrontAlign = false, noTipExtension = false;
  bool visibleRetrieval = false;
  ImportArgs import;
  TuneArgs tune;
};

nlohmann::ordered_json labelGridJson(const LabelGrid& g) {
  nlohmann::ordered_json j;
  j["format"] = "hairdig-label-grid";
  j["version"] = 1;
  j["size"] = {g.nx(), g.ny(), g.nz()};
  j["origin_mm"] = {g.origin().x(), g.origin().y(), g.origin().z()};
  j["voxel_mm"] = g.voxelSize();
  j["labels"] = g.data();
  return j;
}

// The "load" stage: photo, strokes (given or traced from --truth), camera, masks.
SingleViewInputs loadSingleViewInputs(const SingleViewArgs& a, CommandContext& ctx) {
  SingleViewInputs in;
  RunReport::Stage s(ctx.report, "load");
  in.photo = readPhoto(a.photo);
  in.photo.path = a.photo;
  if (a.strokes.empty() == (a.traceStrokes == 0))
    throw InputError("single-view: give --strokes, or --trace-strokes N with --truth and --camera");
  StrokesDocument doc;
  if (!a.strokes.empty()) {
    doc = readStrokesDocument(a.strokes);
    in.strokesName = a.strokes;
  }
  in.strokes = doc.strokes;
  if (doc.imageWidth && (*doc.imageWidth != in.photo.width || *doc.imageHeight != in.photo.height))
    throw InputError(a.strokes + ": the strokes were drawn on a " + std::to_string(*doc.imageWidth) + "x" +
                     std::to_string(*doc.imageHeight) + " image but the photo is " + std::to_string(in.photo.width) +
                     "x" + std::to_string(in.photo.height));
  if (!a.camera.empty()) {
    in.camera = readCameraJson(a.camera);
    if (in.camera->width != in.photo.width || in.camera->height != in.photo.height)
      throw InputError(a.camera + ": the camera's image is " + std::to_string(in.camera->width) + "x" +
                       std::to_string(in.camera->height) + " but the photo is " + std::to_string(in.photo.width) +
                       "x" + std::to_string(in.photo.height));
  }
  if (a.traceStrokes > 0) {
    if (a.truth.empty() || !in.camera) throw InputError("--trace-strokes needs --truth and --camera");
    const Hairstyle truth = loadStrandsChecked(a.truth, resolveImport(a.import));
    in.strokes = traceStrokesFromTruth(truth, *in.camera, a.traceStrokes, a.seed, &defaultHead());
    in.strokesName = "strokes traced from " + a.truth;
    if (in.strokes.empty()) throw InputError(a.truth + ": no visible strand to trace a stroke from");
    std::filesystem::create_directories(a.out);
    writeStrokesJson((std::filesystem::path(a.out) / "strokes.json").string(), in.strokes, in.photo.width,
                     in.photo.height);
  }
  if (!a.mask.empty()) {
    in.mask = readImageAnyChannels(a.mask);
    in.mask.path = a.mask;
  }
  if (!a.roughMask.empty()) {
    in.roughMask = readImageAnyChannels(a.roughMask);
    in.roughMask.path = a.roughMask;
  }
  s.set("width", in.photo.width).set("height", in.photo.height).set("strokes", in.strokes.size());
  return in;
}

// The options from the flags, then the --tune values.
SingleViewOptions singleViewOptions(const SingleViewArgs& a) {
  SingleViewOptions opt;
  opt.strands = a.strands;
  opt.seed = a.seed;
  opt.cut = !a.noCut;
  opt.volumeFit = !a.noVolumeFit;
  opt.depthFit = !a.noDepthFit;
  opt.deform = !a.noDeform;
  opt.refineShapes = !a.noShapes;
  opt.alignFront = !a.noFrontAlign;
  opt.extendTips = !a.noTipExtension;
  opt.retrieval.visibleStrandsOnly = a.visibleRetrieval;
  applyTunes(a.tune, registerSingleViewOptions, opt);
  return opt;
}

// The counts of a finished pipeline stage in its report stage.
void reportStageCounts(const std::string& name, const SingleViewResult& r, RunReport::Stage& s) {
  if (name == "retrieval")
    s.set("strokes", r.matches.size())
        .set("ms_per_stroke", 1000 * r.stages.back().seconds / double(std::max<std::size_t>(1, r.matches.size())));
  if (name == "combination")
    s.set("labels", r.matches.size()).set("energy_before", r.combination.initialEnergy).set("energy", r.combination.energy);
  if (name == "growth") {
    std::size_t followed = 0;
    for (const StrokeCheck& c : r.strokeChecks) followed += c.followed;
    s.set("strands", r.combined.strandCount()).set("strokes_followed", followed);
  }
  if (name == "result check") {
    nlohmann::json checks = nlohmann::json::array();
    std::size_t followed = 0;
    for (const StrokeCheck& c : r.finalStrokeChecks) {
      followed += c.followed;
      checks.push_back({{"followed", c.followed}, {"distance_px", std::isfinite(c.distancePx) ? c.distancePx : -1.0},
                        {"angle_deg", c.angleDeg}, {"coverage", c.coverage}});
    }
    s.set("mask_iou", r.maskIoU).set("strokes_followed", followed).set("strokes_not_followed",
                                                                        r.finalStrokeChecks.size() - followed)
        .set("strokes", checks);
  }
  if (name == "cutting") s.set("cut", r.cutStats.strandsCut).set("removed", r.cutStats.strandsRemoved);
  if (name == "deformation") s.set("deformed", r.deformedStrands);
  if (name == "tip extension")
    s.set("strands_extended", r.tipExtension.strandsExtended).set("mean_extension_mm", r.tipExtension.meanExtensionMm);
  if (name == "front alignment") s.set("aligned", r.frontAlignedStrands);
  if (name == "strand shapes") s.set("clusters", r.shapeStats.clusters).set("helix_rms_px", r.shapeStats.meanHelixRmsPx);
  if (name == "hair mask") s.set("source", r.maskSource);
  if (name == "volume fit")
    s.set("sectors_expanded", r.volumeFit.sectorsExpanded)
        .set("mean_offset_mm", r.volumeFit.meanOffsetMm)
        .set("max_offset_mm", r.volumeFit.maxOffsetMm)
        .set("silhouette_iou_before", r.volumeFit.silhouetteIoUBefore)
        .set("silhouette_iou_after", r.volumeFit.silhouetteIoUAfter);
  if (name == "depth fit" || name == "final depth fit") {
    const DepthSilhouetteFitStats& d = name == "depth fit" ? r.depthFit : r.depthFitFinal;
    s.set("uncovered_px", d.uncoveredPixels)
        .set("covered_px", d.coveredPixels)
        .set("strands_moved", d.strandsMoved)
        .set("rejected_by_orientation", d.rejectedByOrientation)
        .set("dropped_in_sparse_regions", d.strandsInSparseRegions)
        .set("mean_move_mm", d.meanMoveMm);
  }
}

// retrieved.json: the best example and strand per stroke, each example written beside it.
void writeRetrieved(const std::filesystem::path& out, const SingleViewResult& r, const HairstyleDatabase& db) {
  nlohmann::ordered_json retrieved = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.matches.size(); ++k) {
    const auto& m = r.matches[k];
    const auto& ex = db.examples[std::size_t(m.example)];
    const std::string file = "retrieved_" + std::to_string(k) + ".hair";
    saveHairstyle((out / file).string(), ex.strands);
    retrieved.push_back({{"stroke", k}, {"example", m.example}, {"name", ex.name}, {"mirrored", ex.mirrored},
                         {"strand", m.strand}, {"cost_px", m.cost},
                         {"mean_distance_px", m.samples ? m.cost / m.samples : 0.0},
                         {"cells", r.combination.cellsPerLabel[k]}, {"strands_file", file}});
  }
  nlohmann::ordered_json doc;
  doc["format"] = "hairdig-retrieval";
  doc["version"] = 1;
  doc["matches"] = retrieved;
  writeFileAtomically((out / "retrieved.json").string(), doc.dump(2) + "\n");
}

// The "write" stage: every output file of the folder (see the top of this file).
void writeSingleViewOutputs(const SingleViewArgs& a, const SingleViewInputs& in, const SingleViewResult& r,
                            const HairstyleDatabase& db, CommandContext& ctx) {
  RunReport::Stage s(ctx.report, "write");
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) throw InputError(a.out + ": cannot create the output folder (" + ec.message() + ")");
  const fs::path out(a.out);
  saveHairstyle((out / "strands.hair").string(), r.strands);
  saveHairstyle((out / "combined.hair").string(), r.combined);
  writeRetrieved(out, r, db);
  writeFileAtomically((out / "labels.json").string(), labelGridJson(r.combination.labels).dump() + "\n");
  writeOrientationMap((out / "orientation.png").string(), r.orientation);
  writePhoto((out / "orientation_preview.png").string(), orientationMapToColor(r.orientation));
  writePhoto((out / "mask.png").string(), r.hairMask);
  if (!r.maskTrimap.empty()) {
    // Viewable trimap: black background, dark grey probable background, light grey probable hair, white hair.
    Photo view = r.maskTrimap;
    static constexpr std::uint8_t kShade[4] = {0, 255, 80, 170};
    for (auto& v : view.pixels) v = kShade[v & 3];
    writePhoto((out / "mask_trimap.png").string(), view);
  }
  writeCameraJson((out / "camera.json").string(), r.camera);
  const HeadDepthMap headDepth = renderHeadDepth(defaultHead(), r.camera);
  writePhoto((out / "overlay.png").string(),
             renderResultOverlay(in.photo, r.strands, r.camera, &headDepth, r.hairMask, r.guideStrokes, r.finalStrokeChecks));
  s.set("strands", r.strands.strandCount()).set("points", r.strands.pointCount());
}

// The "score" stage (--truth): the result and the single-best-example baseline, printed as JSON.
void scoreAgainstTruth(const SingleViewArgs& a, const SingleViewResult& r, const HairstyleDatabase& db,
                       CommandContext& ctx) {
  RunReport::Stage s(ctx.report, "score");
  const Hairstyle truth = loadStrandsChecked(a.truth, resolveImport(a.import));
  const SingleViewScores sc = scoreSingleView(r.strands, truth, r.camera, defaultHead(), ctx.progress);
  const Hairstyle base = baselineHairstyle(r, db, defaultHead(), a.strands, ctx.progress);
  const SingleViewScores sb = scoreSingleView(base, truth, r.camera, defaultHead(), ctx.progress);
  nlohmann::ordered_json j;
  j["silhouette_iou"] = sc.silhouetteIoU;
  j["orientation_error_deg"] = sc.orientationErrorDeg;
  j["orientation_error_filtered_deg"] = sc.orientationErrorFilteredDeg;
  j["f1_4mm_40deg"] = sc.f1;
  j["mask_iou"] = r.maskIoU;
  j["baseline"] = {{"silhouette_iou", sb.silhouetteIoU}, {"orientation_error_deg", sb.orientationErrorDeg},
                   {"orientation_error_filtered_deg", sb.orientationErrorFilteredDeg}, {"f1_4mm_40deg", sb.f1}};
  s.set("silhouette_iou", sc.silhouetteIoU).set("orientation_error_deg", sc.orientationErrorDeg)
      .set("orientation_error_filtered_deg", sc.orientationErrorFilteredDeg)
      .set("f1", sc.f1).set("baseline_f1", sb.f1).set("baseline_iou", sb.silhouetteIoU);
  std::printf("%s\n", j.dump().c_str());
}

void runSingleViewCommand(const SingleViewArgs& a, CommandContext& ctx) {
  if (!a.camera.empty() && !a.align.empty()) throw InputError("single-view: give either --camera or --align auto, not both");
  if (!a.align.empty() && a.align != "auto") throw InputError("--align: only 'auto' is supported (got '" + a.align + "')");
  if (!a.mask.empty() && !a.roughMask.empty()) throw InputError("single-view: give either --mask or --rough-mask, not both");
  SingleViewInputs in = loadSingleViewInputs(a, ctx);
  HairstyleDatabase db;
  const SingleViewOptions opt = singleViewOptions(a);
  if (!in.camera) {
    // Automatic alignment before the database: a photo without a frontal face fails at once.
    RunReport::Stage s(ctx.report, "alignment");
    in.alignment = alignHeadAutomatic(in.photo, opt.alignment);
    s.set("eyes_detected", in.alignment->eyesDetected).set("roll_deg", in.alignment->rollDeg);
  }
  {
    RunReport::Stage s(ctx.report, "database");
    bool built = false;
    if (!a.db.empty()) db = readHairstyleDatabase(a.db);
    else db = loadOrBuildDefaultDatabase(a.cache, ctx.progress, &built);
    checkDatabase(db, defaultHead(), a.db.empty() ? "default hairstyle database" : a.db);
    s.set("examples", db.size()).set("built", built);
  }
  in.database = &db;
  // Every pipeline stage becomes a report stage timed by the report's own clock.
  std::optional<RunReport::Stage> stage;
  in.stageHook = [&stage, &ctx](const std::string& name, bool begin, const SingleViewResult& r) {
    if (begin) {
      stage.emplace(ctx.report, name);
      return;
    }
    if (!stage) return;
    reportStageCounts(name, r, *stage);
    stage.reset();
  };
  const SingleViewResult r = runSingleView(in, opt, ctx.progress);
  stage.reset();
  for (std::size_t k = 0; k < r.finalStrokeChecks.size(); ++k)
    if (!r.finalStrokeChecks[k].followed)
      logWarning(in.strokesName + ": " + describeStrokeCheck(k, r.finalStrokeChecks[k]) +
                 " (draw it where the hair runs, or add strokes around it)");
  writeSingleViewOutputs(a, in, r, db, ctx);
  if (!a.truth.empty()) {
    scoreAgainstTruth(a, r, db, ctx);
  } else {
    std::size_t followed = 0;
    for (const StrokeCheck& c : r.finalStrokeChecks) followed += c.followed;
    std::printf("%zu strands written to %s (%zu strokes, %zu followed; %zu examples; silhouette IoU %.3f against the hair mask)\n",
                r.strands.strandCount(), a.out.c_str(), r.matches.size(), followed, db.size(), r.maskIoU);
  }
}

}  // namespace

void addSingleViewCommand(std::vector<CommandDef>& table) {
  table.push_back({"single-view", "chapter 5: strands from one photo, a few strokes and a hairstyle database",
                   [](CLI::App& sub) -> CommandRunner {
                     auto a = std::make_shared<SingleViewArgs>();
                     sub.add_option("--photo", a->photo, "reference photo (png/jpg)")->required()->check(CLI::ExistingFile);
                     sub.add_option("--strokes", a->strokes, "guide strokes, root to tip (.json)")->check(CLI::ExistingFile);
                     sub.add_option("--trace-strokes", a->traceStrokes,
                                    "synthetic tests: trace N strokes from --truth (needs --camera) instead of --strokes")
                         ->check(CLI::Range(1, 64));
                     sub.add_option("--camera", a->camera, "manual camera (.json) for profiles and backs")->check(CLI::ExistingFile);
                     sub.add_option("--align", a->align, "'auto': align the standard head from the detected face (frontal)");
                     sub.add_option("--mask", a->mask, "hair mask (png, white = hair)")->check(CLI::ExistingFile);
                     sub.add_option("--rough-mask", a->roughMask, "rough hair mask refined with GrabCut")->check(CLI::ExistingFile);
                     sub.add_option("--db", a->db, "hairstyle database (.hdb); default: the built-in one")->check(CLI::ExistingFile);
                     sub.add_option("--cache", a->cache, "cache folder of the built-in database")->capture_default_str();
                     sub.add_option("--strands", a->strands, "strands grown from the scalp")
                         ->check(CLI::Range(1, 200000))->capture_default_str();
                     sub.add_option("--seed", a->seed, "random seed")->capture_default_str();
                     sub.add_option("--out", a->out, "output folder")->required();
                     sub.add_option("--truth", a->truth, "ground-truth strands: print scores against them (synthetic tests)")
                         ->check(CLI::ExistingFile);
                     sub.add_flag("--no-cut", a->noCut, "skip cutting to the mask");
                     sub.add_flag("--no-volume-fit", a->noVolumeFit,
                                  "skip moving the combined hairstyle outward to the mask's silhouette before cutting");
                     sub.add_flag("--no-depth-fit", a->noDepthFit,
                                  "skip bringing hair hidden behind the body forward where the mask shows it");
                     sub.add_flag("--no-deform", a->noDeform, "skip the 2-D orientation deformation (Eq. 5.6)");
                     sub.add_flag("--no-shapes", a->noShapes, "skip helix fitting, ICP and skinning");
                     sub.add_flag("--no-tip-extension", a->noTipExtension,
                                  "keep strands that end inside the hair mask as cut (no growing on to its outline)");
                     sub.add_flag("--no-front-align", a->noFrontAlign,
                                  "skip aligning the strands in view once more to the photo's orientation map");
                     sub.add_flag("--visible-retrieval", a->visibleRetrieval,
                                  "strokes match only strand parts in front of the head (hair crossing to the far side does not count)");
                     addImportOptions(sub, a->import);
                     addTuneOptions(sub, a->tune, registerSingleViewOptions);
                     return [a](CommandContext& ctx) { runSingleViewCommand(*a, ctx); };
                   }});
}

}  // namespace hairdig
