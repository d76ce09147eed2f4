#include "algorithms/singleview/SingleViewEvaluation.h"

#include "algorithms/common/StrandMetrics.h"
#include "model/Error.h"

#include <cmath>
#include <limits>

namespace hairdig {

SingleViewScores scoreSingleView(const Hairstyle& result, const Hairstyle& truth, const Camera& camera,
                                 const HeadModel& head, Progress& progress) {
  PhotoRenderOptions ro;
  ro.camera = camera;
  ro.supersample = 1;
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
  ro.supersample = 1;
  SubProgress p2(progress, 0.0, 0.5, "render result");
  const RenderedPhoto r = renderPhoto(result, head, ro, p2);
  SingleViewScores s;
  std::size_t inter = 0, uni = 0, n = 0;
  double err = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const bool a = t.hairMask.row(y)[x] != 0, b = r.hairMask.row(y)[x] != 0;
      inter += a && b;
      uni += a || b;
      if (a && b) {
        const std::size_t i = t.orientation.index(x, y);
        err += orientationAngleDifference(t.orientation.angle[i], r.orientation.angle[i]);
        ++n;
      }
    }
  s.silhouetteIoU = uni ? double(inter) / uni : 0;
  s.orientationErrorDeg = n ? err / n * 180.0 / 3.14159265358979323846 : 90;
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
                          const StrokeRetrievalOptions& retrieval) {
  if (result.matches.empty()) throw InputError("baseline: no retrieved example");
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
      total += exampleStrokeCost(db.examples[std::size_t(e)].strands, result.camera, stroke, retrieval);
    if (total < bestCost) bestCost = total, best = k;
  }
  return best;
}

Hairstyle baselineHairstyle(const SingleViewResult& result, const HairstyleDatabase& db, const HeadModel& head,
                            std::size_t strands, Progress& progress, const StrokeRetrievalOptions& retrieval) {
  const std::size_t best = baselineMatch(result, db, retrieval);
  CombinedGrowthOptions go;
  go.strands = strands;
  return growFromField(result.combination.fields.at(best), &result.combination.volumes.at(best), head, go, progress);
}

}  // namespace hairdig
