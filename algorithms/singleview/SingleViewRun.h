// SingleViewRun: the chapter-5 pipeline as a sequence of named stages over one state, so that the
// command line (`hairdig single-view`, which runs them all) and the desktop application (which runs
// the first four after every stroke for its live preview, and the rest for Finish strands) compute
// the very same thing from the same inputs and options.
//
// The stages, in order (SingleViewStageId):
//   camera -> retrieval (Eq. 5.1-5.2) -> combination (Eq. 5.3-5.5) -> growth (H_c) -> hair mask ->
//   volume fit -> orientation map (5.4.1) -> depth fit -> cutting (5.3.3) -> tip extension ->
//   deformation (Eq. 5.6)
//   -> strand shapes (5.4.2-5.4.3) -> final depth fit -> front alignment -> re-cut -> result check
//   (the strokes against the final strands, StrokeCheck, and the visible silhouette against the
//   hair mask, VisibleSilhouette; growth checks the strokes against H_c too).
// A stage reads only the inputs and the outputs of earlier stages. setInputs() compares the new
// inputs with the previous ones and invalidates the first stage that reads a changed input and
// every stage after it; runThrough() runs the invalid stages up to the one asked for, in order.
// So a run continued later (the preview's growth, then Finish) equals a run made in one go.
#pragma once

#include "algorithms/singleview/SingleViewPipeline.h"

#include <memory>
#include <vector>

namespace hairdig {

enum class SingleViewStageId : int {
  Camera,
  Retrieval,
  Combination,
  Growth,
  HairMask,
  VolumeFit,
  OrientationMap,
  DepthFit,
  Cutting,
  TipExtension,
  Deformation,
  Shapes,
  FinalDepthFit,
  FrontAlignment,
  Recut,
  ResultCheck,
};
inline constexpr int kSingleViewStageCount = 16;

// Whether two cameras are identical (image size, intrinsics, pose), bit for bit.
bool sameCamera(const Camera& a, const Camera& b);

// The stage's name as the report and the log show it ("camera", "retrieval", ..., "re-cut").
const char* singleViewStageName(SingleViewStageId stage);

class SingleViewRun {
 public:
  explicit SingleViewRun(SingleViewOptions options = {});
  ~SingleViewRun();
  SingleViewRun(const SingleViewRun&) = delete;
  SingleViewRun& operator=(const SingleViewRun&) = delete;

  // New inputs: the stages from the first one that reads a changed input on become invalid. The
  // database and head are pointers the caller keeps alive; they are compared by address.
  void setInputs(const SingleViewInputs& inputs);
  // New options invalidate every stage.
  void setOptions(const SingleViewOptions& options);
  const SingleViewOptions& options() const { return options_; }

  // Runs every invalid stage up to and including `last` (the last stage: runAll) (stages switched off by the options are
  // skipped). Throws InputError on bad input (as runSingleView); a cancelled or failed stage stays
  // invalid, the earlier ones stay valid.
  const SingleViewResult& runThrough(SingleViewStageId last, Progress& progress);
  const SingleViewResult& result() const { return result_; }
  // Moves the result out; every stage becomes invalid.
  SingleViewResult takeResult();
  // Stages [0, validStages()) hold results for the current inputs.
  int validStages() const { return valid_; }

 private:
  struct Context;
  void validate();
  void runStage(SingleViewStageId stage, Progress& progress);
  void camera(Progress& progress);
  void retrieval(Progress& progress);
  void combination(Progress& progress);
  void growth(Progress& progress);
  void hairMask(Progress& progress);
  void volumeFit(Progress& progress);
  void orientationMap(Progress& progress);
  void depthFit(Progress& progress);
  void cutting(Progress& progress);
  void tipExtension(Progress& progress);
  void deformation(Progress& progress);
  void shapes(Progress& progress);
  void finalDepthFit(Progress& progress);
  void frontAlignment(Progress& progress);
  void recut(Progress& progress);
  void resultCheck(Progress& progress);
  bool enabled(SingleViewStageId stage) const;
  void invalidateFrom(int stage);

  SingleViewOptions options_;
  SingleViewInputs inputs_;
  SingleViewResult result_;
  std::unique_ptr<Context> context_;
  int valid_ = 0;
  bool validated_ = false;
  bool databaseChecked_ = false;
};

}  // namespace hairdig
