// CaptureWorkflow: the GUI's entry to the chapter 3 algorithms (algorithms/capture): fitting the
// head to a scan and running the capture pipeline, returning the result as layers to add plus
// the vote-inspection data and the `hairdig capture` pipeline step. Runs on a worker thread: it
// only reads its inputs (shared, immutable) and builds new data.
#pragma once

#include "algorithms/capture/HeadFitter.h"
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

struct CaptureWorkflowInputs {
  std::shared_ptr<const PointCloud> cloud;
  std::shared_ptr<const HeadModel> head;   // may be null: the capture uses the default head
  std::string cloudPath;                   // for the pipeline step; empty = "scan.ply"
  std::vector<int> databases;              // indices into thesisDatabaseParameters()
};

struct CaptureWorkflowResult {
  std::vector<Layer> layers;               // hair points, cover strands, clusters, ribbons, wisps, strands
  std::optional<SimilarityTransform> headTransform;   // the fitted head placement
  std::optional<HeadFitQuality> headFit;              // its quality (the Head panel shows it)
  std::vector<ExampleVotes> votes;
  QString summary;       // one line (status bar): "12,756 cover strands, ..., 30,000 strands"
  QString panelSummary;  // the Capture panel's form: one row per stage (rich text)
  PipelineStep step;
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
