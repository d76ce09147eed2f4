// CaptureWorkspace: the point-cloud workflow of chapter 3 (robust capture with simulated
// examples) as the window's third workspace beside the photo and braid ones: a new document from
// a synthetic example (head, hidden ground truth, multi-view scan), Fit head (the head's placement
// fitted to the scan's body points), Run capture on the visible scan with the Capture panel's
// databases and the head layer's placement, and the vote inspection (a mode's cover strands and
// transformed example drawn over the scene). It sees the window only as a WorkspaceHost, and
// keeps the Fit head / Run capture actions and buttons enabled only when they can run, with the
// reason in their tooltips otherwise.
#pragma once

#include "algorithms/pipeline/CaptureRunArgs.h"
#include "gui/ExampleScene.h"
#include "model/PointCloud.h"

#include <QObject>

#include <memory>

class QAction;

namespace hairdig {

class CapturePanel;
class HeadPanel;
class WorkspaceHost;

class CaptureWorkspace : public QObject {
  Q_OBJECT

 public:
  CaptureWorkspace(WorkspaceHost& host, HeadPanel* headPanel, CapturePanel* capturePanel);

  // Each returns false when it could not start (another job runs, or an input is missing: the
  // status bar says which).
  bool newFromExample(const ExampleSceneOptions& options);
  bool fitHead();
  bool runCapture(const CaptureRunArgs& args = {});

  // Enables the actions (and the panels' buttons) when they can run, with why not in the tooltip.
  void updateAvailability(QAction* fitHead, QAction* runCapture);
  // The cloud of the last recorded capture that came from no file (Save pipeline writes it).
  std::shared_ptr<const PointCloud> pipelineCloud() const { return pipelineCloud_; }

 private:
  void showMode(int example, int mode);

  WorkspaceHost& host_;
  HeadPanel* headPanel_;
  CapturePanel* capturePanel_;
  std::shared_ptr<const PointCloud> pipelineCloud_;
};

}  // namespace hairdig
