#include "algorithms/pipeline/HeadArgs.h"

#include "algorithms/capture/DerivedScalp.h"
#include "algorithms/scene/DefaultHead.h"
#include "io/HeadIO.h"
#include "model/Error.h"
#include "model/Log.h"

#include <CLI/CLI.hpp>

#include <filesystem>

namespace hairdig {

void addHeadOptions(CLI::App& sub, HeadArgs& args) {
  sub.add_option("--head", args.mesh, "head mesh (.obj .ply .off .stl; any frame: see --head-units, --head-up, --forward) "
                                      "instead of the default head")
      ->check(CLI::ExistingFile)
      ->type_name("MESH");
  sub.add_option("--scalp", args.scalp,
                 "scalp mask of --head: vertex list (.txt/.json) or texture (.png); without it a scalp is derived "
                 "(from strand roots or scan hair points, else a hairline) and written beside the output")
      ->check(CLI::ExistingFile)
      ->type_name("MASK");
  sub.add_option("--head-units", args.units, "units of --head")->check(CLI::IsMember({"mm", "cm", "m"}))->capture_default_str();
  sub.add_option("--head-up", args.up, "up axis of --head (z: z up, converted to y up)")
      ->check(CLI::IsMember({"y", "z"}))
      ->capture_default_str();
  sub.add_option("--forward", args.forward,
                 "the axis the face of --head looks along (after --head-up): +z, -z, +x, -x, or auto (found from the "
                 "mesh: its left-right mirror plane and the nose standing out of the front profile)")
      ->check(CLI::IsMember({"+z", "-z", "+x", "-x", "z", "x", "auto"}))
      ->capture_default_str();
}

std::string scalpPathBeside(const std::string& out) {
  if (out.empty()) return {};
  const std::filesystem::path p(out);
  return (p.parent_path() / (p.stem().string() + ".scalp.txt")).string();
}

std::shared_ptr<const HeadModel> resolveHead(const HeadArgs& args, const HeadEvidence& evidence) {
  if (args.mesh.empty()) {
    if (!args.scalp.empty()) throw InputError(args.scalp + ": --scalp given without --head");
    return std::shared_ptr<const HeadModel>(&defaultHead(), [](const HeadModel*) {});
  }
  HeadFrame frame;
  if (!parseLengthUnit(args.units, frame.units)) throw InputError(args.mesh + ": --head-units: unknown unit '" + args.units + "'");
  if (!parseUpAxis(args.up, frame.up)) throw InputError(args.mesh + ": --head-up: unknown axis '" + args.up + "'");
  if (!parseForward(args.forward, frame.forward))
    throw InputError(args.mesh + ": --forward: unknown axis '" + args.forward + "' (+z, -z, +x, -x or auto)");
  Forward used = frame.forward;
  auto head = std::make_shared<HeadModel>(readHeadModel(args.mesh, args.scalp, frame, &used));
  if (frame.forward == Forward::Auto) logInfo(args.mesh, ": --forward auto: the face looks along ", forwardName(used));
  if (!args.scalp.empty()) return head;
  DerivedScalp d;
  if (evidence.strands && evidence.strands->strandCount() > 0) d = scalpFromRoots(*head, *evidence.strands);
  else if (evidence.cloud && !evidence.cloud->empty()) d = scalpFromHairPoints(*head, *evidence.cloud);
  if (d.scalpVertices == 0 && d.evidence != ScalpEvidence::Roots) {
    if (d.evidence == ScalpEvidence::HairPoints)
      logWarning(args.mesh, ": no scan hair points lie over the head's scalp region; using a hairline from height");
    d = scalpFromHairline(*head);
  }
  if (d.scalpVertices == 0)
    throw InputError(args.mesh + ": no scalp could be derived from " + scalpEvidenceName(d.evidence) +
                     " (the head and the hair do not meet: check --head-units, --head-up, --forward; or pass --scalp)");
  head->scalpWeight = std::move(d.scalpWeight);
  std::string where = "not written";
  if (!evidence.scalpOut.empty()) {
    writeScalpVertexList(evidence.scalpOut, *head);
    where = "written to " + evidence.scalpOut + " (edit it and pass it back with --scalp)";
  }
  logInfo(args.mesh, ": no --scalp: derived a scalp of ", d.scalpVertices, " of ", head->mesh.vertices.size(),
          " vertices from ", scalpEvidenceName(d.evidence), "; ", where);
  if (d.evidence == ScalpEvidence::Roots && d.medianRootDistanceMm > 10.f)
    logWarning(args.mesh, ": the strand roots lie ", d.medianRootDistanceMm,
               " mm from the head (median): head and strands look like different frames (--head-units, --head-up, --forward)");
  return head;
}

void reportHeadFitQuality(const HeadFitQuality& q, RunReport::Stage& stage, const std::string& cloudPath, bool fitted,
                          bool strict) {
  stage.set("inlier_share", q.inlierShare)
      .set("face_neck_points", q.facePoints)
      .set("inliers", q.inliers)
      .set("rms_mm", q.rmsMm)
      .set("scale", q.scale)
      .set("scale_min", q.minScale)
      .set("scale_max", q.maxScale)
      .set("hair_inside_share", q.insideShare)
      .set("quality", q.ok() ? "ok" : "doubtful");
  logInfo(fitted ? "head fit: " : "head as given: ", q.summary());
  if (q.ok()) return;
  std::string problems;
  for (const auto& p : q.problems) problems += (problems.empty() ? "" : "; ") + p;
  const std::string advice =
      fitted ? "the default head does not seem to match this scan: pass the scanned person's head with --head MESH "
               "(and --scalp), or --no-head-fit to keep the default head where it is"
             : "the --head does not seem to sit on this scan: check --head-units, --head-up and --forward";
  const std::string msg = cloudPath + ": " + (fitted ? "head fit" : "head placement") + " doubtful (" + problems + "); " + advice;
  if (strict) throw InputError(msg + " (--strict)");
  logWarning(msg);
}

}  // namespace hairdig
