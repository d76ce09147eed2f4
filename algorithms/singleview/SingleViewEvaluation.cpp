#include "algorithms/singleview/SingleViewEvaluation.h"

#include "algorithms/common/StrandMetrics.h"
#include "model/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>

namespace hairdig {

OrientationMap smoothOrientation(const OrientationMap& map, const Photo& mask, double sigmaPx) {
  if (mask.width != map.width || mask.height != map.height || mask.channels != 1)
    throw InputError("orientation smoothing: the mask does not match the orientation map");
  const int w = map.width, h = map.height;
  cv::Mat1f c(h, w, 0.f), s(h, w, 0.f), m(h, w, 0.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (mask.row(y)[x]) {
        const float a = map.angle[map.index(x, y)];
        c(y, x) = std::cos(2 * a);
        s(y, x) = std::sin(2 * a);
        m(y, x) = 1.f;
      }
  if (sigmaPx > 0) {
    cv::GaussianBlur(c, c, cv::Size(0, 0), sigmaPx, sigmaPx, cv::BORDER_CONSTANT);
    cv::GaussianBlur(s, s, cv::Size(0, 0), sigmaPx, sigmaPx, cv::BORDER_CONSTANT);
    cv::GaussianBlur(m, m, cv::Size(0, 0), sigmaPx, sigmaPx, cv::BORDER_CONSTANT);
  }
  OrientationMap out(w, h);
  constexpr double kPi = 3.14159265358979323846;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!mask.row(y)[x] || !(m(y, x) > 0)) continue;
      const std::size_t i = out.index(x, y);
      double a = 0.5 * std::atan2(double(s(y, x)), double(c(y, x)));
      if (a < 0) a += kPi;
      if (a >= kPi) a -= kPi;
      out.angle[i] = float(a);
      out.confidence[i] = float(std::min(1.0, std::hypot(double(c(y, x)), double(s(y, x))) / m(y, x)));
    }
  return out;
}

SingleViewScores scoreSingleView(const Hairstyle& result, const Hairstyle& truth, const Camera& camera,
                                 const HeadModel& head, Progress& progress) {
  PhotoRenderOptions ro;
  ro.camera = camera;
  ro.supersample = scoringSupersample;
  SubProgress p1(progress, 0.0, 0.3, "render truth");
  const RenderedPhoto t = renderPhoto(truth, head, ro, p1);
  SubProgress rest(progress, 0.3, 1.0, "score");
  return scoreSingleView(result, t, truth, camera, head, rest);
}

SingleViewScores scoreSingleView(const Hairstyle& result, const RenderedPhoto& t, const Hairstyle& truth,
                                 const Camera& camera, const HeadModel& head, Progress& progress) {
  if (t.hairMask.width != camera.width || t.hairMask.height != camera.height)
    throw InputError("scoring: the truth render does not match the camera's image size");
  PhotoRenderOptions ro;
  ro.camera = camera;
  ro.supersample = scoringSupersample;
  SubProgress p2(progress, 0.0, 0.5, "render result");
  const RenderedPhoto r = renderPhoto(result, head, ro, p2);
  SingleViewScores s;
  const OrientationMap tf = smoothOrientation(t.orientation, t.hairMask, orientationFilterSigmaPx);
  const OrientationMap rf = smoothOrientation(r.orientation, r.hairMask, orientationFilterSigmaPx);
  std::size_t inter = 0, uni = 0, n = 0;
  double err = 0, errFiltered = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const bool a = t.hairMask.row(y)[x] != 0, b = r.hairMask.row(y)[x] != 0;
      inter += a && b;
      uni += a || b;
      if (a && b) {
        const std::size_t i = t.orientation.index(x, y);
        err += orientationAngleDifference(t.orientation.angle[i], r.orientation.angle[i]);
        errFiltered += orientationAngleDifference(tf.angle[i], rf.angle[i]);
        ++n;
      }
    }
  s.silhouetteIoU = uni ? double(inter) / uni : 0;
  s.orientationErrorDeg = n ? err / n * 180.0 / 3.14159265358979323846 : 90;
  s.orientationErrorFilteredDeg = n ? errFiltered / n * 180.0 / 3.14159265358979323846 : 90;
  EvalOptions eo;
  eo.thresholds = {{4.f, 40.f}};
  SubProgress p3(progress, 0.5, 1.0, "strand metrics");
  const EvalResult e = evaluateStrands(result, truth, eo, p3);
  s.f1 = e.thresholds[0].f1;
  s.precision = e.thresholds[0].precision;
  s.recall = e.thresholds[0].recall;
  return s;
}

std::size_t baselineMatch(const SingleViewResult& result, const HairstyleDatabase& db,
                          const StrokeRetrievalOptions& retrieval, const HeadModel* head) {
  if (result.matches.empty()) throw InputError("baseline: no retrieved example");
  std::optional<HeadDepthMap> depth;
  if (head && retrieval.visibleStrandsOnly) depth = renderHeadDepth(*head, result.camera);
  std::size_t best = 0;
  double bestCost = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < result.matches.size(); ++k) {
    const int e = result.matches[k].example;
    if (e < 0 || std::size_t(e) >= db.size()) throw InputError("baseline: a match is not in the database");
    bool seen = false;
    for (std::size_t j = 0; j < k; ++j) seen = seen || result.matches[j].example == e;
    if (seen) continue;
    double total = 0;
    for (const auto& stroke : result.guideStrokes)
      total += exampleStrokeCost(db.examples[std::size_t(e)].strands, result.camera, stroke, retrieval,
                                 depth ? &*depth : nullptr);
    if (total < bestCost) bestCost = total, best = k;
  }
  return best;
}

Hairstyle baselineHairstyle(const SingleViewResult& result, const HairstyleDatabase& db, const HeadModel& head,
                            std::size_t strands, Progress& progress, const StrokeRetrievalOptions& retrieval) {
  const std::size_t best = baselineMatch(result, db, retrieval, &head);
  CombinedGrowthOptions go;
  go.strands = strands;
  return growFromField(result.combination.fields.at(best), &result.combination.volumes.at(best), head, go, progress);
}

}  // namespace hairdig
