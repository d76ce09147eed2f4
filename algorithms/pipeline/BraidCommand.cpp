// `hairdig braid --scan scan.ply --scale-lines lines.json --out DIR [--types all|three-strand,...]
//  [--patches extra.json ...] [--seed S] [--truth truth-centerlines.json] [--tune KEY=VALUE ...]`: chapter 4, braid capture
// with procedural patches (runBraidCapture in algorithms/braid/BraidPipeline.h). Writes to DIR:
// labels.ply (the scan with a per-point label: the chosen patch, -1 = unbraided), patches.json
// (database, per-type fitting errors, chosen patches), centerlines.json (BraidCurves.h), tubes.obj,
// strands.data and summary.json (counts, errors, timings, the scale correction and the braid evidence
// ratio of the chosen patches; with --truth also the accuracy).
#include "algorithms/pipeline/CommandTable.h"

#include "algorithms/braid/BraidCurves.h"
#include "algorithms/braid/BraidEvaluation.h"
#include "algorithms/braid/BraidOptionRegistry.h"
#include "algorithms/braid/BraidPipeline.h"
#include "algorithms/pipeline/BraidRunArgs.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/pipeline/HeadPoseArgs.h"
#include "algorithms/pipeline/TuneArgs.h"
#include "io/MeshIO.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/json/JsonSchema.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <sstream>

namespace hairdig {
namespace {

// The result-shaping arguments are BraidRunArgs (shared with the desktop application).
struct BraidArgs : BraidRunArgs {
  std::string scan, lines, out, truth;
  std::vector<std::string> patches;
  HeadArgs head;
  TuneArgs tune;
};

nlohmann::ordered_json vec(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

void runBraidCommand(const BraidArgs& a, CommandContext& ctx) {
  BraidInputs in;
  BraidOptions opt = braidOptionsFrom(a);
  applyTunes(a.tune, registerBraidOptions, opt);
  {
    RunReport::Stage s(ctx.report, "read inputs");
    in.scan = readPointCloudPly(a.scan);
    in.scanName = a.scan;
    in.scaleLines = readScaleLinesJson(a.lines);
    in.scaleLinesName = a.lines;
    for (const auto& p : a.patches) in.extraPatches.push_back(readSketchedBraidJson(p));
    s.set("points", in.scan.size()).set("extra_patches", in.extraPatches.size());
  }
  if (opt.types.empty() && in.extraPatches.empty())
    throw InputError("braid: the patch database is empty (--types none and no --patches)");
  std::shared_ptr<const HeadModel> head = resolveHead(a.head, {nullptr, &in.scan, {}});
  if (a.headPose) {
    auto placed = std::make_shared<HeadModel>(*head);
    placed->transform = *a.headPose;
    head = placed;
  }
  in.head = head.get();
  BraidCurveSet truth;
  if (!a.truth.empty()) truth = readBraidCurvesJson(a.truth);

  BraidResult r;
  {
    RunReport::Stage s(ctx.report, "braid capture");
    r = runBraidCapture(in, opt, ctx.progress);
    s.set("database_patches", r.database.size()).set("candidates", r.candidates.size())
        .set("selected_patches", r.structure.selected.size()).set("braid_points", r.structure.braidPoints)
        .set("braids", r.structure.curves.braids.size()).set("centerlines", r.structure.curves.centerlineCount())
        .set("strands", r.strands.strands.strandCount()).set("best_type", r.bestType)
        .set("scale_correction", r.scaleCorrection);
    for (const auto& [k, v] : r.stageSeconds) s.set(k + "_seconds", v);
  }
  RunReport::Stage s(ctx.report, "write");
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) throw InputError(a.out + ": cannot create the output folder (" + ec.message() + ")");
  const fs::path d(a.out);
  PointCloud labelled = in.scan;
  labelled.labels.assign(r.structure.pointLabel.begin(), r.structure.pointLabel.end());
  writePointCloudPly((d / "labels.ply").string(), labelled);
  writeBraidCurvesJson((d / "centerlines.json").string(), r.structure.curves);
  writeMesh((d / "tubes.obj").string(), r.structure.tubes);
  if (!a.noStrands) saveHairstyle((d / "strands.data").string(), r.strands.strands);

  nlohmann::ordered_json pj;
  pj["format"] = "hairdig-braid-patches";
  pj["version"] = 1;
  pj["measured_scale_mm"] = {{"width", r.measuredScale.x()}, {"period", r.measuredScale.y()},
                             {"thickness", r.measuredScale.z()}};
  nlohmann::ordered_json te = nlohmann::ordered_json::array();
  for (const auto& t : r.typeErrors) te.push_back({{"type", t.type}, {"error", t.error}});
  pj["type_errors"] = te;
  pj["best_type"] = r.bestType;
  nlohmann::ordered_json chosen = nlohmann::ordered_json::array();
  std::vector<int> braidOf(r.candidates.size(), -1);
  for (std::size_t b = 0; b < r.structure.chains.size(); ++b)
    for (int c : r.structure.chains[b]) braidOf[std::size_t(c)] = int(b);
  std::vector<int> points(r.candidates.size(), 0);
  for (int l : r.structure.pointLabel)
    if (l >= 0) ++points[std::size_t(l)];
  for (int c : r.structure.selected) {
    const BraidCandidate& bc = r.candidates[std::size_t(c)];
    const Eigen::Quaternionf q(bc.fit.rotation);
    chosen.push_back({{"label", c}, {"name", bc.name}, {"type", braidTypeName(bc.type)}, {"error", bc.fit.error},
                      {"points", points[std::size_t(c)]}, {"braid", braidOf[std::size_t(c)]},
                      {"scale", vec(bc.fit.scale)}, {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}},
                      {"translation", vec(bc.fit.translation)}, {"center", vec(bc.fit.center)}});
  }
  pj["patches"] = chosen;
  writeJsonFile((d / "patches.json").string(), pj);

  nlohmann::ordered_json sj;
  sj["best_type"] = r.bestType;
  sj["structure_type"] = r.structure.curves.type;
  sj["braids"] = r.structure.curves.braids.size();
  sj["centerlines"] = r.structure.curves.centerlineCount();
  sj["braid_points"] = r.structure.braidPoints;
  sj["scan_points"] = in.scan.size();
  sj["selected_patches"] = r.structure.selected.size();
  sj["strands"] = r.strands.strands.strandCount();
  sj["strands_in_braid"] = r.strands.enteredBraid;
  sj["braid_field_seconds"] = r.strands.braidFieldSeconds;
  sj["braid_field_cells"] = r.strands.braidFieldCells;
  sj["scale_correction"] = r.scaleCorrection;
  sj["measured_scale_mm"] = {{"width", r.measuredScale.x()}, {"period", r.measuredScale.y()},
                             {"thickness", r.measuredScale.z()}};
  // Braid evidence of the chosen patches: their orientation term over the straight-hair term
  // (BraidPatchFitter::evidence); a patch counts as braid when it is <= the limit.
  {
    double worst = 0, sum = 0;
    for (int c : r.structure.selected) {
      const auto& e = r.candidates[std::size_t(c)].evidence;
      const double q = e.straightOrientation > 0.f ? double(e.patchOrientation / e.straightOrientation) : 0.0;
      worst = std::max(worst, q);
      sum += q;
    }
    sj["evidence_ratio"] = {{"max", worst},
                            {"mean", r.structure.selected.empty() ? 0.0 : sum / double(r.structure.selected.size())},
                            {"limit", opt.braidEvidenceRatio}};
  }
  for (const auto& [k, v] : r.stageSeconds) sj["seconds"][k] = v;
  if (!a.truth.empty()) {
    const CenterlineError ce = centerlineError(truth, r.structure.curves);
    nlohmann::ordered_json ev;
    ev["centerline_error_mm"] = ce.mean;
    ev["truth_to_pred_mm"] = ce.truthToPred;
    ev["pred_to_truth_mm"] = ce.predToTruth;
    ev["truth_coverage"] = ce.coverage;
    if (!a.noStrands) {
      const StrandRetention ret = braidStrandRetention(r.strands.strands, truth);
      ev["strands_entering_braid"] = ret.entered;
      ev["strands_staying_to_end"] = ret.stayed;
      ev["retention"] = ret.fraction;
    }
    sj["evaluation"] = ev;
    s.set("centerline_error_mm", ce.mean).set("truth_coverage", ce.coverage);
  }
  writeJsonFile((d / "summary.json").string(), sj);
}

}  // namespace

void addBraidCommand(std::vector<CommandDef>& table) {
  table.push_back({"braid", "chapter 4: braid capture with procedural patches", [](CLI::App& sub) -> CommandRunner {
                     auto a = std::make_shared<BraidArgs>();
                     sub.add_option("--scan", a->scan, "hair point cloud (.ply with normals and orientations, mm)")
                         ->required()->check(CLI::ExistingFile);
                     sub.add_option("--scale-lines", a->lines, "the three scale lines (.json, hairdig-braid-scale-lines)")
                         ->required()->check(CLI::ExistingFile);
                     sub.add_option("--out", a->out, "output folder")->required();
                     sub.add_option("--types", a->types,
                                    "database types: all, none, or a list of three-strand,four-strand,dutch-five-strand,fishtail")
                         ->capture_default_str();
                     sub.add_option("--patches", a->patches, "extra sketched patches (.json, hairdig-braid-patch)")
                         ->check(CLI::ExistingFile);
                     sub.add_option("--seed", a->seed, "random seed")->capture_default_str();
                     sub.add_option("--starts", a->starts, "random starts per patch (thesis: 100)")
                         ->check(CLI::Range(1, 10000))->capture_default_str();
                     sub.add_option("--strands", a->strands, "output strands (roots sampled)")
                         ->check(CLI::Range(1, 1000000))->capture_default_str();
                     sub.add_option("--scale-factor", a->scaleFactor, "multiply the scale-line estimate (robustness tests)")
                         ->check(CLI::Range(0.2, 5.0))->capture_default_str();
                     sub.add_flag("--no-strands", a->noStrands, "stop after the structure analysis");
                     sub.add_flag("--no-tails", a->noTails, "no tail patches in the database");
                     sub.add_option("--truth", a->truth, "ground-truth centerlines (synth braid) to evaluate against")
                         ->check(CLI::ExistingFile);
                     addHeadOptions(sub, a->head);
                     addHeadPoseOption(sub, a->headPose);
                     addTuneOptions(sub, a->tune, registerBraidOptions);
                     return [a](CommandContext& ctx) { runBraidCommand(*a, ctx); };
                   }});
}

}  // namespace hairdig
