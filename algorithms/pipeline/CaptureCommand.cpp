// `hairdig capture --cloud scan.ply --out strands.data [--head head.obj --scalp scalp.png] [--strict]
//  [--db auto|all|none|ID,...|sketch:strokes.json] [--camera cams.json] [--votes votes.json]
//  [--inspect DIR] [--baseline-out B] [--seed S] [--strands N] [--cache DIR] [--tune KEY=VALUE ...]`: chapter 3, robust hair capture with
// simulated examples (runCapture in algorithms/capture/CapturePipeline.h). The 18 Super-Helices
// databases come from the simulate-db cache (simulated on first use).
#include "algorithms/pipeline/CommandTable.h"

#include "algorithms/capture/CaptureOptionRegistry.h"
#include "algorithms/capture/CapturePipeline.h"
#include "algorithms/capture/CloudValidation.h"
#include "algorithms/capture/HeadFitter.h"
#include "algorithms/capture/ScalpGrowthBaseline.h"
#include "algorithms/capture/VotesJson.h"
#include "algorithms/pipeline/CaptureRunArgs.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/pipeline/HeadPoseArgs.h"
#include "algorithms/pipeline/StrandExport.h"
#include "algorithms/pipeline/TuneArgs.h"
#include "io/ImageIO.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/json/CameraJson.h"
#include "io/json/StrokesJson.h"
#include "model/Error.h"
#include "model/Log.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <utility>

namespace hairdig {
namespace {

// The result-shaping arguments are CaptureRunArgs (shared with the desktop application).
struct CaptureArgs : CaptureRunArgs {
  std::string cloud, out, cameras, votes, inspect, baselineOut, cache = defaultExampleCacheDir();
  std::vector<std::string> photos;
  HeadArgs head;
  bool strict = false;
  TuneArgs tune;
  ExportArgs exportArgs;
};

// Simulation guides for an .abc groom: one per wisp, its scalp root followed by its centreline
// from the first sample its strands use (Sec. 3.5: the strands of a wisp follow its centreline).
Hairstyle wispGuides(const SynthesisResult& s) {
  Hairstyle g;
  for (const Wisp& w : s.wisps) {
    if (w.rootIndex < 0 || std::size_t(w.rootIndex) >= w.centreline.size()) continue;
    std::vector<Vec3f> pts{w.root};
    pts.insert(pts.end(), w.centreline.begin() + w.rootIndex, w.centreline.end());
    g.addStrand(pts);
  }
  return g;
}

void runCaptureCommand(const CaptureArgs& a, CommandContext& ctx) {
  CaptureInputs in;
  std::vector<std::string> sketchFiles;
  CaptureOptions opt =
      captureOptionsFrom(a, &sketchFiles, [&a](CaptureOptions& o) { applyTunes(a.tune, registerCaptureOptions, o); });
  {
    RunReport::Stage s(ctx.report, "read cloud");
    in.cloud = readPointCloudPly(a.cloud);
    in.cloudName = a.cloud;
    s.set("points", in.cloud.size());
  }
  // Refuse unusable clouds before the example databases are loaded or simulated (clouds without
  // usable orientations are accepted: runCapture estimates them from --photo or the line structure).
  const CloudCheck check = validateCaptureCloud(in.cloud, a.cloud);
  in.head = *resolveHead(a.head, {nullptr, &in.cloud, scalpPathBeside(a.out)});
  if (a.headPose) in.head.transform = *a.headPose;
  // The default head is fitted to the cloud (HeadFitter) here, before any database work, so a
  // cloud without a head fails fast; a --head is taken as placed. Either way its quality is
  // reported, and a doubtful one warns (or, with --strict, stops).
  in.headIsFitted = true;
  if (!a.head.given() && !a.noHeadFit) {
    RunReport::Stage s(ctx.report, "head fit");
    SubProgress sp(ctx.progress, 0.0, 0.03, "head fit");
    HeadFitResult fit;
    try {
      fit = fitHeadToCloud(in.cloud, in.head, opt.headFit, sp);
    } catch (const InputError& e) {
      std::string msg = a.cloud + ": " + e.what() + " (pass a head placed on the cloud with --head)";
      for (const auto& w : check.warnings) msg += "; note: " + w;
      throw InputError(msg);
    }
    in.head = fit.fitted;
    reportHeadFitQuality(fit.quality, s, a.cloud, true, a.strict);
  } else if (a.head.given()) {
    RunReport::Stage s(ctx.report, "head check");
    reportHeadFitQuality(assessHeadFit(in.cloud, in.head, opt.headFit), s, a.cloud, false, a.strict);
  }
  if (!a.cameras.empty()) in.cameras = readCamerasJson(a.cameras);
  for (const auto& p : a.photos) in.photos.push_back(readPhoto(p));
  if (!in.photos.empty() && in.photos.size() != in.cameras.size())
    throw InputError("--photo: " + std::to_string(in.photos.size()) + " photos but " + std::to_string(in.cameras.size()) +
                     " cameras in --camera");
  for (const auto& f : sketchFiles) {
    const auto strokes = readStrokesJson(f);
    for (const auto& s : strokes)
      if (s.kind == StrokeKind::Example) in.sketchStrokes.push_back(s);
    if (in.sketchStrokes.empty()) throw InputError(f + ": no stroke of kind \"example\" (sketched example strands)");
  }
  if (!in.sketchStrokes.empty() && in.cameras.empty())
    throw InputError("--db sketch:...: the strokes need the camera of the photo they were drawn on (--camera cams.json)");
  std::vector<ExampleDatabase> dbs;
  if (opt.databaseMode != DatabaseMode::None) {
    RunReport::Stage s(ctx.report, "example databases");
    ExampleCacheStats stats;
    SubProgress sp(ctx.progress, 0.0, 0.05, "example databases");
    dbs = loadCaptureDatabases(a.cache, captureDatabaseParameters(a), opt, sp, &stats);
    s.set("databases", dbs.size()).set("loaded", stats.loaded).set("simulated", stats.simulated);
    in.databases = &dbs;
  }
  const CaptureResult r = runCapture(in, opt, ctx.progress);
  for (const auto& w : r.warnings) logWarning(w);
  for (const auto& st : r.stages) {
    RunReport::Stage s(ctx.report, st.name);
    s.set("seconds_inner", st.seconds).set("count", st.count);
    if (st.name == "database selection") s.set("databases", r.exampleSources);
  }
  if (!r.exampleSources.empty()) {
    std::string names;
    for (const auto& n : r.exampleSources) names += (names.empty() ? "" : ", ") + n;
    logInfo("capture: examples from " + names);
  }
  {
    RunReport::Stage s(ctx.report, "write");
    const Hairstyle guides = wispGuides(r.synthesis);
    writeStrandsOut(a.out, r.strands(), a.exportArgs, &r.head, &guides);
    if (!a.votes.empty()) writeVotesJson(a.votes, r);
    if (!a.inspect.empty()) writeCaptureInspection(a.inspect, r);
    s.set("strands", r.strands().strandCount());
  }
  if (!a.baselineOut.empty()) {
    // The comparison method of the chapter-3 evaluation, with as many strands as the capture.
    RunReport::Stage s(ctx.report, "scalp-growth baseline");
    ScalpBaselineOptions bo;
    bo.strands = r.strands().strandCount();
    bo.seed = a.seed;
    const Hairstyle baseline = growBaselineFromScalp(in.cloud, r.isHair, r.head, bo, ctx.progress);
    writeStrandsOut(a.baselineOut, baseline, a.exportArgs, &r.head);
    s.set("strands", baseline.strandCount());
  }
  std::string dbNames;
  for (const auto& n : r.exampleSources) dbNames += (dbNames.empty() ? "" : ", ") + n;
  std::printf("capture: %zu cover strands, examples from %s, %zu votes, %zu clusters, %zu wisps -> %zu strands "
              "(%zu cover-anchored) in %s\n",
              r.coverStrands.strandCount(), dbNames.c_str(), r.voting.votes.size(), r.voting.clusters.size(),
              r.synthesis.wisps.size(), r.strands().strandCount(), r.synthesis.coverAnchored, a.out.c_str());
}

}  // namespace

void addCaptureCommand(std::vector<CommandDef>& table) {
  table.push_back(
      {"capture", "chapter 3: strands from a point cloud with simulated examples (votes, mean shift, wisps)",
       [](CLI::App& sub) -> CommandRunner {
         auto a = std::make_shared<CaptureArgs>();
         sub.add_option("--cloud", a->cloud, "captured point cloud (.ply, mm; orientations ox oy oz optional: estimated from --photo or the points)")
             ->required()->check(CLI::ExistingFile);
         sub.add_option("--out", a->out, "output strands (.hair .data .obj .usda .abc)")->required();
         addExportOptions(sub, a->exportArgs);
         addHeadOptions(sub, a->head);
         addHeadPoseOption(sub, a->headPose);
         sub.add_flag("--no-head-fit", a->noHeadFit,
                      "use the default head where it is (default: fit it to the cloud; a --head is never refitted)");
         sub.add_flag("--strict", a->strict,
                      "exit 2 when the head fit (or a --head as placed) misses its quality thresholds (default: warn)");
         sub.add_option("--db", a->db,
                        "example databases: auto (select 1-5 by fitting error), all, none, a comma list of indices "
                        "0-17 (0-35 with --db-set extended) or names (c0.03_k1.5), and/or sketch:strokes.json (sketched examples)")
             ->capture_default_str();
         sub.add_option("--db-set", a->dbSet,
                        "the databases --db chooses from: thesis (the 18 of Sec. 3.3, kappa1^0 0.01-0.06 /mm) or "
                        "extended (beyond the thesis: 36, kappa1^0 up to 0.12 /mm, for tight curls; simulated into "
                        "the cache on first use, see simulate-db --curvature-max)")
             ->check(CLI::IsMember({"thesis", "extended"}))
             ->capture_default_str();
         sub.add_flag("--sketch-joins", a->sketchJoins, "sketched examples join the selected databases (default: replace)");
         sub.add_option("--camera", a->cameras, "cameras (.json) of the photos / of the photo the strokes were drawn on")
             ->check(CLI::ExistingFile);
         sub.add_option("--photo", a->photos, "photos (one per camera)")->check(CLI::ExistingFile);
         sub.add_option("--votes", a->votes, "write the votes, their 2-D PCA projection and the modes (.json)");
         sub.add_option("--baseline-out", a->baselineOut,
                        "also write the scalp-growth baseline (strands grown from the scalp through the hair points' "
                        "orientation field, no examples; as many strands as the capture)");
         sub.add_option("--inspect", a->inspect, "write cover strands, clusters, ribbons and wisps (+ index.json) here");
         sub.add_option("--seed", a->seed, "random seed")->capture_default_str();
         sub.add_option("--strands", a->strands, "number of output strands")->check(CLI::Range(1, 2000000))
             ->capture_default_str();
         sub.add_option("--error-threshold", a->errorThreshold, "T_E of Eq. 3.4: mean matching error of a vote (mm)")
             ->check(CLI::PositiveNumber)->capture_default_str();
         sub.add_option("--member-threshold", a->memberThreshold, "T_E when a mode reveals its cover strands (mm)")
             ->check(CLI::PositiveNumber)->capture_default_str();
         sub.add_option("--voting-covers", a->votingCovers, "cover strands that vote (spread subset)")
             ->check(CLI::Range(1, 1000000))->capture_default_str();
         sub.add_option("--wisp-max-width", a->wispMaxWidth, "widest wisp the output strands spread over (mm)")
             ->check(CLI::NonNegativeNumber)->capture_default_str();
         sub.add_option("--tip-extension", a->tipExtension,
                        "example samples kept beyond the last matched one (-1 = the whole example)")
             ->capture_default_str();
         addTuneOptions(sub, a->tune, registerCaptureOptions);
         sub.add_option("--cache", a->cache, "example database cache folder (see simulate-db)")->capture_default_str();
         return [a](CommandContext& ctx) { runCaptureCommand(*a, ctx); };
       }});
}

}  // namespace hairdig
