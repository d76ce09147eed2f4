// BraidWorkspace: the braid workflow of chapter 4 and the field views (issue 6): scale lines drawn on the scan in 3-D, patch types, fitting, label colouring, patches, centerlines and tubes; orientation / label / occupancy fields on slices.
// It lives beside the window (created by it, parented to it) and sees it only as a WorkspaceHost:
// edits go through WorkspaceHost::pushCommand / pushLayers, so every edit is undoable. The Braid
// dock's widgets are a BraidPanel; this class is the workflow's controller and the 3-D scale-line
// tool.
//
// What a user does (Braid menu or the Braid panel):
//   1. Braid > New braid example (or the panel's "New example"): a synthetic braided hairstyle
//      on the default head, scanned like a depth camera; the view turns to the back.
//   2. "Draw" x / y / z in the panel (or Braid > Draw scale line): drag ON the scan surface
//      (surface picking: the front-most scan point under the cursor; at the braid's silhouette the
//      pick snaps to the edge): x across the braid (its width), y along one pattern period, z
//      through it (front to back, easiest from the side view, Shift+B). The two ends are then moved
//      along the view direction to their mean depth, so a line measures what the user sees on
//      screen (two silhouette picks can lie at different depths). Each line shows its length
//      in mm; dragging an endpoint handle moves it; every line is one undo step. Presses off the
//      scan, Alt+drag, middle and right drags still navigate.
//   3. Tick the patch types to try (3-strand, 4-strand, Dutch 5, fishtail) and press Fit braid:
//      the fitting runs in the background (progress + Cancel in the status bar).
//   4. Inspect: the per-point label colouring (Fig. 4.6c), candidate and selected patches,
//      connected centerlines, tubes and strands are layers (tick them in Layers); the Braid panel
//      lists every candidate (colour = its label colour, error, points, selected); clicking one
//      highlights its centerlines in the view.
// Fields (Fields panel / Braid > Fields menu): orientation fields as glyphs or streamlines on a
// movable slice, label grids as coloured slices, occupancy as an iso-surface; fields come from
// .vdb volumes (Import volume), the scan's orientations, or a hairstyle's occupancy + flow.
#pragma once

#include "algorithms/braid/BraidModel.h"
#include "gui/BraidWorkflow.h"
#include "gui/ScaleLines.h"
#include "gui/Viewport3D.h"

#include <QObject>
#include <QPointer>

#include <map>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QDockWidget;
class QTreeWidget;

namespace hairdig {

class BraidPanel;
class FieldPanel;
class PanelScrollArea;
class WorkspaceHost;

class BraidWorkspace : public QObject, private ViewportTool {
  Q_OBJECT

 public:
  explicit BraidWorkspace(WorkspaceHost& window);
  ~BraidWorkspace() override;

  WorkspaceHost& window() const { return host_; }   // the host (the main window)

  // 1. Example: replaces the document (like File > New from example); false while a job runs.
  bool newBraidExample(const BraidExampleOptions& options);
  // The lines the synthesizer suggests for the last example (nullopt without one).
  std::optional<BraidScaleLines> suggestedScaleLines() const { return suggested_; }
  const BraidCurveSet& exampleTruth() const { return truth_; }

  // Turns the camera to a preset direction framing the scan (not the whole head and body).
  void viewBraid(ViewPreset preset);

  // 2. Scale lines. The axis being drawn (0 x, 1 y, 2 z; -1 = none: the viewport navigates).
  void setActiveScaleLine(int axis);
  int activeScaleLine() const { return active_; }
  ScaleLineSet scaleLines() const;
  const Layer* scaleLinesLayer() const;
  // One undoable edit setting all three lines (e.g. loaded from a file or the suggestion).
  void setScaleLines(const ScaleLineSet& lines, const std::string& text);
  // The point cloud the lines are drawn on and the fitting reads (the panel's Scan choice).
  const Layer* scanLayer() const;

  // 3. Fitting.
  void setPatchTypes(const std::vector<BraidType>& types);
  std::vector<BraidType> patchTypes() const;
  // Random starts per patch, output strands (0 = no strand synthesis).
  void setFitSize(int starts, int strands);
  // The `hairdig braid` arguments of the panel (types, tails, starts, strands; seed 1) and the
  // options they give (braidOptionsFrom).
  BraidRunArgs fitArgs() const;
  BraidOptions fitOptions() const;
  // Starts the background fitting; false (and a status message saying why) when it cannot.
  bool runFitting();
  // The message of the last refused or failed fitting (empty after a success).
  QString lastError() const { return lastError_; }
  // Writes the files the recorded `braid` steps read beside a saved pipeline (the scale lines of
  // each fit as hairdig-braid-scale-lines JSON, and a scan that came from no file); returns the
  // names written. A step of a reopened project takes the current scale lines.
  std::vector<std::string> writePipelineInputs(const std::string& dir) const;

  // 4. Inspection.
  const std::vector<BraidCandidateInfo>& candidates() const { return candidates_; }
  void inspectCandidate(int label);
  const ScaleLineOverlay& overlay() const { return *overlay_; }
  FieldPanel* fieldPanel() const { return fieldPanel_; }
  QTreeWidget* candidateTree() const;
  PanelScrollArea* panelScrollArea() const { return panelScroll_; }

 private:
  // ViewportTool
  bool toolPress(QPointF position, Qt::KeyboardModifiers modifiers) override;
  void toolMove(QPointF position) override;
  void toolRelease(QPointF position) override;
  void toolCancel() override;

  void createPanel();
  void createMenu();
  void onDocumentChanged();
  void refreshScanChoices();
  void refreshLines();
  void refreshCandidates();
  void updateFitAvailability();
  void updateTool();
  std::optional<Eigen::Vector3f> surfaceAt(QPointF position) const;
  ScaleSegment inViewPlane(const ScaleSegment& s) const;
  void commitLine(int axis, const ScaleSegment& segment, const std::string& text);

  WorkspaceHost& host_;
  std::unique_ptr<ScaleLineOverlay> overlay_;
  int docObserver_ = 0;
  int active_ = -1;
  // Drag state: the axis being edited, the fixed end, whether an endpoint is moved.
  struct Drag {
    int axis = -1;
    Eigen::Vector3f fixed = Eigen::Vector3f::Zero();
    Eigen::Vector3f moving = Eigen::Vector3f::Zero();
    bool moveEnd = false;       // editing an existing line's endpoint
    bool overSurface = true;    // the cursor was last over the scan
    QPointF pressAt;            // widget position of the press
  } drag_;
  std::optional<BraidScaleLines> suggested_;
  BraidCurveSet truth_;
  std::vector<BraidCandidateInfo> candidates_;
  LayerId labelsLayer_ = 0;     // the labels layer of the fit the candidates belong to
  QString lastError_;
  QString resultText_;
  // The inputs of the recorded fits, by the file name their step reads.
  std::map<std::string, BraidScaleLines> pipelineLines_;
  std::map<std::string, std::shared_ptr<const PointCloud>> pipelineScans_;

  BraidPanel* panel_ = nullptr;
  QAction* fitAction_ = nullptr;
  std::array<QAction*, 3> drawActions_{};
  QDockWidget* dock_ = nullptr;
  PanelScrollArea* panelScroll_ = nullptr;
  FieldPanel* fieldPanel_ = nullptr;
};

}  // namespace hairdig
