// PhotoModeling: the computations behind the photo workflow of the desktop app (chapter 5, and the
// user-sketched examples of 3.6), run on JobRunner's worker thread. They only read their inputs
// (shared, immutable) and return new data; the PhotoWorkspace applies the results as commands.
//   - makeSyntheticPhoto: a synthetic portrait (scene/PhotoRenderer) of a preset hairstyle.
//   - buildQuickDatabase: a small in-memory hairstyle database (a few presets and their mirrors,
//     few strands) for trying the workflow without building the default database, and for tests.
//   - runStrokeModel: the single-view pipeline's first stages (camera, retrieval per guide stroke,
//     Eq. 5.1-5.2, combination, Eq. 5.3-5.5, and the combined hairstyle H_c grown from the scalp),
//     the very stages `hairdig single-view` runs, with its options; H_c coloured by label; the
//     example strokes re-projected into 3-D (SketchedExamples, 3.6).
//   - runCut: StrandCutter on a hairstyle with the painted mask (5.3.3).
//   - headWireframe: contour lines of the standard head (horizontal and vertical sections and the
//     hairline) for the projected overlay.
#pragma once

#include "algorithms/singleview/HairstyleDatabase.h"
#include "algorithms/singleview/SingleViewRun.h"
#include "algorithms/singleview/StrandCutter.h"
#include "algorithms/singleview/StrokeRetrieval.h"
#include "model/Camera.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Photo.h"
#include "model/PointCloud.h"
#include "model/Progress.h"
#include "model/Stroke2D.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hairdig {

struct SyntheticPhotoOptions {
  std::string preset = "wavy";   // hairstylePresetNames()
  int strands = 4000;            // strands of the rendered hairstyle
  int size = 768;                // photo width = height (px)
  std::uint64_t seed = 1;        // hairstyle and rendering seed
  std::string view = "front";    // viewCameraNames(): front, right, back, ...
};

struct SyntheticPhoto {
  std::shared_ptr<const HeadModel> head;
  std::shared_ptr<const Hairstyle> truth;
  Photo image;      // RGB
  Photo hairMask;   // 1 channel, 255 = hair
  Camera camera;    // the true camera (not given to the user's photo layer)
};

SyntheticPhoto makeSyntheticPhoto(const SyntheticPhotoOptions& options, Progress& progress);

// A frontal camera guess centred in the image (eyes at 45 % of the height, inter-ocular distance
// 13 % of the smaller side): where the head starts before alignment.
Camera unalignedCameraGuess(int width, int height);

struct QuickDatabaseOptions {
  std::vector<std::string> presets = {"straight-short", "straight-long", "wavy", "bob-bangs", "ponytail"};
  std::size_t sourceStrands = 600;   // synthesised per style
  HairstyleDatabaseOptions database = quick();
  static HairstyleDatabaseOptions quick() {
    HairstyleDatabaseOptions o;
    o.regrowStrands = 400;
    o.storedStrands = 400;
    o.storedPoints = 16;
    o.fieldVoxelMm = 8.f;
    return o;
  }
};

HairstyleDatabase buildQuickDatabase(const HeadModel& head, const QuickDatabaseOptions& options, Progress& progress);

struct StrokeModelInputs {
  std::shared_ptr<const HairstyleDatabase> database;   // required when there are guide strokes
  // The photo's single-view pipeline (algorithms/singleview/SingleViewRun): the preview runs its
  // stages through growth, Finish strands the rest, so both compute what `hairdig single-view`
  // computes from the same photo, strokes, camera, mask and options. Required with guide strokes.
  std::shared_ptr<SingleViewRun> pipeline;
  std::shared_ptr<const HeadModel> head;               // the standard head (null = defaultHead())
  std::shared_ptr<const Photo> photo;                  // required when there are guide strokes
  Camera camera;
  std::shared_ptr<const Photo> mask;                   // the user's hair mask (null = none)
  std::vector<Stroke2D> strokes;                       // all kinds; Cut strokes are ignored
  std::shared_ptr<const PointCloud> cloud;             // surface for example strokes (null: H_c + head)
};

struct StrokeModelResult {
  std::vector<int> guideStrokes;            // document index of each guide stroke
  std::vector<RetrievalMatch> matches;      // per guide stroke
  std::vector<StrokeCheck> strokeChecks;    // per guide stroke: H_c against it
  std::shared_ptr<const Hairstyle> combined;   // H_c, per-point label colours; null without guides
  std::shared_ptr<const Hairstyle> examples;   // re-projected example strokes; null without any
  double retrievalSeconds = 0, combinationSeconds = 0, growthSeconds = 0, totalSeconds = 0;
};

// The single-view inputs of a photo workflow state (shared by the preview and Finish strands).
SingleViewInputs singleViewInputs(const Photo& photo, const std::vector<Stroke2D>& guides, const Camera& camera,
                                  const Photo* mask, const HairstyleDatabase* database, const HeadModel* head);

// H_c coloured by the label of its combination cell (labelColor), for the 3-D view.
Hairstyle colourByLabel(const Hairstyle& combined, const LabelGrid& labels);

StrokeModelResult runStrokeModel(const StrokeModelInputs& in, Progress& progress);

// The colour of combination label k (stroke k of the guides), sRGB in [0,1]; the canvas, the
// thumbnails and the 3-D result use the same palette.
Eigen::Vector3f labelColor(int label);


// Cut a hairstyle with the mask seen through the camera (occlusion by the standard head).
Hairstyle runCut(const Hairstyle& hair, const Photo& mask, const Camera& camera, const HeadModel& head,
                 const StrandCutterOptions& options, CutStats* stats);

struct HeadWireframe {
  std::vector<Eigen::Vector3f> from, to;   // segment end points (world mm)
  std::vector<Eigen::Vector3f> normal;     // outward normal of the triangle the segment lies on
  std::vector<std::uint8_t> hairline;      // 1 = on the hairline (scalp weight 0.5)
};

// Sections of the head every spacingMm horizontally (y = const) and vertically (x = const) above
// the neck, plus the hairline.
HeadWireframe headWireframe(const HeadModel& head, float spacingMm = 22.f);

// The standard head's pivot for the alignment handles (cranium centre, world mm) and its radius.
Eigen::Vector3d headPivot(const HeadModel& head);

}  // namespace hairdig
