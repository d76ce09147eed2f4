#include "algorithms/capture/CapturePipeline.h"

#include "algorithms/capture/CloudValidation.h"
#include "algorithms/common/KdTree.h"
#include "algorithms/common/OrientationField.h"
#include "algorithms/common/StrandGrower.h"
#include "model/Error.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <sstream>
#include <unordered_set>

namespace hairdig {

namespace {

class StageTimer {
 public:
  StageTimer(CaptureResult& r, std::string name) : r_(r), name_(std::move(name)), t0_(std::chrono::steady_clock::now()) {}
  void done(std::size_t count) {
    r_.stages.push_back({name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(), count});
  }

 private:
  CaptureResult& r_;
  std::string name_;
  std::chrono::steady_clock::time_point t0_;
};

// An input error of a front stage, with the validation warnings appended (they often name the
// likely cause: missing orientations, suspicious units).
std::string withNotes(std::string message, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) message += "; note: " + w;
  return message;
}

// The head stage: the given head, or the default one fitted to the cloud (HeadFitter) with its
// doubts as warnings.
void placeHead(const CaptureInputs& in, const CaptureOptions& o, Progress& progress, CaptureResult& res) {
  StageTimer st(res, "head");
  if (in.head.mesh.empty()) throw InputError("capture: no head model (pass the default head or --head)");
  if (in.headIsFitted) {
    res.head = in.head;
  } else {
    SubProgress sp(progress, 0.0, 0.04, "head fit");
    HeadFitResult fit;
    try {
      fit = fitHeadToCloud(in.cloud, in.head, o.headFit, sp);
    } catch (const InputError& e) {
      throw InputError(withNotes(in.cloudName + ": " + e.what() + " (pass a head placed on the cloud with --head)",
                                 res.warnings));
    }
    res.head = fit.fitted;
    res.headFit = fit.quality;
    for (const auto& problem : fit.quality.problems)
      res.warnings.push_back(formatInputError(in.cloudName, "head fit doubtful: " + problem));
  }
  st.done(res.head.mesh.faces.size());
}

// The hair segmentation stage (res.isHair); fewer than 50 hair points is an input error naming
// where the points went.
void segmentHairPoints(const CaptureInputs& in, const CaptureOptions& o, const CloudCheck& check, Progress& progress,
                       CaptureResult& res) {
  StageTimer st(res, "hair segmentation");
  SubProgress sp(progress, 0.04, 0.07, "hair segmentation");
  HairSegmentationOptions so = o.segmentation;
  if (!check.orientationsUsable) so.useOrientationCoherence = false;
  const HairSegmentationResult seg = segmentHair(in.cloud, res.head, so, sp);
  res.isHair = seg.isHair;
  if (seg.radiusScale > 1.f) {
    char note[160];
    std::snprintf(note, sizeof note,
                  "point spacing about %.1f mm: hair segmentation radii scaled by %.2f", seg.spacingMm,
                  seg.radiusScale);
    res.warnings.push_back(formatInputError(in.cloudName, note));
  }
  if (seg.hair < 50)
    throw InputError(withNotes(in.cloudName + ": no hair found (" + std::to_string(seg.hair) + " of " +
                     std::to_string(in.cloud.size()) + " points lie " + std::to_string(int(so.minHeadDistanceMm)) +
                     "-" + std::to_string(int(so.maxHeadDistanceMm)) + " mm outside the head in a dense surface: " +
                     std::to_string(seg.body) + " on or inside the head, " + std::to_string(seg.far) +
                     " too far, " + std::to_string(seg.sparse + seg.detached) +
                     " isolated); likely cause: a scan without hair, a head placed off the cloud (--head), or "
                     "a cloud not in millimetres", res.warnings));
  st.done(seg.hair);
}

// The orientations of the points (res.orientations) and their weights: the cloud's own, else
// estimated from the photos with their cameras, else from the points' line structure.
std::vector<float> pointOrientations(const CaptureInputs& in, const CaptureOptions& o, const CloudCheck& check,
                                     Progress& progress, CaptureResult& res) {
  std::vector<float> weight;
  if (check.orientationsUsable) {
    res.orientations = in.cloud.orientations;
    if (in.cloud.hasConfidence()) weight = in.cloud.confidence;
    return weight;
  }
  StageTimer st(res, "orientation estimation");
  SubProgress sp(progress, 0.07, 0.1, "orientations");
  const bool photos = !in.photos.empty() && in.photos.size() == in.cameras.size();
  PointOrientationResult est =
      photos ? estimateOrientationsFromPhotos(in.cloud, &res.isHair, in.photos, in.cameras, &res.head, o.orientation, sp)
             : estimateOrientationsFromLines(in.cloud, &res.isHair, o.orientation, sp);
  res.warnings.push_back(formatInputError(
      in.cloudName, "orientations estimated from " +
                        std::string(photos ? std::to_string(in.photos.size()) + " photos" : "the points' line structure") +
                        " for " + std::to_string(est.estimated) + " hair points"));
  res.orientations = std::move(est.orientations);
  weight = std::move(est.confidence);
  res.orientationsEstimated = true;
  st.done(est.estimated);
  return weight;
}

// The cover strands stage (Sec. 3.2): grown from the hair points' orientation field.
void coverStrands(const CaptureInputs& in, const CaptureOptions& o, const std::vector<float>& weight,
                  Progress& progress, CaptureResult& res) {
  StageTimer st(res, "cover strands");
  SubProgress sp(progress, 0.1, 0.15, "cover strands");
  CoverStrandInputs ci;
  ci.cloud = &in.cloud;
  ci.isHair = &res.isHair;
  ci.orientations = &res.orientations;
  ci.confidence = weight.empty() ? nullptr : &weight;
  ci.head = &res.head;
  res.coverStrands = growCoverStrands(ci, o.cover, sp);
  if (res.coverStrands.empty())
    throw InputError(withNotes(in.cloudName + ": no cover strands could be grown (the hair points carry no "
                                         "consistent orientations)", res.warnings));
  st.done(res.coverStrands.strandCount());
}

// The example strands (Sec. 3.3): the chosen simulated databases (all, a list, or selected by a
// voting trial), placed on the head, and the sketched examples.
void gatherExamples(const CaptureInputs& in, const CaptureOptions& o, const ScalpSurface& scalp, Progress& progress,
                    CaptureResult& res) {
  const float top = scalpTopLocalY(res.head);
  Hairstyle sketched;
  if (!in.sketchStrokes.empty()) {
    StageTimer st(res, "sketched examples");
    sketched = sketchedExampleStrands(in.sketchStrokes, in.cameras, in.cloud, res.isHair, o.sketch);
    if (sketched.empty())
      throw InputError("sketched strokes: none of the example strokes lies over the captured cloud (check --camera)");
    st.done(sketched.strandCount());
  }
  std::vector<int> chosen;
  const bool haveDbs = in.databases && !in.databases->empty();
  if (haveDbs && o.databaseMode != DatabaseMode::None) {
    StageTimer st(res, "database selection");
    const int nd = static_cast<int>(in.databases->size());
    if (o.databaseMode == DatabaseMode::All) {
      for (int d = 0; d < nd; ++d) chosen.push_back(d);
    } else if (o.databaseMode == DatabaseMode::List) {
      for (int d : o.databaseList) {
        if (d < 0 || d >= nd) throw InputError("--db: database index " + std::to_string(d) + " out of range");
        chosen.push_back(d);
      }
    } else {
      SubProgress sp(progress, 0.15, 0.3, "database selection");
      res.selection = selectDatabases(res.coverStrands, *in.databases, res.head, scalp, o.databaseOptions, o.voting,
                                      o.selection, sp);
      chosen = res.selection.selected;
    }
    res.selection.selected = chosen;
    placeExampleDatabases(res.examples, *in.databases, chosen, res.head, o.databaseOptions, top, o.voteExamples);
    st.done(chosen.size());
  } else {
    res.examples.pivot = canonicalExampleToWorld(res.head, o.databaseOptions, top)
                             .apply(o.databaseOptions.boundary.centre.cast<float>());
  }
  if (!sketched.empty()) appendWorldExamples(res.examples, sketched, "sketch", o.voteExamples.samples);
  res.exampleSources = res.examples.databaseNames;
  if (res.examples.size() == 0)
    throw InputError("no example strands: give simulated databases (--db auto|all|list) or sketched examples");
}

// The synthesis stage (Sec. 3.4-3.5): strands from the clusters, with the hair points' own or
// estimated orientations.
void synthesizeStrands(const CaptureInputs& in, const CaptureOptions& o, const ScalpSurface& scalp,
                       const HeadDistance& headProx, Progress& progress, CaptureResult& res) {
  StageTimer st(res, "synthesis");
  SubProgress sp(progress, 0.8, 1.0, "strand synthesis");
  std::vector<Vec3f> hairPos, hairDir;
  // The cloud's own orientations or the estimated ones (res.orientations, one per point).
  if (res.orientations.size() == in.cloud.size())
    for (std::size_t i = 0; i < in.cloud.size() && i < res.isHair.size(); ++i)
      if (res.isHair[i]) {
        hairPos.push_back(in.cloud.positions[i]);
        hairDir.push_back(res.orientations[i]);
      }
  res.synthesis =
      synthesizeFromClusters(res.coverStrands, res.voting, scalp, headProx, o.synthesis, sp, hairPos, hairDir);
  st.done(res.synthesis.strands.strandCount());
}

}  // namespace

void parseDatabaseSpec(const std::string& spec, const std::vector<ExampleDatabaseParams>& params, CaptureOptions& o,
                       std::vector<std::string>& sketchFiles) {
  o.databaseList.clear();
  if (spec.empty() || spec == "auto") {
    o.databaseMode = DatabaseMode::Auto;
    return;
  }
  bool any = false, auto_ = false, all = false, none = false;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    if (item.rfind("sketch:", 0) == 0) {
      if (item.size() == 7) throw InputError("--db: 'sketch:' needs a strokes file (sketch:strokes.json)");
      sketchFiles.push_back(item.substr(7));
      continue;
    }
    if (item == "auto") { auto_ = true; continue; }
    if (item == "all") { all = true; continue; }
    if (item == "none") { none = true; continue; }
    int found = -1;
    for (std::size_t d = 0; d < params.size(); ++d)
      if (exampleDatabaseName(params[d]) == item) found = static_cast<int>(d);
    if (found < 0) {
      char* end = nullptr;
      const long v = std::strtol(item.c_str(), &end, 10);
      if (end && *end == '\0' && v >= 0 && v < static_cast<long>(params.size())) found = static_cast<int>(v);
    }
    if (found < 0) {
      std::string names;
      for (const auto& p : params) names += (names.empty() ? "" : ", ") + exampleDatabaseName(p);
      throw InputError("--db: unknown database '" + item + "' (use auto, all, none, sketch:FILE, an index 0-" +
                       std::to_string(params.size() - 1) + " or a name: " + names + ")");
    }
    o.databaseList.push_back(found);
    any = true;
  }
  if (any) o.databaseMode = DatabaseMode::List;
  else if (all) o.databaseMode = DatabaseMode::All;
  else if (none) o.databaseMode = DatabaseMode::None;
  else if (auto_ || sketchFiles.empty()) o.databaseMode = DatabaseMode::Auto;
  else o.databaseMode = o.sketchReplaces ? DatabaseMode::None : DatabaseMode::Auto;
}

CaptureResult runCapture(const CaptureInputs& in, const CaptureOptions& o, Progress& progress) {
  CaptureResult res;
  // Validation.
  CloudCheck check;
  {
    StageTimer st(res, "validation");
    check = validateCaptureCloud(in.cloud, in.cloudName);
    res.warnings = check.warnings;
    st.done(in.cloud.size());
  }
  progress.checkCancelled();
  placeHead(in, o, progress, res);
  const ScalpSurface scalp(res.head);
  const HeadDistance headProx(res.head);
  // Hair points and cover strands.
  if (in.coverStrands) {
    res.coverStrands = *in.coverStrands;
    res.isHair.assign(in.cloud.size(), 1);
    if (in.cloud.hasOrientations()) res.orientations = in.cloud.orientations;
  } else {
    segmentHairPoints(in, o, check, progress, res);
    const std::vector<float> weight = pointOrientations(in, o, check, progress, res);
    coverStrands(in, o, weight, progress, res);
  }
  progress.checkCancelled();
  gatherExamples(in, o, scalp, progress, res);
  {
    StageTimer st(res, "voting");
    SubProgress sp(progress, 0.3, 0.8, "strand voting");
    const ExampleIndex index(res.examples);
    res.voting = voteAndCluster(res.coverStrands, index, scalp, o.voting, sp);
    st.done(res.voting.votes.size());
  }
  synthesizeStrands(in, o, scalp, headProx, progress, res);
  if (res.synthesis.strands.empty())
    throw InputError(in.cloudName + ": no strand could be synthesised (" + std::to_string(res.voting.clusters.size()) +
                     " clusters); the examples do not fit the cover strands");
  progress.report(1.0, "capture done");
  return res;
}

}  // namespace hairdig
