// SingleViewPipeline: chapter 5 end to end (single-view hair modeling with a hairstyle database):
//   camera (manual, or automatic head alignment, 5.3) -> example retrieval per stroke (5.3.1,
//   Eq. 5.1-5.2) -> combination of the retrieved examples by alpha-expansion (5.3.2, Eq. 5.3-5.5)
//   -> the combined hairstyle H_c grown from the scalp -> hair mask (user, or automaticHairMask:
//   GrabCut from a rough one or from H_c's visible projection, with the aligned head's face as
//   background and the strokes as definite hair) -> fitting H_c's volume to the mask's silhouette
//   (SilhouetteVolumeFit, beyond the thesis: strands moved outward where the mask extends beyond
//   them) -> bringing hidden hair forward over the body where the mask shows it (DepthSilhouetteFit,
//   beyond the thesis) -> cutting to the mask (5.3.3) -> the 2-D orientation map
//   (5.4.1) -> deformation of the visible strands (Eq. 5.6) -> piecewise-helix depth, k-means,
//   non-rigid ICP and skinning (5.4.2-5.4.3) -> the strands in view aligned to the photo's
//   orientation once more (alignFront, beyond the thesis) -> the final strands cut to the mask
//   once more (recutFinal, beyond the thesis).
// Every stage is a function of its own header (the GUI calls them one by one); runSingleView
// chains them and records per-stage timings.
#pragma once

#include "algorithms/singleview/DepthSilhouetteFit.h"
#include "algorithms/singleview/HairMask.h"
#include "algorithms/singleview/HairstyleCombination.h"
#include "algorithms/singleview/HairstyleDatabase.h"
#include "algorithms/singleview/HeadAlignment.h"
#include "algorithms/common/OrientationMap2D.h"
#include "algorithms/singleview/SilhouetteVolumeFit.h"
#include "algorithms/singleview/StrandCutter.h"
#include "algorithms/singleview/StrandDeformation2D.h"
#include "algorithms/singleview/StrandShapeRefinement.h"
#include "algorithms/singleview/StrokeCheck.h"
#include "algorithms/singleview/StrokeRetrieval.h"
#include "algorithms/singleview/TipExtension.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/OrientationMap.h"
#include "model/Photo.h"
#include "model/Progress.h"
#include "model/Stroke2D.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hairdig {

struct SingleViewResult;
// Called when a stage of runSingleView begins (begin = true) and ends, with the result so far (a
// caller times the stages with its own clock and reads the stage's counts at its end).
using SingleViewStageHook = std::function<void(const std::string& stage, bool begin, const SingleViewResult& partial)>;

struct SingleViewInputs {
  Photo photo;                                  // the reference photo (RGB)
  std::vector<Stroke2D> strokes;                // guide strokes, root -> tip (other kinds are ignored)
  std::optional<Camera> camera;                 // manual camera; empty = automatic head alignment
  std::optional<HeadAlignment> alignment;       // automatic alignment done beforehand (used when camera is empty)
  Photo mask;                                   // user hair mask (1 channel); empty = none
  Photo roughMask;                              // rough mask refined by GrabCut (used when mask is empty)
  const HairstyleDatabase* database = nullptr;  // required
  const HeadModel* head = nullptr;              // the standard head (nullptr = defaultHead())
  std::string strokesName = "strokes";          // for messages
  SingleViewStageHook stageHook;                // optional
};

struct SingleViewOptions {
  std::size_t strands = 10000;                  // strands grown from the scalp for H_c
  std::uint64_t seed = 1;
  HeadAlignmentOptions alignment;
  StrokeRetrievalOptions retrieval;
  HairstyleCombinationOptions combination;
  StrandGrowerOptions growth;                   // H_c growth (1 mm steps, 100 points per strand)
  HairMaskOptions mask;
  OrientationMap2DOptions orientation;
  bool volumeFit = true;                        // move H_c outward to the mask's silhouette before cutting (SilhouetteVolumeFit)
  SilhouetteVolumeFitOptions volume;
  // Beyond the thesis: after the volume fit, strands hidden behind the head/body where the mask
  // shows hair nobody covers are re-routed in front of the body along their view rays (DepthSilhouetteFit).
  bool depthFit = true;
  DepthSilhouetteFitOptions depth;
  bool cut = true;                              // 5.3.3 cutting to the mask
  StrandCutterOptions cutting;
  // Beyond the thesis: after the cut, strands whose tips end well inside the mask grow on along the
  // photo's orientation map to its outline (TipExtension; the cut only shortens).
  bool extendTips = true;
  TipExtensionOptions tipExtension;
  bool deform = true;                           // 5.4.1 Eq. 5.6
  bool deformHiddenRoots = false;               // also deform strands whose root is hidden (default: visible roots only)
  StrandDeformationOptions deformation;
  bool refineShapes = true;                     // 5.4.2-5.4.3
  StrandShapeOptions shapes;
  bool keepVisibleProjection = true;            // the shape stage changes only the depth of visible strands
  // false (beyond the thesis): strands whose root is hidden keep their shape through the shape
  // stage (the photo does not show them; skinning them from the cluster centres only adds error).
  bool refineHiddenRoots = true;
  // Beyond the thesis: the shape stage moves no point further than this from its place before the
  // stage (mm, 0 = unlimited; visible strands move along their view rays, so this bounds their
  // depth change; the skinning's depth swings far from the cluster centres cost precision).
  float shapeMaxMoveMm = 3.f;
  // Beyond the thesis (front alignment): after the shape stage and the final depth fit, the strands
  // that show in the view (frontStrands: front-most at >= frontMinPixels pixels, whatever their
  // root) are deformed once more by Eq. 5.6 with frontAlignment's weights towards an orientation
  // map of the photo at frontOrientation's (finer) filter scale. Only image positions change (each
  // sample keeps its camera depth, the root stays): the shape stage's skinning and the depth fit
  // move the projections of strands with a hidden root freely, and at the thesis weights the
  // visible ones follow the map only partly. Measurements: docs/experiments.md.
  bool alignFront = true;
  int frontMinPixels = 4;
  StrandDeformationOptions frontAlignment{.alpha1 = 30};
  bool frontFineMap = true;                     // false: align to `orientation`'s map
  // The fine map also filters the photo's red-blue chroma (OrientationMap2DOptions::chromaWeight,
  // beyond the thesis), so strands that differ in tint rather than brightness show.
  OrientationMap2DOptions frontOrientation{.sigma = 1.f, .lambda = 2.5f, .refinementIterations = 2, .chromaWeight = 3.f};
  // Beyond the thesis: the cut (5.3.3, without a second length variation) applied once more to the
  // final strands. The shape stage's depth changes move the projections of strands with a hidden
  // root (and any refit strand) across the mask's outline; the photo says there is no hair there.
  bool recutFinal = true;
  // Beyond the thesis: the depth fit applied once more to the final strands, before the re-cut (the
  // shape stage's depth changes can take re-routed strands back behind the body).
  bool depthFitFinal = true;
  // Beyond the thesis: every guide stroke is checked against H_c after growth and against the
  // final strands (StrokeCheck); a stroke the result does not follow is reported.
  StrokeCheckOptions strokeCheck;
};

struct SingleViewStage {
  std::string name;
  double seconds = 0;
};

struct SingleViewResult {
  Camera camera;
  std::optional<HeadAlignment> alignment;       // set when the camera came from the face detector
  std::vector<RetrievalMatch> matches;          // one per guide stroke
  std::vector<double> consensusCosts;           // per match: its example's exampleConsensusCosts (px per sample)
  std::vector<Stroke2D> guideStrokes;
  CombinationResult combination;
  Hairstyle combined;                           // H_c (grown from the combined field)
  Photo hairMask;                               // 1 channel 0/255
  Photo maskTrimap;                             // the GrabCut trimap (TrimapLabel values; empty for a user mask)
  std::string maskSource;                       // "user", "grabcut from the rough mask, head and strokes",
                                                // "grabcut from the combined hairstyle, head and strokes"
  OrientationMap orientation;
  Hairstyle fitted;                             // H_c after the volume and depth fits (= combined when off)
  SilhouetteVolumeFitStats volumeFit;
  DepthSilhouetteFitStats depthFit;             // the depth fit (depthFit)
  DepthSilhouetteFitStats depthFitFinal;        // the depth fit of the final strands (depthFitFinal)
  Hairstyle cut;                                // after cutting
  CutStats cutStats;
  TipExtensionStats tipExtension;               // the tip extension after the cut (extendTips)
  std::size_t deformedStrands = 0;
  std::size_t frontAlignedStrands = 0;          // strands of the front alignment (alignFront)
  Hairstyle deformed;                           // after Eq. 5.6, before the shape stage (= cut when off)
  StrandShapeStats shapeStats;
  Hairstyle strands;                            // the final result (after the shape stage and the re-cut)
  CutStats recutStats;                          // the re-cut of the final strands (recutFinal)
  std::vector<StrokeCheck> strokeChecks;        // per guide stroke: H_c after growth
  std::vector<StrokeCheck> finalStrokeChecks;   // per guide stroke: the final strands
  double maskIoU = 0;                           // the final strands' visible silhouette vs the hair mask
  std::vector<SingleViewStage> stages;
};

// Throws InputError on bad input (no database, incompatible database, strokes outside the photo,
// empty mask, no face for automatic alignment, ...). Polls cancellation.
SingleViewResult runSingleView(const SingleViewInputs& inputs, const SingleViewOptions& options, Progress& progress);

// The camera of the inputs: the manual one (checked against the photo size) or automatic alignment.
Camera resolveCamera(const SingleViewInputs& inputs, const SingleViewOptions& options,
                     std::optional<HeadAlignment>* alignment = nullptr);

// A rough hair mask from a hairstyle's projection (points splatted, closed and dilated by radiusPx).
Photo projectedHairMask(const Hairstyle& hair, const Camera& camera, int radiusPx);

// Checks that a database can be used with `head`: non-empty, built for the same standard head
// (fingerprint), and aligned to it (the median distance of every example's sampled strand roots
// from the scalp at most 10 mm). Throws InputError naming the database and the example.
void checkDatabase(const HairstyleDatabase& db, const HeadModel& head, const std::string& name);

// Guide strokes traced from a ground-truth hairstyle for synthetic tests and the demo: `count`
// strands whose roots are visible (not behind the head) and that project into the image with at
// least minLengthPx, spread over the image by farthest-point sampling of their projected roots and
// tips, each projected and resampled to 24 points (root -> tip). Deterministic for a seed.
std::vector<Stroke2D> traceStrokesFromTruth(const Hairstyle& truth, const Camera& camera, int count, std::uint64_t seed,
                                            const HeadModel* head = nullptr, float minLengthPx = 60.f);

}  // namespace hairdig
