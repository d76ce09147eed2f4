// SingleViewEvaluation: scores of a single-view result against a synthetic ground truth (the
// targets of the chapter-5 pipeline; the thesis evaluates visually, sec. 5.5.3):
// - silhouette IoU: the hair masks of renderPhoto for result and truth in the photo's camera;
// - orientation error: mean sign-free angle (degrees) between the rendered 2-D orientation maps,
//   over the pixels of the truth mask that the result covers too;
// - F1 at (4 mm, 40 deg) of common/StrandMetrics.
// baselineHairstyle gives the comparison "single best retrieved example" (no combination, no
// cutting or refinement): of the examples retrieved for the strokes, the one that best explains
// all strokes together (the smallest sum over the strokes of its retrieval cost D(U_k, E)), its
// strands' field grown from the scalp inside its hair volume.
#pragma once

#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/synth/PhotoRenderer.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Progress.h"

namespace hairdig {

struct SingleViewScores {
  double silhouetteIoU = 0;
  double orientationErrorDeg = 0;
  double f1 = 0, precision = 0, recall = 0;   // at (4 mm, 40 deg)
};

SingleViewScores scoreSingleView(const Hairstyle& result, const Hairstyle& truth, const Camera& camera,
                                 const HeadModel& head, Progress& progress);

// The same scores against a truth already rendered with renderPhoto in `camera` (supersample 1),
// so one truth render serves several results.
SingleViewScores scoreSingleView(const Hairstyle& result, const RenderedPhoto& truthRender, const Hairstyle& truth,
                                 const Camera& camera, const HeadModel& head, Progress& progress);

// The baseline (see above). `database` is the one the result was retrieved from.
Hairstyle baselineHairstyle(const SingleViewResult& result, const HairstyleDatabase& database, const HeadModel& head,
                            std::size_t strands, Progress& progress,
                            const StrokeRetrievalOptions& retrieval = StrokeRetrievalOptions{});

// The index (into result.matches) of the baseline's example.
std::size_t baselineMatch(const SingleViewResult& result, const HairstyleDatabase& database,
                          const StrokeRetrievalOptions& retrieval = StrokeRetrievalOptions{});

}  // namespace hairdig
