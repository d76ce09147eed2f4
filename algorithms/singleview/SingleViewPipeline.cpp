#include "algorithms/singleview/SingleViewPipeline.h"

#include "algorithms/common/Random.h"
#include "algorithms/singleview/MaskCoverage.h"
#include "algorithms/singleview/StandardHead.h"
#include "algorithms/synth/DefaultHead.h"
#include "io/json/CameraJson.h"
#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <exception>
#include <cstdio>
#include <cstring>
#include <cmath>
#include <limits>
#include <optional>
#include <algorithm>

namespace hairdig {

namespace {

constexpr float kMaxRootDistanceMm = 10.f;   // median root distance from the scalp of an aligned example

class StageTimer {
 public:
  StageTimer(SingleViewResult& result, const SingleViewStageHook& hook, std::string name)
      : result_(result), hook_(hook), name_(std::move(name)), start_(std::chrono::steady_clock::now()) {
    if (hook_) hook_(name_, true, result_);
  }
  ~StageTimer() {
    result_.stages.push_back({name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()});
    if (hook_ && !std::uncaught_exceptions()) hook_(name_, false, result_);
  }

 private:
  SingleViewResult& result_;
  const SingleViewStageHook& hook_;
  std::string name_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

void checkDatabase(const HairstyleDatabase& db, const HeadModel& head, const std::string& name) {
  if (db.empty()) throwInputError(name, "the hairstyle database holds no example");
  if (db.headFingerprint != headFingerprint(head))
    throwInputError(name, "the hairstyle database was built for a different standard head");
  for (std::size_t i = 0; i < db.size(); ++i)
    if (db.examples[i].strands.empty()) throwInputError(name, "example " + std::to_string(i) + " has no strand");
  // Alignment: the examples' roots must lie on the standard head's scalp (a database of strands in
  // other units, another up axis or another head frame has them far from it).
  const auto sdf = headSignedDistance(head);
  const Eigen::AlignedBox3f box = hairBox(head);
  for (std::size_t i = 0; i < db.size(); ++i) {
    const Hairstyle& h = db.examples[i].strands;
    const std::size_t n = h.strandCount(), step = std::max<std::size_t>(1, n / 32);
    std::vector<float> d;
    for (std::size_t s = 0; s < n; s += step) {
      if (h.strandSize(s) == 0) continue;
      const Vec3f& r = h.root(s);
      d.push_back(box.contains(r) ? std::abs(sdf->sample(r)) : std::numeric_limits<float>::infinity());
    }
    if (d.empty()) continue;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    const float median = d[d.size() / 2];
    if (!(median <= kMaxRootDistanceMm)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.0f mm", double(median));
      throwInputError(name, "example " + std::to_string(i) + " ('" + db.examples[i].name +
                                "') is not aligned with the standard head: its strand roots lie a median of " +
                                (std::isfinite(median) ? std::string(buf) : std::string("far (outside the hair volume)")) +
                                " from the scalp (rebuild the database from strands aligned to the head, with the "
                                "right --units / --up)");
    }
  }
}

Camera resolveCamera(const SingleViewInputs& in, const SingleViewOptions& o, std::optional<HeadAlignment>* alignment) {
  const std::string photoName = in.photo.path.empty() ? std::string("photo") : in.photo.path;
  if (in.camera) {
    const Camera& c = *in.camera;
    if (const std::string p = cameraProblem(c); !p.empty()) throw InputError("camera: " + p);
    if (c.width != in.photo.width || c.height != in.photo.height)
      throw InputError("camera: its image is " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                       " but the photo is " + std::to_string(in.photo.width) + "x" + std::to_string(in.photo.height));
    return c;
  }
  if (in.alignment && (in.alignment->camera.width != in.photo.width || in.alignment->camera.height != in.photo.height))
    throw InputError("head alignment: it was made for another photo size");
  const HeadAlignment a = in.alignment ? *in.alignment : alignHeadAutomatic(in.photo, o.alignment);
  if (alignment) *alignment = a;
  return a.camera;
}

Photo projectedHairMask(const Hairstyle& hair, const Camera& camera, int radiusPx) {
  cv::Mat m(camera.height, camera.width, CV_8UC1, cv::Scalar(0));
  for (std::size_t s = 0; s < hair.strandCount(); ++s) {
    const auto pts = hair.strand(s);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      Eigen::Vector2d a, b;
      if (!camera.project(pts[i].cast<double>(), a) || !camera.project(pts[i + 1].cast<double>(), b)) continue;
      cv::line(m, cv::Point(int(std::lround(a.x())), int(std::lround(a.y()))),
               cv::Point(int(std::lround(b.x())), int(std::lround(b.y()))), cv::Scalar(255), 2);
    }
  }
  const int r = std::max(1, radiusPx);
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  cv::morphologyEx(m, m, cv::MORPH_CLOSE, k);
  Photo out = Photo::blank(camera.width, camera.height, 1, 0);
  std::memcpy(out.pixels.data(), m.data, out.pixels.size());
  return out;
}

std::vector<Stroke2D> traceStrokesFromTruth(const Hairstyle& truth, const Camera& camera, int count, std::uint64_t seed,
                                            const HeadModel* head, float minLengthPx) {
  std::vector<Stroke2D> out;
  if (count <= 0 || truth.empty()) return out;
  std::optional<HeadDepthMap> depth;
  if (head) depth = renderHeadDepth(*head, camera);
  struct Candidate {
    std::size_t strand;
    Eigen::Vector2f root, tip;
  };
  std::vector<Candidate> cand;
  for (std::size_t s = 0; s < truth.strandCount(); ++s) {
    const auto pts = truth.strand(s);
    if (pts.size() < 2) continue;
    if (depth && depth->occluded(camera, pts[0], 2.f)) continue;
    bool inside = true;
    float len = 0;
    Eigen::Vector2d prev;
    for (std::size_t i = 0; i < pts.size() && inside; ++i) {
      Eigen::Vector2d px;
      if (!camera.project(pts[i].cast<double>(), px) || px.x() < 2 || px.y() < 2 || px.x() > camera.width - 3 ||
          px.y() > camera.height - 3)
        inside = false;
      if (i) len += float((px - prev).norm());
      prev = px;
    }
    if (!inside || len < minLengthPx) continue;
    Eigen::Vector2d r, t;
    camera.project(pts.front().cast<double>(), r);
    camera.project(pts.back().cast<double>(), t);
    cand.push_back({s, r.cast<float>(), t.cast<float>()});
  }
  if (cand.empty()) return out;
  Rng rng = itemRng(seed, 0);
  std::vector<std::size_t> chosen{std::size_t(uniform01(rng) * cand.size()) % cand.size()};
  std::vector<float> dmin(cand.size(), std::numeric_limits<float>::infinity());
  while (int(chosen.size()) < count && chosen.size() < cand.size()) {
    const Candidate& c = cand[chosen.back()];
    std::size_t best = 0;
    float bd = -1;
    for (std::size_t i = 0; i < cand.size(); ++i) {
      const float d = (cand[i].root - c.root).norm() + 0.5f * (cand[i].tip - c.tip).norm();
      dmin[i] = std::min(dmin[i], d);
      if (dmin[i] > bd) bd = dmin[i], best = i;
    }
    if (bd <= 0) break;
    chosen.push_back(best);
  }
  for (std::size_t ci : chosen) {
    const auto pts = truth.strand(cand[ci].strand);
    const std::vector<Vec3f> r = resamplePolyline(pts, 24);
    Stroke2D s;
    s.kind = StrokeKind::Guide;
    for (const auto& p : r) {
      Eigen::Vector2d px;
      camera.project(p.cast<double>(), px);
      s.points.push_back(px.cast<float>());
    }
    out.push_back(std::move(s));
  }
  return out;
}

SingleViewResult runSingleView(const SingleViewInputs& in, const SingleViewOptions& o, Progress& progress) {
  SingleViewResult r;
  const HeadModel& head = in.head ? *in.head : defaultHead();
  const std::string photoName = in.photo.path.empty() ? std::string("photo") : in.photo.path;
  if (in.photo.empty() || in.photo.width <= 0 || in.photo.height <= 0) throwInputError(photoName, "the photo is empty");
  if (!in.database) throw InputError("single-view: no hairstyle database");
  checkDatabase(*in.database, head, "hairstyle database");
  for (const auto& s : in.strokes)
    if (s.kind == StrokeKind::Guide) r.guideStrokes.push_back(s);
  if (r.guideStrokes.empty() && !in.strokes.empty())
    throwInputError(in.strokesName, "no guide stroke (only example or cut strokes)");
  validateStrokes(r.guideStrokes, in.photo.width, in.photo.height, in.strokesName);
  if (o.strands == 0) throw InputError("single-view: --strands must be at least 1");
  // Masks are checked before any long stage (an empty or missized mask is an input error).
  Photo userMask, roughMask;   // normalised (1 channel, 0 / 255)
  if (!in.mask.empty()) userMask = normalizeHairMask(in.mask, in.photo.width, in.photo.height);
  else if (!in.roughMask.empty()) roughMask = normalizeHairMask(in.roughMask, in.photo.width, in.photo.height);

  {
    StageTimer t(r, in.stageHook, "camera");
    progress.report(0.0, "head alignment");
    r.camera = resolveCamera(in, o, &r.alignment);
  }
  // The standard head's depth in the camera: occlusion for retrieval's mask coverage, the depth
  // fits, cutting and the front-most strands.
  const HeadDepthMap headDepth = renderHeadDepth(head, r.camera);
  progress.checkCancelled();
  {
    StageTimer t(r, in.stageHook, "retrieval");
    progress.report(0.02, "example retrieval");
    const ProjectedDatabase pd = projectDatabase(*in.database, r.camera, o.retrieval.visibleStrandsOnly ? &headDepth : nullptr,
                                                 o.retrieval.occlusionMarginMm);
    // The coverage term needs a mask before the hair-mask stage: the user's, else the rough one.
    std::optional<MaskCells> cells;
    const Photo& known = userMask.empty() ? roughMask : userMask;
    if (o.retrieval.coverageWeight > 0.f && !known.empty()) cells = maskCells(known, o.retrieval.coverageCellPx);
    r.matches = retrieveExamples(pd, r.guideStrokes, o.retrieval, cells ? &*cells : nullptr, &headDepth);
    for (std::size_t k = 0; k < r.matches.size(); ++k)
      if (r.matches[k].example < 0)
        throwInputError(in.strokesName, "stroke " + std::to_string(k) + ": no example strand projects into the photo");
    if (o.combination.consensusWeight > 0) {
      std::vector<int> examples;
      for (const auto& m : r.matches) examples.push_back(m.example);
      r.consensusCosts =
          exampleConsensusCosts(pd, r.guideStrokes, examples, o.retrieval, o.combination.consensusExcessCapPx);
    } else {
      r.consensusCosts.assign(r.matches.size(), 0.0);
    }
  }
  progress.checkCancelled();
  {
    StageTimer t(r, in.stageHook, "combination");
    std::vector<CombinationLabel> labels;
    for (std::size_t k = 0; k < r.matches.size(); ++k)
      labels.push_back({&in.database->examples[std::size_t(r.matches[k].example)].strands, r.matches[k].strand,
                        r.consensusCosts[k]});
    SubProgress sp(progress, 0.05, 0.2, "combination");
    r.combination = combineExamples(labels, head, o.combination, sp);
  }
  {
    StageTimer t(r, in.stageHook, "growth");
    CombinedGrowthOptions go;
    go.strands = o.strands;
    go.seed = splitmix64(o.seed ^ 0x6772);
    go.grower = o.growth;
    SubProgress sp(progress, 0.2, 0.35, "growing the combined hairstyle");
    r.combined = growCombinedHairstyle(r.combination, head, go, sp);
    if (r.combined.empty()) throw InputError("single-view: no strand could be grown from the combined field");
  }
  {
    StageTimer t(r, in.stageHook, "hair mask");
    progress.report(0.35, "hair mask");
    if (!in.mask.empty()) {
      r.hairMask = std::move(userMask);
      r.maskSource = "user";
    } else {
      // GrabCut from everything known: the rough mask or H_c's visible projection (probable hair),
      // the aligned head's face (background), the strokes (definite hair).
      HairMaskPriors priors;
      priors.camera = &r.camera;
      priors.head = &head;
      priors.strokes = r.guideStrokes;
      if (!in.roughMask.empty()) priors.roughMask = &in.roughMask;
      else priors.hair = &r.combined;
      if (r.alignment && r.alignment->eyesDetected) {
        priors.eyes = {r.alignment->leftEye, r.alignment->rightEye};
        priors.faceBox = r.alignment->face;
      }
      r.hairMask = automaticHairMask(in.photo, priors, o.mask, &r.maskTrimap);
      r.maskSource = in.roughMask.empty() ? "grabcut from the combined hairstyle, head and strokes"
                                          : "grabcut from the rough mask, head and strokes";
    }
  }
  progress.checkCancelled();
  if (o.volumeFit) {
    StageTimer t(r, in.stageHook, "volume fit");
    progress.report(0.37, "fitting the hair volume to the mask");
    r.fitted = fitVolumeToSilhouette(r.combined, r.hairMask, r.camera, head, o.volume, &r.volumeFit);
  } else {
    r.fitted = r.combined;
  }
  progress.checkCancelled();
  {
    StageTimer t(r, in.stageHook, "orientation map");
    SubProgress sp(progress, 0.375, 0.44, "orientation map");
    r.orientation = computeOrientationMap(in.photo, &r.hairMask, o.orientation, sp);
  }
  if (o.depthFit) {
    StageTimer t(r, in.stageHook, "depth fit");
    progress.report(0.44, "bringing hidden hair in front of the body");
    r.fitted = fitDepthToSilhouette(r.fitted, r.hairMask, r.camera, head, headDepth, o.depth, &r.depthFit, &r.orientation);
  }
  {
    StageTimer t(r, in.stageHook, "cutting");
    progress.report(0.45, "cutting to the mask");
    if (o.cut) {
      r.cut = cutStrands(r.fitted, r.hairMask, r.camera, &headDepth, o.cutting, &r.cutStats);
      if (r.cut.empty()) throwInputError(photoName, "no strand of the combined hairstyle lies inside the hair mask");
    } else {
      r.cut = r.fitted;
    }
  }
  r.strands = r.cut;
  const auto visible = visibleRoots(r.strands, r.camera, &headDepth);
  if (o.deform) {
    StageTimer t(r, in.stageHook, "deformation");
    SubProgress sp(progress, 0.47, 0.75, "deforming visible strands (Eq. 5.6)");
    const std::vector<std::uint8_t> which =
        o.deformHiddenRoots ? std::vector<std::uint8_t>(r.strands.strandCount(), 1) : visible;
    r.deformedStrands = deformStrandsToOrientationMap(r.strands, r.camera, r.orientation, which, o.deformation, sp);
  }
  r.deformed = r.strands;
  if (o.refineShapes) {
    StageTimer t(r, in.stageHook, "strand shapes");
    SubProgress sp(progress, 0.75, 1.0, "strand shapes");
    r.strands = refineStrandShapes(r.strands, r.camera, o.shapes, sp, &r.shapeStats,
                                   o.keepVisibleProjection ? &visible : nullptr);
    if (o.shapeMaxMoveMm > 0 && r.strands.offsets() == r.deformed.offsets()) {
      auto& pts = r.strands.points();
      const auto& before = r.deformed.points();
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Vec3f d = pts[i] - before[i];
        const float len = d.norm();
        if (len > o.shapeMaxMoveMm) pts[i] = before[i] + d * (o.shapeMaxMoveMm / len);
      }
    }
    if (!o.refineHiddenRoots && r.strands.offsets() == r.deformed.offsets()) {
      auto& pts = r.strands.points();
      const auto& before = r.deformed.points();
      for (std::size_t s = 0; s < r.strands.strandCount(); ++s)
        if (!visible[s])
          std::copy(before.begin() + std::ptrdiff_t(r.strands.strandBegin(s)),
                    before.begin() + std::ptrdiff_t(r.strands.strandEnd(s)),
                    pts.begin() + std::ptrdiff_t(r.strands.strandBegin(s)));
    }
  }
  if (o.depthFit && o.depthFitFinal) {
    StageTimer t(r, in.stageHook, "final depth fit");
    r.strands = fitDepthToSilhouette(r.strands, r.hairMask, r.camera, head, headDepth, o.depth, &r.depthFitFinal,
                                     &r.orientation);
  }
  if (o.alignFront) {
    StageTimer t(r, in.stageHook, "front alignment");
    SubProgress mp(progress, 0.96, 0.97, "orientation map for the front alignment");
    const OrientationMap fine =
        o.frontFineMap ? computeOrientationMap(in.photo, &r.hairMask, o.frontOrientation, mp) : OrientationMap{};
    const auto front = frontStrands(r.strands, r.camera, &headDepth, o.frontMinPixels);
    SubProgress dp(progress, 0.97, 0.99, "aligning the strands in view to the photo");
    r.frontAlignedStrands =
        deformStrandsToOrientationMap(r.strands, r.camera, o.frontFineMap ? fine : r.orientation, front, o.frontAlignment, dp);
  }
  if (o.cut && o.recutFinal) {
    StageTimer t(r, in.stageHook, "re-cut");
    StrandCutterOptions co = o.cutting;
    co.lengthVariation = 0;
    Hairstyle recut = cutStrands(r.strands, r.hairMask, r.camera, &headDepth, co, &r.recutStats);
    if (!recut.empty()) r.strands = std::move(recut);
  }
  progress.report(1.0, "single-view done");
  return r;
}

}  // namespace hairdig
