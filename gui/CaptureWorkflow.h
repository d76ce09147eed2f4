// CaptureWorkflow: the GUI's entry to the chapter 3 algorithms (algorithms/capture): fitting the
// head to a scan and running the capture pipeline, returning the result as layers to add plus
// the vote-inspection data and the `hairdig capture` pipeline step. Runs on a worker thread: it
// only reads its inputs (shared, immutable) and builds new data.
#pragma once

#include "algorithms/capture/HeadFitter.h"
#include "algorithms/pipeline/CaptureRunArgs.h"
#include "gui/CapturePanel.h"
#include "model/Document.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"
#include "model/Progress.h"

#include <QString>

#include <memory>
#include <optional>
#include <vector>

namespace hairdig {

// The capture runs as `hairdig capture` would with `args` (captureOptionsFrom, the same database
// loading and head): the head layer contributes its placement (--head-pose when it is not the
// default one; every head the application makes is the built-in default head), which the head
// fit starts from unless args.noHeadFit. args.db and args.headPose are set from `databases` and
// `head`; the other arguments keep the command's defaults unless a caller sets them.
struct CaptureWorkflowInputs {
  std::shared_ptr<const PointCloud> cloud;
  std::shared_ptr<const HeadModel> head;   // may be null: the default head where it is defined
  std::string cloudPath;                   // for the pipeline step; empty = kCaptureCloudFile
  std::vector<int> databases;              // indices into thesisDatabaseParameters(); all = --db auto
  CaptureRunArgs args;
};

// The file a cloud without one is written to beside a saved pipeline (the capture step reads it).
inline constexpr const char* kCaptureCloudFile = "capture-cloud.ply";

// The arguments the capture of `in` runs with (args with --db and --head-pose from the inputs).
CaptureRunArgs captureRunArgs(const CaptureWorkflowInputs& in);

struct CaptureWorkflowResult {
  std::vector<Layer> layers;               // hair points, cover strands, clusters, ribbons, wisps, strands
  std::optional<SimilarityTransform> headTransform;   // the fitted head placement
  std::optional<HeadFitQuality> headFit;              // its quality (the Head panel shows it)
  std::vector<ExampleVotes> votes;
  QString summary;       // one line (status bar): "12,756 cover strands, ..., 30,000 strands"
  QString panelSummary;  // the Capture panel's form: one row per stage (rich text)
  PipelineStep step;       // `hairdig capture` with the same arguments (captureStep)
};

// Whether this build has the capture pipeline / head fitter; else why not (for a tooltip).
bool captureAvailable();
bool headFitAvailable();
QString captureUnavailableReason();
QString headFitUnavailableReason();

CaptureWorkflowResult runCaptureWorkflow(const CaptureWorkflowInputs& in, Progress& progress);
struct HeadFitWorkflowResult {
  SimilarityTransform transform;   // the head's new placement fitted to the cloud
  HeadFitQuality quality;          // how well it explains the cloud (HeadFitter's thresholds)
};
HeadFitWorkflowResult fitHeadWorkflow(const PointCloud& cloud, const HeadModel& head, Progress& progress);

}  // namespace hairdig
