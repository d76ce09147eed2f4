// SingleViewEvaluation: scores of a single-view result against a synthetic ground truth (the
// targets of the chapter-5 pipeline; the thesis evaluates visually, sec. 5.5.3):
// Both renders use renderPhoto at the photo's own sampling (scoringSupersample: 2 x 2 samples per
// pixel, as `synth photo` renders the photo and writes its true orientation map).
// - silhouette IoU: the hair masks of renderPhoto for result and truth in the photo's camera;
// - orientation error: mean sign-free angle (degrees) between the rendered 2-D orientation maps,
//   over the pixels of the truth mask that the result covers too (per pixel: the doubled-angle
//   mean of the front-most strands' projected tangents at the pixel's samples; where wavy strands
//   of different phase cross this is a crosshatch, so even the truth smoothed over a few pixels
//   is well off its own map; sampling both renders like the photo keeps that floor low);
// - filtered orientation error: the same mean, with both renders' orientations first smoothed
//   identically at the scale of the photo's orientation map (orientationFilterSigmaPx): per render the
//   structure tensor of the unit tangents t t^T (= the doubled-angle vector (cos 2a, sin 2a)) is
//   Gaussian-filtered inside its hair mask (normalised convolution) and its principal direction
//   taken; this compares the hair flow a filter bank can see, not which strand lies on top;
// - F1 at (4 mm, 40 deg) of common/StrandMetrics.
// baselineHairstyle gives the comparison "single best retrieved example" (no combination, no
// cutting or refinement): of the examples retrieved for the strokes, the one that best explains
// all strokes together (the smallest sum over the strokes of its retrieval cost D(U_k, E)), its
// strands' field grown from the scalp inside its hair volume.
#pragma once

#include "algorithms/singleview/SingleViewPipeline.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/OrientationMap.h"
#include "model/Photo.h"
#include "model/Progress.h"

namespace hairdig {

struct SingleViewScores {
  double silhouetteIoU = 0;
  double orientationErrorDeg = 0;           // per pixel (primary)
  double orientationErrorFilteredDeg = 0;   // both renders smoothed at orientationFilterSigmaPx (see above)
  double f1 = 0, precision = 0, recall = 0;   // at (4 mm, 40 deg)
};

// Gaussian std-dev (px) of the filtered orientation error: the photo's orientation map's own
// scale, the along-strand std-dev of the default Gabor kernel (OrientationMap2DOptions sigma / gamma
// = 2.4 px).
constexpr double orientationFilterSigmaPx = 2.4;

// Samples per pixel per axis of both scoring renders (PhotoRenderOptions' default, the photo's).
constexpr int scoringSupersample = 2;

// An orientation render smoothed as the filtered error does (angle of the Gaussian-filtered
// structure tensor inside `mask`; confidence = its coherence in [0, 1], 0 outside the mask).
OrientationMap smoothOrientation(const OrientationMap& map, const Photo& mask, double sigmaPx);

SingleViewScores scoreSingleView(const Hairstyle& result, const Hairstyle& truth, const Camera& camera,
                                 const HeadModel& head, Progress& progress);

// The same scores against a truth already rendered with renderPhoto in `camera` (scoringSupersample),
// so one truth render serves several results.
SingleViewScores scoreSingleView(const Hairstyle& result, const RenderedPhoto& truthRender, const Hairstyle& truth,
                                 const Camera& camera, const HeadModel& head, Progress& progress);

// The baseline (see above). `database` is the one the result was retrieved from.
Hairstyle baselineHairstyle(const SingleViewResult& result, const HairstyleDatabase& database, const HeadModel& head,
                            std::size_t strands, Progress& progress,
                            const StrokeRetrievalOptions& retrieval = StrokeRetrievalOptions{});

// The index (into result.matches) of the baseline's example.
// head: the standard head, for retrieval.visibleStrandsOnly (nullptr = every strand point counts).
std::size_t baselineMatch(const SingleViewResult& result, const HairstyleDatabase& database,
                          const StrokeRetrievalOptions& retrieval = StrokeRetrievalOptions{},
                          const HeadModel* head = nullptr);

}  // namespace hairdig
