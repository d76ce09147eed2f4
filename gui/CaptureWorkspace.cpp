#include "gui/CaptureWorkspace.h"

#include "gui/CapturePanel.h"
#include "gui/CaptureWorkflow.h"
#include "gui/HeadPanel.h"
#include "gui/HighlightOverlay.h"
#include "gui/JobRunner.h"
#include "gui/Viewport3D.h"
#include "gui/VotePlot.h"
#include "gui/WorkspaceHost.h"
#include "model/commands/AddLayerCommand.h"
#include "model/commands/MacroCommand.h"
#include "model/commands/SetHeadTransformCommand.h"
#include "model/commands/SetLayerDisplayCommand.h"
#include "model/commands/SetPipelineCommand.h"
#include "gui/VectorText.h"

#include <QAction>
#include <QPushButton>

namespace hairdig {

CaptureWorkspace::CaptureWorkspace(WorkspaceHost& host, HeadPanel* headPanel, CapturePanel* capturePanel)
    : QObject(host.hostWidget()), host_(host), headPanel_(headPanel), capturePanel_(capturePanel) {
  setObjectName("captureWorkspace");
  connect(headPanel_, &HeadPanel::fitRequested, this, [this] { fitHead(); });
  connect(capturePanel_, &CapturePanel::runRequested, this, [this] { runCapture(); });
  connect(capturePanel_, &CapturePanel::modeSelected, this, &CaptureWorkspace::showMode);
}

void CaptureWorkspace::showMode(int example, int mode) {
  HighlightOverlay* overlay = host_.highlightOverlay();
  overlay->clear("modeCover");
  overlay->clear("modeExample");
  const auto& ex = capturePanel_->inspection();
  if (example >= 0 && std::size_t(example) < ex.size() && mode >= 0) {
    const ExampleVotes& e = ex[std::size_t(example)];
    const Eigen::Vector3f c = modeColor(mode);
    if (std::size_t(mode) < e.modeCoverStrands.size()) overlay->setStrands("modeCover", e.modeCoverStrands[std::size_t(mode)], c, 2.f);
    if (std::size_t(mode) < e.modeExample.size()) overlay->setStrands("modeExample", e.modeExample[std::size_t(mode)], {1.f, 1.f, 1.f}, 4.f);
    const std::size_t covers = std::size_t(mode) < e.modeCoverStrands.size() ? e.modeCoverStrands[std::size_t(mode)].strandCount() : 0;
    host_.showMessage(QString("%1, mode %2: %3 cover strand%4 (colour), transformed example (white)")
                          .arg(e.name).arg(mode + 1).arg(covers).arg(covers == 1 ? "" : "s"));
  }
  host_.viewport()->requestRender();
}

bool CaptureWorkspace::newFromExample(const ExampleSceneOptions& options) {
  auto scene = std::make_shared<ExampleScene>();
  return host_.jobs()->start(
      QString("generating example (%1, %2 strands)").arg(QString::fromStdString(options.preset)).arg(options.strands),
      [scene, options](Progress& progress) { *scene = makeExampleScene(options, progress); },
      [this, scene, options] {
        host_.clearDocument();
        Document& doc = host_.document();
        Layer head;
        head.name = scene->head->name;
        head.data = scene->head;
        doc.insertLayer(std::move(head));
        Layer truth;
        truth.name = "ground truth (" + options.preset + ", seed " + std::to_string(options.seed) + ")";
        truth.data = scene->truth;
        truth.display.visible = false;
        truth.sourcePath = kExampleTruthFile;
        doc.insertLayer(std::move(truth));
        Layer scan;
        scan.name = "scan (" + std::to_string(options.cameras) + " cameras)";
        scan.data = scene->scan;
        scan.sourcePath = kExampleScanFile;
        doc.insertLayer(std::move(scan));
        doc.setPipeline(scene->steps);
        doc.title = "example " + options.preset;
        host_.markDocumentClean();
        host_.viewport()->resetCamera();
        host_.showMessage(QString("example ready: %1 scan points; ground truth hidden (tick it in Layers)").arg(scene->scan->size()));
      });
}

bool CaptureWorkspace::fitHead() {
  const Document& doc = host_.document();
  const Layer* cloudLayer = doc.firstOfKind(LayerKind::PointCloud);
  const Layer* headLayer = doc.firstOfKind(LayerKind::Head);
  if (!headFitAvailable() || !cloudLayer || !headLayer) {
    host_.showMessage(!headFitAvailable() ? headFitUnavailableReason() : "Fit head needs a head and a point-cloud scan");
    return false;
  }
  auto cloud = cloudLayer->get<PointCloud>();
  auto head = headLayer->get<HeadModel>();
  const LayerId id = headLayer->id;
  auto fitted = std::make_shared<HeadFitWorkflowResult>();
  return host_.jobs()->start(
      "fitting head", [cloud, head, fitted](Progress& p) { *fitted = fitHeadWorkflow(*cloud, *head, p); },
      [this, id, fitted] {
        if (!host_.document().find(id)) return;
        const SimilarityTransform& t = fitted->transform;
        host_.pushCommand(std::make_unique<SetHeadTransformCommand>(id, t, "Fit head to scan"));
        headPanel_->showFitQuality(fitted->quality, t);
        host_.showMessage(QString("head fitted%1: scale %2, translation %3 mm")
                              .arg(fitted->quality.ok() ? "" : " (doubtful: see the Head panel)")
                              .arg(t.scale, 0, 'f', 3).arg(vecText(t.translation, 1)));
      });
}

bool CaptureWorkspace::runCapture(const CaptureRunArgs& args) {
  const Document& doc = host_.document();
  const Layer* cloudLayer = nullptr;
  for (const Layer& l : doc.layers())
    if (l.kind() == LayerKind::PointCloud && l.display.visible && !cloudLayer) cloudLayer = &l;
  if (!cloudLayer) cloudLayer = doc.firstOfKind(LayerKind::PointCloud);
  if (!captureAvailable() || !cloudLayer) {
    host_.showMessage(!captureAvailable() ? captureUnavailableReason() : "Run capture needs a point-cloud scan");
    return false;
  }
  CaptureWorkflowInputs in;
  in.cloud = cloudLayer->get<PointCloud>();
  if (const Layer* h = doc.firstOfKind(LayerKind::Head)) in.head = h->get<HeadModel>();
  in.cloudPath = cloudLayer->sourcePath;
  in.databases = capturePanel_->selectedDatabases();
  in.args = args;
  if (in.databases.empty()) {
    host_.showMessage("tick at least one example database in the Capture panel");
    return false;
  }
  auto result = std::make_shared<CaptureWorkflowResult>();
  return host_.jobs()->start(
      "capturing", [in, result](Progress& p) { *result = runCaptureWorkflow(in, p); },
      [this, result, cloudId = cloudLayer->id, cloud = in.cloud, fromFile = !in.cloudPath.empty()] {
        if (!fromFile) pipelineCloud_ = cloud;
        const Document& doc = host_.document();
        auto macro = std::make_unique<MacroCommand>("Run capture");
        if (const Layer* h = doc.firstOfKind(LayerKind::Head); h && result->headTransform)
          macro->add(std::make_unique<SetHeadTransformCommand>(h->id, *result->headTransform, "Fit head"));
        if (const Layer* c = doc.find(cloudId); c && c->display.visible) {
          LayerDisplay d = c->display;
          d.visible = false;   // the result replaces the scan in view; tick it to compare
          macro->add(std::make_unique<SetLayerDisplayCommand>(cloudId, d));
        }
        for (Layer& l : result->layers) macro->add(std::make_unique<AddLayerCommand>(std::move(l)));
        std::vector<PipelineStep> steps = doc.pipeline();
        steps.push_back(result->step);
        macro->add(std::make_unique<SetPipelineCommand>(std::move(steps)));
        host_.pushCommand(std::move(macro));
        capturePanel_->setInspection(result->votes, result->panelSummary);
        if (result->headFit && result->headTransform) headPanel_->showFitQuality(*result->headFit, *result->headTransform);
        host_.showMessage("capture done: " + result->summary);
      });
}

void CaptureWorkspace::updateAvailability(QAction* fitAction, QAction* captureAction) {
  const Document& doc = host_.document();
  const bool busy = host_.isBusy();
  const Layer* cloud = doc.firstOfKind(LayerKind::PointCloud);
  const Layer* head = doc.firstOfKind(LayerKind::Head);
  QString why;
  if (!captureAvailable()) why = captureUnavailableReason();
  else if (!cloud) why = "Run capture needs a point-cloud scan: File > New from example, or Capture > Load scan.";
  else if (busy) why = "Run capture waits for the running job to finish.";
  captureAction->setEnabled(why.isEmpty());
  captureAction->setToolTip(why.isEmpty() ? "Run the chapter 3 capture on the scan (background job)" : why);
  capturePanel_->setRunAvailable(why.isEmpty(), why);
  QString fitWhy;
  if (!headFitAvailable()) fitWhy = headFitUnavailableReason();
  else if (!cloud && !head)
    fitWhy = "Fit head needs a head and a point-cloud scan: File > New from example adds both (the default head and a scan).";
  else if (!head) fitWhy = "Fit head needs a head layer: File > Import a head mesh, or File > New from example.";
  else if (!cloud) fitWhy = "Fit head needs a point-cloud scan to fit to: Capture > Load scan, or File > New from example.";
  else if (busy) fitWhy = "Fit head waits for the running job to finish.";
  fitAction->setEnabled(fitWhy.isEmpty());
  fitAction->setToolTip(fitWhy.isEmpty() ? "Fit the head to the scan's body points (background job)" : fitWhy);
  headPanel_->fitButton()->setEnabled(fitWhy.isEmpty());
  headPanel_->fitButton()->setToolTip(fitAction->toolTip());
}

}  // namespace hairdig
